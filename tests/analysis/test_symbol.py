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
