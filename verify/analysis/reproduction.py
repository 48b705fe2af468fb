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
>>> reproduction_report(dd4, 2)
ReproductionReport(tau=0, generation=3, reproduction=3)
>>> limit_reproduction(dd4, 2)
LimitReproduction(generation=3, reproduction=3, strang_fix_order=4)
"""
from __future__ import annotations

from dataclasses import dataclass

import flint

from ..core.laurent import Laurent
from .support import tau as tau_of
from .symbol import check_arity
from .unitcircle import cyclotomic_factors

__all__ = ["generation_degree", "reproduction_degree", "ReproductionReport", "reproduction_report",
           "LimitReproduction", "limit_reproduction", "at_one_degree", "cyclotomic_multiplicities"]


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
    """Largest d such that S reproduces Pi_d (Conti-Hormann); -1 if not even constants:
    generation of Pi_d and the conditions at z = 1 up to d."""
    gen = generation_degree(a, m)
    if gen < 0:
        return -1
    return min(gen, at_one_degree(a, m))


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

    def __repr__(self) -> str:
        return (f"ReproductionReport(tau={self.tau}, generation={self.generation}, "
                f"reproduction={self.reproduction})")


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


# ------------------------------------------------------------------ the limit's reproduction
# Step-by-step reproduction (above) is what one subdivision step does to polynomial data.
# What the limit function does can be more: sum_j p(j) phi(x - j) = p(x - c) for p in Pi_d
# holds iff (Strang-Fix; Poisson summation, e.g. Jia, Math. Comp. 67 (1998) 647-665, and
# de Boor-DeVore-Ron 1994) phi^ vanishes to order d + 1 at every 2 pi k, k != 0, and
# phi^(xi) e^{i c xi} = 1 + O(xi^(d+1)) at 0.  With phi^(xi) = prod_{j>=1} A(xi/m^j),
# A(xi) = a(e^{-i xi})/m, the condition at 0 is exactly the Conti-Hormann condition at z = 1
# (log phi^ = sum_j log A(xi/m^j)), and the order of the zero of phi^ at 2 pi k is
# sum_{j>=1} mult(a, e^{2 pi i k/m^j}): a has rational coefficients, so the multiplicity at a
# root of unity of order d is that of the cyclotomic factor Phi_d.  Where the shifts of phi
# are linearly independent both notions agree; otherwise the limit can reproduce more.


def _prime_exponents(n: int) -> dict[int, int]:
    out: dict[int, int] = {}
    p = 2
    while p * p <= n:
        while n % p == 0:
            out[p] = out.get(p, 0) + 1
            n //= p
        p += 1
    if n > 1:
        out[n] = out.get(n, 0) + 1
    return out


def cyclotomic_multiplicities(a: Laurent, m: int) -> dict[int, int]:
    """{d: multiplicity of Phi_d in a} for every d > 1 whose primes all divide m (the orders
    of the points e^{2 pi i k/m^j}); only the d with a positive multiplicity are listed."""
    primes = set(_prime_exponents(m))
    return {d: e for d, e in cyclotomic_factors(a).items()
            if d > 1 and set(_prime_exponents(d)) <= primes}


@dataclass(frozen=True)
class LimitReproduction:
    """What the basic limit function's shifts reproduce and generate."""
    at_one_degree: int            # the Conti-Hormann conditions at z = 1 hold for j <= this
    strang_fix_order: int         # min_{k != 0} order of the zero of phi^ at 2 pi k
    worst_k: int                  # a k attaining it (its m-smooth part)
    multiplicities: dict[int, int]    # {d: multiplicity of Phi_d in a}

    @property
    def generation(self) -> int:
        """Largest d with Pi_d in the span of the shifts of phi."""
        return self.strang_fix_order - 1

    @property
    def reproduction(self) -> int:
        """Largest d with sum_j p(j) phi(x - j) = p(x - c) for every p in Pi_d."""
        return min(self.at_one_degree, self.generation)

    def __repr__(self) -> str:
        return (f"LimitReproduction(generation={self.generation}, reproduction={self.reproduction}, "
                f"strang_fix_order={self.strang_fix_order})")


def at_one_degree(a: Laurent, m: int) -> int:
    """Largest d with D^j a(1) = m tau (tau-1)...(tau-j+1) for j <= d, tau = a'(1)/m.

    Equivalently sum_i a_i p(i) = m p(tau) for p in Pi_d; a measure on N points with that many
    vanishing moments is zero, so the conditions fail by j = (number of terms) unless a = m z^tau.
    """
    t = tau_of(a, m)
    current, falling, d = a, flint.fmpq(m), -1
    for j in range(len(a.terms()) + 2):
        if current.value_at_one() != falling:
            break
        d = j
        falling *= (t - j)
        current = current.derivative()
    return d


def limit_reproduction(a: Laurent, m: int) -> LimitReproduction:
    """Strang-Fix order and the limit's reproduction degree, exactly (see above).

    ord_{2 pi k} phi^ depends on k only through gcd(k, m^infinity) = prod p^(e_p): the point
    e^{2 pi i k/m^j} has order prod_p p^max(0, j v_p(m) - e_p).  k -> m k shifts the sum, so
    some e_p < v_p(m) may be assumed; then only j <= F (the largest prime exponent of a listed
    d) contributes, and e_p beyond F v_p(m) act like F v_p(m): a finite search.
    """
    check_arity(m)
    if a.value_at_one() != m:
        raise ValueError(f"a(1) = {a.value_at_one()}, not {m}: no normalised refinable function")
    mult = cyclotomic_multiplicities(a, m)
    vp = _prime_exponents(m)
    primes = sorted(vp)
    F = max((max(_prime_exponents(d).values()) for d in mult), default=0)
    best: int | None = None
    worst = 1
    import itertools
    ranges = [range(0, F * vp[p] + 1) for p in primes]
    for exps in itertools.product(*ranges):
        if all(e >= vp[p] for p, e in zip(primes, exps)):
            continue                     # divisible by m: the same sum as k/m
        total = 0
        for j in range(1, F + 2):
            d = 1
            for p, e in zip(primes, exps):
                d *= p ** max(0, j * vp[p] - e)
            total += mult.get(d, 0)
        if best is None or total < best:
            best = total
            worst = 1
            for p, e in zip(primes, exps):
                worst *= p ** e
    assert best is not None        # exps = (0, ..., 0) is never skipped
    return LimitReproduction(at_one_degree(a, m), best, worst, mult)
