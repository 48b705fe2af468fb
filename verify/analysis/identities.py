"""Identities in the level k, decided exactly: formulas such as c_k = -tau (1 - m^-k)/(m - 1)
or supp(S^k delta) = supp(a) (m^k - 1)/(m - 1) that papers state for every k >= 0.

After m^(a k + b) is rewritten as t^a m^b with t = m^k, both sides of a stated identity are
rational functions of t when they are built from powers of m, and the identity holds for every
k iff the numerator of their difference cancels.  Other forms are only disproved (a nonzero
value at some k = 0..12), never proved by agreement at finitely many k.

>>> k = LEVEL
>>> same_in_k(2 ** (k + 1) - 2, 2 * (2 ** k - 1), 2)
True
>>> same_in_k(2 ** k, 3 ** k, 2)
False
"""
from __future__ import annotations

import sympy

__all__ = ["LEVEL", "UndecidedIdentity", "same_in_k"]

LEVEL = sympy.Symbol("k", integer=True, nonnegative=True)
_T = sympy.Symbol("t", positive=True)          # t = m^k


class UndecidedIdentity(Exception):
    """An identity in k that can neither be proved nor disproved exactly."""


def _in_powers_of(expr: sympy.Expr, m: int) -> sympy.Expr:
    """Rewrite m^(a k + b) (a an integer) as t^a m^b with t = m^k."""
    def swap(e):
        exponent = sympy.expand(e.exp)
        a, b = exponent.coeff(LEVEL, 1), exponent.coeff(LEVEL, 0)
        if a.is_Integer and sympy.expand(a * LEVEL + b - exponent) == 0:
            return _T ** a * sympy.Integer(m) ** b
        return e
    return expr.replace(lambda e: e.is_Pow and e.base == m and e.exp.has(LEVEL), swap)


def same_in_k(stated: sympy.Expr, derived: sympy.Expr, m: int) -> bool:
    """stated == derived for every level k >= 0, decided exactly (UndecidedIdentity when a
    difference that is not a rational function of m^k agrees at k = 0..12)."""
    diff = _in_powers_of(sympy.expand(stated - derived), m)
    if not diff.has(LEVEL):
        return sympy.cancel(sympy.together(diff)) == 0
    for k in range(13):
        if sympy.simplify(diff.subs({LEVEL: k, _T: sympy.Integer(m) ** k})) != 0:
            return False
    raise UndecidedIdentity(f"cannot decide the identity {stated} = {derived} for all k")
