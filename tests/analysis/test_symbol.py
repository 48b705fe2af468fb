import pytest
from helpers import bspline

from verify.analysis.symbol import (
    NotDivisible,
    difference_mask,
    factor_chain,
    interpolating_residue,
    smoothing_factor_count,
    submask_sums,
    symbol_values,
)
from verify.core.laurent import Laurent


@pytest.mark.parametrize("m, degree", [(2, 1), (2, 3), (3, 2), (3, 3), (4, 2)])
def test_bspline_has_degree_plus_one_factors(m, degree):
    a = bspline(m, degree)
    assert smoothing_factor_count(a, m) == degree + 1
    assert submask_sums(a, m) == [1] * m


def test_symbol_values_of_dd4(dd4):
    values = symbol_values(dd4, 2)
    assert values[0].rational() == 2 and values[1].is_zero()


def test_difference_mask_of_chaikin_is_linear_bspline_times_two(chaikin):
    # a_1 = 2z a(z)/(1+z) for a = (1+z)^3/(4z^2): a_1 = (1+z)^2/(2z)
    assert difference_mask(chaikin, 2, 1) == Laurent.from_coeffs([1, 2, 1], -1) / 2


def test_difference_mask_needs_a_factor():
    with pytest.raises(NotDivisible):
        difference_mask(Laurent.from_coeffs([1, 1, 1]), 2, 1)


def test_factor_chain_stops_with_remainder(dd4):
    chain = factor_chain(dd4, 2)
    assert chain.factors == 4
    assert chain.blocked_remainder is not None and not chain.blocked_remainder.is_zero()


def test_interpolating(dd4, chaikin):
    assert interpolating_residue(dd4, 2) == (0, 0)
    assert interpolating_residue(chaikin, 2) is None


def test_arity_must_be_at_least_two(dd4):
    with pytest.raises(ValueError):
        submask_sums(dd4, 1)


# ----------------------------------------------------------------------------- over Q[t]
import flint  # noqa: E402
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from verify.analysis.symbol import difference_scheme, residue_classes  # noqa: E402
from verify.core.laurent import QQ_T  # noqa: E402

T = flint.fmpq_poly([0, 1])
small = st.fractions(min_value=-4, max_value=4, max_denominator=6)
qt_coeff = st.builds(lambda cs: flint.fmpq_poly([flint.fmpq(c.numerator, c.denominator) for c in cs]),
                     st.lists(small, min_size=1, max_size=3))
point = small.map(lambda f: flint.fmpq(f.numerator, f.denominator))


def family_with_factors(m, k, b_coeffs, low):
    """((1 + ... + z^(m-1)) / m)^k b(z; t): k generic smoothing factors, maybe more at some t."""
    return (Laurent.cyclic(m) / m) ** k * Laurent.from_coeffs(b_coeffs, low, QQ_T)


@settings(max_examples=40, deadline=None)
@given(st.integers(2, 3), st.integers(0, 3), st.lists(qt_coeff, min_size=1, max_size=4),
       st.integers(-3, 1), point)
def test_difference_schemes_over_q_t_evaluate_to_those_of_the_member(m, k, b, low, t):
    fam = family_with_factors(m, k, b, low)
    if fam.is_zero():
        return
    n = factor_chain(fam, m).factors
    assert n >= k
    member = fam.at(t)
    if member.is_zero():
        return
    assert factor_chain(member, m).factors >= n          # a member can gain factors, never lose
    for j in range(1, n + 1):
        assert difference_scheme(fam, m, j).at(t) == difference_scheme(member, m, j)
        assert difference_mask(fam, m, j).at(t) == difference_mask(member, m, j)
    assert [s(t) for s in submask_sums(fam, m)] == submask_sums(member, m)


def test_difference_scheme_over_q_t_needs_the_factor_for_every_t():
    fam = Laurent.from_dict({0: T, 1: 1 - T})            # a(-1) = 2t - 1: a factor only at t = 1/2
    with pytest.raises(NotDivisible):
        difference_scheme(fam, 2, 1)
    assert smoothing_factor_count(fam.at(flint.fmpq(1, 2)), 2) == 1


def test_residue_classes_and_interpolating_over_q_t():
    fam = Laurent.from_dict({-3: -T, -1: 1 / flint.fmpq(2) + T, 0: flint.fmpq_poly([1]),
                             1: 1 / flint.fmpq(2) + T, 3: -T})        # the four-point family
    assert residue_classes(fam, 2) == {0: {0: 1}, 1: {-3: -T, -1: T + flint.fmpq(1, 2),
                                                      1: T + flint.fmpq(1, 2), 3: -T}}
    assert interpolating_residue(fam, 2) == (0, 0)
    assert submask_sums(fam, 2) == [1, 1]
    assert smoothing_factor_count(fam, 2) == 2
