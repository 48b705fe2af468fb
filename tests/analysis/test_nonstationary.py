"""Level-k analysis of the Siddiqi-Younis weights against independent facts."""
from pathlib import Path

import mpmath
import pytest
import sympy

from verify.analysis.nonstationary import H, LevelScheme
from verify.core.loader import load_paper
from verify.core.scheme import bspline_piece, trig_bspline_value

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def sy():
    scheme = load_paper(ROOT / "schemes" / "siddiqi-younis.toml").schemes["sy"]
    return LevelScheme(scheme), scheme.parameters["alpha"].domain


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
    # cos(6h) < 0 for h in (pi/12, pi/4): the first failing cell starts at pi/12
    assert any("0.2617993878" in r for r in d.region)


def test_difference_order_is_two(sy):
    ls, dom = sy
    v, lead, bad = ls.difference_order(dom)
    assert (v, bad) == (2, None) and lead > 0


def test_matrix_kind_handles_complex_eigenvalues():
    from verify.claims.kinds.nonstationary import MatrixKind
    rotation = sympy.Matrix([[0, -1], [1, 0]])          # eigenvalues +-i, spectral radius 1
    def check(rho):
        return MatrixKind().check(None, {"matrices": [rotation], "spectral_radius": rho,
                                         "norm": None}).verdict.value
    assert check(sympy.Integer(2)) == "refuted"
    assert check(sympy.Integer(1)) != "refuted"       # |+-i| = 1, not a real eigenvalue
