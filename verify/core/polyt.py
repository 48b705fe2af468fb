"""Dense polynomials in z and square matrices over Q[t]: the storage of the Laurent type over
Q[t] (one-parameter families), with the part of python-flint's fmpq_poly / fmpq_mat interface
that the generic code in laurent.py, symbol.py and jsr.py uses, so that code is written once.

A coefficient of z^i is an ``fmpq_poly`` read as a polynomial in the parameter t.  A list of
fmpq_poly was measured faster than a dict (as the former PolyLaurent) and than a bivariate
``fmpq_mpoly`` once its coefficients must be read back as polynomials in t for Sturm sequences.

>>> t = flint.fmpq_poly([0, 1])
>>> p = QtPoly([1, t]) * QtPoly([1, 1])           # (1 + t z)(1 + z)
>>> p
QtPoly([1, t + 1, t])
>>> p.at(2)                                         # t = 2
2*x^2 + 3*x + 1
>>> divmod(p, flint.fmpq_poly([1, 1]))[1].is_zero()
True
>>> QtMatrix([[t, 1], [1, t]]).det()
x^2 + (-1)
"""
from __future__ import annotations

from typing import Any, Iterable, Sequence

import flint

__all__ = ["QtPoly", "QtMatrix", "ZERO_T", "to_qt"]

ZERO_T = flint.fmpq_poly([])
ONE_T = flint.fmpq_poly([1])


def to_qt(value: Any) -> flint.fmpq_poly:
    """A coefficient in Q[t]: an fmpq_poly as it is, an exact rational as a constant."""
    if isinstance(value, flint.fmpq_poly):
        return value
    if isinstance(value, (int, flint.fmpz, flint.fmpq)):
        return flint.fmpq_poly([value])
    from .laurent import to_fmpq  # Fraction, sympy Rational
    return flint.fmpq_poly([to_fmpq(value)])


class QtPoly:
    """sum_i c_i z^i, c_i in Q[t], stored as the list [c_0, ..., c_d] without trailing zeros."""

    __slots__ = ("c",)

    def __init__(self, coeffs: Iterable = ()):
        c = [to_qt(x) for x in coeffs]
        while c and c[-1].is_zero():
            c.pop()
        self.c = c

    @classmethod
    def _raw(cls, c: list) -> "QtPoly":
        """From a list of fmpq_poly already (only trailing zeros are dropped)."""
        out = cls.__new__(cls)
        while c and c[-1].is_zero():
            c.pop()
        out.c = c
        return out

    @classmethod
    def promote(cls, p: Any) -> "QtPoly":
        """A polynomial over Q (fmpq_poly in z) as one over Q[t]; a QtPoly as it is."""
        if isinstance(p, QtPoly):
            return p
        return cls._raw([flint.fmpq_poly([x]) for x in flint.fmpq_poly(p).coeffs()])

    # the fmpq_poly interface ------------------------------------------------------------
    def is_zero(self) -> bool:
        return not self.c

    def degree(self) -> int:
        return len(self.c) - 1

    def coeffs(self) -> list:
        return list(self.c)

    def __getitem__(self, i: int) -> flint.fmpq_poly:
        return self.c[i] if 0 <= i < len(self.c) else ZERO_T

    def left_shift(self, k: int) -> "QtPoly":
        return QtPoly._raw([ZERO_T] * k + self.c) if self.c else self

    def right_shift(self, k: int) -> "QtPoly":
        return QtPoly._raw(self.c[k:])

    def __add__(self, other: Any) -> "QtPoly":
        other = _as_qt(other)
        a, b = (self.c, other.c) if len(self.c) >= len(other.c) else (other.c, self.c)
        return QtPoly._raw([x + y for x, y in zip(a, b)] + a[len(b):])

    __radd__ = __add__

    def __neg__(self) -> "QtPoly":
        return QtPoly._raw([-x for x in self.c])

    def __sub__(self, other: Any) -> "QtPoly":
        return self + (-_as_qt(other))

    def __rsub__(self, other: Any) -> "QtPoly":
        return _as_qt(other) - self

    def __mul__(self, other: Any) -> "QtPoly":
        if not isinstance(other, QtPoly):
            if isinstance(other, flint.fmpq_poly):
                other = QtPoly.promote(other)
            else:                               # a rational scalar
                return QtPoly._raw([x * other for x in self.c])
        if not self.c or not other.c:
            return QtPoly._raw([])
        out = [ZERO_T] * (len(self.c) + len(other.c) - 1)
        right = [(j, y) for j, y in enumerate(other.c) if not y.is_zero()]   # spread symbols are sparse
        for i, x in enumerate(self.c):
            if x.is_zero():
                continue
            for j, y in right:
                out[i + j] += x * y
        return QtPoly._raw(out)

    __rmul__ = __mul__

    def __truediv__(self, scalar: Any) -> "QtPoly":
        return QtPoly._raw([x / scalar for x in self.c])

    def __pow__(self, n: int) -> "QtPoly":
        result, base = QtPoly._raw([ONE_T]), self
        while n:
            if n & 1:
                result = result * base
            n >>= 1
            if n:
                base = base * base
        return result

    def __eq__(self, other: object) -> bool:
        if isinstance(other, (QtPoly, flint.fmpq_poly, int, flint.fmpq)):
            return self.c == _as_qt(other).c
        return NotImplemented

    __hash__ = None  # type: ignore[assignment]  # mutable-looking storage: hash the Laurent

    def __call__(self, x: Any) -> flint.fmpq_poly:
        """The value at z = x (rational): a polynomial in t."""
        total = ZERO_T
        for c in reversed(self.c):
            total = total * x + c
        return total

    def __divmod__(self, divisor: Any) -> tuple["QtPoly", "QtPoly"]:
        """Long division by a polynomial in z whose leading coefficient is a nonzero rational
        (1 + z + ... + z^(m-1), a cyclotomic polynomial): exact over Q[t]."""
        d = QtPoly.promote(divisor)
        if d.is_zero():
            raise ZeroDivisionError("division by the zero polynomial")
        lead = d.c[-1]
        if lead.degree() != 0:
            raise ValueError("division over Q[t] needs a divisor with a rational leading coefficient")
        inv, dd = 1 / lead[0], len(d.c) - 1
        rem = list(self.c)
        quotient = [ZERO_T] * max(len(rem) - dd, 0)
        for top in range(len(rem) - 1, dd - 1, -1):
            q = rem[top] * inv
            if q.is_zero():
                continue
            quotient[top - dd] = q
            for j, y in enumerate(d.c):
                if not y.is_zero():
                    rem[top - dd + j] -= q * y
        return QtPoly._raw(quotient), QtPoly._raw(rem[:dd])

    # Q[t]-specific ------------------------------------------------------------------------
    def at(self, value: Any) -> flint.fmpq_poly:
        """The polynomial in z over Q at t = value (rational)."""
        return flint.fmpq_poly([c(value) for c in self.c])

    def __repr__(self) -> str:
        return f"QtPoly([{', '.join(c.str(var='t') for c in self.c)}])"


def _as_qt(value: Any) -> QtPoly:
    if isinstance(value, QtPoly):
        return value
    if isinstance(value, flint.fmpq_poly):
        return QtPoly.promote(value)
    return QtPoly([value])


class QtMatrix:
    """A square matrix over Q[t], as rows of fmpq_poly: the products, determinant and
    evaluation that the transition matrices of a family need (fmpq_mat's role over Q)."""

    __slots__ = ("rows",)

    def __init__(self, rows: Sequence[Sequence]):
        self.rows = [[to_qt(x) for x in row] for row in rows]

    @classmethod
    def square(cls, n: int, entries: Sequence) -> "QtMatrix":
        """From n*n entries in row-major order (as fmpq_mat(n, n, entries))."""
        return cls([entries[i * n:(i + 1) * n] for i in range(n)])

    def __len__(self) -> int:
        return len(self.rows)

    def __getitem__(self, i: int) -> list:
        return self.rows[i]

    def __mul__(self, other: "QtMatrix") -> "QtMatrix":
        n, x, y = len(self.rows), self.rows, other.rows
        return QtMatrix([[sum((x[i][k] * y[k][j] for k in range(n)), ZERO_T) for j in range(n)]
                         for i in range(n)])

    def __eq__(self, other: object) -> bool:
        return isinstance(other, QtMatrix) and self.rows == other.rows

    __hash__ = None  # type: ignore[assignment]

    def at(self, value: Any) -> flint.fmpq_mat:
        """The rational matrix at t = value."""
        return flint.fmpq_mat([[c(value) for c in row] for row in self.rows])

    def det(self) -> flint.fmpq_poly:
        """Determinant by Bareiss's fraction-free elimination (its divisions are exact)."""
        a = [row[:] for row in self.rows]
        n, sign, previous = len(a), 1, ONE_T
        for k in range(n - 1):
            if a[k][k].is_zero():
                swap = next((i for i in range(k + 1, n) if not a[i][k].is_zero()), None)
                if swap is None:
                    return ZERO_T
                a[k], a[swap] = a[swap], a[k]
                sign = -sign
            for i in range(k + 1, n):
                for j in range(k + 1, n):
                    a[i][j] = (a[i][j] * a[k][k] - a[i][k] * a[k][j]) // previous
            previous = a[k][k]
        return a[-1][-1] * sign

    def __repr__(self) -> str:
        return "QtMatrix([" + ", ".join("[" + ", ".join(c.str(var="t") for c in row) + "]"
                                        for row in self.rows) + "])"
