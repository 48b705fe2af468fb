"""Exact infinity norms of iterated subdivision operators and the contractivity search.

For an m-ary scheme with symbol b(z) the L-step symbol is
b^[L](z) = prod_{j<L} b(z^(m^j)); the scheme S_b^L has m^L rules, one per residue class
r mod m^L, and ||S_b^L||_inf = max_r sum_j |b^[L]_{r + m^L j}| (Dyn and Levin 2002, sec. 4).
A difference scheme (1/m) S_n is contractive iff this norm drops below 1 for some L.

The computation is exact: b is scaled to an integer polynomial, the product is formed
in python-flint's fmpz_poly, and the residue sums are integers over a common
denominator.

>>> from verify.core.laurent import Laurent
>>> b = Laurent.from_coeffs([1, 2, 1], lowest=-1) / 4    # (1/2) S_1 of Chaikin's scheme
>>> iterated_norm(b, 2, 1)
IteratedNorm(m=2, L=1, value=1/2)
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import flint

from ..core.laurent import Laurent
from .symbol import check_arity

__all__ = ["IteratedNorm", "iterated_symbol", "iterated_norm", "contractivity_search",
           "ContractivityResult"]


@dataclass(frozen=True)
class IteratedNorm:
    """||S_b^L||_inf with its per-residue sums (exact).

    The sums are kept as integers over the common denominator ``scale`` so that
    L = 12 ternary steps (531441 classes) need no rational arithmetic per class.
    """
    arity: int
    steps: int
    offset: int                      # index of b^[L] whose class is column 0
    column_sums: tuple = field(repr=False)
    denominator: flint.fmpz = field(repr=False)

    @property
    def value(self) -> flint.fmpq:
        return flint.fmpq(max(self.column_sums), self.denominator)

    def __repr__(self) -> str:
        return f"IteratedNorm(m={self.arity}, L={self.steps}, value={self.value})"

    def distinct_sums(self) -> list[flint.fmpq]:
        return sorted(flint.fmpq(s, self.denominator) for s in set(self.column_sums))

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
    modulus = m ** steps
    if b.is_zero():
        return IteratedNorm(m, steps, 0, (flint.fmpz(0),) * modulus, flint.fmpz(1))
    numer, denom = b.integer_form()
    product = numer
    for _ in range(1, steps):                # b^[L](z) = b(z) b^[L-1](z^m)
        product = numer * product.inflate(m)
    coeffs = [abs(c) for c in product.coeffs()]
    coeffs.extend([flint.fmpz(0)] * ((-len(coeffs)) % modulus))
    rows = [coeffs[i:i + modulus] for i in range(0, len(coeffs), modulus)]
    column_sums = tuple(sum(col, flint.fmpz(0)) for col in zip(*rows))
    offset = b.low * (modulus - 1) // (m - 1)          # lowest index of b^[L]
    return IteratedNorm(m, steps, offset, column_sums, denom ** steps)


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
