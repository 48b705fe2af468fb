"""Numerical subdivision (verify.analysis.subdivide) against closed forms and exact products."""
from fractions import Fraction

import flint
import mpmath
import pytest

from verify.analysis.subdivide import Sequence, max_difference, refine, subdivide, subdivide_to, to_mpf
from verify.core.laurent import Laurent


def test_stationary_subdivision_is_the_product_of_the_dilated_symbols():
    # f^k after k steps from delta = the coefficients of a(z) a(z^m) ... a(z^(m^(k-1))), exactly
    a = {-1: Fraction(1, 3), 0: Fraction(2, 3), 1: Fraction(2, 3), 2: Fraction(1, 3)}
    m, k = 2, 4
    symbol = Laurent.from_dict({i: flint.fmpq(c.numerator, c.denominator) for i, c in a.items()})
    product = Laurent.from_dict({0: flint.fmpq(1)})
    for j in range(k):
        product = product * Laurent.from_dict({i * m ** j: c for i, c in symbol.terms().items()})
    seq = subdivide_to([a] * k, m, dps=50)
    assert seq.start == product.low and seq.level == k
    with mpmath.workdps(50):
        for j, v in enumerate(seq.values):
            exact = product[seq.start + j]
            assert abs(v - mpmath.mpf(int(exact.p)) / int(exact.q)) < mpmath.mpf(10) ** -45


def test_linear_bspline_gives_the_hat_function():
    seq = subdivide_to([{-1: 0.5, 0: 1, 1: 0.5}] * 5, 2)
    with mpmath.workdps(40):
        for x, y in zip(seq.points(), seq.values):
            assert abs(y - max(0, 1 - abs(x))) < mpmath.mpf(10) ** -30


def test_level_masks_change_from_step_to_step():
    # step 0 by the identity-like mask {0: 1, 1: 1}, step 1 by the hat mask: one refinement each
    masks = [{0: 1, 1: 1}, {-1: 0.5, 0: 1, 1: 0.5}]
    first, second = list(subdivide(masks, 2))
    assert [float(v) for v in first.values] == [1.0, 1.0] and first.start == 0
    assert second.start == -1 and second.level == 2
    assert [float(v) for v in second.values] == [0.5, 1.0, 1.0, 1.0, 0.5]
    assert second == refine(first, masks[1])


def test_ternary_iterates_keep_unit_mass():
    a = {i: Fraction(c, 9) for i, c in zip(range(-2, 5), (1, 3, 6, 7, 6, 3, 1))}    # (1+z+z^2)^3/9
    seq = subdivide_to([a] * 4, 3)
    assert sum(seq.values) / 3 ** 4 == pytest.approx(1.0, abs=1e-30)


def test_differences_and_conversions():
    seq = Sequence(0, (1, 2, 1), 1, 2)
    assert max_difference(seq, 0) == 2 and max_difference(seq, 2) == 2
    assert to_mpf(flint.fmpq(1, 4)) == mpmath.mpf(0.25) and to_mpf(Fraction(3, 4)) == 0.75
    assert to_mpf(flint.arb("0.5 +/- 0.001")) == 0.5 and to_mpf(flint.fmpz(7)) == 7
