"""Exact half-angle decisions, against hand-checked trigonometric facts."""
import flint
import pytest
import sympy

from verify.analysis.halfangle import HalfAngle, NotReducible

h = sympy.Symbol("h", positive=True)


def profile(expr, upper=sympy.pi / 2, closed=False):
    ha = HalfAngle(h, upper, closed, [expr])
    return ha, ha.sign_profile(ha.ratfun(expr))


def test_pythagoras_and_double_angle_are_identities():
    for e in (sympy.sin(h) ** 2 + sympy.cos(h) ** 2 - 1,
              sympy.sin(2 * h) - 2 * sympy.sin(h) * sympy.cos(h),
              sympy.cos(3 * h / 2) - 4 * sympy.cos(h / 2) ** 3 + 3 * sympy.cos(h / 2)):
        assert profile(e)[1].zero


def test_sign_change_of_cos_minus_half_is_at_pi_over_3():
    ha, p = profile(sympy.cos(h) - sympy.Rational(1, 2))
    assert [c.sign for c in p.cells] == [1, -1]
    (root,) = p.roots
    assert ha.h_of_t(root).overlaps(flint.arb.pi() / 3)


def test_root_exactly_at_the_open_endpoint_is_recognised():
    # sin(3h) > 0 on (0, pi/3) and vanishes at the endpoint itself
    ha, p = profile(sympy.sin(3 * h), upper=sympy.pi / 3)
    assert p.signs == {1} and p.roots == () and p.root_at_end


def test_limit_and_rate_at_zero():
    ha = HalfAngle(h, sympy.pi / 3, False, [sympy.cos(h)])
    f = ha.ratfun(1 - sympy.cos(h))          # = h^2/2 + O(h^4)
    assert f.order_at_zero() == 2
    assert f.leading_at_zero() / flint.fmpq(2 * ha.N) ** 2 == flint.fmpq(1, 2)


def test_bare_angle_is_not_reducible():
    with pytest.raises(NotReducible):
        HalfAngle(h, sympy.pi / 3, False, [h]).ratfun(h * sympy.sin(h))
    with pytest.raises(NotReducible):
        HalfAngle(h, sympy.pi / 3, False, [sympy.sin(sympy.sqrt(2) * h)])
