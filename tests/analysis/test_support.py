import flint
import pytest

from verify.analysis.support import (
    level_offset,
    level_support,
    limit_support,
    parameter_shift,
    shifted_limit_support,
    support_size,
    tau,
)
from verify.core.laurent import Laurent


def test_dd4_support(dd4):
    assert limit_support(dd4, 2) == (-3, 3) and tau(dd4, 2) == 0


def test_chaikin_is_centred_in_its_natural_parametrisation(chaikin):
    # quadratic B-spline: support of width 3 centred at 0 once the dual shift is applied
    assert tau(chaikin, 2) == flint.fmpq(-1, 2)
    assert shifted_limit_support(chaikin, 2) == (flint.fmpq(-3, 2), flint.fmpq(3, 2))


def test_ko_support_and_shift(ko_mask):
    assert parameter_shift(ko_mask, 3) == flint.fmpq(1, 4)
    assert shifted_limit_support(ko_mask, 3) == (flint.fmpq(-11, 4), flint.fmpq(11, 4))
    assert support_size(ko_mask, 3) == flint.fmpq(11, 2)
    assert level_offset(ko_mask, 3, 1) == flint.fmpq(1, 4) * (1 - flint.fmpq(1, 3))


@pytest.mark.parametrize("k", [1, 2, 3])
def test_level_support_matches_refinement(ko_mask, k):
    power = Laurent.one()
    for _ in range(k):
        power = ko_mask * power.substitute_power(3)
    assert (power.low, power.high) == level_support(ko_mask, 3, k)
