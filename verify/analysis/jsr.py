"""Transition matrices and certified lower bounds on their joint spectral radius.

For a scheme f^{k+1}_i = sum_j b_{i - m j} f^k_j the window of N consecutive values
starting at m i + e at level k+1 depends only on the window of N values starting at
i + t0 at level k, through the matrix T_e[s, t] = b_{e + s - m (t + t0)}.  Rows of a
product T_{e_L} ... T_{e_1} are residue classes of the L-step symbol, so
||S_b^L||_inf = max over words of length L of ||T_w||_inf, and S_b is contractive
(some ||S_b^L|| < 1) iff the joint spectral radius rho(T_0, ..., T_{m-1}) < 1
(Dyn and Levin 2002; Charina, Conti, Jetter, Zimmermann 2011).

For every product, rho(T_w)^(1/|w|) <= JSR.  The spectral radius of the exact rational
product is enclosed from its characteristic polynomial with python-flint's certified
complex root isolation; eigenvalues on the unit circle that are roots of unity are
recognised exactly through cyclotomic factors, so rho = 1 is decided, not guessed.

transition_matrices and the word products are written once over the Laurent type: over Q they
are fmpq_mat, over Q[t] (a one-parameter family) QtMatrix with polynomial entries, evaluated
at a parameter value with ``.at(t)`` (optimality.py).

>>> from verify.core.laurent import Laurent
>>> b = Laurent.from_coeffs([1, 1], lowest=0)          # S_b is the identity-like scheme
>>> bound = jsr_lower_bound(transition_matrices(b, 2), max_length=2)
>>> bound.at_least_one
True
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass

import flint

from ..core.laurent import Laurent
from ..core.precision import complex_roots, max_enclosure, working_precision
from .symbol import check_arity

__all__ = ["transition_matrices", "window_size", "word_product", "canonical_cycles", "SpectralRadius",
           "spectral_radius", "JSRLowerBound", "jsr_lower_bound"]


def window_size(lo: int, hi: int, m: int) -> tuple[int, int]:
    """Smallest window N (and level-k start offset t0) closed under the refinement."""
    t0 = -((hi) // m)                       # ceil(-hi / m)
    n = 1
    while True:
        t_max = (m - 1 + n - 1 - lo) // m
        if t_max <= t0 + n - 1:
            return n, t0
        n += 1


def transition_matrices(b: Laurent, m: int) -> list:
    """[T_0, ..., T_{m-1}] of the scheme with symbol b (see the module docstring), over b's
    ring: fmpq_mat over Q, QtMatrix over Q[t]."""
    check_arity(m)
    if b.is_zero():
        raise ValueError("the zero symbol has no transition matrices")
    n, t0 = window_size(b.low, b.high, m)
    matrix = b.ring.matrix
    mats = []
    for e in range(m):
        entries = [b[e + s - m * (t + t0)] for s in range(n) for t in range(n)]
        mats.append(matrix(n, entries))
    return mats


@dataclass(frozen=True)
class SpectralRadius:
    """A certified enclosure of rho(T) and whether rho(T) = 1 exactly."""
    ball: flint.arb
    exactly_one: bool

    def compare_one(self) -> int | None:
        """+1 if rho > 1, -1 if rho < 1, 0 if rho = 1, None if undecided."""
        if self.exactly_one:
            return 0
        if self.ball > 1:
            return 1
        if self.ball < 1:
            return -1
        return None


def spectral_radius(t: flint.fmpq_mat, prec: int = 128) -> SpectralRadius:
    """Certified enclosure of the spectral radius of an exact rational matrix."""
    with working_precision(prec):
        charpoly = t.charpoly()
        numer = charpoly.numer()
        moduli = [abs(r) for r, _ in complex_roots(charpoly)]
        radius = max_enclosure(moduli)
        exactly_one = False
        if radius.overlaps(flint.arb(1)):
            # Unimodular eigenvalues of a rational matrix at the top: decide exactly.
            factors = numer.factor()[1]
            unimodular = any(f.is_cyclotomic() for f, _ in factors)
            others: list[flint.arb] = []
            for f, _ in factors:
                if not f.is_cyclotomic():
                    others.extend(abs(r) for r, _ in complex_roots(f))
            if unimodular and all(o < 1 for o in others):
                exactly_one = True
                radius = flint.arb(1)
        return SpectralRadius(radius, exactly_one)


@dataclass(frozen=True)
class JSRLowerBound:
    """rho(T_w)^(1/|w|) <= JSR for the best word w found."""
    word: tuple[int, ...]
    radius: SpectralRadius          # of the product T_w
    ball: flint.arb                 # enclosure of rho(T_w)^(1/|w|)
    words_tried: int
    max_length: int

    @property
    def at_least_one(self) -> bool:
        """True when JSR >= 1 is certified (hence no L gives ||S^L|| < 1)."""
        c = self.radius.compare_one()
        return c is not None and c >= 0

    @property
    def exceeds_one(self) -> bool:
        return self.radius.compare_one() == 1


def word_product(mats, word):
    """T_{w_L} ... T_{w_1} for the word w = (w_1, ..., w_L), over either ring."""
    result = mats[word[0]]
    for e in word[1:]:
        result = mats[e] * result
    return result


def canonical_cycles(m: int, length: int):
    """Words up to cyclic rotation (rotations have equal spectral radius)."""
    seen = set()
    for word in itertools.product(range(m), repeat=length):
        rotations = [word[i:] + word[:i] for i in range(length)]
        key = min(rotations)
        if key not in seen:
            seen.add(key)
            yield key


def jsr_lower_bound(mats: list[flint.fmpq_mat], max_length: int = 6,
                    prec: int = 128, stop_above_one: bool = True) -> JSRLowerBound:
    """Best certified lower bound max_w rho(T_w)^(1/|w|) over words of length <= max_length.

    With ``stop_above_one`` the search ends at the first product with rho > 1 (enough to
    prove non-contractivity); otherwise it looks at every word.  A longer word replaces
    the best one only when it is larger beyond rounding, so ties keep the shortest word.
    """
    m = len(mats)
    best = None
    tried = 0
    with working_precision(prec):       # the roots rho^(1/|w|) too, not only the eigenvalues
        for length in range(1, max_length + 1):
            for word in canonical_cycles(m, length):
                tried += 1
                rad = spectral_radius(word_product(mats, word), prec)
                ball = rad.ball ** (flint.arb(1) / length) if length > 1 else rad.ball
                if best is None or ball.lower() > best.ball.upper():
                    best = JSRLowerBound(word, rad, ball, tried, max_length)
                if stop_above_one and rad.compare_one() == 1:
                    return JSRLowerBound(word, rad, ball, tried, max_length)   # the certificate
    if best is None:
        raise ValueError(f"no word to try: max_length must be >= 1 and there must be a matrix, "
                         f"got {max_length} and {m}")
    return JSRLowerBound(best.word, best.radius, best.ball, tried, max_length)
