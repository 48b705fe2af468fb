"""Exact decisions for trigonometric expressions in one angle h (the level-k mesh alpha/3^k).

Weights of trigonometric (non-stationary) schemes are rational functions of sines and
cosines of rational multiples of h.  With theta = h/N (N the common denominator of the
multiples) and the half-angle substitution t = tan(theta/2),

    cos(j theta) = Re (1 + i t)^(2j) / (1 + t^2)^j,   sin(j theta) = Im (1 + i t)^(2j) / (1 + t^2)^j,

so every such expression becomes an exact rational function of t with rational coefficients
(python-flint fmpq_poly).  h in (0, H) is t in (0, tan(H/(2N))), monotone.  On that interval

* an identity is a polynomial identity (decided exactly, for every h at once);
* the sign of an expression is decided by certified real-root isolation (arb) of the
  numerator and denominator, and one exact rational evaluation per root-free cell;
* the limit h -> 0 is the value at t = 0 and the rate is the order of vanishing at t = 0,
  with the exact leading coefficient in h (t = h/(2N) + O(h^3)).

Because alpha/3^k ranges over (0, H) when alpha does and k >= 0, a statement "for all
k >= 0 and alpha in (0, H)" about an expression in h alone is decided in one stroke.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import flint
import sympy

from ..core.laurent import to_fmpq
from .arbeval import arb_value

__all__ = ["NotReducible", "Undecided", "RatFun", "HalfAngle", "Cell", "SignProfile"]


class NotReducible(ValueError):
    """The expression is not a rational function of sin/cos of rational multiples of h."""


class Undecided(ArithmeticError):
    """Certified root isolation could not place a root relative to an endpoint."""


@dataclass(frozen=True)
class RatFun:
    num: flint.fmpq_poly
    den: flint.fmpq_poly

    @staticmethod
    def const(value) -> "RatFun":
        return RatFun(flint.fmpq_poly([value]), flint.fmpq_poly([1]))

    def normal(self) -> "RatFun":
        if self.den == 0:
            raise ZeroDivisionError("division by an expression that is identically zero")
        g = self.num.gcd(self.den)
        num, den = self.num / g if g != 0 else self.num, self.den / g if g != 0 else self.den
        lead = den.leading_coefficient()
        return RatFun(num / lead, den / lead)

    def __add__(self, other):
        return RatFun(self.num * other.den + other.num * self.den, self.den * other.den).normal()

    def __sub__(self, other):
        return RatFun(self.num * other.den - other.num * self.den, self.den * other.den).normal()

    def __mul__(self, other):
        return RatFun(self.num * other.num, self.den * other.den).normal()

    def inverse(self):
        if self.num == 0:
            raise ZeroDivisionError("division by an expression that is identically zero")
        return RatFun(self.den, self.num).normal()

    def power(self, n: int):
        base = self if n >= 0 else self.inverse()
        return RatFun(base.num ** abs(n), base.den ** abs(n)).normal()

    @property
    def is_zero(self) -> bool:
        return self.num == 0

    def at_zero(self) -> flint.fmpq:
        """The value at t = 0 (h -> 0); raises if there is a pole there."""
        if self.den(0) == 0:
            raise ZeroDivisionError("pole at h = 0")
        return self.num(0) / self.den(0)

    def order_at_zero(self) -> int:
        """Order of vanishing at t = 0 (negative for a pole); None for the zero function."""
        return _valuation(self.num) - _valuation(self.den)

    def leading_at_zero(self) -> flint.fmpq:
        """The coefficient c with f = c t^v + O(t^(v+1)), v = order_at_zero()."""
        vn, vd = _valuation(self.num), _valuation(self.den)
        return self.num.coeffs()[vn] / self.den.coeffs()[vd]


def _valuation(p: flint.fmpq_poly) -> int:
    for i, c in enumerate(p.coeffs()):
        if c != 0:
            return i
    raise ZeroDivisionError("valuation of the zero polynomial")


@lru_cache(maxsize=None)
def _unit_power(n: int) -> tuple[flint.fmpq_poly, flint.fmpq_poly]:
    """(Re, Im) of (1 + i t)^n as polynomials in t."""
    re, im = [0] * (n + 1), [0] * (n + 1)
    for r in range(n + 1):
        c = math.comb(n, r) * (1 if (r // 2) % 2 == 0 else -1)
        (re if r % 2 == 0 else im)[r] = c
    return flint.fmpq_poly(re), flint.fmpq_poly(im)


def _trig(name: str, j: int) -> RatFun:
    sign = -1 if j < 0 and name in ("sin", "tan", "cot", "csc") else 1
    j = abs(j)
    re, im = _unit_power(2 * j)
    norm = flint.fmpq_poly([1, 0, 1]) ** j
    cos, sin = RatFun(re, norm), RatFun(im, norm)
    value = {"sin": lambda: sin, "cos": lambda: cos, "tan": lambda: sin * cos.inverse(),
             "cot": lambda: cos * sin.inverse(), "sec": lambda: cos.inverse(),
             "csc": lambda: sin.inverse()}[name]()
    return value if sign == 1 else RatFun.const(-1) * value


_TRIG = {sympy.sin: "sin", sympy.cos: "cos", sympy.tan: "tan", sympy.cot: "cot",
         sympy.sec: "sec", sympy.csc: "csc"}

MAX_MULTIPLE = 2000       # sin(j theta) has degree 2j in t: keep polynomials of sane size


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
    roots: tuple[flint.arb, ...]       # distinct real roots inside the open interval
    cells: tuple[Cell, ...]
    root_at_end: bool                  # a root exactly at the upper endpoint

    @property
    def signs(self) -> set[int]:
        return {c.sign for c in self.cells}


class HalfAngle:
    """Expressions in h on 0 < h < H (or <= H) as rational functions of t = tan(h/(2N))."""

    def __init__(self, h: sympy.Symbol, upper: sympy.Expr, upper_closed: bool, exprs,
                 prec: int = 256):
        self.h = h
        self.upper = sympy.nsimplify(upper) if not isinstance(upper, sympy.Basic) else upper
        self.upper_closed = upper_closed
        self.prec = prec
        multiples = set()
        for e in exprs:
            multiples |= self._multiples(e)
        self.N = math.lcm(*(int(q.q) for q in multiples)) if multiples else 1
        if any(abs(q * self.N) > MAX_MULTIPLE for q in multiples):
            raise NotReducible(f"a multiple of h above {MAX_MULTIPLE} after clearing denominators")
        with _precision(prec):
            self.t_max = arb_from_sympy(self.upper / (2 * self.N)).tan()
            self.t_upper_q = _rational_above(self.t_max)

    # ------------------------------------------------------------ conversion
    def _multiples(self, expr) -> set:
        found = set()
        for f in expr.atoms(sympy.Function):
            if f.func in _TRIG:
                q = sympy.expand(f.args[0] / self.h)
                if not q.is_Rational:
                    raise NotReducible(f"the argument {f.args[0]} is not a rational multiple of {self.h}")
                found.add(q)
        return found

    def ratfun(self, expr: sympy.Expr) -> RatFun:
        """The exact rational function of t equal to expr (NotReducible otherwise)."""
        missing = self._multiples(expr)
        if any((q * self.N).q != 1 for q in missing):
            raise NotReducible("a new multiple of h: build the HalfAngle with every expression")
        return self._convert(expr)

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
            return self._convert(e.base).power(int(e.exp))
        if isinstance(e, sympy.Function) and e.func in _TRIG:
            j = sympy.expand(e.args[0] / self.h) * self.N
            return _trig(_TRIG[e.func], int(j))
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
        with _precision(self.prec):
            return 2 * self.N * flint.arb(t).atan()

    def t_of_h(self, h: sympy.Expr) -> flint.arb:
        with _precision(self.prec):
            return (arb_from_sympy(h) / (2 * self.N)).tan()

    # ------------------------------------------------------------ signs
    def sign_profile(self, f: RatFun) -> SignProfile:
        """The sign of f on every cell of 0 < t < t_max between zeros and poles of f."""
        if f.is_zero:
            return SignProfile(True, (), (), False)
        product = f.num * f.den
        roots, at_end = self._roots_inside(product)
        cells = []
        with _precision(self.prec):
            bounds = [flint.arb(0)] + list(roots) + [self.t_max]
            for lo, hi in zip(bounds, bounds[1:]):
                w = _rational_between(lo, hi)
                value = product(w)
                sign = (value > 0) - (value < 0)
                if sign == 0:
                    raise Undecided("a test point hit a root")
                cells.append(Cell(lo, hi, sign, w))
        return SignProfile(False, tuple(roots), tuple(cells), at_end)

    def _roots_inside(self, p: flint.fmpq_poly):
        v = _valuation(p)
        p = p.right_shift(v) if v else p
        roots, at_end = [], False
        _, factors = p.factor_squarefree()
        with _precision(self.prec):
            for factor, _mult in factors:
                z = flint.fmpz_poly(factor.numer().coeffs())
                for r, _m in z.complex_roots():
                    if not r.imag.is_zero():
                        if r.imag.contains(0):
                            raise Undecided("a root could not be certified real or complex")
                        continue
                    x = r.real
                    if x < 0:
                        continue
                    if not x > 0:
                        raise Undecided("a root could not be separated from 0")
                    if x < self.t_max:
                        roots.append(x)
                    elif x > self.t_max:
                        continue
                    elif self._is_endpoint_root(factor):
                        at_end = True
                    else:
                        raise Undecided("a root could not be separated from the upper endpoint "
                                        f"tan({self.upper}/{2 * self.N})")
        roots.sort(key=lambda r: float(r.mid()))
        for a, b in zip(roots, roots[1:]):
            if not a < b:
                raise Undecided("two roots could not be separated")
        return roots, at_end

    def _is_endpoint_root(self, factor: flint.fmpq_poly) -> bool:
        """Exact test that t_max = tan(pi/q) is a root: gcd with Im (1 + i t)^q."""
        ratio = sympy.nsimplify(self.upper / (2 * self.N * sympy.pi))
        if not (ratio.is_Rational and ratio.p == 1):
            return False
        _, im = _unit_power(int(ratio.q))
        g = factor.gcd(im)
        if g.degree() < 1:
            return False
        # Im(1+it)^q has the simple roots tan(m pi/q); tan(pi/q) is its smallest positive one,
        # so a positive root of g that cannot be told apart from t_max is t_max itself.
        z = flint.fmpz_poly(g.numer().coeffs())
        return any(r.imag.is_zero() and r.real.overlaps(self.t_max) for r, _ in z.complex_roots())

    def cell_h(self, cell: Cell) -> tuple[flint.arb, flint.arb]:
        return self.h_of_t(cell.low), self.h_of_t(cell.high)


# ---------------------------------------------------------------------- arb helpers
class _precision:
    def __init__(self, prec):
        self.prec = prec

    def __enter__(self):
        self.saved = flint.ctx.prec
        flint.ctx.prec = max(self.prec, self.saved)

    def __exit__(self, *exc):
        flint.ctx.prec = self.saved


def arb_from_sympy(e) -> flint.arb:
    """A certified ball for a constant sympy expression (the tree is walked)."""
    return arb_value(e, {})


def _arb_to_fmpq(x: flint.arb) -> flint.fmpq:
    man, exp = x.mid().man_exp()
    man, exp = int(man), int(exp)
    return flint.fmpq(man * 2 ** exp) if exp >= 0 else flint.fmpq(man, 2 ** -exp)


def _rational_above(x: flint.arb) -> flint.fmpq:
    return _arb_to_fmpq(flint.arb(x.upper())) + flint.fmpq(1, 2 ** 200)


def _rational_between(lo: flint.arb, hi: flint.arb) -> flint.fmpq:
    a = _arb_to_fmpq(flint.arb(lo.upper()))
    b = _arb_to_fmpq(flint.arb(hi.lower()))
    if not a < b:
        raise Undecided("two consecutive roots are too close to place a test point")
    return (a + b) / 2
