"""Reporting where a level-dependent statement fails, with an exact counterexample.

A counterexample is an exact point of the set of h, never a rounded decimal: a closed end or
point of the set, a rational multiple of pi, a zero or pole as h = 2N atan(t0) with t0
rational, a quadratic surd, or the root of a named irreducible factor in an isolating rational
interval, or, inside a failing open cell, the shortest decimal strictly inside it (placed on the
chart exactly: tan of a nonzero rational is transcendental, so it is never a root).  A closed
form carries a decimal approximation labelled as such (``Decision.approx``).
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import flint
import sympy

from ..core.precision import complex_roots, exact_ball, working_precision
from .arbeval import arb_from_sympy, exact_binary
from .exacttext import (
    domain_text,
    exact_text,
    fmt_ball,
    interval_ball,
    round_decimal,
    short_decimal_inside,
)
from .halfangle import HalfAngle
from .hset import HSet
from .ratfun import MAX_PREC, Undecided
from .signchart import SignChart, rational_inside

__all__ = ["Failure", "Angle", "root_angle", "cell_point", "describe_failure"]


@dataclass
class Failure:
    k: int
    position: int
    reason: str                 # 'undefined' | 'sign'
    sign: int | None
    labels: list[str]
    level: tuple
    tail: bool = False



@dataclass(frozen=True)
class Angle:
    """An exact value of h: a sympy constant, or 2N atan(t0) with t0 the root of the
    irreducible polynomial poly in the rational interval [lo, hi] (which holds no other root)."""
    expr: sympy.Expr | None
    scale: int = 0
    poly: flint.fmpq_poly | None = None
    lo: str | None = None                      # exact rational ends (decimal text)
    hi: str | None = None
    approx: flint.arb | None = None            # a ball for h, for reading only
    origin: str = ""                           # whose irreducible factor poly is

    def times(self, s: int, approx: bool = False) -> str:
        """alpha = s h as exact text (approx: followed by '~ decimal' for reading).  A long
        factor is named by its degree and origin, which determine it."""
        if self.expr is not None:
            text = exact_text(self.expr * s)
        else:
            assert self.poly is not None            # a root of poly when there is no closed form
            poly = _poly_text(self.poly)
            text = (f"{self.scale * s}*atan(t0) with t0 the root of {poly} in [{self.lo}, {self.hi}]"
                    if len(poly) <= 80 else
                    f"{self.scale * s}*atan(t0) with t0 the root in [{self.lo}, {self.hi}] of the "
                    f"irreducible factor of degree {self.poly.degree()} of {self.origin}")
        if approx and self.approx is not None:
            text += f" ~ {self.approx_alpha(s)}"
        return text

    def approx_alpha(self, s: int) -> str | None:
        return None if self.approx is None else fmt_ball(self.approx * s)


def _poly_text(g: flint.fmpq_poly) -> str:
    t = sympy.Symbol("t")
    c = [sympy.Rational(int(x.p), int(x.q)) for x in g.coeffs()]
    return str(sum(ci * t ** j for j, ci in enumerate(c))).replace("**", "^")


def _surd_root(g: flint.fmpq_poly, t: flint.arb):
    """The root of g (degree 1 or 2) in the ball t as an exact rational or quadratic surd,
    or None (higher degree, or the exact roots' balls do not single it out)."""
    c = [sympy.Rational(int(x.p), int(x.q)) for x in g.coeffs()]
    if len(c) == 2:
        return -c[0] / c[1]
    if len(c) != 3:
        return None
    a2, b, c0 = c[2], c[1], c[0]
    disc = b * b - 4 * a2 * c0
    if disc <= 0:
        return None
    cands = [sympy.radsimp((-b + sgn * sympy.sqrt(disc)) / (2 * a2)) for sgn in (1, -1)]
    hits = [x for x in cands if arb_from_sympy(x).overlaps(t)]
    return hits[0] if len(hits) == 1 else None


def _isolating_interval(g: flint.fmpq_poly, t: flint.arb):
    """Rational [lo, hi] (exact text) that contains the root of g in the ball t and no other
    root of g: the ball's ends rounded outward to 12 digits where that still isolates it
    (every other root's ball is certified outside), else the ball's exact ends."""
    lo, hi = exact_binary(t.lower()), exact_binary(t.upper())
    z = flint.fmpz_poly((g * g.denom()).numer().coeffs())
    others = [r for r, _ in complex_roots(z) if not (r.imag.is_zero() and r.real.overlaps(t))]
    x, y = Fraction(int(lo.p), int(lo.q)), Fraction(int(hi.p), int(hi.q))
    a_text, b_text = round_decimal(x, 12, -1), round_decimal(y, 12, 1)
    a, b = Fraction(a_text), Fraction(b_text)
    box = flint.arb(flint.fmpq(a.numerator, a.denominator)).union(
        flint.arb(flint.fmpq(b.numerator, b.denominator)))
    if not any(r.imag.contains(0) and r.real.overlaps(box) for r in others):
        return a_text, b_text                       # exact decimals
    return str(lo), str(hi)



def root_angle(chart: SignChart, ha: HalfAngle, i: int) -> "Angle":
    """The h of root i, exactly: a rational multiple of pi where it is one (certified by
    :meth:`SignChart._is_root`), else h = 2N atan(t0) with t0 the root itself: a rational
    or a quadratic surd (identified among the exact roots of its factor by disjoint balls),
    or named by its irreducible factor and an isolating interval with rational ends."""
    with working_precision(chart.prec):
        t = chart.roots[i].t
        x = t.atan() / flint.arb.pi()
        guess = Fraction(float(x.mid())).limit_denominator(720)
        g = chart.factors[chart.roots[i].factor].poly
        if guess.numerator > 0:
            ratio = sympy.Rational(guess.numerator, guess.denominator)
            tc = (flint.arb.pi() * guess.numerator / guess.denominator).tan()
            others = [r for j, r in enumerate(chart.roots) if j != i and r.t.overlaps(tc)]
            if tc.overlaps(t) and not others and chart._is_root(tc, g, ratio, "pi"):
                return Angle(2 * ha.N * sympy.pi * ratio)
        scale = 2 * ha.N
        approx = scale * t.atan()
        t0 = _surd_root(g, t)
        if t0 is not None:
            return Angle(scale * sympy.atan(t0), approx=approx)
        lo, hi = _isolating_interval(g, t)
        fa = chart.factors[chart.roots[i].factor]
        origin = ("the numerator of lhs - rhs" if fa.zero else
                  "the denominator of lhs - rhs" if fa.pole else
                  "the denominator of " + ", ".join(fa.undefined))
        return Angle(None, scale, g, lo, hi, approx, origin)

def cell_point(chart: SignChart, ha: HalfAngle, p: int, scale: int, low, high):
    """A point of level k (alpha = scale h) inside chart cell p, exactly: the shortest
    decimal alpha strictly between the cell's ends (low, high: ('h', exact h) for an end of
    the level, ('root', i) for a root of the chart), placed on the chart exactly (a rational
    h is never a root: tan of a nonzero rational is transcendental).  Else a rational
    t = tan(h/(2N)) strictly inside, with the exact h = 2N atan(t).  Precision is raised up
    to MAX_PREC until the ends separate.  Returns (alpha text, h, a certified ball of
    lhs - rhs there, a ball for alpha when alpha is a closed form (else None), a note) or
    None."""
    prec = chart.prec
    while prec <= MAX_PREC:
        with working_precision(prec):
            def ball(end, in_t):
                kind, x = end
                if kind == "h":
                    v = arb_from_sympy(x)
                    return (v / (2 * ha.N)).tan() if in_t else v * scale
                if kind == "zero":
                    return flint.arb(0)
                t = chart.roots[x].t
                return t if in_t else 2 * ha.N * scale * t.atan()
            a, b = ball(low, False), ball(high, False)
            lo_q, hi_q = exact_binary(a.upper()), exact_binary(b.lower())
            if lo_q < hi_q:
                text = short_decimal_inside(lo_q, hi_q)
                alpha = sympy.Rational(text)
                h = alpha / scale
                try:
                    loc = chart.locate(h)
                except Undecided:
                    loc = None
                if loc is not None and loc.position == p:
                    return text, h, chart.value_at(loc), None, None
            ta, tb = ball(low, True), ball(high, True)
            w = rational_inside(ta, tb)
            if w is not None:
                h = 2 * ha.N * sympy.atan(sympy.Rational(int(w.p), int(w.q)))
                v = None if chart.f is None else exact_ball(chart.f.num(w) / chart.f.den(w))
                approx = 2 * ha.N * scale * flint.arb(w).atan()
                return (exact_text(h * scale), h, v, approx,
                        f"t = tan(h/{2 * ha.N}) = {w} exactly")
        if prec >= MAX_PREC:
            return None
        prec *= 2
        if low[0] == "root" or high[0] == "root":
            try:
                chart._refine("the ends of a failing cell could not be separated")
            except Undecided:
                return None
    return None

def describe_failure(chart: SignChart, hs: HSet, ha: HalfAngle, fail: Failure, rel: str | None):
    """(region text, counterexample text, witness): the witness (alpha, k, approximation)
    is exact: a closed end or point of the set, a rational multiple of pi, an exact
    closed form 2N atan(t0), or a decimal that is the point itself (never a rounding)."""
    k = fail.k
    lv = f"k = {k}" if not fail.tail else f"k >= {k}"
    what = "lhs - rhs" if rel is not None else "the expression"
    p = fail.position
    if fail.reason == "undefined":
        why = f"{', '.join(fail.labels)} undefined (a pole)"
    else:
        sign = fail.sign or 0
        why = f"{what} {'= 0' if sign == 0 else ('> 0' if sign > 0 else '< 0')}"
    if p == -1:
        return (f"{lv}: {hs.name} = 0 (h = 0): {why}",
                f"counterexample: k = {hs.kmin}, {hs.name} = 0 (h = 0): {why}", ("0", hs.kmin))
    if p % 2 == 1:
        return _at_root(chart, hs, ha, fail, lv, why)
    if fail.tail:
        return _in_tail(chart, hs, fail, lv, why, rel)
    lo, hi = fail.level[0], fail.level[1]
    if lo == hi:                       # a point of an 'at' claim
        scale = sympy.Integer(hs.m) ** k
        v = chart.value_at(fail.level[4])
        alpha = exact_text(lo * scale)
        return (f"{lv}: {hs.name} = {alpha} (h = {exact_text(lo)}): {why}",
                f"counterexample: k = {k}, {hs.name} = {alpha} (h = {exact_text(lo)}, exact): {why}"
                + (f", lhs - rhs in {interval_ball(v)} (exact sign of its cell)" if v is not None else ""),
                (alpha, k))
    return _in_cell(chart, hs, ha, fail, lv, why, rel)


def _at_root(chart, hs, ha, fail: Failure, lv: str, why: str):
    """A failure exactly at a zero or pole of the chart (or at a level end that is one)."""
    k, p = fail.k, fail.position
    scale = sympy.Integer(hs.m) ** k
    lo, hi, _, _, start, end = fail.level
    if start is not None and start.position == p:
        angle = Angle(lo)
    elif end is not None and end.position == p:
        angle = Angle(hi)
    else:
        angle = root_angle(chart, ha, p // 2)
    alpha = angle.times(int(scale))
    value = ("" if fail.reason == "undefined" else
             " exactly (a zero of the numerator, located exactly)")
    approx = angle.approx_alpha(int(scale))
    note = f"; {hs.name} ~ {approx} (approximate, for reading only)" if approx else ""
    return (f"{lv}: {hs.name} = {alpha} (h = {angle.times(1)}): {why}",
            f"counterexample: k = {k}, {hs.name} = {alpha} (h = {angle.times(1)}, exact): "
            f"{why}{value}{note}",
            (alpha, k, approx))


def _in_tail(chart, hs, fail: Failure, lv: str, why: str, rel):
    """A failure on the tail cell (0, b/m^K], which holds every level k >= K."""
    k = fail.k
    scale = sympy.Integer(hs.m) ** k
    alpha = hs.domain.lower if hs.is_point else (hs.domain.lower + hs.domain.upper) / 2
    h = alpha / scale
    loc = chart.locate(h)
    v = chart.value_at(loc)
    return (f"{lv}: every {hs.name} " + (f"= {exact_text(alpha)}" if hs.is_point else
                                         f"in {domain_text(hs.domain)}") + f": {why}",
            f"counterexample: k = {k}, {hs.name} = {exact_text(alpha)} (h = {exact_text(h)}, "
            f"exact): {why}"
            + (f", lhs - rhs in {interval_ball(v)} (exact sign of the cell below the first root)"
               if v is not None and rel is not None else ""), (exact_text(alpha), k))


def _in_cell(chart, hs, ha, fail: Failure, lv: str, why: str, rel):
    """A failure on an open cell (or part of one) of a level set: the region between its
    exact ends, and a witness: a closed end of the level inside the cell, else an exact point."""
    k, p = fail.k, fail.position
    scale = sympy.Integer(hs.m) ** k
    lo, hi, lc, hc, start, end = fail.level
    i = p // 2
    inside_lo = start.position == p
    inside_hi = end.position == p
    low = ("h", lo) if inside_lo else (("root", i - 1) if i > 0 else ("zero", None))
    high = ("h", hi) if inside_hi else ("root", i)
    low_text = (f"{'[' if lc else '('}{exact_text(lo * scale)}" if inside_lo else
                "(" + (root_angle(chart, ha, i - 1).times(int(scale), True) if i > 0 else "0"))
    high_text = (f"{exact_text(hi * scale)}{']' if hc else ')'}" if inside_hi else
                 root_angle(chart, ha, i).times(int(scale), True) + ")")
    region = f"{lv}: {hs.name} in {low_text}, {high_text}: {why}"
    approx = None
    if inside_hi and hc:
        alpha, v = exact_text(hi * scale), chart.value_at(end)
        point = f"{hs.name} = {alpha} (h = {exact_text(hi)}, exact)"
    elif inside_lo and lc:
        alpha, v = exact_text(lo * scale), chart.value_at(start)
        point = f"{hs.name} = {alpha} (h = {exact_text(lo)}, exact)"
    else:
        found = cell_point(chart, ha, p, int(scale), low, high)
        if found is None:
            return region, (f"counterexample: k = {k}, every {hs.name} in {low_text}, "
                            f"{high_text} (no single point could be separated from the ends "
                            f"at {MAX_PREC} bits): {why}"), (f"{low_text}, {high_text}", k)
        alpha, h, v, ball, note = found
        if ball is None:
            point = (f"{hs.name} = {alpha} (exact, certified inside the level set and inside "
                     f"the failing cell, h = {exact_text(h)})")
        else:
            approx = fmt_ball(ball)
            point = (f"{hs.name} = {alpha} (exact, {note}; certified inside the level set and "
                     f"inside the failing cell; {hs.name} ~ {approx}, approximate, for reading "
                     "only)")
    value = (f", lhs - rhs in {interval_ball(v)} (certified; exact sign of the cell)"
             if v is not None and rel is not None else "")
    return region, f"counterexample: k = {k}, {point}: {why}{value}", (alpha, k, approx)
