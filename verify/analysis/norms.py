"""Exact infinity norms of iterated subdivision operators and the contractivity search.

For an m-ary scheme with symbol b(z) the L-step symbol is
b^[L](z) = prod_{j<L} b(z^(m^j)); the scheme S_b^L has m^L rules, one per residue class
r mod m^L, and ||S_b^L||_inf = max_r sum_j |b^[L]_{r + m^L j}| (Dyn and Levin 2002, sec. 4).
A difference scheme (1/m) S_n is contractive iff this norm drops below 1 for some L.

The computation is exact: b is scaled to an integer polynomial and the residue sums are
integers over a common denominator. For large L the L-step symbol is never formed: the
columns come from products of the transition matrices, in numpy int64 limbs, block by
block (L = 14 ternary: 4.8 million classes in ~1 s and ~250 MiB instead of 8 s and 2.4 GiB).

>>> from verify.core.laurent import Laurent
>>> b = Laurent.from_coeffs([1, 2, 1], lowest=-1) / 4    # (1/2) S_1 of Chaikin's scheme
>>> iterated_norm(b, 2, 1)
IteratedNorm(m=2, L=1, value=1/2)
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import flint
import numpy as np

from ..core.laurent import Laurent
from .symbol import check_arity

__all__ = ["IteratedNorm", "iterated_symbol", "iterated_norm", "contractivity_search",
           "ContractivityResult"]


@dataclass(frozen=True)
class IteratedNorm:
    """||S_b^L||_inf with its per-residue sums (exact).

    The sums are integers over the common denominator ``denominator``, packed as fixed-width
    big-endian records in ``packed_sums`` (one per column, ``width`` bytes each): L = 14
    ternary steps (4.8 million classes) then take 72 MB instead of 4.8 million Python ints.
    Column i is the class of index ``offset + i`` of b^[L].
    """
    arity: int
    steps: int
    offset: int                      # index of b^[L] whose class is column 0
    maximum: flint.fmpz = field(repr=False)
    denominator: flint.fmpz = field(repr=False)
    packed_sums: bytes = field(repr=False)
    width: int = field(repr=False)

    @property
    def value(self) -> flint.fmpq:
        return flint.fmpq(self.maximum, self.denominator)

    def __repr__(self) -> str:
        return f"IteratedNorm(m={self.arity}, L={self.steps}, value={self.value})"

    @property
    def column_sums(self) -> tuple[flint.fmpz, ...]:
        """The numerators of the residue sums, column by column (decoded on demand)."""
        data, w = self.packed_sums, self.width
        return tuple(flint.fmpz(int.from_bytes(data[i:i + w], "big")) for i in range(0, len(data), w))

    def distinct_sums(self) -> list[flint.fmpq]:
        records = np.unique(np.frombuffer(self.packed_sums, dtype=np.dtype((np.void, self.width))))
        numerators = sorted(int.from_bytes(r.tobytes(), "big") for r in records)
        return [flint.fmpq(s, self.denominator) for s in numerators]

    @property
    def residue_sums(self) -> dict[int, flint.fmpq]:
        """{r: sum_j |b^[L]_{r + m^L j}|} for every residue class r mod m^L."""
        modulus = self.arity ** self.steps
        return {(self.offset + i) % modulus: flint.fmpq(s, self.denominator)
                for i, s in enumerate(self.column_sums)}


def iterated_symbol(b: Laurent, m: int, steps: int) -> Laurent:
    """b^[L](z) = prod_{j=0}^{L-1} b(z^(m^j))."""
    check_arity(m)
    result = Laurent.one()
    for j in range(steps):
        result = result * b.substitute_power(m ** j)
    return result


def iterated_norm(b: Laurent, m: int, steps: int) -> IteratedNorm:
    """Exact ||S_b^L||_inf for L = steps >= 1, with every residue-class sum."""
    check_arity(m)
    if steps < 1:
        raise ValueError("the number of steps L must be >= 1")
    if b.is_zero():
        return IteratedNorm(m, steps, 0, flint.fmpz(0), flint.fmpz(1), bytes(m ** steps), 1)
    numer, denom = b.integer_form()
    p = [int(c) for c in numer.coeffs()]
    maximum, packed, width = _class_sums(p, m, steps)
    offset = b.low * (m ** steps - 1) // (m - 1)          # lowest index of b^[L]
    return IteratedNorm(m, steps, offset, flint.fmpz(maximum), denom ** steps, packed, width)


# The class sums without the L-step symbol --------------------------------------------------
# With p(z) = z^-low * numerator of b and p^[L] its L-step product, the coefficients of column
# i = i' + m^(L-1) e (i' < m^(L-1), e < m) are v^L_i = A_e v^(L-1)_i', where
# v^L_i[j] = p^[L]_{i + m^L j} (j < J) and A_e[j][t] = p_{e + m j - t}: the transition matrices.
# So column i = sum_l e_l m^(l-1) holds A_(e_L) ... A_(e_1) v^0 with v^0 = (1, 0, ..., 0).
# The columns are formed L1 digits at a time in numpy: the m^L1 prefix vectors W once, then
# W B_h^T for each of the m^L2 suffix products B_h (exact, flint), class sum = |row|_1.
# Integers are int64 arrays of base-2^24 limbs (the last one signed); every coefficient and
# class sum is at most H^L with H = sum |p_k| (the 1-norm is submultiplicative), which fixes
# the number of limbs; a limb product is < 2^48, so int64 sums of < 2^15 of them are exact.

_BITS = 24
_MASK = (1 << _BITS) - 1
_HALF = 1 << (_BITS - 1)
_CHUNK = 1 << 18                   # entries (rows * J) of one block of columns
_SMALL = 1 << 11                   # up to this many entries the whole product is quicker


def _limbs_for(bound: int) -> int:
    """Limbs enough for every integer |x| <= bound (x < 2^(24 K - 1))."""
    return (bound.bit_length() + _BITS) // _BITS


def _split(x: int, limbs: int) -> list[int]:
    return [(x >> (_BITS * k)) & _MASK for k in range(limbs - 1)] + [x >> (_BITS * (limbs - 1))]


def _normalize(c: np.ndarray) -> np.ndarray:
    """Carry the limbs c[0], c[1], ... in place: all but the last into [0, 2^24), the last signed.

    Exact when the value fits (|x| < 2^(24 K - 1)); carries past the top limb are
    multiples of 2^(24 K) and drop out.
    """
    for k in range(len(c) - 1):
        carry = c[k] >> _BITS
        c[k] &= _MASK
        c[k + 1] += carry
    top = c[-1]
    top += _HALF
    top &= _MASK
    top -= _HALF
    return c


def _apply(w: np.ndarray, matrix: list[list[int]], limbs: int) -> np.ndarray:
    """matrix times the columns of w (K_w, J, N), truncated to ``limbs`` limbs (exact if they fit).

    One int64 matmul with the limb-Toeplitz form of the matrix,
    T[(k, j), (a, t)] = limb (k - a) of matrix[j][t]; limbs lead so that carries run over
    contiguous rows.
    """
    kw, size, n = w.shape
    kb = _limbs_for(max(abs(x) for row in matrix for x in row))
    toeplitz = np.zeros((limbs, size, kw, size), dtype=np.int64)
    for j, row in enumerate(matrix):
        for t, x in enumerate(row):
            for b, limb in enumerate(_split(x, kb)):
                for a in range(min(kw, limbs - b)):
                    toeplitz[a + b, j, a, t] = limb
    out = toeplitz.reshape(limbs * size, kw * size) @ w.reshape(kw * size, n)
    return _normalize(out.reshape(limbs, size, n))


def _column_sums(c: np.ndarray) -> np.ndarray:
    """|column|_1 of signed limb columns (K, J, N) -> (K, N) normalised, non-negative."""
    np.negative(c, out=c, where=c[-1] < 0)
    return _normalize(c.sum(axis=1))


def _pack(s: np.ndarray) -> bytes:
    """(K, N) non-negative normalised limbs -> N big-endian records of 3 K bytes."""
    be = np.ascontiguousarray(s[::-1].T, dtype=">u4").view(np.uint8)
    return be.reshape(s.shape[1], -1, 4)[:, :, 1:].tobytes()


def _max_column(s: np.ndarray) -> int:
    rows = np.arange(s.shape[1])
    for k in reversed(range(len(s))):              # lexicographic from the top limb
        column = s[k, rows]
        rows = rows[column == column.max()]
    return sum(int(x) << (_BITS * k) for k, x in enumerate(s[:, rows[0]]))


_MAX_NUMPY_WIDTH = 256      # limbs * J of one int64 block (Ko at L = 14: 5 * 3; 2^100 masks: 52 * 29)


def _class_sums(p: list[int], m: int, steps: int) -> tuple[int, bytes, int]:
    """(max, packed records, record width) of sum_j |p^[L]_{i + m^L j}| over i < m^L."""
    d = len(p) - 1
    size = max(1, -(-d // (m - 1)))                  # J: coefficients per column
    mats = [[[p[e + m * j - t] if 0 <= e + m * j - t <= d else 0 for t in range(size)]
             for j in range(size)] for e in range(m)]
    # ||A_e x||_1 <= sigma ||x||_1: every coefficient and class sum of p^[L] is <= sigma^L
    sigma = max(sum(abs(row[t]) for row in a) for a in mats for t in range(size))
    limbs = _limbs_for(sigma ** steps)
    # int64 sums could overflow, too small for numpy, or a block so wide that the (limbs J)^2
    # int64 products lose to flint's product (measured: J = 29 with 52 limbs, 200x slower)
    if size * limbs >= 1 << 14 or m ** steps * size <= _SMALL or size * limbs > _MAX_NUMPY_WIDTH:
        return _sums_by_product(p, m, steps, limbs)
    prefix = steps
    while prefix > 1 and m ** prefix * size > _CHUNK:
        prefix -= 1
    w = np.zeros((1, size, 1), dtype=np.int64)
    w[0, 0, 0] = 1                                   # v^0: the coefficients of p^[0] = 1
    for level in range(1, prefix + 1):               # column i' + m^(level-1) e: A_e v_i'
        w = np.concatenate([_apply(w, a, _limbs_for(sigma ** level)) for a in mats], axis=2)
    best, chunks = 0, []
    for b in _suffix_products(mats, steps - prefix):   # column i' + m^prefix h: B_h v_i'
        s = _column_sums(_apply(w, b, limbs))
        best = max(best, _max_column(s))
        chunks.append(_pack(s))
    return best, b"".join(chunks), 3 * limbs


def _suffix_products(mats: list[list[list[int]]], length: int) -> list[list[list[int]]]:
    """B_h = A_(e_length) ... A_(e_1) for h = sum_l e_l m^(l-1), exactly (flint)."""
    size = len(mats[0])
    factors = [flint.fmpz_mat(a) for a in mats]
    products = [flint.fmpz_mat(size, size, [int(i == j) for i in range(size) for j in range(size)])]
    for _ in range(length):
        products = [a * q for a in factors for q in products]
    return [[[int(q[i, j]) for j in range(size)] for i in range(size)] for q in products]


def _sums_by_product(p: list[int], m: int, steps: int, limbs: int) -> tuple[int, bytes, int]:
    """The same sums from the whole product p^[L]: for small L (no numpy overhead) and for
    masks too long for int64 limb sums."""
    modulus = m ** steps
    numer = flint.fmpz_poly(p)
    product = numer
    for _ in range(1, steps):                        # p^[L](z) = p(z) p^[L-1](z^m)
        product = numer * product.inflate(m)
    sums = [0] * modulus
    for i, c in enumerate(product.coeffs()):
        sums[i % modulus] += abs(int(c))
    return max(sums), b"".join(s.to_bytes(3 * limbs, "big") for s in sums), 3 * limbs


@dataclass(frozen=True)
class ContractivityResult:
    """Outcome of searching L = 1 .. max_steps for ||S_b^L|| < 1."""
    arity: int
    max_steps: int
    norms: tuple[flint.fmpq, ...]          # norms[L-1] = ||S_b^L||

    @property
    def contractive_at(self) -> int | None:
        for L, n in enumerate(self.norms, start=1):
            if n < 1:
                return L
        return None

    @property
    def is_contractive(self) -> bool:
        return self.contractive_at is not None

    def __repr__(self) -> str:
        L = self.contractive_at
        if L is not None:
            return f"ContractivityResult(m={self.arity}, contractive at L = {L}: ||S^{L}|| = {self.norms[L - 1]})"
        if not self.norms:
            return f"ContractivityResult(m={self.arity}, no step tried)"
        least = min(range(len(self.norms)), key=lambda i: self.norms[i])
        return (f"ContractivityResult(m={self.arity}, not contractive for L = 1..{len(self.norms)}; "
                f"least norm {self.norms[least]} at L = {least + 1})")


def contractivity_search(b: Laurent, m: int, max_steps: int = 10,
                         norm: Callable[[int], flint.fmpq] | None = None) -> ContractivityResult:
    """Smallest L <= max_steps with ||S_b^L||_inf < 1 (stops at the first one).

    ``norm`` (L -> ||S_b^L||_inf) lets a caller that caches the norms supply them.

    >>> contractivity_search(Laurent.from_coeffs([-1, 0, 9, 16, 9, 0, -1], -3) / 16, 2)   # S itself
    ContractivityResult(m=2, not contractive for L = 1..10; least norm 5/4 at L = 1)
    >>> contractivity_search(Laurent.from_coeffs([-1, 1, 8, 8, 1, -1], -2) / 16, 2)   # (1/2) S_1
    ContractivityResult(m=2, contractive at L = 1: ||S^1|| = 5/8)
    """
    norms: list[flint.fmpq] = []
    for L in range(1, max_steps + 1):
        n = norm(L) if norm is not None else iterated_norm(b, m, L).value
        norms.append(n)
        if n < 1:
            break
    return ContractivityResult(m, max_steps, tuple(norms))
