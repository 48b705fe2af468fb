"""Exact rational functions of one variable t over Q, canonical at construction.

The half-angle algebra (:mod:`verify.analysis.halfangle`) turns trigonometric expressions in
h into rational functions of t = tan(h/(2N)); this module is their arithmetic.  A
:class:`RatFun` is stored reduced (numerator and denominator coprime) with a monic
denominator, so equality is equality of functions and the repr is deterministic:

>>> RatFun(2, 4) == RatFun(1, 2)
True
>>> RatFun(flint.fmpq_poly([2, 2]), flint.fmpq_poly([0, 4]))
RatFun(1/2*t + 1/2, t)
>>> hash(RatFun(3, 6)) == hash(RatFun.const(flint.fmpq(1, 2)))
True
"""
from __future__ import annotations

import math
from functools import lru_cache

import flint

__all__ = ["NotReducible", "Undecided", "RatFun", "MAX_PREC", "unit_power"]

MAX_PREC = 4096           # bits: precision is doubled from the chart's start up to this


class NotReducible(ValueError):
    """The expression is not a rational function of sin/cos of rational multiples of h."""


class Undecided(ArithmeticError):
    """Certified root isolation could not place a root relative to a point."""


def _poly(x) -> flint.fmpq_poly:
    if isinstance(x, flint.fmpq_poly):
        return x
    if isinstance(x, (list, tuple)):
        return flint.fmpq_poly(list(x))
    return flint.fmpq_poly([x])


class RatFun:
    """num/den in Q(t), reduced with a monic denominator at construction (ZeroDivisionError
    for a zero denominator).  num and den may be polynomials, coefficient lists or numbers."""

    __slots__ = ("num", "den")
    num: flint.fmpq_poly
    den: flint.fmpq_poly

    def __init__(self, num, den=1):
        num, den = _poly(num), _poly(den)
        if den == 0:
            raise ZeroDivisionError("division by an expression that is identically zero")
        g = num.gcd(den)
        if g != 0 and g.degree() > 0:
            num, den = num / g, den / g
        lead = den.leading_coefficient()
        object.__setattr__(self, "num", num / lead)
        object.__setattr__(self, "den", den / lead)

    def __setattr__(self, name, value):
        raise AttributeError("RatFun is immutable")

    @staticmethod
    def const(value) -> "RatFun":
        return RatFun(flint.fmpq_poly([value]))

    def normal(self) -> "RatFun":
        """The canonical form: the function itself (kept for callers of the old API)."""
        return self

    def __eq__(self, other) -> bool:
        if not isinstance(other, RatFun):
            return NotImplemented
        return self.num == other.num and self.den == other.den

    def __hash__(self) -> int:
        return hash((tuple(str(c) for c in self.num.coeffs()), tuple(str(c) for c in self.den.coeffs())))

    def __repr__(self) -> str:
        return f"RatFun({_text(self.num)}, {_text(self.den)})"

    def __add__(self, other: "RatFun") -> "RatFun":
        return RatFun(self.num * other.den + other.num * self.den, self.den * other.den)

    def __sub__(self, other: "RatFun") -> "RatFun":
        return RatFun(self.num * other.den - other.num * self.den, self.den * other.den)

    def __mul__(self, other: "RatFun") -> "RatFun":
        return RatFun(self.num * other.num, self.den * other.den)

    def inverse(self) -> "RatFun":
        if self.num == 0:
            raise ZeroDivisionError("division by an expression that is identically zero")
        return RatFun(self.den, self.num)

    def power(self, n: int) -> "RatFun":
        base = self if n >= 0 else self.inverse()
        return RatFun(base.num ** abs(n), base.den ** abs(n))

    @property
    def is_zero(self) -> bool:
        return self.num == 0

    @property
    def pole_at_zero(self) -> bool:
        """Whether the (reduced) function has a pole at t = 0: |f| -> oo as h -> 0."""
        return self.den(0) == 0

    def at_zero(self) -> flint.fmpq:
        """The value at t = 0 (h -> 0); raises if there is a pole there."""
        if self.den(0) == 0:
            raise ZeroDivisionError("pole at h = 0")
        return self.num(0) / self.den(0)

    def order_at_zero(self) -> int:
        """Order of vanishing at t = 0 (negative for a pole); ZeroDivisionError for the zero
        function."""
        return _valuation(self.num) - _valuation(self.den)

    def leading_at_zero(self) -> flint.fmpq:
        """The coefficient c with f = c t^v + O(t^(v+1)), v = order_at_zero()."""
        vn, vd = _valuation(self.num), _valuation(self.den)
        return self.num.coeffs()[vn] / self.den.coeffs()[vd]


def _text(p: flint.fmpq_poly) -> str:
    return str(p).replace("x", "t")


def _valuation(p: flint.fmpq_poly) -> int:
    for i, c in enumerate(p.coeffs()):
        if c != 0:
            return i
    raise ZeroDivisionError("valuation of the zero polynomial")


@lru_cache(maxsize=None)
def unit_power(n: int) -> tuple[flint.fmpq_poly, flint.fmpq_poly]:
    """(Re, Im) of (1 + i t)^n as polynomials in t.

    >>> [str(p) for p in unit_power(2)]
    ['(-1)*x^2 + 1', '2*x']
    """
    re, im = [0] * (n + 1), [0] * (n + 1)
    for r in range(n + 1):
        c = math.comb(n, r) * (1 if (r // 2) % 2 == 0 else -1)
        (re if r % 2 == 0 else im)[r] = c
    return flint.fmpq_poly(re), flint.fmpq_poly(im)
