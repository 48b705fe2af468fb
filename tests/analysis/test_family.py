"""FamilyAnalysis: the one place that decides range, counterexample, maximality and optimality
questions about a one-parameter family (the DD four-point family a(z; w) throughout)."""
from fractions import Fraction

import flint
import pytest
import sympy

from verify.analysis.family import FamilyAnalysis, Profile, RangeCertificate, rational_ends
from verify.analysis.stationary import Budget
from verify.core.laurent import Laurent
from verify.core.loader import scheme_from_text
from verify.core.scheme import Domain

FOUR_POINT = "[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]"


def q(a, b=1):
    return flint.fmpq(a, b)


def domain(lo, hi, lo_closed=False, hi_closed=False):
    return Domain(sympy.sympify(lo), sympy.sympify(hi), lo_closed, hi_closed)


def four_point(lo="0", hi="1/8", lo_closed=False, hi_closed=False, budget=None):
    scheme = scheme_from_text(2, FOUR_POINT, -3, parameter="w")
    return FamilyAnalysis(scheme, 2, "w", domain(lo, hi, lo_closed, hi_closed), budget)


def test_the_c1_range_of_the_four_point_scheme_is_certified():
    res = four_point().smoothness_range(1)
    assert isinstance(res, RangeCertificate) and res.complete
    assert res.certified == ("(0, 1/8)",) and res.uncertified == () and not res.hull
    assert "RangeCertificate(C^1, w in (0, 1/8): certified (0, 1/8))" == repr(res)
    assert four_point().smoothness_range(1) is not res           # one facade, one cache


def test_beyond_the_c1_range_a_member_is_certified_not_c1():
    fam = four_point(hi="1/4")
    res = fam.smoothness_range(1)
    assert not res.complete and res.reasons == ["no L <= 8 certifies this piece"]
    found = fam.counterexample(1)
    assert found.decision.holds is False
    assert Fraction(19273, 100000) < Fraction(str(found.value)) < Fraction(1, 4)   # Hechler et al. 2009
    assert fam.smoothness_range(1) is res                      # cached per class


def test_probes_are_special_values_closed_ends_pieces_and_quartiles():
    fam = four_point(hi="1/4", lo_closed=True)
    probes = fam.probes(1)
    assert probes[0] == q(1, 16)                # one more smoothing factor: the cubic Lagrange rule
    assert q(0) in probes and q(1, 4) not in probes      # the closed end only
    assert {q(1, 16), q(1, 8), q(3, 16)} <= set(probes)
    assert len(probes) == len(set(probes))


def test_the_budget_is_the_callers():
    res = four_point(budget=Budget(max_steps=1)).smoothness_range(1)
    assert all(L == 1 for _, _, L in res.pieces)
    assert not res.complete


def test_widest_certified_range_around_a_claim():
    wider = four_point(hi="1/16").widest_certified(1)
    assert wider is not None and wider.lower == 0 and wider.upper > q(1, 16)
    assert str(wider).startswith("(0, ")


def test_maximality_c1_and_not_c2_for_every_member():
    fam = four_point()
    mx = fam.maximality(1)
    assert mx.smoother is None and mx.holds is True
    assert mx.generic_factors == 2 and mx.special == (q(1, 16),) and mx.stability.stable


def test_maximality_c0_is_false_where_a_member_is_c1():
    mx = four_point().maximality(0)
    assert mx.smoother is not None and mx.smoother.decision.holds is True and mx.holds is None


def test_a_family_given_as_laurent_over_q_t():
    scheme = scheme_from_text(2, FOUR_POINT, -3, parameter="w")
    fam = FamilyAnalysis(Laurent.from_scheme(scheme, "w"), 2, "w", domain("0", "1/8"))
    assert fam.member_mask(sympy.Rational(1, 16)) == scheme.laurent({"w": sympy.Rational(1, 16)})
    assert fam.smoothness_range(1).complete and fam.parameter_domain is None


def test_the_optimum_of_the_four_point_family_is_certified():
    fam = four_point()
    profile = fam.profile([sympy.Rational(1, 16)])
    assert isinstance(profile, Profile) and len(profile.points) == 17
    at_p = profile.at(sympy.Rational(1, 16))
    assert at_p.stable and profile.above(at_p.exponent.upper) == ()
    assert profile.rows()[0][0] == "1/136" and len(profile.rows()[0]) == 3
    result = fam.optimality(sympy.Rational(1, 16), at_p.exponent)
    assert result.complete and result.smoother is None and result.stability.stable
    assert "covered" in repr(result)


def test_a_value_that_is_not_optimal_gets_a_smoother_member():
    fam = four_point()
    at_p = fam.profile([sympy.Rational(1, 20)]).at(sympy.Rational(1, 20))
    result = fam.optimality(sympy.Rational(1, 20), at_p.exponent)
    assert not result.complete and result.smoother[0] == q(1, 16)


def test_rational_ends_round_outward_or_inward():
    lo, hi = rational_ends(domain("0", "pi/3"), outward=True)
    assert lo == 0 and hi > q(1047197, 1000000)
    _, inner = rational_ends(domain("0", "pi/3"), outward=False)
    assert inner < q(1047198, 1000000) and inner < hi
    assert rational_ends(domain("-oo", "1"), outward=True) == (None, q(1))


def test_an_unbounded_range_is_refused():
    with pytest.raises(ValueError, match="not bounded"):
        four_point(hi="oo").smoothness_range(0)


def test_a_family_that_is_not_polynomial_over_q_in_the_parameter():
    import dataclasses
    scheme = scheme_from_text(2, "[w, 1, w]", parameter="w")
    w = scheme.parameters["w"].symbol
    scheme = dataclasses.replace(scheme, mask={-1: w, 0: sympy.sqrt(2) * w, 1: w})
    fam = FamilyAnalysis(scheme, 2, "w", domain("0", "1"))
    with pytest.raises(ValueError, match="not a polynomial"):
        fam.family


def test_irrational_ends_sample_at_rational_points_and_refuse_the_covering():
    """(0, pi/20): the profile samples rational members inside; the optimality covering, like
    the optimal-parameter kind, needs rational ends and says so."""
    four = scheme_from_text(2, "[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]", -3, parameter="w")
    fam = FamilyAnalysis(four, 2, "w", Domain(sympy.Integer(0), sympy.pi / 20, False, False))
    samples = fam.sample_points()
    assert samples and all(s.is_Rational and 0 < s < sympy.pi / 20 for s in samples)
    assert len(fam.profile().points) == len(samples)
    with pytest.raises(ValueError, match="rational ends"):
        fam.optimality(sympy.Rational(1, 20))


def test_optimality_takes_rioul_exponent_at_p_by_default_and_refuses_the_facades_exponent():
    four = scheme_from_text(2, "[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]", -3, parameter="w")
    fam = FamilyAnalysis(four, 2, "w", Domain(sympy.Integer(0), sympy.Rational(1, 8), False, False))
    p = sympy.Rational(1, 16)
    assert fam.optimality(p).complete          # w = 1/16 is the smoothest 4-point scheme (alpha = 2)
    with pytest.raises(TypeError, match="HolderExponent"):
        fam.optimality(p, fam.member(p).regularity.exponent)
