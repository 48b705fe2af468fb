"""Exact decisions for trigonometric expressions in one angle h (the level-k mesh alpha/m^k).

Weights of trigonometric (non-stationary) schemes are rational functions of sines and
cosines of rational multiples of h.  With theta = h/N and the half-angle substitution
t = tan(theta/2),

    cos(j theta) = Re (1 + i t)^(2j) / (1 + t^2)^j,   sin(j theta) = Im (1 + i t)^(2j) / (1 + t^2)^j,

so every such expression becomes an exact rational function of t with rational coefficients
(python-flint fmpq_poly).  N is a multiple of the common denominator of the multiples of h,
chosen so large that H/(2N) < pi/2 for the largest angle H of interest: then h -> t is
finite and increasing on [0, H] (for H >= pi the plain t = tan(h/2) would leave the chart).

* An identity is a polynomial identity (decided exactly, for every h at once).
* The rational functions are :class:`~verify.analysis.ratfun.RatFun` (canonical at
  construction); their zeros and poles, the exact sign between them and the placement of an
  exact h among them are the :class:`~verify.analysis.signchart.SignChart` (its own module).
* Where an expression is defined: an expression is the function of h given by its reduced
  rational function of t (numerator and denominator coprime), so a removable singularity is
  replaced by its continuous extension and the expression is undefined exactly at the poles,
  the zeros of the reduced denominator.  sin(h)^2/sin(h), cot(h) tan(h) and sin(2h)/sin(h) are
  defined everywhere (= sin h, 1, 2 cos h); 1/cos(h), tan(h) and cot(h) are not (poles at
  pi/2, pi/2 and 0).  This reading does not depend on how an expression is written or on what
  sympy's automatic evaluation (or the loader's expansion) cancels before the engine sees it:
  every such rewriting is an identity, which keeps the continuous extension.
* The limit h -> 0 is the value at t = 0 and the rate is the order of vanishing at t = 0,
  with the exact leading coefficient in h (t = h/(2N) + O(h^3)).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import flint
import sympy

from ..core.laurent import to_fmpq
from ..core.precision import exact_ball, working_precision
from .arbeval import arb_from_sympy
from .ratfun import NotReducible, RatFun, unit_power
from .signchart import MAX_MULTIPLE, SignChart

__all__ = ["HalfAngle", "Cell", "SignProfile"]


def _trig(name: str, j: int) -> tuple[RatFun, flint.fmpq_poly | None]:
    """name(j theta) as a rational function of t = tan(theta/2), and the polynomial whose
    zeros are its poles (None for sin and cos, which are defined everywhere)."""
    sign = -1 if j < 0 and name in ("sin", "tan", "cot", "csc") else 1
    j = abs(j)
    re, im = unit_power(2 * j)
    norm = flint.fmpq_poly([1, 0, 1]) ** j
    cos, sin = RatFun(re, norm), RatFun(im, norm)
    value, divisor = {"sin": lambda: (sin, None), "cos": lambda: (cos, None),
                      "tan": lambda: (sin * cos.inverse(), re),
                      "cot": lambda: (cos * sin.inverse(), im),
                      "sec": lambda: (cos.inverse(), re),
                      "csc": lambda: (sin.inverse(), im)}[name]()
    return (value if sign == 1 else RatFun.const(-1) * value), divisor


_TRIG = {sympy.sin: "sin", sympy.cos: "cos", sympy.tan: "tan", sympy.cot: "cot",
         sympy.sec: "sec", sympy.csc: "csc"}



@dataclass(frozen=True)
class Cell:
    """An open t-interval between consecutive roots, with the exact sign inside."""
    low: flint.arb
    high: flint.arb
    sign: int
    witness: flint.fmpq       # an exact point inside where the sign was evaluated


@dataclass(frozen=True)
class SignProfile:
    zero: bool                         # identically zero
    roots: tuple[flint.arb, ...]       # distinct zeros and poles inside the open interval
    cells: tuple[Cell, ...]
    root_at_end: bool                  # a zero or pole exactly at the upper endpoint

    @property
    def signs(self) -> set[int]:
        return {c.sign for c in self.cells}


class HalfAngle:
    """Expressions in h on 0 <= h <= upper as rational functions of t = tan(h/(2N))."""

    def __init__(self, h: sympy.Symbol, upper, upper_closed: bool = False, exprs=(),
                 prec: int = 256):
        self.h = h
        if isinstance(upper, flint.fmpq):
            upper = sympy.Rational(int(upper.p), int(upper.q))
        elif isinstance(upper, int):
            upper = sympy.Integer(upper)
        if not isinstance(upper, sympy.Basic):      # never a float: it would be rounded
            raise TypeError(f"the end of the h-range must be exact, got {upper!r}")
        self.upper = upper
        self.upper_closed = upper_closed
        self._multiple: dict[sympy.Expr, sympy.Expr] = {}    # trig argument -> argument / h
        self.prec = prec
        multiples = set()
        for e in exprs:
            multiples |= self._multiples(e)
        base = math.lcm(*(int(q.q) for q in multiples)) if multiples else 1
        with working_precision(prec):
            ratio = arb_from_sympy(self.upper) / (flint.arb.pi() * base)
            if not ratio.is_finite() or not ratio >= 0:
                raise NotReducible(f"the range of h up to {self.upper} is not a finite interval "
                                   "of nonnegative numbers")
            # upper/(2N) < pi/2 iff upper/(N pi) < 1: the smallest multiple N of base with that
            stretch = int(math.floor(float(ratio.upper()))) + 1
        self.N = base * stretch
        if any(abs(q * self.N) > MAX_MULTIPLE for q in multiples):
            raise NotReducible(f"a multiple of h above {MAX_MULTIPLE} after clearing denominators "
                               f"(t = tan(h/{2 * self.N}))")
        with working_precision(prec):
            self.t_max = arb_from_sympy(self.upper / (2 * self.N)).tan()

    # ------------------------------------------------------------ conversion
    def _multiples(self, expr) -> set:
        found = set()
        for f in expr.atoms(sympy.Function):
            if f.func in _TRIG:
                q = self._over_h(f.args[0])
                if not q.is_Rational:
                    raise NotReducible(f"the argument {f.args[0]} is not a rational multiple of {self.h}")
                found.add(q)
        return found

    def _over_h(self, argument: sympy.Expr) -> sympy.Expr:
        """argument / h, expanded once per argument (the same few angles recur in every weight)."""
        if argument not in self._multiple:
            self._multiple[argument] = sympy.expand(argument / self.h)
        return self._multiple[argument]

    def ratfun(self, expr: sympy.Expr) -> RatFun:
        """The exact rational function of t equal to expr (NotReducible otherwise)."""
        return self.convert(expr)[0]

    def convert(self, expr: sympy.Expr) -> tuple[RatFun, tuple[flint.fmpq_poly, ...]]:
        """expr as a reduced rational function of t, and its poles: the denominator of the
        reduced function (empty when it is a constant), the polynomial in t whose zeros are
        the points where expr is undefined.  A removable singularity (sin(h)^2/sin(h),
        cot(h) tan(h)) is not a pole: the expression stands for its continuous extension
        (see the module docstring)."""
        missing = self._multiples(expr)
        if any((q * self.N).q != 1 for q in missing):
            raise NotReducible("a new multiple of h: build the HalfAngle with every expression")
        value = self._convert(expr)
        den, norm = value.den, flint.fmpq_poly([1, 0, 1])      # 1 + t^2 > 0: never a pole
        while den.degree() >= 2 and den % norm == 0:
            den = den // norm
        return value, ((den,) if den.degree() >= 1 else ())

    def _convert(self, e) -> RatFun:
        if e.is_Rational:
            return RatFun.const(to_fmpq(e))
        if e.is_Add:
            total = RatFun.const(0)
            for a in e.args:
                total = total + self._convert(a)
            return total
        if e.is_Mul:
            total = RatFun.const(1)
            for a in e.args:
                total = total * self._convert(a)
            return total
        if e.is_Pow and e.exp.is_Integer:
            base = self._convert(e.base)
            if int(e.exp) < 0 and base.is_zero:
                raise ZeroDivisionError(f"division by {e.base}, which is identically zero")
            return base.power(int(e.exp))
        if isinstance(e, sympy.Function) and e.func in _TRIG:
            j = self._over_h(e.args[0]) * self.N
            value, _ = _trig(_TRIG[e.func], int(j))
            return value
        if isinstance(e, sympy.Abs):
            inner = self._convert(e.args[0])
            signs = self.sign_profile(inner).signs
            if signs == {1} or signs == set():
                return inner
            if signs == {-1}:
                return RatFun.const(-1) * inner
            raise NotReducible(f"|{e.args[0]}| changes sign on the interval")
        raise NotReducible(f"{e} is not a rational function of sin/cos of multiples of {self.h}")

    # ------------------------------------------------------------ points
    def h_of_t(self, t) -> flint.arb:
        with working_precision(self.prec):
            return 2 * self.N * exact_ball(t).atan()

    def t_of_h(self, h: sympy.Expr) -> flint.arb:
        with working_precision(self.prec):
            return (arb_from_sympy(h) / (2 * self.N)).tan()

    # ------------------------------------------------------------ signs
    def sign_profile(self, f: RatFun) -> SignProfile:
        """The sign of f on every cell of 0 < t < t_max between the zeros and poles of f."""
        if f.is_zero:
            return SignProfile(True, (), (), False)
        chart = SignChart(self, f)
        end = chart.locate(self.upper)
        inside = [r for r in range(len(chart.roots)) if 2 * r + 1 < end.position]
        cells = []
        last_cell = end.position // 2
        for i in range(last_cell + 1):
            lo = chart.roots[i - 1].t if i else flint.arb(0)
            hi = chart.roots[i].t if i < len(chart.roots) and 2 * i + 1 <= end.position else self.t_max
            cells.append(Cell(lo, hi, chart.cell_sign(i), chart.cell_witness(i)))
        return SignProfile(False, tuple(chart.roots[r].t for r in inside), tuple(cells),
                           end.kind == "root")

    def cell_h(self, cell: Cell) -> tuple[flint.arb, flint.arb]:
        return self.h_of_t(cell.low), self.h_of_t(cell.high)


