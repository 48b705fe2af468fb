"""Exact half-angle decisions, against hand-checked trigonometric facts."""
import flint
import pytest
import sympy

from verify.analysis.halfangle import HalfAngle
from verify.analysis.ratfun import NotReducible, Undecided
from verify.analysis.signchart import SignChart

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


# ---------------------------------------------------------------- the chart reaches pi and beyond
def test_range_reaching_pi_gets_a_finer_half_angle():
    # t = tan(h/2) would be infinite at h = pi: N is raised until upper/(2N) < pi/2
    ha = HalfAngle(h, sympy.pi, False, [sympy.cos(h)])
    assert ha.N == 2 and ha.t_max.overlaps(flint.arb(1))          # tan(pi/4) = 1
    p = ha.sign_profile(ha.ratfun(sympy.cos(h) + 1))
    assert p.signs == {1} and p.roots == () and p.root_at_end     # cos(pi) = -1 exactly
    wide = HalfAngle(h, 7 * sympy.pi, True, [sympy.sin(h)])
    assert wide.N == 8 and wide.t_max.is_finite()


def test_poles_are_recorded_where_the_reduced_function_has_them():
    ha = HalfAngle(h, sympy.pi, False, [sympy.cos(h)])
    _, none = ha.convert(sympy.sin(h) ** 2 + sympy.cos(h))
    assert none == ()
    for e in (1 / sympy.cos(h), sympy.tan(h), sympy.sec(h), sympy.cos(h) ** -3):
        _, divs = ha.convert(e)
        chart = SignChart(ha, None, {"e": divs})
        # the only positive zero of cos on (0, pi) is pi/2, found exactly
        assert chart.locate(sympy.pi / 2).kind == "root"
        assert chart.root_undefined(chart.locate(sympy.pi / 2).index) == ["e"]


def test_a_removable_singularity_is_its_continuous_extension():
    # cot(h) tan(h) = 1 and sin(h)^2/sin(h) = sin(h) wherever both sides are defined: the
    # expressions stand for their continuous extensions, which have no pole on (0, pi]
    ha = HalfAngle(h, sympy.pi, True, [sympy.cot(h), sympy.tan(h)])
    for e in (sympy.cot(h) * sympy.tan(h), sympy.Mul(sympy.sin(h) ** 2, sympy.sin(h) ** -1,
                                                      evaluate=False)):
        _, poles = ha.convert(e)
        assert poles == ()
        chart = SignChart(ha, None, {"e": poles})
        assert chart.undefined_at_origin == [] and all(
            chart.root_undefined(i) == [] for i in range(len(chart.roots)))
    # sin(2h)/sin(h) = 2 cos(h): the value 2 at h = 0, no pole there; cot has one (cot h ~ 1/h)
    f, poles = ha.convert(sympy.sin(2 * h) / sympy.sin(h))
    assert not f.pole_at_zero and f.at_zero() == 2 and poles == ()
    g, poles = ha.convert(sympy.cot(h))
    assert g.pole_at_zero and g.order_at_zero() == -1
    assert SignChart(ha, None, {"cot": poles}).undefined_at_origin == ["cot"]


def test_locate_decides_equality_with_a_root_exactly():
    ha = HalfAngle(h, sympy.pi, True, [sympy.cos(h)])
    f = ha.ratfun(2 * sympy.cos(h) - 1)                 # zero at pi/3 only
    chart = SignChart(ha, f)
    at = chart.locate(sympy.pi / 3)
    assert at.kind == "root" and chart.root_zero(at.index)
    # tan(1/4) is transcendental: 1 is never a root, the balls are refined until they part
    assert chart.locate(sympy.Integer(1)).kind == "cell"
    assert chart.locate(sympy.Rational(21, 20)).kind == "cell"     # 1.05 > pi/3 = 1.0472
    assert chart.locate(sympy.Rational(21, 20)).index == 1
    assert chart.locate(sympy.Integer(0)).kind == "zero"


def test_positions_follow_open_and_closed_ends():
    ha = HalfAngle(h, sympy.pi / 2, True, [sympy.cos(h)])
    chart = SignChart(ha, ha.ratfun(sympy.cos(h)))
    root = chart.locate(sympy.pi / 2).position
    assert root in chart.positions(0, sympy.pi / 2, False, True)
    assert root not in chart.positions(0, sympy.pi / 2, False, False)
    assert chart.positions(0, sympy.pi / 2, True, False) == [-1, 0]
    assert chart.positions(sympy.pi / 2, sympy.pi / 2, True, True) == [root]


def test_an_endpoint_that_cannot_be_told_from_a_root_is_undecided():
    # tan(h/4) at h = 2 atan(sqrt 2) is a root of tan(h/2)^2 - 2, but not tan of a rational
    # multiple of pi: the engine cannot certify either answer
    upper = 2 * sympy.atan(sympy.sqrt(2))
    ha = HalfAngle(h, upper, True, [sympy.tan(h / 2)])
    chart = SignChart(ha, ha.ratfun(sympy.tan(h / 2) ** 2 - 2))
    with pytest.raises(Undecided):
        chart.locate(upper)


# ---------------------------------------------------------------- RatFun: canonical at construction
from verify.analysis.ratfun import RatFun  # noqa: E402


def test_ratfun_is_canonical_at_construction():
    assert RatFun(2, 4) == RatFun(1, 2) == RatFun.const(flint.fmpq(1, 2))
    t = flint.fmpq_poly([0, 1])
    f = RatFun(t * t - 1, 2 * t - 2)                   # (t - 1)(t + 1) / (2 (t - 1)) = (t + 1)/2
    assert f == RatFun(flint.fmpq_poly([1, 1]), 2)
    assert f.den == 1 and f.num == flint.fmpq_poly([flint.fmpq(1, 2), flint.fmpq(1, 2)])
    assert hash(f) == hash(RatFun([1, 1], [2])) and len({f, RatFun([2, 2], [4])}) == 1
    assert repr(RatFun(3, 6)) == repr(RatFun(1, 2)) == "RatFun(1/2, 1)"
    assert RatFun(0, t) == RatFun(0) and RatFun(0, t).den == 1


def test_ratfun_arithmetic_stays_canonical_and_refuses_zero_denominators():
    t = flint.fmpq_poly([0, 1])
    f = RatFun(1, t)
    assert (f * RatFun(t)) == RatFun(1) and (f - f).is_zero and (f + f) == RatFun(2, t)
    assert f.inverse() == RatFun(t) and f.power(-2) == RatFun(t * t)
    with pytest.raises(ZeroDivisionError):
        RatFun(1, 0)
    with pytest.raises(ZeroDivisionError):
        RatFun(0).inverse()
    with pytest.raises(AttributeError):
        f.num = t


def test_positive_real_roots_are_remembered_and_right():
    """t^2 - 2 (one positive root sqrt 2) and t^2 + 1 (none), each isolated once per precision."""
    from verify.analysis import signchart
    signchart._ROOTS.clear()
    (r,) = signchart._positive_real_roots((-2, 0, 1), 128)
    assert r.overlaps(flint.arb(2).sqrt()) and not r.overlaps(flint.arb("1.4142"))
    assert signchart._positive_real_roots((-2, 0, 1), 128) is signchart._positive_real_roots((-2, 0, 1), 128)
    assert signchart._positive_real_roots((1, 0, 1), 128) == ()
    assert len(signchart._ROOTS) == 2
