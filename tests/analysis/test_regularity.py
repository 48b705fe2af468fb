"""The regularity decision against facts derived outside it: B-splines, convolution with boxes,
the 4-point scheme's classical C^1 range, and hand-computed difference-scheme norms."""
import flint
import pytest
import sympy
from helpers import bspline

from verify.analysis.regularity import Regularity
from verify.analysis.reproduction import generation_degree
from verify.analysis.stationary import Budget, StationaryAnalysis
from verify.core.laurent import Laurent


def four_point(w) -> Laurent:
    """[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w], the 4-point scheme (Dyn-Levin-Gregory 1987)."""
    w = flint.fmpq(w)
    return Laurent.from_dict({-3: -w, -1: flint.fmpq(1, 2) + w, 0: 1, 1: flint.fmpq(1, 2) + w, 3: -w})


BOX3 = Laurent.from_coeffs([1, 0, 0, 1])          # chi_[0,3] = chi_[0,3](2x) + chi_[0,3](2x - 3)


def reg(a, m=2, **budget) -> Regularity:
    return StationaryAnalysis(a, m, Budget(**budget) if budget else None).regularity


@pytest.mark.parametrize("m", [2, 3, 4, 5])
@pytest.mark.parametrize("degree", [1, 2, 3])
def test_bsplines_are_exactly_c_degree_minus_one(m, degree):
    # a B-spline of degree d is a piecewise polynomial with simple knots: C^(d-1), not C^d,
    # Hoelder exponent d; its shifts are linearly independent (de Boor)
    r = reg(bspline(m, degree), m)
    assert r.stability.linearly_independent
    assert r.decide(degree - 1).holds is True
    assert r.decide(degree).holds is False
    assert r.exact_class == degree - 1
    assert r.exponent.exact_form == degree


def test_four_point_is_c1_and_not_c2_at_w_one_sixteenth():
    # Dubuc-Deslauriers: Hoelder exponent exactly 2 (Daubechies-Lagarias 1992), so C^1, not C^2
    r = reg(four_point(flint.fmpq(1, 16)))
    assert r.maximal(1).holds is True
    assert r.decide(2).holds is False
    assert r.exponent.exact_form == 2


def test_box_convolutions_raise_the_class_through_the_stable_generator():
    # reproducer (a): phi = phi_4pt(1/32) * chi_[0,3] * chi_[0,3] / 9; the 4-point limit at w = 1/32
    # is C^1 (its C^1 range is 0 < w < (sqrt(5) - 1)/8), each box convolution adds one derivative,
    # so phi is C^3 although a(z) has the cycle factor (1 - z + z^2)^2 (unstable shifts)
    a = four_point(flint.fmpq(1, 32)) * BOX3 * BOX3 / 4
    r = reg(a)
    assert not r.stability.stable
    assert r.decide(3).holds is True
    assert r.maximal(2).holds is False
    # exponent of phi = exponent of the 4-point limit + 2 > 3, far from Rioul's 2.3 of a itself
    assert r.exponent.lower > 3 and r.exponent.rioul.upper < 3
    assert r.generator.b * r.generator.c.substitute_power(2) == a * r.generator.c


def test_hat_times_box_is_c1_and_not_c2():
    # (1+z)^2 (1+z^3)/4: phi = hat * chi_[0,3] / 3, a C^1 piecewise quadratic with a kink in the
    # first derivative: exactly C^1, Hoelder exponent 2 (cycle n = 3: Phi_6 | a)
    a = Laurent.from_coeffs([1, 2, 1]) * BOX3 / 4
    r = reg(a)
    assert [c.order for c in r.stability.cycles] == [3]
    assert r.exact_class == 1
    assert r.exponent.exact_form == 2


def test_symmetric_zero_at_minus_one():
    # (1+z)^3 (1+z^2)/8 = b(z) (1+z^2)/(1+z) with b the cubic B-spline mask: phi = (psi + psi(.-1))/2,
    # a cubic spline, exactly C^2
    a = Laurent.from_coeffs([1, 3, 3, 1]) * Laurent.from_coeffs([1, 0, 1]) / 8
    r = reg(a)
    assert not r.stability.stable
    assert r.generator.b == bspline(2, 3)
    assert r.exact_class == 2


def limit_values(a: Laurent, levels: int) -> dict:
    """Exact values of the basic limit function of a binary mask at the points j/2^levels: the
    values at the integers are the eigenvector of (a_{2i-j}) for eigenvalue 1 with sum 1, then
    phi(x/2) = sum_j a_{x - 2j} phi(j) level by level (the refinement equation, nothing else)."""
    coeffs = {i: sympy.Rational(int(c.p), int(c.q)) for i, c in a.terms().items()}
    lo, hi = a.low, a.high
    inner = list(range(lo + 1, hi))
    M = sympy.Matrix(len(inner), len(inner), lambda r, c: coeffs.get(2 * inner[r] - inner[c], 0))
    (v,) = (M - sympy.eye(len(inner))).nullspace()
    v = v / sum(v)
    values = {sympy.Integer(x): v[n] for n, x in enumerate(inner)}
    for level in range(1, levels + 1):
        step = sympy.Rational(1, 2 ** level)
        new = {}
        for n in range(lo * 2 ** level, hi * 2 ** level + 1):
            x = n * step
            new[x] = sum(c * values.get(2 * x - i, 0) for i, c in coeffs.items())
        values = new
    return values


def test_approximation_order_from_the_limit_with_dependent_shifts():
    # reproducer (b): the limit of a reproduces cubics (not quartics), although one step of S_a
    # keeps only quadratics (generation 2: three factors (1+z), the shifts are dependent through
    # the factor 1 + z^2).  Checked on exact values of phi at the points j/4.
    a = Laurent.from_coeffs([-7, 1, 31, 39, 39, 31, 1, -7], -1) / 64
    phi = limit_values(a, 2)

    def moment(p, x):
        return sum(p(j) * phi.get(x - j, 0) for j in range(-10, 12))
    c = -moment(lambda j: j, sympy.Integer(0))          # sum_j j phi(x - j) = x - c
    points = [sympy.Rational(n, 4) for n in range(0, 8)]
    for d in range(4):
        assert all(moment(lambda j: j ** d, x) == (x - c) ** d for x in points)
    assert any(moment(lambda j: j ** 4, x) != (x - c) ** 4 for x in points)
    assert generation_degree(a, 2) == 2
    ap = reg(a).approximation
    assert ap.order == 4
    assert ap.step_reproduction == 2


@pytest.mark.parametrize("m, degree", [(2, 1), (2, 3), (3, 2), (4, 1), (6, 2)])
def test_approximation_order_of_bsplines_is_two(m, degree):
    # B-spline schemes reproduce linear functions only: approximation order 2
    assert reg(bspline(m, degree), m).approximation.order == 2


def test_divergent_scheme_has_no_class():
    # a_DD4(z^3) is interpolatory but does not converge (data off 3Z stay 0)
    dd4 = four_point(flint.fmpq(1, 16))
    r = reg(dd4.substitute_power(3) * Laurent.monomial(0))
    assert r.convergence.holds is False
    assert r.decide(0).holds is False and r.approximation.order is None


def test_a_small_budget_is_undecided_not_a_guess():
    r = reg(four_point(flint.fmpq(1, 16)), max_steps=1, max_word_length=1)
    d = r.decide(1)
    assert d.holds in (None, True)
    if d.holds is None:
        assert d.hint is not None and d.missing is None


def test_beyond_max_class_the_exponent_decides_and_otherwise_names_the_budget(monkeypatch):
    # the quintic B-spline: exponent 5 exactly, C^4 and not C^5
    r = reg(bspline(2, 5), max_class=2)
    assert r.decide(3).holds is True and r.decide(5).holds is False
    # an exponent enclosure that straddles the class leaves it open, naming --max-class
    from verify.analysis.regularity import Exponent
    wide = Exponent(flint.arb(flint.fmpq(5, 2)), flint.arb(flint.fmpq(7, 2)), None, None, None, ())
    r = reg(bspline(2, 5), max_class=2)
    monkeypatch.setattr(type(r), "exponent", property(lambda self: wide))
    d = r.decide(3)
    assert d.holds is None and "--max-class" in d.hint


# --- what a notebook user sees ------------------------------------------------------------
def test_decision_reprs_show_the_answer_and_the_exact_values():
    cubic = reg(bspline(2, 3))
    assert repr(cubic.decide(2)) == "ClassDecision(C^2 holds, exact)"
    assert repr(cubic.maximal(3)) == "ClassDecision(C^3 fails, exact)"       # not C^3 already
    assert repr(cubic.exponent) == "Exponent(alpha = 3 exactly)"
    assert repr(cubic.approximation) == "Approximation(order=2, converges, step reproduction degree 1)"
    # a budget too small for C^1: undecided, with what to raise
    small = reg(four_point(flint.fmpq(1, 16)), max_steps=1, max_word_length=1)
    decision = small.decide(1)
    assert decision.holds is None and repr(decision).startswith("ClassDecision(C^1 undecided, none, hint: ")
    # a width-only enclosure prints as an outward-rounded interval
    e = reg(four_point(flint.fmpq(1, 20))).exponent
    text = repr(e)
    assert text.startswith("Exponent(alpha ") and "0x" not in text
    assert ("exactly" in text) == (e.exact_form is not None)


def test_unstable_exponent_says_it_is_the_generators():
    e = reg(Laurent.from_coeffs([1, 2, 1]) * BOX3 / 4).exponent
    assert repr(e) == "Exponent(alpha = 2 exactly, of the stable generator)"
