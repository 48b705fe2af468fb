"""Level-k analysis of the Siddiqi-Younis weights against independent facts."""
from pathlib import Path

import mpmath
import pytest
import sympy
from helpers import level_scheme_toml, paper_toml

from verify.analysis.nonstationary import H, LevelAnalysis
from verify.core.loader import load_paper
from verify.core.scheme import bspline_piece, trig_bspline_value

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def sy():
    scheme = load_paper(ROOT / "schemes" / "siddiqi-younis.toml").schemes["sy"]
    return LevelAnalysis(scheme), scheme.parameters["alpha"].domain


def recurrence(r, x, mesh):
    """Definition (2.2) evaluated directly in mpmath (an independent implementation)."""
    if r == 1:
        return mpmath.mpf(1) if 0 <= x < mesh else mpmath.mpf(0)
    return (mpmath.sin(x) * recurrence(r - 1, x, mesh)
            + mpmath.sin(r * mesh - x) * recurrence(r - 1, x - mesh, mesh)) / mpmath.sin((r - 1) * mesh)


@pytest.mark.parametrize("u", [sympy.Rational(1, 6), sympy.Rational(3, 2), sympy.Rational(19, 6)])
def test_trig_bspline_matches_the_recurrence_numerically(u):
    value = trig_bspline_value(4, u, H).subs(H, sympy.Rational(1, 3))
    assert abs(float(value) - float(recurrence(4, float(u) / 3, mpmath.mpf(1) / 3))) < 1e-12


def test_weights_tend_to_cubic_bspline_values(sy):
    ls, dom = sy
    u_of = {"eta": sympy.Rational(1, 6), "omega": sympy.Rational(1, 2)}
    scheme = ls.scheme
    for name, expr in scheme.weights.items():
        i = int(name[-1])
        w = u_of[name[:-1]]
        # T_0^4(((3-i) + w) h; h) -> N_4((3-i) + w) = the cubic B-spline basis piece i at w
        expected = bspline_piece(3, i, w)
        assert sympy.Rational(str(ls.rate(ls.to_h(expr), dom).limit)) == expected


def test_rate_coefficient_agrees_with_sympy_series(sy):
    ls, dom = sy
    expr = ls.to_h(ls.scheme.weights["eta0"])
    r = ls.rate(expr, dom)
    series = sympy.series(expr, H, 0, 4).removeO()
    assert r.order == 2
    assert sympy.Rational(str(r.coefficient)) == series.coeff(H, 2)


def test_submask_sums_differ_so_no_smoothing_factor(sy):
    ls, dom = sy
    same, sums = ls.divisible_by_smoothing_factor(dom)
    assert not same
    at = {H: sympy.pi / 6}
    assert abs(float(sums[0].subs(at)) - float(sums[1].subs(at))) > 1e-3


def test_decide_refutes_sum_one_and_verifies_lower_bound(sy):
    ls, dom = sy
    w = ls.scheme.weights
    assert ls.decide(w["eta0"] + w["eta1"] + w["eta2"] + w["eta3"], "=", sympy.Integer(1), dom).status == "fails"
    assert ls.decide(sympy.Rational(125, 1296), "<=", w["eta0"], dom).status == "holds"


def test_upper_bound_fails_where_the_cosine_is_negative(sy):
    ls, dom = sy
    w = ls.scheme.weights
    a, k = ls.alpha, ls.k
    rhs = sympy.Rational(125, 1296) / sympy.cos(6 * a / 3 ** k) ** 3
    d = ls.decide(w["eta0"], "<=", rhs, dom)
    assert d.status == "fails"
    # cos(6h) = 0 at h = pi/12 (the bound is undefined there) and < 0 on (pi/12, pi/4); the
    # ends are recognised exactly as rational multiples of pi
    assert d.witness == ("pi/12", 0) and "undefined" in d.counterexample
    assert "k = 0: alpha in (pi/12, pi/4): lhs - rhs > 0" in d.region


def test_difference_order_is_two(sy):
    ls, dom = sy
    v, lead, bad = ls.difference_order(dom)
    assert (v, bad) == (2, None) and lead > 0


def test_matrix_kind_handles_complex_eigenvalues():
    from verify.claims.kinds.matrix import MatrixKind, MatrixStated
    rotation = sympy.Matrix([[0, -1], [1, 0]])          # eigenvalues +-i, spectral radius 1
    def check(rho):
        return MatrixKind().check(None, MatrixStated((rotation,), rho, None)).verdict.value
    assert check(sympy.Integer(2)) == "refuted"
    assert check(sympy.Integer(1)) != "refuted"       # |+-i| = 1, not a real eigenvalue


# ---------------------------------------------------------------- the exact set of h = alpha/m^k
from verify.analysis.hset import HSet  # noqa: E402
from verify.core.scheme import Domain  # noqa: E402

PI = sympy.pi

LEVEL_SCHEMES = (
    paper_toml("levels", "level-dependent test schemes")
    # binary, 4-point-like; w has a pole where 1 - 2 cos(alpha/2^k) = 0, i.e. alpha/2^k = pi/3
    + level_scheme_toml("b4", 2, [(0, [0], [1]), (1, [-1, 0, 1, 2], ["-w", "v", "v", "-w"])],
                        {"w": "1/16 + sin(alpha/2^k)^2/(1 - 2*cos(alpha/2^k))",
                         "v": "9/16 + sin(alpha/2^k)^2/(1 - 2*cos(alpha/2^k))"})
    # ternary exponential B-spline of order 2 (reproduces cos, sin); no pole for alpha < 2 pi
    + level_scheme_toml("e3", 3, [(0, [0], ["3*(4*c^2 - 1)/(1 + 2*c)^2"]),
                                  (1, [0, 1], ["6*c/(1 + 2*c)^2", "3/(1 + 2*c)^2"]),
                                  (2, [0, 1], ["3/(1 + 2*c)^2", "6*c/(1 + 2*c)^2"])],
                        {"c": "cos(alpha/3^(k+1))"}))


@pytest.fixture(scope="module")
def level_schemes(tmp_path_factory):
    path = tmp_path_factory.mktemp("levels") / "levels.toml"
    path.write_text(LEVEL_SCHEMES)
    paper = load_paper(path)
    return {key: LevelAnalysis(s) for key, s in paper.schemes.items()}


def interval(text_lo, text_hi, lo_closed=False, hi_closed=False):
    return Domain(sympy.sympify(text_lo), sympy.sympify(text_hi), lo_closed, hi_closed)


def point(value):
    v = sympy.sympify(value)
    return Domain(v, v, True, True)


def test_hset_gaps_and_ends():
    # (3pi/5, 4pi/5) with m = 3: level 1 is (pi/5, 4pi/15) and 4pi/15 < 3pi/5: gaps
    assert HSet(3, interval("3*pi/5", "4*pi/5")).gaps
    assert not HSet(3, interval("0", "pi/2", hi_closed=True)).gaps
    # a m = b: consecutive levels touch at a/m^k, which belongs to S iff one end is closed
    assert HSet(3, interval("pi/3", "pi")).gaps
    assert not HSet(3, interval("pi/3", "pi", lo_closed=True)).gaps
    assert HSet(2, point("pi/2")).gaps
    text = HSet(3, interval("0", "pi/2", hi_closed=True)).describe()
    assert "(0, pi/2]" in text
    text = HSet(3, interval("3*pi/5", "4*pi/5")).describe()
    assert "(3*pi/5, 4*pi/5), (pi/5, 4*pi/15), (pi/15, 4*pi/45)" in text


def test_closed_end_is_decided_exactly(level_schemes):
    ls = level_schemes["e3"]
    a, k = ls.alpha, ls.k
    h = a / 3 ** k
    dom = interval("0", "pi/2", hi_closed=True)
    # sin(pi/2) = 1 and cos(pi/2) = 0 exactly, at k = 0, alpha = pi/2
    for lhs, rel, rhs in ((sympy.sin(h), "<", 1), (sympy.cos(h), ">", 0)):
        d = ls.decide(lhs, rel, sympy.Integer(rhs), dom)
        assert d.status == "fails" and d.witness == ("pi/2", 0)
    # 1/cos is undefined there: a relation on an undefined value is not true
    d = ls.decide(1 / sympy.cos(h), ">=", sympy.Integer(1), dom)
    assert d.status == "fails" and d.witness == ("pi/2", 0) and "undefined" in d.counterexample
    # the same statements on the open interval hold
    dom_open = interval("0", "pi/2")
    assert ls.decide(sympy.sin(h), "<", sympy.Integer(1), dom_open).status == "holds"
    assert ls.decide(1 / sympy.cos(h), ">=", sympy.Integer(1), dom_open).status == "holds"
    # from level 1 on, h <= pi/6 < pi/2
    assert ls.decide(sympy.sin(h), "<", sympy.Integer(1), dom, kmin=1).status == "holds"


def test_gaps_hide_the_failing_points(level_schemes):
    ls = level_schemes["e3"]
    h = ls.alpha / 3 ** ls.k
    dom = interval("3*pi/5", "4*pi/5")
    # h runs over (3pi/5, 4pi/5) U (pi/5, 4pi/15) U ...: never pi/2, where cos vanishes
    for lhs, rel, rhs in ((sympy.cos(h), "!=", 0), (sympy.cos(h) ** 2, ">", 0),
                          (1 / sympy.cos(h) ** 2, ">=", 1)):
        d = ls.decide(lhs, rel, sympy.Integer(rhs), dom)
        assert d.status == "holds", d.evidence
        assert any("(0, 4*pi/15)" in e for e in d.evidence)
    # widen the domain to (2pi/5, 4pi/5): pi/2 occurs at k = 0
    d = ls.decide(sympy.cos(h), "!=", sympy.Integer(0), interval("2*pi/5", "4*pi/5"))
    assert d.status == "fails" and d.witness == ("pi/2", 0)


def test_touching_levels_leave_out_single_points(level_schemes):
    ls = level_schemes["e3"]
    h = ls.alpha / 3 ** ls.k
    stmt = (sympy.cos(h), "!=", sympy.Rational(1, 2))       # false only at h = pi/3
    # (pi/3, pi), m = 3: level 0 is (pi/3, pi), level 1 is (pi/9, pi/3): pi/3 never occurs
    assert ls.decide(*stmt, interval("pi/3", "pi")).status == "holds"
    d = ls.decide(*stmt, interval("pi/3", "pi", lo_closed=True))
    assert d.status == "fails" and d.witness == ("pi/3", 0)
    # closed at pi: h = pi/3 is reached at level 1 by alpha = pi
    d = ls.decide(*stmt, interval("pi/3", "pi", hi_closed=True))
    assert d.status == "fails" and d.witness == ("pi", 1)


def test_at_points_are_the_only_values(level_schemes):
    ls = level_schemes["b4"]
    h = ls.alpha / 2 ** ls.k
    d = ls.decide(sympy.sin(h), "<", sympy.Integer(1), point("pi/2"))
    assert d.status == "fails" and d.witness == ("pi/2", 0)
    # alpha = pi/3: h = pi/3, pi/6, ...; sin(h) < 1 at each of them
    assert ls.decide(sympy.sin(h), "<", sympy.Integer(1), point("pi/3")).status == "holds"
    # alpha = pi: h = pi, pi/2, pi/4, ...: cos(h) = 0 at k = 1 (the range reaches pi)
    d = ls.decide(sympy.cos(h), "!=", sympy.Integer(0), point("pi"))
    assert d.status == "fails" and d.witness == ("pi", 1)


def test_range_reaching_pi_is_decided(level_schemes):
    ls = level_schemes["b4"]
    h = ls.alpha / 2 ** ls.k
    # [pi/2, pi) U [pi/4, pi/2) U ... = (0, pi): cos > -1 there, cos(pi) = -1 is not reached
    assert ls.decide(sympy.cos(h), ">", sympy.Integer(-1),
                     interval("pi/2", "pi", lo_closed=True)).status == "holds"
    d = ls.decide(sympy.cos(h), ">", sympy.Integer(-1), interval("0", "pi", hi_closed=True))
    assert d.status == "fails" and d.witness == ("pi", 0)


def test_an_interior_failing_cell_names_its_level(level_schemes):
    ls = level_schemes["b4"]
    h = ls.alpha / 2 ** ls.k
    # cos(h) > -1/2 on (0, 2pi/3]: fails only at the closed end
    d = ls.decide(sympy.cos(h), ">", sympy.Rational(-1, 2), interval("0", "2*pi/3", hi_closed=True))
    assert d.status == "fails" and d.witness == ("2*pi/3", 0)
    # cos(h) > 0 on (pi, 3pi/2) with m = 2: level 0 (pi, 3pi/2) fails entirely; so does level 1
    # on (pi/2, 3pi/4); level 2 (pi/4, 3pi/8) and beyond hold
    d = ls.decide(sympy.cos(h), ">", sympy.Integer(0), interval("pi", "3*pi/2"))
    assert d.status == "fails" and d.witness[1] == 0
    assert any(r.startswith("k = 1: alpha in (pi, 3*pi/2)") for r in d.region)
    assert not any(r.startswith("k = 2") for r in d.region)


def test_undecidable_endpoint_is_never_holds(level_schemes):
    ls = level_schemes["b4"]
    h = ls.alpha / 2 ** ls.k
    upper = 2 * sympy.atan(sympy.sqrt(2))       # tan(h/2)^2 = 2 exactly at k = 0 and this end
    d = ls.decide(sympy.tan(h / 2) ** 2, "<", sympy.Integer(2), Domain(sympy.Integer(0), upper, False, True))
    assert d.status == "undecided"


def test_weight_poles_on_the_set_of_h(level_schemes):
    ls = level_schemes["b4"]
    # 1 - 2 cos(h) = 0 at h = pi/3: alpha = pi/3 at level 0
    d = ls.masks_defined(interval("0", "pi/2"))
    assert d.status == "fails" and d.witness == ("pi/3", 0)
    assert ls.masks_defined(interval("0", "pi/4")).status == "holds"
    # (2pi/5, 3pi/5): levels (2pi/5, 3pi/5), (pi/5, 3pi/10), ... leave out pi/3
    assert ls.masks_defined(interval("2*pi/5", "3*pi/5")).status == "holds"
    # (pi/2, 3pi/4): level 1 is (pi/4, 3pi/8), which holds pi/3 = (2pi/3)/2
    d = ls.masks_defined(interval("pi/2", "3*pi/4"))
    assert d.status == "fails" and d.witness == ("2*pi/3", 1)
    assert level_schemes["e3"].masks_defined(interval("0", "pi")).status == "holds"


def test_siddiqi_younis_weights_exist_on_the_paper_range(sy):
    ls, dom = sy
    assert ls.masks_defined(dom).status == "holds"
    # the recurrence divides by sin(3h): at alpha = pi/3 (a closed end) the weights do not exist
    d = ls.masks_defined(Domain(sympy.Integer(0), PI / 3, False, True))
    assert d.status == "fails" and d.witness == ("pi/3", 0)


# ---------------------------------------------------------------- review regressions
def test_boxes_stay_inside_a_narrow_irrational_domain(level_schemes):
    # cos(alpha) < 0 on (pi/2, pi/2 + 10^-20): true (cos falls through 0 at pi/2), and the
    # boxes built from float(pi/2) used to lie left of pi/2 and certify a false failure
    ls = level_schemes["b4"]
    a = ls.alpha
    narrow = Domain(PI / 2, PI / 2 + sympy.Rational(1, 10 ** 20), False, False)
    d = ls.decide(sympy.cos(a), "<", sympy.Integer(0), narrow)
    assert d.status == "undecided", d.evidence          # mixed: never verified for every k
    # the opposite statement fails, at a point that lies inside the domain (checked in mpmath)
    d = ls.decide(sympy.cos(a), ">", sympy.Integer(0), narrow)
    assert d.status == "fails" and d.method == "certified-interval"
    alpha, k = d.witness
    with mpmath.workdps(60):
        x = mpmath.mpf(sympy.Rational(alpha).p) / sympy.Rational(alpha).q
        assert mpmath.pi / 2 < x < mpmath.pi / 2 + mpmath.mpf(10) ** -20
        assert mpmath.cos(x) < 0


def test_boxes_check_a_closed_end_exactly(level_schemes):
    ls = level_schemes["b4"]
    a = ls.alpha
    # alpha < 1 on (0, 1] (alpha = 2^k h: a mixed statement) fails only at the closed end 1
    d = ls.decide(a, "<", sympy.Integer(1), Domain(sympy.Integer(0), sympy.Integer(1), False, True))
    assert d.status == "fails" and d.witness == ("1", 0)
    assert ls.decide(a, "<", sympy.Integer(1), Domain(sympy.Integer(0), sympy.Integer(1), False, False)
                     ).status == "undecided"


def test_shifted_angles_are_expanded_and_identities_are_three_valued(level_schemes):
    ls = level_schemes["b4"]
    h = ls.alpha / 2 ** ls.k
    dom = interval("0", "pi/2")
    # sqrt(2) sin(h + pi/4) = sin h + cos h (addition theorem, sin(pi/4) = cos(pi/4) = 1/sqrt 2)
    e = sympy.sqrt(2) * sympy.sin(h + PI / 4) - sympy.sin(h) - sympy.cos(h)
    assert ls.to_h(e) == 0
    assert ls.identity(e, dom).status == "holds"
    # sqrt(1 - sin^2 h) = cos h on (0, pi/2) (cos > 0 there): true, but not reducible to a
    # rational function of t: undecided, never "not identical"
    e = sympy.sqrt(1 - sympy.sin(h) ** 2) - sympy.cos(h)
    assert ls.identity(e, dom).status == "undecided"
    # a real difference: sin h - sin h cos h = sin h (1 - cos h) > 0 on (0, pi/2): refuted at a point
    d = ls.identity(sympy.sin(h) - sympy.sin(h) * sympy.cos(h), dom)
    assert d.status == "fails" and d.witness[1] >= 0


def test_rate_of_a_pole_at_zero(level_schemes):
    ls = level_schemes["b4"]
    dom = interval("0", "pi/2")
    # cot h = 1/h - h/3 + ...: order -1, coefficient 1; 1/sin(h)^2 = 1/h^2 + ...
    r = ls.rate(sympy.cot(H), dom)
    assert r.diverges and (r.order, r.coefficient) == (-1, 1)
    r = ls.rate(1 / sympy.sin(H) ** 2, dom)
    assert r.diverges and (r.order, r.coefficient) == (-2, 1)
    # sin(2h)/sin(h) = 2 cos h = 2 - h^2 + ...: a removable singularity, no pole
    r = ls.rate(sympy.sin(2 * H) / sympy.sin(H), dom)
    assert (r.limit, r.order, r.coefficient) == (2, 2, -1)


def test_difference_masks_of_the_four_point_like_scheme(level_schemes):
    # a^k(z) = 1 + v (z + 1/z) - w (z^3 + 1/z^3), v - w = 1/2, w = 1/16 + s(h), s != 0.
    # a(-1) = 1 - 2(v - w) = 0 and a'(-1) = 0: (1 + z)^2 | a^k; a''(-1) = 16 w - 1 != 0
    ls = level_schemes["b4"]
    dom = interval("0", "pi/4")
    two = ls.difference_masks(dom, 2)
    assert two.divides and two.failed_at is None
    # the limit: 4 (1 + z)^2 (-1 + 4z - z^2)/(16 z^3) = (-1 + 2z + 6z^2 + 2z^3 - z^4)/(4 z^3)
    expected = {-3: sympy.Rational(-1, 4), -2: sympy.Rational(1, 2), -1: sympy.Rational(3, 2),
                0: sympy.Rational(1, 2), 1: sympy.Rational(-1, 4)}
    assert {i: sympy.Rational(str(two.limit[i])) for i in range(-3, 2)} == expected
    assert two.order == 2                      # w - 1/16 = sin^2/(1 - 2 cos) = -h^2 + O(h^4)
    three = ls.difference_masks(dom, 3)
    assert not three.divides and three.failed_at == 3


# ---------------------------------------------------------------- second review: exact output
from verify.analysis.exacttext import domain_text, exact_text  # noqa: E402

REVIEW_SCHEMES = (
    paper_toml("review", "second review")
    # the 4-point rules with W = 1/16 + sin(h)^2 and a fifth weight sin(2h) - 2 sin(h) cos(h),
    # which is 0 for every h (double angle): p_(2i+1) gets it from p_(i+3), i.e. a_(-5)
    + level_scheme_toml("f", 2, [(0, [0], [1]),
                                 (1, [-1, 0, 1, 2, 3], ["-w", "1/2 + w", "1/2 + w", "-w",
                                                        "sin(2*alpha/2^k) - 2*sin(alpha/2^k)*cos(alpha/2^k)"])],
                        {"w": "1/16 + sin(alpha/2^k)^2"}, "(0, pi/2)"))


@pytest.fixture(scope="module")
def review(tmp_path_factory):
    path = tmp_path_factory.mktemp("review") / "review.toml"
    path.write_text(REVIEW_SCHEMES)
    return LevelAnalysis(load_paper(path).schemes["f"])


def test_exact_text_puts_the_rational_last_and_writes_powers_of_ten():
    assert exact_text(PI / 2 - sympy.Rational(1, 10 ** 20)) == "pi/2 - 1/10^20"
    assert exact_text(sympy.Rational(-3, 7)) == "-3/7"
    assert exact_text(PI / 4 + sympy.Rational(1, 2 * 10 ** 30)) == "pi/4 + 1/(2*10^30)"
    assert domain_text(interval("pi/2 - 1/10^20", "pi/2")) == "(pi/2 - 1/10^20, pi/2)"


def test_level_intervals_are_parenthesised():
    # (pi/2 - 10^-20) * 2 > pi/2: the level sets are disjoint, each end divided by 2^k
    text = HSet(2, interval("pi/2 - 1/10^20", "pi/2")).describe()
    assert "((pi/2 - 1/10^20)/2^k, (pi/2)/2^k)" in text
    assert "(pi/2 - 1/10^20, pi/2), (pi/4 - 1/(2*10^20), pi/4)" in text
    assert "-1/100000000000000000000 + pi/2" not in text


def test_support_skips_a_weight_that_vanishes_identically(review):
    # sin(2h) = 2 sin(h) cos(h): a_(-5) = 0 for every h; the ends are a_(-3) = a_3 = -w != 0
    sup = review.support(interval("0", "pi/2"))
    assert (sup.lower, sup.upper, sup.zero, sup.certified) == (-3, 3, (-5,), True)


def test_difference_order_on_the_single_point_zero(review):
    # at alpha = 0 every level has h = 0: a^k = a^0 = the 4-point mask, so ||S_{a^k} - S_a|| = 0;
    # on (0, pi/2) the difference is sin(h)^2 ~ h^2 (order 2)
    assert review.difference_order(point("0"))[0] is None
    assert review.difference_order(interval("0", "pi/2"))[0] == 2


def test_counterexample_in_a_narrow_cell_is_an_exact_point_of_the_domain(review):
    # cos(h) > 0 on (pi/2 - 10^-20, pi/2) (k = 0) and below (k >= 1): "cos < 0" fails there
    a, k = review.alpha, review.k
    dom = interval("pi/2 - 1/10^20", "pi/2")
    d = review.decide(sympy.cos(a / 2 ** k), "<", sympy.Integer(0), dom)
    assert d.status == "fails" and d.witness[1] == 0
    x = sympy.Rational(d.witness[0])                  # an exact decimal: the point itself
    assert PI / 2 - sympy.Rational(1, 10 ** 20) < x < PI / 2
    assert sympy.cos(x).evalf(40) > 0
    assert "exact" in d.counterexample and d.approx is None


def test_a_root_that_is_not_a_pi_multiple_is_given_in_closed_form(review):
    # cos(h) = 1/3 at h = arccos(1/3) = 2 atan(1/sqrt(2)) in (1, 2): cos(2 atan x) =
    # (1 - x^2)/(1 + x^2) = 1/3 for x^2 = 1/2
    a, k = review.alpha, review.k
    d = review.decide(sympy.cos(a / 2 ** k), "!=", sympy.Rational(1, 3), interval("1", "2"))
    x = 2 * sympy.atan(1 / sympy.sqrt(2))
    assert sympy.simplify(sympy.cos(x) - sympy.Rational(1, 3)) == 0      # the hand computation
    assert d.status == "fails" and d.witness == (str(x), 0)
    assert d.approx.startswith("1.230959417")
    assert "lhs - rhs = 0 exactly" in d.counterexample


# ---------------------------------------------------------------- the facade: cached decisions, evidence
def test_level_analysis_caches_its_decisions(level_schemes):
    la = level_schemes["e3"]
    dom = interval("0", "pi")
    assert la.masks_defined(dom) is la.masks_defined(dom)
    assert la.support(dom) is la.support(dom) and la.limit_mask(dom) is la.limit_mask(dom)
    assert la.smoothing_factor(dom) is la.smoothing_factor(dom)
    assert repr(la) == "LevelAnalysis('e3', m=3, 5 weights in h = alpha/3^k)"
    assert la.contains_zero(interval("0", "pi", lo_closed=True)) and not la.contains_zero(dom)
    assert la.has_positive(dom) and not la.has_positive(point("0"))


def test_smoothness_argument_names_the_failing_hypothesis(level_schemes):
    # e3: the sub-mask sums differ (3(2c - 1)/(2c + 1) != 3/(1 + 2c)), so sigma does not divide
    # a^k: C^1 fails at (i); C^0 is certified (the limit is the ternary linear B-spline)
    from verify.analysis.stationary import Budget
    la, dom, budget = level_schemes["e3"], interval("0", "pi"), Budget()
    c1 = la.smoothness(dom, 1, budget)
    assert not c1.certified and c1.failed[0].startswith("(i) sigma(z)^1 does not divide")
    assert c1.derived["factor_every_level"] is False
    c0 = la.smoothness(dom, 0, budget)
    assert c0.certified and not c0.stationary and c0.order == 2
    assert list(c0.derived) == ["limit_class", "difference_order", "factor_every_level", "limit_own_class"]


def test_regularity_estimate_approaches_the_limit_exponent(level_schemes):
    # the ternary linear B-spline has Hoelder exponent 1: the level estimates tend to it
    estimates = level_schemes["e3"].regularity_estimate(PI / 6, 7)
    assert len(estimates) == 6 and abs(estimates[-1] - 1.0) < 0.02
    balls = level_schemes["e3"].level_mask(PI / 6, 0)
    assert set(balls) == set(level_schemes["e3"].mask_h) and all(b.rad() < 1e-40 for b in balls.values())
