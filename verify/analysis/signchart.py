"""The sign chart of a rational function of t = tan(h/(2N)) on the h-range of a HalfAngle.

A :class:`SignChart` isolates (certified arb root isolation of the irreducible factors) every
positive zero and pole of f and every pole of the expressions it is built from
(``conditions``), so that the exact sign of f is known on every cell between them (one exact
rational evaluation per cell), and where f is undefined.  :meth:`SignChart.locate` places an
exact h (an endpoint such as pi/2 or 4 pi/15) on that chart: certified comparison where the
balls separate, and an exact test where they do not: tan(p pi/q) is a root of
Im (1 + i t)^q, whose roots tan(j pi/q) are pi/q apart, so a gcd and one distance bound decide
whether it is a root of f; tan(r) for rational r != 0 is transcendental (Lindemann), so it is
never a root and precision is raised until the balls separate.  Anything else that cannot be
separated is reported as :class:`~verify.analysis.ratfun.Undecided`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from typing import TYPE_CHECKING, Mapping, Sequence

import flint
import sympy

from ..core.expr import as_sympy
from ..core.precision import complex_roots, exact_ball, working_precision
from .arbeval import arb_from_sympy, exact_binary
from .ratfun import MAX_PREC, RatFun, Undecided, unit_power

if TYPE_CHECKING:
    from .halfangle import HalfAngle

__all__ = ["Root", "Location", "SignChart", "rational_inside", "MAX_MULTIPLE"]

MAX_MULTIPLE = 2000       # sin(j theta) has degree 2j in t: keep polynomials of sane size


@dataclass(frozen=True)
class Root:
    """A positive real root of one irreducible factor of the chart."""
    t: flint.arb
    factor: int


@dataclass(frozen=True)
class Location:
    """Where an exact h lies on a chart.  position: -1 the point h = 0, 2i the open cell i
    (between roots i-1 and i), 2i+1 exactly the root i."""
    position: int
    h: sympy.Expr

    @property
    def kind(self) -> str:
        return "zero" if self.position < 0 else ("root" if self.position % 2 else "cell")

    @property
    def index(self) -> int:
        return self.position // 2


@dataclass
class _Factor:
    poly: flint.fmpq_poly
    zero: bool = False                 # divides the numerator of f
    pole: bool = False                 # divides the denominator of f
    undefined: list[str] = field(default_factory=list)   # labels of expressions undefined at its roots


class SignChart:
    """The positive zeros and poles of f and the poles of some expressions (``conditions``:
    label -> the reduced denominators from :meth:`HalfAngle.convert`), isolated and sorted;
    f's exact sign on each cell."""

    def __init__(self, ha: HalfAngle, f: RatFun | None = None,
                 conditions: Mapping[str, Sequence[flint.fmpq_poly]] | None = None):
        self.ha = ha
        self.f = None if f is None or f.is_zero else f
        self.identically_zero = f is not None and f.is_zero
        self.conditions = dict(conditions or {})
        self.factors: list[_Factor] = []
        t = flint.fmpq_poly([0, 1])
        self.zero_at_origin = False
        self.undefined_at_origin: list[str] = []
        if self.f is not None:
            self._add(self.f.num, "zero")
            self._add(self.f.den, "pole")
            self.zero_at_origin = self.f.num(0) == 0
            if self.f.den(0) == 0:
                self.undefined_at_origin.append("lhs - rhs")
        for label, polys in self.conditions.items():
            for p in polys:
                self._add(p, label)
                if p(0) == 0 and label not in self.undefined_at_origin:
                    self.undefined_at_origin.append(label)
        self.factors = [fa for fa in self.factors if fa.poly != t]
        self.prec = ha.prec
        self._isolate()
        self._signs: dict[int, int] = {}
        self._witness: dict[int, flint.fmpq] = {}

    def _add(self, p: flint.fmpq_poly, tag: str):
        if p.degree() < 1:
            return
        _, parts = p.factor()
        for g, _mult in parts:
            g = g / g.leading_coefficient()
            for fa in self.factors:
                if fa.poly == g:
                    break
            else:
                fa = _Factor(g)
                self.factors.append(fa)
            if tag == "zero":
                fa.zero = True
            elif tag == "pole":
                fa.pole = True
            elif tag not in fa.undefined:
                fa.undefined.append(tag)

    # ------------------------------------------------------------ isolation
    def _isolate(self):
        while True:
            try:
                with working_precision(self.prec):
                    self.roots = self._roots_at_precision()
                return
            except Undecided:
                if self.prec >= MAX_PREC:
                    raise
                self.prec *= 2

    def _roots_at_precision(self) -> list[Root]:
        roots: list[Root] = []
        for n, fa in enumerate(self.factors):
            coeffs = tuple(int(c) for c in (fa.poly * fa.poly.denom()).numer().coeffs())
            roots.extend(Root(x, n) for x in _positive_real_roots(coeffs, self.prec))
        roots.sort(key=lambda r: float(r.t.mid()))
        for a, b in zip(roots, roots[1:]):
            if not a.t < b.t:
                raise Undecided("two roots could not be separated")
        return roots

    def _refine(self, reason: str):
        if self.prec >= MAX_PREC:
            raise Undecided(reason + f" (at {MAX_PREC} bits)")
        self.prec *= 2
        with working_precision(self.prec):
            self.roots = self._roots_at_precision()

    # ------------------------------------------------------------ what holds where
    def root_zero(self, i: int) -> bool:
        return self.factors[self.roots[i].factor].zero

    def root_undefined(self, i: int) -> list[str]:
        fa = self.factors[self.roots[i].factor]
        return list(fa.undefined) + (["lhs - rhs"] if fa.pole and not fa.undefined else [])

    def cell_witness(self, i: int) -> flint.fmpq:
        if i not in self._witness:
            with working_precision(self.prec):
                lo = self.roots[i - 1].t if i > 0 else flint.arb(0)
                if i < len(self.roots):
                    w = _rational_between(lo, self.roots[i].t)
                else:
                    w = exact_binary(flint.arb(lo.upper())) + 1
            self._witness[i] = w
        return self._witness[i]

    def cell_sign(self, i: int) -> int:
        """The exact sign of f on the open cell i (0 if f vanishes identically)."""
        if self.f is None:
            return 0
        if i not in self._signs:
            w = self.cell_witness(i)
            value = self.f.num(w) * self.f.den(w)
            self._signs[i] = (value > 0) - (value < 0)
            if self._signs[i] == 0:
                raise Undecided("a test point hit a root")
        return self._signs[i]

    def value_at(self, loc: Location) -> flint.arb | None:
        """A certified ball for f at an exact point (None where f is undefined)."""
        if self.f is None:
            return flint.arb(0)
        with working_precision(self.prec):
            t = self.ha.t_of_h(loc.h) if loc.position >= 0 else flint.arb(0)
            den = flint.arb_poly(_arb_coeffs(self.f.den))(t)
            if den.contains(0):
                return None
            return flint.arb_poly(_arb_coeffs(self.f.num))(t) / den

    # ------------------------------------------------------------ exact points
    def locate(self, h: sympy.Expr) -> Location:
        """The position of the exact value h (0 <= h <= ha.upper) on the chart."""
        h = as_sympy(h)
        if h == 0:
            return Location(-1, h)
        ratio = h / (2 * self.ha.N * sympy.pi)
        kind = "pi" if ratio.is_Rational else ("rational" if h.is_Rational else "other")
        while True:
            with working_precision(self.prec):
                t = (arb_from_sympy(h) / (2 * self.ha.N)).tan()
                overlapping = [i for i, r in enumerate(self.roots) if r.t.overlaps(t)]
                if not overlapping:
                    below = sum(1 for r in self.roots if r.t < t)
                    return Location(2 * below, h)
                if len(overlapping) == 1:
                    i = overlapping[0]
                    equal = self._is_root(t, self.factors[self.roots[i].factor].poly, ratio, kind)
                    if equal:
                        return Location(2 * i + 1, h)
            self._refine(f"h = {h} could not be placed relative to a root of lhs - rhs "
                         "or of a pole")

    def _is_root(self, t: flint.arb, g: flint.fmpq_poly, ratio, kind) -> bool | None:
        """Whether tan(h/(2N)) (ball t) is a root of g: exact where decidable, else None."""
        if kind == "rational":
            return False          # tan of a nonzero rational is transcendental
        if kind != "pi" or ratio.q > 4 * MAX_MULTIPLE:
            return None
        q = int(ratio.q)
        im = unit_power(q)[1]
        common = g.gcd(im)
        if common.degree() < 1:
            return False          # the minimal polynomial of tan(p pi/q) divides Im(1+it)^q
        z = flint.fmpz_poly((common * common.denom()).numer().coeffs())
        bound = flint.arb(3) / q  # < pi/q <= |tan(a) - tan(b)| for distinct roots of Im(1+it)^q
        for r, _m in complex_roots(z):
            if r.imag.is_zero() and abs(r.real - t) < bound:
                return True
        return None if any(r.imag.is_zero() and r.real.overlaps(t) for r, _ in complex_roots(z)) \
            else False

    def positions(self, lo: sympy.Expr, hi: sympy.Expr, lo_closed: bool, hi_closed: bool,
                  start: Location | None = None, end: Location | None = None) -> list[int]:
        """The chart positions met by {h : lo <(=) h <(=) hi} (a point when lo == hi)."""
        a = start or self.locate(lo)
        b = end or self.locate(hi)
        if a.h == b.h:
            return [a.position] if lo_closed and hi_closed else []
        first = a.position
        if a.kind != "cell" and not lo_closed:
            first += 1
        last = b.position
        if b.kind == "root" and not hi_closed:
            last -= 1
        return list(range(first, last + 1))



def _arb_coeffs(p: flint.fmpq_poly) -> list[flint.arb]:
    return [exact_ball(c) for c in p.coeffs()]


def _rational_between(lo: flint.arb, hi: flint.arb) -> flint.fmpq:
    a = exact_binary(flint.arb(lo.upper()))
    b = exact_binary(flint.arb(hi.lower()))
    if not a < b:
        raise Undecided("two consecutive roots are too close to place a test point")
    return (a + b) / 2



_ROOTS: dict[tuple[tuple[int, ...], int], tuple[flint.arb, ...]] = {}
_ROOTS_KEPT = 4096          # the same factors recur across a paper's claims (one scheme's weights)


def _positive_real_roots(coeffs: tuple[int, ...], prec: int) -> tuple[flint.arb, ...]:
    """The positive real roots of an irreducible integer polynomial, certified at ``prec``
    bits (Undecided when a root is not separated from 0 or from the real axis), remembered per
    polynomial and precision: arb balls are immutable, so a cached answer is the answer."""
    key = (coeffs, prec)
    if key in _ROOTS:
        return _ROOTS[key]
    found = []
    with working_precision(prec):
        for r, _m in complex_roots(flint.fmpz_poly(list(coeffs))):
            if not r.imag.is_zero():
                if r.imag.contains(0):
                    raise Undecided("a root could not be certified real or complex")
                continue
            x = r.real
            if x < 0:
                continue
            if not x > 0:
                raise Undecided("a root could not be separated from 0")
            found.append(x)
    if len(_ROOTS) >= _ROOTS_KEPT:
        _ROOTS.clear()
    _ROOTS[key] = tuple(found)
    return _ROOTS[key]

def rational_inside(lo: flint.arb, hi: flint.arb) -> flint.fmpq | None:
    """A simple rational strictly between two certified balls (None if they overlap)."""
    a = exact_binary(flint.arb(lo.upper()))
    b = exact_binary(flint.arb(hi.lower()))
    if not a < b:
        return None
    fa, fb = Fraction(int(a.p), int(a.q)), Fraction(int(b.p), int(b.q))
    mid = (fa + fb) / 2
    for den in (1, 2, 4, 8, 16, 32, 64, 128, 256, 1024, 4096, 65536):
        cand = mid.limit_denominator(den)
        if fa < cand < fb:
            return flint.fmpq(cand.numerator, cand.denominator)
    return (a + b) / 2
