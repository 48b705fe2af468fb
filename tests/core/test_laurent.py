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
    assert (a * b) * c == a * (b * c) and (a + b) + c == a + (b + c)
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


# ----------------------------------------------------------------------------- over Q[t]
from verify.core.laurent import QQ, QQ_T  # noqa: E402
from verify.core.polyt import QtPoly  # noqa: E402

T = flint.fmpq_poly([0, 1])
qt_coeff = st.builds(lambda cs: flint.fmpq_poly([flint.fmpq(c.numerator, c.denominator) for c in cs]),
                     st.lists(coeff, min_size=0, max_size=3))
family = st.builds(lambda cs, low: Laurent.from_coeffs(cs, low, QQ_T),
                   st.lists(qt_coeff, min_size=0, max_size=5), st.integers(-4, 4))
point = st.fractions(min_value=-3, max_value=3, max_denominator=9).map(
    lambda f: flint.fmpq(f.numerator, f.denominator))


@given(family, family, family)
def test_ring_laws_over_q_t(a, b, c):
    assert (a * b) * c == a * (b * c)
    assert (a + b) * c == a * c + b * c
    assert a * b == b * a and (a - a).is_zero()


@given(family, family, point)
def test_evaluation_at_t_commutes_with_the_operations(a, b, t):
    assert (a * b).at(t) == a.at(t) * b.at(t)
    assert (a + b).at(t) == a.at(t) + b.at(t)
    assert a.at(t).ring is QQ


@given(family, laurent, point)
def test_mixed_rings_promote_q_to_q_t(a, b, t):
    assert (a * b).at(t) == a.at(t) * b
    assert (b * a) == (a * b)


@given(family, st.integers(2, 4), point)
def test_division_over_q_t_evaluates_to_division_over_q(a, m, t):
    """The division identity evaluates; an exact division stays exact.  (The remainders need
    not agree: a Laurent remainder depends on the lowest power, which evaluation can raise,
    e.g. t + z at t = 0 is z: quotient 1, remainder t - 1 over Q[t], but 0 and z over Q.)"""
    quotient, remainder = a.divmod_cyclic(m)
    assert quotient * Laurent.cyclic(m) + remainder == a
    assert quotient.at(t) * Laurent.cyclic(m) + remainder.at(t) == a.at(t)
    if remainder.is_zero():
        q_t, r_t = a.at(t).divmod_cyclic(m)
        assert r_t.is_zero() and q_t == quotient.at(t)
    c = a * Laurent.cyclic(m)                  # a multiple divides exactly, before and after
    q_c, r_c = c.divmod_cyclic(m)
    assert r_c.is_zero() and q_c == a and c.at(t).divmod_cyclic(m)[1].is_zero()


@given(family, family)
def test_canonical_equality_and_hash_over_q_t(a, b):
    padded = Laurent(QtPoly([0, 0] + a.poly.coeffs() + [0]), a.low - 2)
    assert padded == a and hash(padded) == hash(a) and repr(padded) == repr(a)
    if a == b:
        assert hash(a) == hash(b)


@given(laurent)
def test_a_q_polynomial_equals_its_promotion(a):
    promoted = Laurent(QtPoly.promote(a.poly), a.low)
    assert promoted.ring is QQ_T and promoted == a and hash(promoted) == hash(a)


def test_repr_over_q_t_is_deterministic():
    a = Laurent.from_dict({3: T, 1: 1 - T, 2: flint.fmpq_poly([])})
    assert repr(a) == "Laurent([(-1)*t + 1, 0, t], lowest=1, ring=QQ[t])"
    assert repr(a) == repr(Laurent.from_dict({1: 1 - T, 3: T}))
    assert str(a) == "((-1)*t + 1)*z + (t)*z^3"


def test_zero_over_q_t_is_canonical():
    zero = Laurent.from_dict({4: flint.fmpq_poly([])}, QQ_T)
    assert zero.is_zero() and zero.low == 0 and zero == Laurent.zero(QQ_T) == Laurent.zero()


def test_q_only_operations_refuse_q_t():
    with pytest.raises(TypeError):
        Laurent.monomial(1, T).at_root_of_unity(2, 1)
    with pytest.raises(TypeError):
        Laurent.monomial(1, T).integer_form()
