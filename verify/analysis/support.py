"""Supports and parametrisations of stationary m-ary schemes.

* supp(a) = [lo, hi] (first and last nonzero coefficient);
* supp(S^k delta) = [lo (m^k - 1)/(m - 1), hi (m^k - 1)/(m - 1)], from
  supp(S^k delta) = supp(a) + m supp(S^(k-1) delta);
* the basic limit function attached to the points i/m^k has support
  [lo/(m-1), hi/(m-1)] (exact when a_lo a_hi != 0);
* the parametrisation in which the scheme reproduces linear functions (Conti and
  Hormann, JAT 163 (2011)) uses tau = a'(1)/m: level-k values sit at
  x_i^k = i/m^k + c_k with c_k = -tau (1 - m^-k)/(m - 1), so phi(x) = psi(x - c),
  c = -tau/(m - 1), and supp(phi) = supp(psi) + c.

>>> from verify.core.laurent import Laurent
>>> dd4 = Laurent.from_coeffs([-1, 0, 9, 16, 9, 0, -1], lowest=-3) / 16
>>> limit_support(dd4, 2)
(-3, 3)
"""
from __future__ import annotations

import flint
import sympy

from ..core.laurent import Laurent
from .identities import LEVEL, same_in_k
from .symbol import check_arity

INDEX = sympy.Symbol("i", integer=True)

__all__ = ["mask_support", "limit_support", "tau", "parameter_shift", "shifted_limit_support",
           "support_size", "level_support", "level_offset", "level_support_in_k", "level_offset_in_k",
           "attached_ends_in_k", "rules_off_the_parametrisation", "INDEX"]


def mask_support(a: Laurent) -> tuple[int, int]:
    if a.is_zero():
        raise ValueError("the zero mask has no support")
    return a.low, a.high


def limit_support(a: Laurent, m: int) -> tuple[flint.fmpq, flint.fmpq]:
    """Support of the basic limit function in the parametrisation i/m^k."""
    check_arity(m)
    lo, hi = mask_support(a)
    return flint.fmpq(lo, m - 1), flint.fmpq(hi, m - 1)


def support_size(a: Laurent, m: int) -> flint.fmpq:
    lo, hi = limit_support(a, m)
    return hi - lo


def tau(a: Laurent, m: int) -> flint.fmpq:
    """Conti-Hormann shift tau = a'(1)/m."""
    check_arity(m)
    return a.derivative().value_at_one() / m


def parameter_shift(a: Laurent, m: int) -> flint.fmpq:
    """c = -tau/(m-1): the limit of the offsets c_k of the natural parametrisation."""
    return -tau(a, m) / (m - 1)


def level_offset(a: Laurent, m: int, k: int) -> flint.fmpq:
    """c_k with x_i^k = i/m^k + c_k (exact, for a given level k >= 0)."""
    return parameter_shift(a, m) * (1 - flint.fmpq(1, m ** k))


def shifted_limit_support(a: Laurent, m: int) -> tuple[flint.fmpq, flint.fmpq]:
    """Support of the basic limit function in the natural (tau) parametrisation."""
    lo, hi = limit_support(a, m)
    c = parameter_shift(a, m)
    return lo + c, hi + c


def level_support(a: Laurent, m: int, k: int) -> tuple[int, int]:
    """supp(S^k delta) as an index interval, from the closed form of the recursion."""
    lo, hi = mask_support(a)
    factor = (m ** k - 1) // (m - 1)
    return lo * factor, hi * factor


def _q(x) -> sympy.Rational:
    return sympy.Rational(int(x.p), int(x.q))


def level_support_in_k(a: Laurent, m: int) -> tuple[sympy.Expr, sympy.Expr]:
    """supp(S^k delta) as formulas in the level k (the closed recursion above)."""
    lo, hi = mask_support(a)
    factor = (sympy.Integer(m) ** LEVEL - 1) / (m - 1)
    return lo * factor, hi * factor


def level_offset_in_k(a: Laurent, m: int) -> sympy.Expr:
    """c_k = -tau (1 - m^-k)/(m - 1) as a formula in the level k."""
    return _q(parameter_shift(a, m)) * (1 - sympy.Integer(m) ** (-LEVEL))


def attached_ends_in_k(a: Laurent, m: int) -> tuple[sympy.Expr, sympy.Expr]:
    """The parameter values c_k + i/m^k attached to the ends i of supp(S^k delta)."""
    ck = level_offset_in_k(a, m)
    lo, hi = level_support_in_k(a, m)
    return ck + lo / sympy.Integer(m) ** LEVEL, ck + hi / sympy.Integer(m) ** LEVEL


def rules_off_the_parametrisation(a: Laurent, m: int, offset: sympy.Expr) -> list[int]:
    """The rules j that do not map x^k_i = offset(k) + i/m^k to x^(k+1) (each checked as an
    identity in i and k: sum_t a_{j - m t} x^k_{i+t} = x^(k+1)_{m i + j})."""
    def x(level_offset, level, idx):
        return level_offset + idx / sympy.Integer(m) ** level

    failing = []
    for j in range(m):
        lhs = sum(_q(c) * x(offset, LEVEL, INDEX + (j - idx) // m)
                  for idx, c in a.terms().items() if (j - idx) % m == 0)
        rhs = x(offset.subs(LEVEL, LEVEL + 1), LEVEL + 1, m * INDEX + j)
        if not same_in_k(lhs, rhs, m):
            failing.append(j)
    return failing
