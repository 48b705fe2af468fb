"""Symbol conditions of a stationary m-ary scheme with mask symbol a(z).

Implements the standard necessary conditions and factorisations (Dyn and Levin,
"Subdivision schemes in geometric modelling", Acta Numerica 2002; Hassan et al.,
CAGD 19 (2002) for the ternary case):

* sub-mask sums sum_j a_{r + m j} (all equal to 1 for a convergent scheme);
* a(1) = m and a(w^j) = 0 at the nontrivial m-th roots of unity, exactly;
* the number k of smoothing factors with a(z) = ((1 + z + ... + z^(m-1)) / m)^k b(z);
* the divided-difference schemes a_n(z) = (m z^(m-1) / (1 + ... + z^(m-1)))^n a(z);
* the interpolating test a_{r + m j} = delta_{j, j0}.

Every function but symbol_values is written once over the Laurent type and serves both of its
coefficient rings: a mask over Q, and a one-parameter family over Q[t], where "divides" and
"equals" hold identically in the parameter.

>>> from verify.core.laurent import Laurent
>>> chaikin = Laurent.from_coeffs([1, 3, 3, 1], lowest=-2) / 4
>>> submask_sums(chaikin, 2)
[1, 1]
>>> smoothing_factor_count(chaikin, 2)
3
>>> difference_mask(chaikin, 2, 1)
Laurent([1/2, 1, 1/2], lowest=-1)

Over Q[t], the same functions for the family (1 + z)^2 (t + (1 - 2 t) z + t z^2) / (2 z^2):

>>> import flint
>>> t = flint.fmpq_poly([0, 1])
>>> fam = Laurent.from_coeffs([1, 2, 1], -2) * Laurent.from_dict({0: t, 1: 1 - 2 * t, 2: t}) / 2
>>> submask_sums(fam, 2)
[1, 1]
>>> smoothing_factor_count(fam, 2), difference_scheme(fam, 2, 2)
(2, Laurent([t, (-2)*t + 1, t], lowest=0, ring=QQ[t]))
>>> difference_scheme(fam, 2, 2).at(flint.fmpq(1, 4)) == difference_scheme(fam.at(flint.fmpq(1, 4)), 2, 2)
True
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from ..core.laurent import CyclotomicNumber, Laurent

__all__ = ["submask_sums", "symbol_values", "smoothing_factor_count", "difference_mask", "difference_scheme",
           "NotDivisible", "interpolating_residue", "residue_classes", "check_arity", "FactorChain",
           "factor_chain"]


class NotDivisible(ArithmeticError):
    """The smoothing factor does not divide the symbol: the difference scheme does not exist."""

    def __init__(self, order: int, remainder: Laurent):
        super().__init__(f"(1+...+z^(m-1)) does not divide the symbol at step {order}; "
                         f"remainder {remainder}")
        self.order = order
        self.remainder = remainder


def check_arity(m: int) -> None:
    if not isinstance(m, int) or m < 2:
        raise ValueError(f"arity must be an integer >= 2, got {m!r}")


def residue_classes(a: Laurent, modulus: int) -> dict[int, dict[int, Any]]:
    """{r: {i: a_i for the nonzero a_i with i = r mod modulus}}, classes without terms left out
    (the rows of the transition matrices, the sums of ||S^L|| over the classes of a^[L])."""
    classes: dict[int, dict[int, Any]] = {}
    for i, c in a.terms().items():
        classes.setdefault(i % modulus, {})[i] = c
    return classes


def submask_sums(a: Laurent, m: int) -> list:
    """[sum_j a_{r + m j} for r = 0 .. m-1] (rationals over Q, polynomials in t over Q[t])."""
    check_arity(m)
    sums = [a.ring.zero] * m
    for i, c in a.terms().items():
        sums[i % m] += c
    return sums


def symbol_values(a: Laurent, m: int) -> list[CyclotomicNumber]:
    """[a(w^j) for j = 0 .. m-1] with w = exp(2 pi i / m), exact."""
    check_arity(m)
    return [a.at_root_of_unity(m, j) for j in range(m)]


def smoothing_factor_count(a: Laurent, m: int) -> int:
    """Largest k with (1 + z + ... + z^(m-1))^k dividing a(z) exactly."""
    return factor_chain(a, m).factors


def difference_mask(a: Laurent, m: int, n: int) -> Laurent:
    """a_n(z) = (m z^(m-1) / (1 + ... + z^(m-1)))^n a(z); raises NotDivisible."""
    chain = factor_chain(a, m)
    if n > chain.factors:
        raise NotDivisible(chain.factors + 1, chain.blocked_remainder)
    return chain.masks[n]


def difference_scheme(a: Laurent, m: int, n: int) -> Laurent:
    """The symbol of (1/m) S_n, a_n(z) / m, whose contractivity gives C^(n-1); raises NotDivisible."""
    return difference_mask(a, m, n) / m


def interpolating_residue(a: Laurent, m: int) -> tuple[int, int] | None:
    """The residue r and index i0 with a_{r + m j} = delta_{j, j0}, or None.

    A scheme is interpolating when one of its rules copies an old point (over Q[t]: for every
    parameter value).
    """
    check_arity(m)
    classes = residue_classes(a, m)
    for r in range(m):
        terms = classes.get(r, {})
        if len(terms) == 1:
            (i, c), = terms.items()
            if c == 1:
                return r, i
    return None


@dataclass(frozen=True)
class FactorChain:
    """The chain a = a_0, a_1, ..., a_k of divided-difference symbols."""
    arity: int
    masks: tuple[Laurent, ...]
    blocked_remainder: Laurent          # the nonzero remainder when dividing a_k once more

    @property
    def factors(self) -> int:
        return len(self.masks) - 1


def factor_chain(a: Laurent, m: int) -> FactorChain:
    """All divided-difference symbols that exist, plus the remainder that stops the chain.

    There are at most deg(a)/(m-1) of them, so no cap is needed.  Over Q[t] the factors are
    those that divide for every parameter value (the remainder is not identically zero).
    """
    check_arity(m)
    if a.is_zero():
        raise ValueError("the zero symbol has no smoothing factors")
    masks = [a]
    while True:
        q, r = masks[-1].divmod_cyclic(m)
        if not r.is_zero():
            return FactorChain(m, tuple(masks), r)
        masks.append(q * Laurent.monomial(m - 1, m))
