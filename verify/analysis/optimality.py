"""Certified upper bounds of Rioul's Hoelder exponent over a parameter range: does the
parameter value p give the highest smoothness of a family?

For a family a(z; t) polynomial in t with n smoothing factors for every t, Rioul's exponent
is alpha(t) = (n - 1) - log_m rho(t), rho(t) the joint spectral radius of the transition
matrices T_e(t) of (1/m) S_n (see holder.py).  rho(t) >= rho(T_w(t))^(1/|w|) for every word
w, so alpha <= alpha(p) on a piece J of the range follows from

    T_w(t) has a real eigenvalue of modulus >= r = rho_p^|w| for every t in J,

where rho_p = m^(n - 1 - alpha(p)).  The characteristic polynomial chi_t is monic, so
chi_t(r) <= 0 gives a real eigenvalue >= r: that is the sign of one polynomial in t,
P(t) = det(r I - T_w(t)) (det(r I + T_w(t)) for a negative eigenvalue), decided exactly
with Sturm sequences.  The pieces next to p close with equality at p when rho_p is rational
(an exact Hoelder exponent at p); pieces where the best word at their midpoint does not
work are bisected.  Parameter values where the mask gains a smoothing factor (the common
roots of the division remainders) are split off and checked one by one with the exact
analysis at that value, because there alpha is not given by the n-factor formula.

The family is a Laurent polynomial over Q[t]; its factor chain, transition matrices (QtMatrix)
and word products are the functions of symbol.py and jsr.py that also serve a single mask.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import flint

from ..core.laurent import Laurent, to_fmpq
from ..core.polyt import QtMatrix
from ..core.precision import complex_roots, working_precision
from .families import _strip_end_roots, sign_on, spread, sturm_count
from .holder import HolderExponent, holder_exponent
from .jsr import jsr_lower_bound, transition_matrices, word_product
from .symbol import factor_chain, interpolating_residue

__all__ = ["OptimalityCovering", "generic_factors", "special_points", "cover_optimality", "exponent_at",
           "interpolatory_family", "smoother_point", "SAMPLE_BUDGET"]

ZERO = flint.fmpq_poly([])
ONE = flint.fmpq_poly([1])
MAX_WORD_LENGTH = 4          # words tried per piece (ternary: 24 cycles up to rotation)
MAX_MATRIX = 24              # polynomial determinants of larger transition matrices get slow


# ----------------------------------------------------------------------------- algebra
def generic_factors(a: Laurent, m: int) -> tuple[int, Laurent]:
    """(n, c): (1+...+z^(m-1))^n divides a for every t, and c = the n-th quotient stage
    (the factor chain over Q[t], symbol.py).  No cap: a capped count would make every member's
    n-factor exponent look <= n and hide the values that gain more factors."""
    if a.is_zero():
        return 0, a
    chain = factor_chain(a, m)
    return chain.factors, chain.masks[-1]


def special_points(stage: Laurent, m: int, lo, hi) -> tuple[list[flint.fmpq], int]:
    """Rational t in [lo, hi] where one more smoothing factor divides, and how many
    irrational such t lie there (the gcd of the remainders has them as roots)."""
    g = ZERO
    for r in stage.divmod_cyclic(m)[1].terms().values():
        g = r if g.is_zero() else g.gcd(r)
    if g.is_zero() or g.degree() <= 0:
        return [], 0
    rational = []
    for f, _ in g.factor()[1]:
        if f.degree() == 1:
            root = -f[0] / f[1]
            if lo <= root <= hi:
                rational.append(root)
    g_sqf = g
    for root in rational:
        while g_sqf(root) == 0:
            g_sqf = g_sqf // flint.fmpq_poly([-root, 1])
    irrational = 0
    if g_sqf.degree() > 0:
        q = _strip_end_roots(g_sqf, lo, hi)
        irrational = sturm_count(q, lo, hi) if q.degree() > 0 else 0
    return sorted(rational), irrational


def _at(mats: list[QtMatrix], value) -> list[flint.fmpq_mat]:
    return [mat.at(value) for mat in mats]


# A search budget for samples and witnesses: certified, but a looser box than the default
# budget's branch and bound, which can spend seconds on one point for little gain.
SAMPLE_BUDGET = {"max_word_length": 4, "max_depth": 10, "max_products": 400}


def exponent_at(scheme_family: Laurent, m: int, value, quick: bool = False) -> HolderExponent:
    """Rioul's exponent of the family member at a rational parameter value (holder.py)."""
    return holder_exponent(scheme_family.at(flint.fmpq(value)), m, **(SAMPLE_BUDGET if quick else {}))


# ----------------------------------------------------------------------------- covering
@dataclass
class OptimalityCovering:
    """alpha(t) <= alpha(p) for t in each certified piece; what is left and why."""
    factors: int                                   # n, smoothing factors for every t
    target: flint.fmpq | None                      # rho_p when rational (exact closure at p)
    pieces: list[tuple] = field(default_factory=list)       # (lo, hi, word, sign)
    special: list[tuple] = field(default_factory=list)      # (t, HolderExponent, below)
    failed: list[tuple] = field(default_factory=list)       # (lo, hi, reason)
    irrational_special: int = 0
    intervals_examined: int = 0

    @property
    def complete(self) -> bool:
        return not self.failed and self.irrational_special == 0 \
            and all(below for _, _, below in self.special)


def _thresholds(product_at_middle: flint.fmpq_mat, r: flint.fmpq, sign: int) -> list[flint.fmpq]:
    """r, then a rational between the largest real eigenvalue (times sign) at the piece's
    middle and the next one: chi(r) <= 0 only sees an odd number of eigenvalues above r, so
    two eigenvalues above r need a higher threshold (any threshold >= r is sound)."""
    roots = complex_roots(product_at_middle.charpoly().numer())
    values = sorted({round(sign * float(e.real.mid()), 12) for e, _ in roots
                     if e.imag.contains(0)}, reverse=True)
    out = [r]
    if values and values[0] > float(r):
        below = max(values[1], float(r)) if len(values) > 1 else float(r)
        near = Fraction((values[0] + below) / 2).limit_denominator(10 ** 6)
        guess = flint.fmpq(near.numerator, near.denominator)
        if guess > r:
            out.append(guess)
    return out


def _word_certifies(mats: list[QtMatrix], word, r: flint.fmpq, lo, hi, check_lo: bool, check_hi: bool):
    """+1 / -1: T_w(t) has an eigenvalue >= r / <= -r for every t in the piece; else None."""
    product = word_product(mats, word)
    d = len(product)
    try:
        middle = _at([product], (lo + hi) / 2)[0]
    except (ValueError, ZeroDivisionError):
        middle = None
    for sign in (1, -1):
        candidates = _thresholds(middle, r, sign) if middle is not None else [r]
        for threshold in candidates:
            shifted = [[(ONE * threshold if i == j else ZERO) - product[i][j] * sign
                        for j in range(d)] for i in range(d)]
            p = QtMatrix(shifted).det()      # det(x I - sign T_w(t)) is monic in x: <= 0 suffices
            if sign_on(p, lo, hi) not in (0, -1):
                continue
            if (check_lo and p(lo) > 0) or (check_hi and p(hi) > 0):
                continue
            return sign
    return None


def cover_optimality(a: Laurent, m: int, p, alpha_p: HolderExponent, lo, hi,
                     lo_closed: bool, hi_closed: bool, min_width=flint.fmpq(1, 10 ** 5),
                     max_intervals: int = 200) -> OptimalityCovering:
    """Certify alpha(t) <= alpha(p) for every t of the range, piece by piece."""
    p, lo, hi = flint.fmpq(p), flint.fmpq(lo), flint.fmpq(hi)
    n, stage = generic_factors(a, m)
    cover = OptimalityCovering(n, None)
    if a.value_at_one() != m:
        cover.failed.append((lo, hi, f"the symbol at z = 1 is not {m} for every parameter value"))
        return cover
    if n == 0:
        cover.failed.append((lo, hi, "the family has no smoothing factor for every parameter value"))
        return cover
    mats = transition_matrices(stage / m, m)      # (1/m) S_n, over Q[t]
    if len(mats[0]) > MAX_MATRIX:
        cover.failed.append((lo, hi, f"transition matrices of size {len(mats[0])} (more than "
                                     f"{MAX_MATRIX}) are not covered"))
        return cover
    rho = alpha_p.jsr.exact
    if rho is not None and rho.is_Rational:
        cover.target = to_fmpq(rho) * flint.fmpq(m) ** (n - alpha_p.order)

    def target_power(length: int) -> flint.fmpq:
        if cover.target is not None:
            return cover.target ** length
        # rho_p <= m^(n - 1 - alpha_lower(p)): a rational above it keeps the bound sound
        with working_precision(128):
            return _rational_above(flint.arb(m) ** ((n - 1 - alpha_p.lower.lower()) * length))

    specials, cover.irrational_special = special_points(stage, m, lo, hi)
    specials = [s for s in specials if (lo < s < hi) or (s == lo and lo_closed) or (s == hi and hi_closed)]
    for s in specials:
        h = exponent_at(a, m, s)
        cover.special.append((s, h, bool(h.upper <= alpha_p.lower) or s == p))
    cuts = sorted({lo, hi, *specials, *([p] if lo < p < hi else [])})
    queue = []
    for left, right in zip(cuts, cuts[1:]):
        check_left = left not in specials and (left != lo or lo_closed)
        check_right = right not in specials and (right != hi or hi_closed)
        queue.append((left, right, check_left, check_right))
    while queue:
        left, right, check_left, check_right = queue.pop(0)
        cover.intervals_examined += 1
        middle = (left + right) / 2
        word = jsr_lower_bound(_at(mats, middle), MAX_WORD_LENGTH, stop_above_one=False).word
        sign = _word_certifies(mats, word, target_power(len(word)), left, right, check_left, check_right)
        if sign is not None:
            cover.pieces.append((left, right, word, sign))
        elif right - left > min_width and cover.intervals_examined + len(queue) < max_intervals:
            queue.append((left, middle, check_left, True))
            queue.append((middle, right, False, check_right))
        else:
            cover.failed.append((left, right, f"no word of length <= {MAX_WORD_LENGTH} bounds the "
                                              "exponent by alpha(p) on this piece"))
    cover.pieces.sort(key=lambda piece: piece[0])
    cover.failed.sort(key=lambda piece: piece[0])
    return cover


def _rational_above(ball: flint.arb) -> flint.fmpq:
    """The exact upper end of the ball, as a rational number."""
    if not ball.is_finite():
        raise ArithmeticError("the target spectral radius is not finite")
    man, exp = ball.upper().man_exp()
    return flint.fmpq(man) * flint.fmpq(2) ** exp if exp >= 0 else flint.fmpq(man, 2 ** -exp)


def interpolatory_family(a: Laurent, m: int) -> bool:
    """One rule copies an old point for every parameter value (so the basic limit function
    interpolates, its shifts are stable, and Rioul's exponent is its Hoelder exponent)."""
    return interpolating_residue(a, m) is not None


def smoother_point(a: Laurent, m: int, alpha_p: HolderExponent, cover: OptimalityCovering,
                   tries: int = 6):
    """(t, exponent) with alpha(t) > alpha(p) certified: a special value of the covering, or
    the midpoint of one of the pieces it did not close; None if none is found."""
    for t, h, _ in cover.special:
        if h.lower > alpha_p.upper:
            return t, h
    for lo, hi, *_ in spread(cover.failed, tries):
        t = (lo + hi) / 2
        try:
            h = exponent_at(a, m, t, quick=True)
        except ValueError:
            continue
        if h.lower > alpha_p.upper:
            return t, h
    return None
