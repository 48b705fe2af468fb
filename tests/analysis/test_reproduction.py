import pytest
import sympy
from helpers import bspline, reproduces_one_step

from verify.analysis.reproduction import generation_degree, reproduction_degree
from verify.analysis.support import tau
from verify.core.laurent import Laurent


def weissman(theta):
    t = sympy.Rational(theta)
    w = {0: 1, 1: sympy.Rational(9, 16) + 2 * t, -1: sympy.Rational(9, 16) + 2 * t,
         3: -(sympy.Rational(1, 16) + 3 * t), -3: -(sympy.Rational(1, 16) + 3 * t), 5: t, -5: t}
    return Laurent.from_dict(w)


@pytest.mark.parametrize("m, degree", [(2, 2), (2, 3), (3, 3), (3, 4)])
def test_bsplines_generate_their_degree_and_reproduce_linear(m, degree):
    a = bspline(m, degree)
    assert generation_degree(a, m) == degree
    assert reproduction_degree(a, m) == 1


def test_dd4_reproduces_cubics(dd4):
    assert reproduction_degree(dd4, 2) == 3


def test_dd6_reproduces_quintics_only_at_three_over_256():
    assert reproduction_degree(weissman("3/256"), 2) == 5
    assert reproduction_degree(weissman("1/100"), 2) == 3


@pytest.mark.parametrize("name", ["dd4", "chaikin", "ko_mask"])
def test_conti_hormann_agrees_with_one_step_simulation(name, request):
    a = request.getfixturevalue(name)
    m = 3 if name == "ko_mask" else 2
    d = reproduction_degree(a, m)
    assert reproduces_one_step(a, m, d, tau(a, m))
    assert not reproduces_one_step(a, m, d + 1, tau(a, m))


def test_ko_reproduces_cubics_not_quartics(ko_mask):
    assert reproduction_degree(ko_mask, 3) == 3


def test_reprs(dd4):
    from verify.analysis.reproduction import limit_reproduction, reproduction_report
    assert repr(reproduction_report(dd4, 2)) == "ReproductionReport(tau=0, generation=3, reproduction=3)"
    assert repr(limit_reproduction(dd4, 2)) == (
        "LimitReproduction(generation=3, reproduction=3, strang_fix_order=4)")
