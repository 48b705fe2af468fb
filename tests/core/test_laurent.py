import flint
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from verify.core.laurent import Laurent, cyclotomic_poly

coeff = st.fractions(min_value=-50, max_value=50, max_denominator=20)
laurent = st.builds(lambda cs, low: Laurent.from_coeffs(cs, low),
                    st.lists(coeff, min_size=0, max_size=7), st.integers(-5, 5))


def test_canonical_form_drops_zero_ends():
    a = Laurent.from_coeffs([0, 0, 1, 2, 0], -4)
    assert a.low == -2 and a.high == -1
    assert a == Laurent.from_coeffs([1, 2], -2)
    assert repr(a) == "Laurent([1, 2], lowest=-2)"


def test_zero_is_canonical():
    assert Laurent.from_coeffs([0, 0], 7) == Laurent.zero()
    assert Laurent.zero().low == 0


def test_square_of_one_plus_z():
    assert Laurent.from_coeffs([1, 1]) ** 2 == Laurent.from_coeffs([1, 2, 1])


def test_negative_powers_multiply():
    assert Laurent.monomial(-2) * Laurent.monomial(3, 5) == Laurent.monomial(1, 5)


def test_derivative_of_negative_power():
    assert Laurent.monomial(-2).derivative() == Laurent.monomial(-3, -2)


def test_substitute_power():
    a = Laurent.from_coeffs([1, 2], -1)
    assert a.substitute_power(3) == Laurent.from_dict({-3: 1, 0: 2})


def test_division_by_cyclic_with_remainder():
    a = Laurent.from_coeffs([1, 0, 0, 0], 0) + Laurent.monomial(3)   # 1 + z^3
    q, r = a.divmod_cyclic(3)
    assert q * Laurent.cyclic(3) + r == a
    assert r == Laurent.from_coeffs([2])                              # 1 + z^3 = 2 mod (1+z+z^2)


def test_values_at_cube_roots_of_unity():
    a = Laurent.cyclic(3)
    assert a.at_root_of_unity(3, 0).rational() == 3
    assert a.at_root_of_unity(3, 1).is_zero() and a.at_root_of_unity(3, 2).is_zero()


def test_value_at_root_of_unity_matches_enclosure():
    a = Laurent.monomial(5)                       # zeta_6^5 = e^(5 pi i / 3)
    value = a.at_root_of_unity(6, 1).enclosure()
    expected = (flint.acb(5) / 3).exp_pi_i()
    assert value.overlaps(expected) and value.rad() < 1e-30


def test_negative_exponents_at_roots_of_unity():
    a = Laurent.monomial(-1) + Laurent.monomial(1)   # z^-1 + z = 2 cos at the unit circle
    assert a.at_root_of_unity(4, 1).is_zero()        # i^-1 + i = 0
    assert a.at_root_of_unity(3, 1).rational() == -1


def test_cyclotomic_polynomial():
    assert cyclotomic_poly(4) == flint.fmpq_poly([1, 0, 1])


def test_division_by_zero_polynomial():
    with pytest.raises(ZeroDivisionError):
        Laurent.one().divmod_poly(flint.fmpq_poly([]))


def test_evaluate_at_zero_with_negative_powers():
    with pytest.raises(ZeroDivisionError):
        Laurent.monomial(-1).evaluate(0)


@given(laurent, laurent, laurent)
def test_ring_laws(a, b, c):
    assert (a + b) * c == a * c + b * c
    assert a * b == b * a
    assert (a - a).is_zero()


@given(laurent, laurent, st.integers(1, 4))
def test_substitution_is_a_homomorphism(a, b, m):
    assert (a * b).substitute_power(m) == a.substitute_power(m) * b.substitute_power(m)


@given(laurent, laurent)
def test_product_rule(a, b):
    assert (a * b).derivative() == a.derivative() * b + a * b.derivative()


@given(laurent, laurent, st.fractions(min_value=1, max_value=5, max_denominator=7))
def test_evaluation_is_a_homomorphism(a, b, x):
    assert (a * b).evaluate(x) == a.evaluate(x) * b.evaluate(x)


@settings(max_examples=50)
@given(laurent, laurent, st.integers(2, 6), st.integers(0, 5))
def test_root_of_unity_values_multiply(a, b, m, j):
    lhs = (a * b).at_root_of_unity(m, j).enclosure()
    rhs = a.at_root_of_unity(m, j).enclosure() * b.at_root_of_unity(m, j).enclosure()
    assert lhs.overlaps(rhs)


@given(laurent, st.integers(2, 5))
def test_divmod_identity(a, m):
    q, r = a.divmod_cyclic(m)
    assert q * Laurent.cyclic(m) + r == a
    assert r.is_zero() or r.high - a.low < m - 1 or r.poly.degree() < m - 1
