"""The storage of the Laurent type over Q[t]: polynomials in z and matrices over Q[t]."""
import flint
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from verify.core.laurent import Laurent
from verify.core.polyt import QtMatrix, QtPoly

T = flint.fmpq_poly([0, 1])
coeff = st.fractions(min_value=-50, max_value=50, max_denominator=20)
qt_coeff = st.builds(lambda cs: flint.fmpq_poly([flint.fmpq(c.numerator, c.denominator) for c in cs]),
                     st.lists(coeff, min_size=0, max_size=3))
point = st.fractions(min_value=-3, max_value=3, max_denominator=9).map(
    lambda f: flint.fmpq(f.numerator, f.denominator))
qt_poly = st.lists(qt_coeff, min_size=0, max_size=5).map(QtPoly)


def test_trailing_zeros_are_dropped():
    assert QtPoly([1, T, 0, 0]) == QtPoly([1, T]) and QtPoly([0, 0]).is_zero()
    assert QtPoly([1, T]).degree() == 1 and QtPoly([1, T])[5] == 0


@given(qt_poly, qt_poly, point)
def test_evaluation_at_t_is_a_homomorphism(a, b, t):
    assert (a * b).at(t) == a.at(t) * b.at(t)
    assert (a + b).at(t) == a.at(t) + b.at(t) and (a - b).at(t) == a.at(t) - b.at(t)
    assert (a ** 2).at(t) == a.at(t) ** 2


@given(qt_poly, st.integers(2, 5))
def test_division_identity(a, m):
    d = flint.fmpq_poly([1] * m)
    q, r = divmod(a, d)
    assert q * d + r == a and r.degree() < m - 1


def test_division_over_q_t_needs_a_rational_leading_coefficient():
    with pytest.raises(ValueError):
        divmod(QtPoly([1, 1]), QtPoly([1, T]))
    with pytest.raises(ZeroDivisionError):
        Laurent.monomial(0, T).divmod_poly(flint.fmpq_poly([]))


@settings(max_examples=30)
@given(st.lists(st.lists(qt_coeff, min_size=3, max_size=3), min_size=3, max_size=3),
       st.lists(st.lists(qt_coeff, min_size=3, max_size=3), min_size=3, max_size=3), point)
def test_matrices_over_q_t_evaluate_to_rational_matrices(x, y, t):
    a, b = QtMatrix(x), QtMatrix(y)
    assert (a * b).at(t) == a.at(t) * b.at(t)
    assert a.det()(t) == a.at(t).det()
