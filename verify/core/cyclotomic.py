"""Exact elements of cyclotomic fields: the values of a symbol at roots of unity.

An element of Q(zeta_d), zeta_d = exp(2 pi i / d), is a rational polynomial in zeta_d reduced
modulo the cyclotomic polynomial Phi_d, so equality is exact (used by laurent.py's
``at_root_of_unity`` and the symbol conditions a(w^j) = 0 of symbol.py).
"""
from __future__ import annotations

import flint

from .precision import exact_ball, working_precision

__all__ = ["CyclotomicNumber", "cyclotomic_poly"]

_CYCLOTOMIC_CACHE: dict[int, flint.fmpq_poly] = {}


def cyclotomic_poly(d: int) -> flint.fmpq_poly:
    """The d-th cyclotomic polynomial Phi_d over Q.

    >>> cyclotomic_poly(3)
    x^2 + x + 1
    """
    if d not in _CYCLOTOMIC_CACHE:
        _CYCLOTOMIC_CACHE[d] = flint.fmpq_poly(flint.fmpz_poly.cyclotomic(d))
    return _CYCLOTOMIC_CACHE[d]


class CyclotomicNumber:
    """An element r(zeta_d) of Q(zeta_d), zeta_d = exp(2 pi i / d), deg r < phi(d)."""

    __slots__ = ("order", "residue")

    def __init__(self, order: int, residue: flint.fmpq_poly):
        self.order = order
        self.residue = flint.fmpq_poly(residue) % cyclotomic_poly(order)

    def is_zero(self) -> bool:
        return self.residue.is_zero()

    def rational(self):
        """The value as fmpq when it lies in Q, else None."""
        if self.residue.degree() <= 0:
            return self.residue[0]
        return None

    def enclosure(self, prec: int = 128) -> flint.acb:
        """A certified complex ball containing the value."""
        with working_precision(prec):
            zeta = flint.acb(exact_ball(flint.fmpq(2, self.order))).exp_pi_i()
            total = flint.acb(0)
            for i, c in enumerate(self.residue.coeffs()):
                total += flint.acb(exact_ball(c)) * zeta ** i
            return total

    def __eq__(self, other):
        if isinstance(other, CyclotomicNumber):
            return self.order == other.order and self.residue == other.residue
        from .laurent import to_fmpq
        try:
            return self.rational() == to_fmpq(other)
        except TypeError:
            return False

    def __repr__(self):
        if self.rational() is not None:
            return str(self.rational())
        terms = []
        for i, c in enumerate(self.residue.coeffs()):
            if c != 0:
                terms.append(f"({c})" + ("" if i == 0 else f"*zeta{self.order}^{i}"))
        return " + ".join(terms)

