"""Certified ball evaluation of sympy expression trees with python-flint arb.

The tree is walked node by node (never printed and re-parsed), so the result is a rigorous
enclosure of the exact value for every point of the argument balls.

>>> import sympy
>>> x = sympy.Symbol("x")
>>> v = arb_value(sympy.sin(x) ** 2 + sympy.cos(x) ** 2, {x: flint.arb("0.3 +/- 0.01")})
>>> v.contains(1)
True
"""
from __future__ import annotations

import flint
import sympy

from ..core.precision import exact_ball

__all__ = ["arb_value", "arb_from_sympy", "exact_binary", "NotEvaluable"]


class NotEvaluable(ValueError):
    pass


_UNARY = {sympy.sin: "sin", sympy.cos: "cos", sympy.tan: "tan", sympy.cot: "cot",
          sympy.sec: "sec", sympy.csc: "csc", sympy.exp: "exp", sympy.log: "log",
          sympy.atan: "atan", sympy.sinh: "sinh", sympy.cosh: "cosh", sympy.tanh: "tanh"}


def arb_value(e, bindings) -> flint.arb:
    if e.is_Integer:
        return flint.arb(int(e))
    if e.is_Rational:          # one rounding of the exact rational, at the working precision
        return flint.arb(flint.fmpq(int(e.p), int(e.q)))
    if e is sympy.pi:
        return flint.arb.pi()
    if e is sympy.E:
        return flint.arb(1).exp()
    if e.is_Symbol:
        if e not in bindings:
            raise NotEvaluable(f"no value for {e}")
        return flint.arb(bindings[e])
    if e.is_Add:
        total = flint.arb(0)
        for a in e.args:
            total += arb_value(a, bindings)
        return total
    if e.is_Mul:
        total = flint.arb(1)
        for a in e.args:
            total *= arb_value(a, bindings)
        return total
    if e.is_Pow:
        base = arb_value(e.base, bindings)
        exponent = e.exp.subs({s: v for s, v in bindings.items()
                               if isinstance(v, int)}) if not e.exp.is_number else e.exp
        if exponent.is_Integer:
            n = int(exponent)
            if n >= 0:
                return base ** n
            if base.contains(0):
                raise ZeroDivisionError(f"division by a ball containing 0 in {e}")
            return 1 / base ** (-n)
        if exponent.is_Rational and exponent == sympy.Rational(1, 2):
            if not base >= 0:
                raise NotEvaluable(f"square root of a ball not certainly >= 0 in {e}")
            return base.sqrt()
        value = arb_value(exponent, bindings)
        if not base > 0:
            raise NotEvaluable(f"real power of a ball not certainly positive in {e}")
        return (value * base.log()).exp()
    if isinstance(e, sympy.Abs):
        return abs(arb_value(e.args[0], bindings))
    if isinstance(e, sympy.Function) and e.func in _UNARY:
        x = arb_value(e.args[0], bindings)
        name = _UNARY[e.func]
        if name in ("cot", "csc", "sec"):
            d = {"cot": x.tan, "csc": x.sin, "sec": x.cos}[name]()
            if d.contains(0):
                raise ZeroDivisionError(f"pole of {name} in {e}")
            return 1 / d
        if name == "log" and not x > 0:
            raise NotEvaluable(f"log of a ball not certainly positive in {e}")
        return getattr(x, name)()
    raise NotEvaluable(f"cannot evaluate {e} with balls")


def arb_from_sympy(e) -> flint.arb:
    """A certified ball for a constant sympy expression (the tree is walked; a rational is
    enclosed exactly at the working precision)."""
    if getattr(e, "is_Rational", False):
        return exact_ball(e)
    return arb_value(e, {})




def exact_binary(x) -> flint.fmpq:
    """The midpoint of a ball (or an arf/number) as the exact rational it is.

    >>> exact_binary(flint.arb("0.75 +/- 0.1"))
    3/4
    """
    man, exp = flint.arb(x).mid().man_exp()
    n, e = int(man), int(exp)
    return flint.fmpq(n * 2 ** e) if e >= 0 else flint.fmpq(n, 2 ** -e)
