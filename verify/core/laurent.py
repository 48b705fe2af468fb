"""Exact Laurent polynomials over a coefficient ring: Q, or Q[t] for one-parameter families.

A Laurent polynomial sum_i a_i z^i is stored as ``z**low * poly(z)`` with ``poly`` a dense
polynomial in z whose constant term is nonzero (canonical form), so equality is field equality
and ``repr`` is deterministic.  The zero polynomial has ``low == 0``.  As with the domains of
sympy.polys, the ring is the storage's: over Q (:data:`QQ`) ``poly`` is a python-flint
``fmpq_poly`` (the fast path, unchanged), over Q[t] (:data:`QQ_T`) a
:class:`~verify.core.polyt.QtPoly` whose coefficients are fmpq_poly in t; every algorithm
written over :class:`Laurent` serves both.  Mixed arithmetic promotes Q to Q[t].

Roots of unity are handled exactly: ``a(exp(2*pi*i*j/m))`` is reduced modulo the
cyclotomic polynomial of its order and returned as a :class:`CyclotomicNumber`.

>>> a = Laurent.from_coeffs([1, 2, 1], lowest=-1)
>>> a
Laurent([1, 2, 1], lowest=-1)
>>> a * Laurent.monomial(1)
Laurent([1, 2, 1], lowest=0)
>>> q, r = a.divmod_cyclic(2)
>>> q, r.is_zero()
(Laurent([1, 1], lowest=-1), True)
>>> a.at_root_of_unity(2, 1).is_zero()
True

Over Q[t] (coefficients fmpq_poly in t), evaluation at a rational t gives the Q polynomial:

>>> t = flint.fmpq_poly([0, 1])
>>> f = Laurent.from_dict({-1: t, 0: 1 - 2 * t, 1: t})
>>> f
Laurent([t, (-2)*t + 1, t], lowest=-1, ring=QQ[t])
>>> f.at(flint.fmpq(1, 4)) == Laurent.from_coeffs([1, 2, 1], lowest=-1) / 4
True
>>> (f * a).at(3) == f.at(3) * a
True
"""
from __future__ import annotations

from fractions import Fraction
from math import gcd
from typing import Any, Callable, Iterable

import flint

from .cyclotomic import CyclotomicNumber, cyclotomic_poly
from .polyt import ZERO_T, QtMatrix, QtPoly, to_qt

__all__ = ["Laurent", "CyclotomicNumber", "Ring", "QQ", "QQ_T", "to_fmpq", "cyclotomic_poly"]


def to_fmpq(value) -> flint.fmpq:
    """Convert int, Fraction, fmpz, fmpq or an exact sympy Rational to fmpq."""
    if isinstance(value, flint.fmpq):
        return value
    if isinstance(value, (int, flint.fmpz)):
        return flint.fmpq(int(value))
    if isinstance(value, Fraction):
        return flint.fmpq(value.numerator, value.denominator)
    p = getattr(value, "p", None)
    q = getattr(value, "q", None)
    if p is not None and q is not None and getattr(value, "is_Rational", False):
        return flint.fmpq(int(p), int(q))
    raise TypeError(f"not an exact rational: {value!r}")


class Ring:
    """A coefficient ring, as a sympy.polys domain: its zero, how a coefficient is coerced,
    how a polynomial in z and a square matrix over it are stored."""

    __slots__ = ("name", "zero", "coerce", "storage", "matrix")

    def __init__(self, name: str, zero: Any, coerce: Callable[[Any], Any], storage: type,
                 matrix: Callable[[int, list], Any]):
        self.name, self.zero, self.coerce, self.storage, self.matrix = name, zero, coerce, storage, matrix

    def poly(self, coeffs: Iterable) -> Any:
        """The storage of sum_i coeffs[i] z^i."""
        return self.storage([self.coerce(c) for c in coeffs])

    def __repr__(self) -> str:
        return self.name


QQ = Ring("QQ", flint.fmpq(0), to_fmpq, flint.fmpq_poly, lambda n, entries: flint.fmpq_mat(n, n, entries))
QQ_T = Ring("QQ[t]", ZERO_T, to_qt, QtPoly, QtMatrix.square)


def _ring_of(coeffs: Iterable) -> Ring:
    """Q[t] when some coefficient is a polynomial in t, else Q."""
    return QQ_T if any(isinstance(c, (flint.fmpq_poly, QtPoly)) for c in coeffs) else QQ



class Laurent:
    """An exact Laurent polynomial in z over Q (fmpq_poly storage) or Q[t] (QtPoly storage)."""

    __slots__ = ("poly", "low")
    poly: Any          # fmpq_poly or QtPoly: the same duck-typed interface
    low: int

    def __init__(self, poly: Any, low: int = 0):
        if type(poly) is not QtPoly:
            poly = flint.fmpq_poly(poly)
        if poly.is_zero():
            self.poly, self.low = poly, 0
            return
        shift = 0
        while poly[shift] == 0:
            shift += 1
        self.poly = poly.right_shift(shift) if shift else poly
        self.low = int(low) + shift

    # construction -----------------------------------------------------------------
    @classmethod
    def from_coeffs(cls, coeffs: Iterable, lowest: int = 0, ring: Ring | None = None) -> "Laurent":
        """sum_i coeffs[i] z^(lowest + i); the ring is Q[t] if a coefficient is an fmpq_poly."""
        coeffs = list(coeffs)
        return cls((ring or _ring_of(coeffs)).poly(coeffs), lowest)

    @classmethod
    def from_dict(cls, terms: dict, ring: Ring | None = None) -> "Laurent":
        if not terms:
            return cls.zero(ring or QQ)
        lo, hi = min(terms), max(terms)
        ring = ring or _ring_of(terms.values())
        return cls.from_coeffs([terms.get(i, ring.zero) for i in range(lo, hi + 1)], lo, ring)

    @classmethod
    def from_scheme(cls, scheme, parameter: str, fixed=None) -> "Laurent":
        """The mask of a scheme as a Laurent polynomial over Q[t], t its parameter ``parameter``
        (the other parameters fixed at the exact values ``fixed``); ValueError when a
        coefficient is not a polynomial in t with rational coefficients."""
        import sympy
        t = scheme.parameters[parameter].symbol
        subs = {scheme.parameters[k].symbol: v for k, v in (fixed or {}).items()}
        terms = {}
        for i, expr in scheme.mask.items():
            e = sympy.expand(expr.subs(subs)) if subs else expr
            poly = sympy.Poly(e, t)
            if not all(c.is_Rational for c in poly.all_coeffs()) or (e.free_symbols - {t}):
                raise ValueError(f"mask coefficient a_{i} is not a polynomial in {parameter} with "
                                 "rational coefficients")
            terms[i] = flint.fmpq_poly([to_fmpq(c) for c in reversed(poly.all_coeffs())])
        return cls.from_dict(terms, QQ_T)

    @classmethod
    def zero(cls, ring: Ring = QQ) -> "Laurent":
        return cls(ring.storage([]), 0)

    @classmethod
    def one(cls, ring: Ring = QQ) -> "Laurent":
        return cls(ring.storage([1]), 0)

    @classmethod
    def monomial(cls, power: int, coeff=1, ring: Ring | None = None) -> "Laurent":
        if ring is None and not isinstance(coeff, flint.fmpq_poly):      # the Q fast path
            return cls(flint.fmpq_poly([to_fmpq(coeff)]), power)
        return cls((ring or QQ_T).poly([coeff]), power)

    @classmethod
    def cyclic(cls, m: int) -> "Laurent":
        """The polynomial 1 + z + ... + z^(m-1)."""
        return cls(flint.fmpq_poly([1] * m), 0)

    # inspection -------------------------------------------------------------------
    @property
    def ring(self) -> Ring:
        return QQ_T if type(self.poly) is QtPoly else QQ

    def is_zero(self) -> bool:
        return self.poly.is_zero()

    @property
    def high(self) -> int:
        """Highest power with a nonzero coefficient (``low - 1`` for zero)."""
        return self.low + self.poly.degree()

    def coeffs(self) -> list:
        """Coefficients a_low .. a_high."""
        return list(self.poly.coeffs())

    def terms(self) -> dict[int, Any]:
        """{i: a_i} for the nonzero coefficients, ascending."""
        return {self.low + i: c for i, c in enumerate(self.poly.coeffs()) if c != 0}

    def __getitem__(self, i: int) -> Any:
        return self.poly[i - self.low]       # both storages give the ring's zero out of range

    def value_at_one(self) -> Any:
        return sum(self.poly.coeffs(), self.ring.zero)

    # arithmetic -------------------------------------------------------------------
    def __add__(self, other):
        other = _coerce(other)
        if other is NotImplemented:
            return other
        p, q = self.poly, other.poly
        if type(p) is not type(q):
            p, q = QtPoly.promote(p), QtPoly.promote(q)
        elif p.is_zero():
            return other
        elif q.is_zero():
            return self
        lo = min(self.low, other.low)
        return Laurent(p.left_shift(self.low - lo) + q.left_shift(other.low - lo), lo)

    __radd__ = __add__

    def __neg__(self):
        return Laurent(-self.poly, self.low)

    def __sub__(self, other):
        other = _coerce(other)
        if other is NotImplemented:
            return other
        return self + (-other)

    def __rsub__(self, other):
        return (-self) + other

    def __mul__(self, other):
        other = _coerce(other)
        if other is NotImplemented:
            return other
        p, q = self.poly, other.poly
        if type(p) is not type(q):
            p, q = QtPoly.promote(p), QtPoly.promote(q)
        return Laurent(p * q, self.low + other.low)

    __rmul__ = __mul__

    def __truediv__(self, scalar):
        return Laurent(self.poly / to_fmpq(scalar), self.low)

    def __pow__(self, n: int):
        if not isinstance(n, int) or n < 0:
            raise ValueError("Laurent powers must be non-negative integers")
        return Laurent(self.poly ** n, self.low * n)

    def __eq__(self, other):
        other = _coerce(other)
        if other is NotImplemented:
            return False
        p, q = self.poly, other.poly
        if type(p) is not type(q):
            p, q = QtPoly.promote(p), QtPoly.promote(q)
        return self.low == other.low and p == q

    def __hash__(self):
        if type(self.poly) is QtPoly:      # a constant coefficient hashes as over Q (a == its promotion)
            return hash((self.low, tuple(str(c[0]) if c.degree() <= 0 else tuple(map(str, c.coeffs()))
                                         for c in self.poly.coeffs())))
        return hash((self.low, tuple(str(c) for c in self.poly.coeffs())))

    def __repr__(self):
        if type(self.poly) is QtPoly:
            return (f"Laurent([{', '.join(c.str(var='t') for c in self.poly.coeffs())}], "
                    f"lowest={self.low}, ring=QQ[t])")
        return f"Laurent([{', '.join(str(c) for c in self.poly.coeffs())}], lowest={self.low})"

    def __str__(self):
        if self.is_zero():
            return "0"
        parts = []
        for i, c in self.terms().items():
            mono = "" if i == 0 else ("z" if i == 1 else f"z^{i}")
            c = c.str(var="t") if isinstance(c, flint.fmpq_poly) else c
            parts.append(f"({c})*{mono}" if mono else f"({c})")
        return " + ".join(parts)

    def shift(self, k: int) -> "Laurent":
        """z^k a(z)."""
        return Laurent(self.poly, self.low + k) if not self.is_zero() else self

    # operations of subdivision theory ------------------------------------------------
    def substitute_power(self, m: int) -> "Laurent":
        """a(z^m) for an integer m >= 1."""
        if m < 1:
            raise ValueError("substitute_power needs m >= 1")
        if self.is_zero() or m == 1:
            return self
        coeffs = self.poly.coeffs()
        spread = [self.ring.zero] * ((len(coeffs) - 1) * m + 1)
        spread[::m] = coeffs
        return Laurent(type(self.poly)(spread), self.low * m)

    def derivative(self) -> "Laurent":
        """d/dz of sum a_i z^i = sum i a_i z^(i-1)."""
        return Laurent.from_dict({i - 1: c * i for i, c in self.terms().items() if i != 0}, self.ring)

    def evaluate(self, x) -> Any:
        """Exact value at a rational z = x (nonzero if there are negative powers): a rational
        over Q, a polynomial in t over Q[t]."""
        x = to_fmpq(x)
        if x == 0:
            if self.low < 0:
                raise ZeroDivisionError("Laurent polynomial with negative powers at z = 0")
            return self[0]
        return self.poly(x) * x ** self.low

    def at(self, value) -> "Laurent":
        """The polynomial over Q at the parameter value t = value (rational); over Q itself."""
        if type(self.poly) is QtPoly:
            return Laurent(self.poly.at(to_fmpq(value)), self.low)
        return self

    def divmod_poly(self, divisor: flint.fmpq_poly):
        """Divide z^-low a(z) by a polynomial with nonzero constant term.

        Returns (quotient, remainder) as Laurent polynomials with
        a = quotient * divisor + remainder, where the remainder has degree
        (relative to ``low``) below that of the divisor.  Over Q[t] the divisor has rational
        coefficients, so the division is exact in Q[t].
        """
        divisor = flint.fmpq_poly(divisor)
        if divisor.is_zero():
            raise ZeroDivisionError("division by the zero polynomial")
        q, r = divmod(self.poly, divisor)
        return Laurent(q, self.low), Laurent(r, self.low)

    def divmod_cyclic(self, m: int):
        """Exact division by 1 + z + ... + z^(m-1) with remainder."""
        return self.divmod_poly(flint.fmpq_poly([1] * m))

    def at_root_of_unity(self, m: int, j: int) -> "CyclotomicNumber":
        """Exact value at exp(2 pi i j / m), as an element of Q(zeta_d), d its order (over Q)."""
        if m < 1:
            raise ValueError("m must be positive")
        _require_q(self, "values at roots of unity")
        j %= m
        g = gcd(j, m)
        d, e = m // g, j // g            # the point is zeta_d^e with gcd(e, d) = 1
        phi = cyclotomic_poly(d)
        # z^low p(z) at zeta_d^e: reduce exponents mod d, then modulo Phi_d.
        residues = [flint.fmpq(0)] * d
        for i, c in enumerate(self.poly.coeffs()):
            if c != 0:
                residues[((self.low + i) * e) % d] += c
        return CyclotomicNumber(d, flint.fmpq_poly(residues) % phi)

    def integer_form(self):
        """(numerator fmpz_poly, denominator fmpz) with self = z^low * num / den (over Q)."""
        _require_q(self, "the integer form")
        return self.poly.numer(), self.poly.denom()


def _require_q(a: Laurent, what: str) -> None:
    if type(a.poly) is QtPoly:
        raise TypeError(f"{what} of a Laurent polynomial over QQ[t]: evaluate at t first (.at)")


def _coerce(value):
    if isinstance(value, Laurent):
        return value
    if isinstance(value, flint.fmpq_poly):          # a coefficient in Q[t]
        return Laurent(QtPoly([value]), 0)
    try:
        return Laurent(flint.fmpq_poly([to_fmpq(value)]), 0)
    except TypeError:
        return NotImplemented
