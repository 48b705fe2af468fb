"""Polynomial generation and reproduction, and approximation order.

Conti and Hormann, "Polynomial reproduction for univariate subdivision schemes of any
arity", J. Approx. Theory 163 (2011) 413-437:

* S generates Pi_d iff a(1) = m and D^j a(w^k) = 0 for k = 1..m-1, j = 0..d;
* S reproduces Pi_d (in the parametrisation with tau = a'(1)/m) iff it generates Pi_d
  and D^j a(1) = m tau (tau - 1) ... (tau - j + 1) for j = 0..d.

A convergent scheme that reproduces Pi_d has approximation order d + 1 (Dyn and Levin
2002); a scaling argument with g = x^(d+1) shows the order is not higher when Pi_(d+1)
is not reproduced.

>>> from verify.core.laurent import Laurent
>>> dd4 = Laurent.from_coeffs([-1, 0, 9, 16, 9, 0, -1], lowest=-3) / 16
>>> generation_degree(dd4, 2), reproduction_degree(dd4, 2)
(3, 3)
"""
from __future__ import annotations

from dataclasses import dataclass

import flint

from ..core.laurent import Laurent
from .support import tau as tau_of
from .symbol import check_arity

__all__ = ["generation_degree", "reproduction_degree", "ReproductionReport", "reproduction_report"]


def _derivatives(a: Laurent, count: int) -> list[Laurent]:
    out = [a]
    for _ in range(count):
        out.append(out[-1].derivative())
    return out


def generation_degree(a: Laurent, m: int) -> int:
    """Largest d such that S generates Pi_d; -1 if a(1) != m or a(w) != 0.

    Bounded by deg(a)/(m-1): each order of vanishing at the roots of unity is a factor.
    """
    check_arity(m)
    if a.value_at_one() != m:
        return -1
    d = -1
    current = a
    while not current.is_zero():
        if not all(current.at_root_of_unity(m, k).is_zero() for k in range(1, m)):
            break
        d += 1
        current = current.derivative()
    return d


def reproduction_degree(a: Laurent, m: int) -> int:
    """Largest d such that S reproduces Pi_d (Conti-Hormann); -1 if not even constants."""
    gen = generation_degree(a, m)
    if gen < 0:
        return -1
    t = tau_of(a, m)
    d = -1
    current = a
    falling = flint.fmpq(m)           # m tau (tau - 1) ... (tau - j + 1)
    for j in range(gen + 1):
        if current.value_at_one() != falling:
            break
        d = j
        falling *= (t - j)
        current = current.derivative()
    return d


@dataclass(frozen=True)
class ReproductionReport:
    tau: flint.fmpq
    generation: int
    reproduction: int
    derivative_values_at_one: tuple[flint.fmpq, ...]
    required_values_at_one: tuple[flint.fmpq, ...]

    @property
    def approximation_order(self) -> int:
        return self.reproduction + 1


def reproduction_report(a: Laurent, m: int) -> ReproductionReport:
    gen = generation_degree(a, m)
    rep = reproduction_degree(a, m)
    t = tau_of(a, m)
    depth = max(gen, rep) + 2
    derivs = _derivatives(a, depth)
    actual, required = [], []
    falling = flint.fmpq(m)
    for j in range(depth + 1):
        actual.append(derivs[j].value_at_one())
        required.append(falling)
        falling *= (t - j)
    return ReproductionReport(t, gen, rep, tuple(actual), tuple(required))
