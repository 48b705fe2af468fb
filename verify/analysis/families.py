"""Certified smoothness over a parameter range for a mask polynomial in one parameter.

For a family a(z; t) whose coefficients are polynomials in t, the coefficients of the
L-step symbol of (1/m) S_n are polynomials in t too, and on a parameter interval where
none of them changes sign, every residue-class sum f_r(t) = sum_j |c_j(t)| is one
polynomial.  ||((1/m) S_n)^L|| < 1 on the interval is then the positivity of the
polynomials 1 - f_r, which is decided exactly with Sturm sequences over Q (no floating
point, no sampling).  Coefficients that change sign inside the interval are handled by
taking every sign pattern (an upper bound), or by bisection.  Roots at an open end of the
claimed range are allowed, so a range like (0, 1/50) whose end scheme is not smooth can
still be certified up to that end.  Each polynomial's Sturm sequence is built once (a bounded
cache keyed by the polynomial) and its real roots are located lazily, exactly, only as finely
as the sub-intervals asked about need: the bisection asks the same polynomials again and again.

Contractivity of (1/m) S_{k+1} for every t in the interval gives C^k for every t
(Dyn-Levin 2002), provided the sub-mask sums are 1 for every t (checked exactly).

The family is a Laurent polynomial over Q[t] (``Laurent.from_scheme``); the difference scheme,
the iterated symbol and its residue classes are the same functions as for one mask
(symbol.py, norms.py), applied over that ring.
"""
from __future__ import annotations

import bisect
import itertools
from collections import OrderedDict
from dataclasses import dataclass, field

import flint

from ..core.laurent import Laurent
from .norms import iterated_symbol
from .symbol import NotDivisible, difference_scheme, residue_classes, submask_sums

__all__ = ["RangeResult", "certify_smoothness_range", "range_texts", "bracket_text",
           "sturm_count", "sign_on", "positive_on", "spread", "norm_below_one", "ClassSums"]

X = flint.fmpq_poly([0, 1])


# ----------------------------------------------------------------------------- Sturm
def _squarefree(p: flint.fmpq_poly) -> flint.fmpq_poly:
    g = p.gcd(p.derivative())
    return p if g.degree() <= 0 else p // g


def _sign_changes(seq, x) -> int:
    signs = [v for v in (s(x) for s in seq) if v != 0]
    return sum(1 for a, b in zip(signs, signs[1:]) if (a > 0) != (b > 0))


def _sign(v) -> int:
    return (v > 0) - (v < 0)


class _Roots:
    """The distinct real roots of p, located lazily and exactly.

    Sorted rational breakpoints x carry C(x) = #{roots <= x} and sign p(x).  A gap without
    a root is never refined; a gap with one root is an isolating interval, narrowed by one
    evaluation of p when a query point falls inside it; only a gap with several roots costs a
    Sturm evaluation (V(x), C(x) = V(-oo) - V(x)).  Built once per polynomial: the range
    certification asks the same coefficient polynomials on hundreds of sub-intervals."""
    __slots__ = ("p", "seq", "v_minus", "total", "sign_plus", "xs", "counts", "signs")

    def __init__(self, p: flint.fmpq_poly):
        p = _squarefree(p)
        self.p, self.seq = p, [p]
        self.xs: list[flint.fmpq] = []             # breakpoints, sorted
        self.counts: list[int] = []                # C(x) at each
        self.signs: list[int] = []                 # sign p(x) at each (0: x is a root)
        if p.degree() <= 0:
            self.v_minus = self.total = 0
            self.sign_plus = _sign(p(0))
            return
        seq = self.seq = [p, p.derivative()]
        while True:
            r = -(seq[-2] % seq[-1])
            if r.is_zero():
                break
            seq.append(r)
        plus = [_sign(s.leading_coefficient()) for s in seq]
        minus = [v if s.degree() % 2 == 0 else -v for v, s in zip(plus, seq)]
        self.v_minus = sum(1 for a, b in zip(minus, minus[1:]) if a != b)
        self.total = self.v_minus - sum(1 for a, b in zip(plus, plus[1:]) if a != b)
        self.sign_plus = plus[0]

    def upto(self, x) -> tuple[int, bool]:
        """(#roots <= x, whether x is a root)."""
        xs = self.xs
        i = bisect.bisect_left(xs, x)
        if i < len(xs) and xs[i] == x:
            return self.counts[i], self.signs[i] == 0
        c_lo = self.counts[i - 1] if i else 0
        c_hi, s_hi = (self.counts[i], self.signs[i]) if i < len(xs) else (self.total, self.sign_plus)
        inside = c_hi - c_lo - (s_hi == 0)          # roots strictly inside the gap around x
        if inside == 0:
            return c_lo, False
        s = _sign(self.p(x))
        if inside == 1 and s == 0:
            c = c_lo + 1
        elif inside == 1 and s_hi != 0:
            c = c_lo + (s == s_hi)          # the root lies left of x iff p keeps its sign up to the gap end
        else:
            c = self.v_minus - _sign_changes(self.seq, x)
        xs.insert(i, x)
        self.counts.insert(i, c)
        self.signs.insert(i, s)
        return c, s == 0

    def between(self, lo, hi) -> int:
        """Distinct roots in the open interval (lo, hi)."""
        c_hi, at_hi = self.upto(hi)
        return c_hi - self.upto(lo)[0] - at_hi


_ROOTS: OrderedDict = OrderedDict()
ROOTS_CACHE_SIZE = 4096                 # polynomials; a range run of the 4-point family builds ~1,100


def _roots(p: flint.fmpq_poly) -> _Roots:
    """The root structure of p from a bounded LRU cache keyed by p's integer coefficients."""
    key = (tuple(p.numer().coeffs()), int(p.denom()))
    hit = _ROOTS.get(key)
    if hit is None:
        hit = _ROOTS[key] = _Roots(p)
        if len(_ROOTS) > ROOTS_CACHE_SIZE:
            _ROOTS.popitem(last=False)
    else:
        _ROOTS.move_to_end(key)
    return hit


def sturm_count(p: flint.fmpq_poly, lo: flint.fmpq, hi: flint.fmpq) -> int:
    """Distinct real roots of p in the open interval (lo, hi); p(lo), p(hi) != 0 required
    (in general: V(lo) - V(hi), the roots in (lo, hi]).  From the cached root structure."""
    r = _roots(p)
    return r.upto(hi)[0] - r.upto(lo)[0] if r.total else 0


def _strip_end_roots(p, lo, hi):
    """Divide out roots at the ends: p = (t - lo)^a (hi - t)^b q with q(lo), q(hi) != 0."""
    left, right = X - lo, hi - X
    while p(lo) == 0 and not p.is_zero():
        p = p // left
    while p(hi) == 0 and not p.is_zero():
        p = p // right
    return p


def sign_on(p: flint.fmpq_poly, lo, hi) -> int | None:
    """+1 / -1 if p has one sign on the open interval (lo, hi), 0 if p = 0, None if it has a
    root there (of any multiplicity: a double root counts as a change).

    >>> t, q = flint.fmpq_poly([0, 1]), flint.fmpq
    >>> sign_on(t * (1 - t), q(0), q(1)), sign_on((2 * t - 1) ** 2, q(0), q(1)), sign_on(t - 2, q(0), q(1))
    (1, None, -1)
    """
    if p.is_zero():
        return 0
    r = _roots(p)
    if r.total and r.between(lo, hi):
        return None
    return 1 if p((lo + hi) / 2) > 0 else -1


def positive_on(g: flint.fmpq_poly, lo, hi, zero_ok_lo: bool, zero_ok_hi: bool) -> bool:
    """g > 0 on [lo, hi], except that g may vanish at an end flagged zero_ok."""
    if g.is_zero():
        return False
    g_lo, g_hi = g(lo), g(hi)
    if g_lo < 0 or g_hi < 0 or (g_lo == 0 and not zero_ok_lo) or (g_hi == 0 and not zero_ok_hi):
        return False
    r = _roots(g)
    return not (r.total and r.between(lo, hi)) and g((lo + hi) / 2) > 0


def spread(pieces: list, count: int = 6) -> list:
    """Up to ``count`` pieces evenly spread over the list, the last one included: where to look
    for a counterexample (the pieces next to a certified one are the least likely)."""
    if len(pieces) <= count:
        return list(pieces)
    step = (len(pieces) - 1) / (count - 1)
    return [pieces[round(i * step)] for i in range(count)]


# ----------------------------------------------------------------------------- algebra
# ----------------------------------------------------------------------------- certification
class ClassSums:
    """The residue classes of one L-step symbol over Q[t] (coefficient lists in residue order),
    built once per L for a whole range, and the classes last seen to reach 1 at a midpoint:
    tried first (one exact sum each), they decide most failing pieces without the others."""

    def __init__(self, bl: Laurent, modulus: int, keep: int = 4):
        self.classes = [list(terms.values()) for terms in residue_classes(bl, modulus).values()]
        self.suspects: list[int] = []
        self.keep = keep

    def suspect(self, j: int) -> None:
        if j in self.suspects:
            self.suspects.remove(j)
        self.suspects.insert(0, j)
        del self.suspects[self.keep:]


def norm_below_one(bl: Laurent | ClassSums, modulus: int, lo, hi, open_lo: bool, open_hi: bool,
                   max_patterns: int = 3) -> bool | None:
    """True if ||.|| < 1 on the interval, False if some class sum reaches 1, None: split.

    The exact sums at the midpoint come first: a class whose sum there is >= 1 decides False
    at once, and the others are checked largest first, where a failure is likeliest (the
    answer True does not depend on the order; the Sturm checks are the cost, answered from
    the cached root structures of the coefficients and of the class polynomials)."""
    cs = bl if isinstance(bl, ClassSums) else ClassSums(bl, modulus)
    mid = (lo + hi) / 2

    def at_mid(coeffs):
        return sum((abs(c(mid)) for c in coeffs), flint.fmpq(0))
    if any(at_mid(cs.classes[j]) >= 1 for j in cs.suspects):
        return False
    sums = []
    for j, coeffs in enumerate(cs.classes):
        sums.append(at_mid(coeffs))
        if sums[-1] >= 1:
            cs.suspect(j)
            return False
    for j in sorted(range(len(sums)), key=sums.__getitem__, reverse=True):
        fixed, loose = flint.fmpq_poly([]), []
        for c in cs.classes[j]:
            s = sign_on(c, lo, hi)
            if s is None:
                loose.append(c)
            else:
                fixed = fixed + c * s
        if len(loose) > max_patterns:
            return None
        for signs in itertools.product((1, -1), repeat=len(loose)):
            g = 1 - fixed - sum((c * s for c, s in zip(loose, signs)), flint.fmpq_poly([]))
            if not positive_on(g, lo, hi, open_lo, open_hi):
                return None if loose else False
    return True


@dataclass
class RangeResult:
    """Where C^k holds for every parameter value, with the L that proves each piece."""
    parameter: str
    order: int                                   # n of (1/m) S_n, = k + 1
    certified: list[tuple] = field(default_factory=list)     # (lo, hi, L)
    failed: list[tuple] = field(default_factory=list)        # (lo, hi, reason)
    counterexamples: list[tuple] = field(default_factory=list)  # (value, evidence)
    intervals_examined: int = 0

    @property
    def complete(self) -> bool:
        return not self.failed

    def merged(self) -> list[tuple]:
        out: list[tuple] = []
        for lo, hi, _ in sorted(self.certified, key=lambda c: c[0]):
            if out and out[-1][1] == lo:
                out[-1] = (out[-1][0], hi)
            else:
                out.append((lo, hi))
        return out


def bracket_text(a, b, left_closed: bool, right_closed: bool) -> str:
    return ("[" if left_closed else "(") + f"{a}, {b}" + ("]" if right_closed else ")")


def range_texts(res: RangeResult, lo, hi, open_lo: bool, open_hi: bool,
                ends: tuple | None = None) -> tuple[list[str], list[str]]:
    """The certified and the uncertified parameter sets as texts with their true ends: an open
    end of the range stays open, and an uncertified piece is open where it meets a certified one.
    ``ends`` = ((lower text, closed), (upper text, closed)) replaces lo / hi by the claim's own
    ends when the range was certified on a rational hull of it."""
    def end(x, closed, side):
        if ends is not None and x == (lo if side == 0 else hi):
            return ends[side]
        return x, closed

    def text(a, b, left_closed, right_closed):
        (a, left_closed), (b, right_closed) = end(a, left_closed, 0), end(b, right_closed, 1)
        return bracket_text(a, b, left_closed, right_closed)

    merged = res.merged()
    covered = {x for a, b in merged for x in (a, b)}
    certified = [text(a, b, not (a == lo and open_lo), not (b == hi and open_hi)) for a, b in merged]
    failed: list[tuple] = []
    for a, b, _ in sorted(res.failed, key=lambda f: f[0]):
        if failed and failed[-1][1] == a:
            failed[-1] = (failed[-1][0], b)
        else:
            failed.append((a, b))
    uncertified = [text(a, b, a not in covered and not (a == lo and open_lo),
                        b not in covered and not (b == hi and open_hi)) for a, b in failed]
    return certified, uncertified


def certify_smoothness_range(a: Laurent, m: int, k: int, lo, hi, open_lo: bool,
                             open_hi: bool, max_steps: int = 8, min_width=flint.fmpq(1, 10 ** 6),
                             max_intervals: int = 120, max_classes: int = 2 ** 12,
                             parameter: str = "t") -> RangeResult:
    """Certify C^k on the parameter interval by contractivity of (1/m) S_(k+1)."""
    result = RangeResult(parameter, k + 1)
    if any(s != 1 for s in submask_sums(a, m)):
        result.failed.append((lo, hi, "the sub-mask sums are not identically 1 in the parameter"))
        return result
    try:
        b = difference_scheme(a, m, k + 1)
    except NotDivisible:
        result.failed.append((lo, hi, f"(1+...+z^{m - 1})^{k + 1} does not divide the symbol "
                                      "for every parameter value"))
        return result
    powers = {}
    queue = [(flint.fmpq(lo), flint.fmpq(hi), open_lo, open_hi)]
    while queue:
        a_lo, a_hi, o_lo, o_hi = queue.pop(0)
        result.intervals_examined += 1
        done, split = False, False
        for L in range(1, max_steps + 1):
            if m ** L > max_classes:          # polynomial class sums get expensive beyond this
                break
            if L not in powers:
                powers[L] = ClassSums(iterated_symbol(b, m, L), m ** L)
            verdict = norm_below_one(powers[L], m ** L, a_lo, a_hi, o_lo, o_hi)
            if verdict:
                result.certified.append((a_lo, a_hi, L))
                done = True
                break
            split = split or verdict is None
        if done:
            continue
        if a_hi - a_lo > min_width and result.intervals_examined + len(queue) < max_intervals:
            mid = (a_lo + a_hi) / 2
            queue.append((a_lo, mid, o_lo, False))
            queue.append((mid, a_hi, False, o_hi))
        else:
            result.failed.append((a_lo, a_hi, f"no L <= {max_steps} certifies this piece"))
    result.failed.sort(key=lambda piece: piece[0])
    return result
