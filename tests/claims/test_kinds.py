"""Verdicts of each claim kind on schemes whose properties are textbook facts."""
import pytest
import sympy
from helpers import audit_toml, claim_toml, paper_toml, scheme_toml

# the 4-point family p_2i+1 = -w p_(i-1) + (1/2 + w)(p_i + p_(i+1)) - w p_(i+2), p_2i = p_i
FAM_RULES = [(0, [0], [1]), (1, [-1, 0, 1, 2], ["-w", "1/2 + w", "1/2 + w", "-w"])]

HEADER = (paper_toml()
          + scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3)
          + scheme_toml("chaikin", symbol="(1 + z)^3/(4*z^2)")
          + scheme_toml("fam", parameters={"w": "(0, 1/8)"}, rules=FAM_RULES))


def verdict(tmp_path, claim: str):
    (result,) = audit_toml(tmp_path, HEADER + claim)
    return result


def claim(kind, stated, scheme="dd4", extra=""):
    return claim_toml(kind, stated, scheme, extra)


@pytest.mark.parametrize("kind, stated, scheme, expected", [
    ("mask", '{ lowest = -3, coefficients = "[-1, 0, 9, 16, 9, 0, -1]/16" }', "dd4", "verified"),
    ("mask", '{ coefficients = "[-1, 0, 9, 16, 9, 0, -1]/16" }', "dd4", "verified"),
    ("mask", '{ lowest = -3, coefficients = "[-1, 0, 9, 15, 9, 0, -1]/16" }', "dd4", "refuted"),
    ("mask", '{ lowest = -2, coefficients = "[-1, 0, 9, 16, 9, 0, -1]/16" }', "dd4", "discrepancy"),
    ("mask", '{ difference = 1, coefficients = "[1, 2, 1]/2" }', "chaikin", "verified"),
    ("rules", '{ rules = [{ residue = 1, offsets = [-1, 0, 1, 2], weights = ["-1/16", "9/16", "9/16", "-1/16"] }] }', "dd4", "verified"),
    ("rules", '{ rules = [{ residue = 1, offsets = [-1, 0, 1], weights = ["-1/16", "9/16", "9/16"] }] }', "dd4", "refuted"),
    ("submask-sums", "{ value = 1 }", "dd4", "verified"),
    ("submask-sums", '{ values = [1, "1/2"] }', "dd4", "refuted"),
    ("symbol-values", "{ at_one = 2, at_roots = 0 }", "dd4", "verified"),
    ("symbol-values", "{ at_one = 1 }", "dd4", "refuted"),
    ("smoothing-factors", "{ exactly = 4 }", "dd4", "verified"),
    ("smoothing-factors", "{ at_least = 5 }", "dd4", "refuted"),
    ("type", '{ type = "interpolating" }', "dd4", "verified"),
    ("type", '{ type = "interpolating" }', "chaikin", "refuted"),
    ("norm", '{ difference = 1, value = "1/2", relation = "< 1" }', "chaikin", "verified"),
    ("norm", '{ difference = 1, value = "3/4", relation = "< 1" }', "chaikin", "discrepancy"),
    ("norm", '{ difference = 1, value = "1/2", relation = "> 1" }', "chaikin", "refuted"),
    ("norm", '{ difference = 1, value = { approx = "0.5" } }', "chaikin", "verified"),
    ("contractivity", "{ difference = 2, contractive = true }", "dd4", "verified"),
    ("contractivity", "{ difference = 3, contractive = false }", "dd4", "verified"),
    ("contractivity", "{ difference = 3, contractive = true }", "dd4", "refuted"),
    ("convergence", "{}", "dd4", "verified"),
    ("smoothness", "{ class = 1 }", "dd4", "verified"),
    # the 4-point scheme is C^1 and not C^2 (Hoelder exponent exactly 2: Daubechies-Lagarias 1992);
    # its shifts are stable (interpolatory and convergent), so the failed test of (1/2) S_3 decides
    ("smoothness", "{ class = 2 }", "dd4", "refuted"),
    ("smoothness", "{ class = 0, maximal = true }", "dd4", "discrepancy"),
    ("not-smooth", "{ class = 2 }", "dd4", "verified"),
    ("not-smooth", "{ class = 1 }", "dd4", "refuted"),
    ("reproduction", "{ degree = 3 }", "dd4", "verified"),
    ("reproduction", '{ degree = 2, relation = "exactly" }', "dd4", "refuted"),
    ("reproduction", '{ degree = 1, relation = "exactly" }', "chaikin", "verified"),
    ("generation", '{ degree = 2, relation = "exactly" }', "chaikin", "verified"),
    ("approximation-order", "{ order = 4 }", "dd4", "verified"),
    ("approximation-order", "{ order = 3 }", "chaikin", "refuted"),
    ("support", '{ lower = -3, upper = 3 }', "dd4", "verified"),
    ("support", '{ lower = "-3/2", upper = "3/2" }', "chaikin", "verified"),
    ("support", '{ lower = -2, upper = 1 }', "chaikin", "refuted"),
    ("support", '{ lower = -2, upper = 1, parametrisation = "standard" }', "chaikin", "verified"),
    ("support-size", "{ size = 6 }", "dd4", "verified"),
    ("support-size", '{ size = { approx = "6.0" } }', "dd4", "verified"),
    ("support-size", '{ size = { approx = "6.1" } }', "dd4", "refuted"),
    ("mask-support", "{ lower = -3, upper = 3 }", "dd4", "verified"),
    ("level-support", '{ lower = "-3*(2^k - 1)", upper = "3*(2^k - 1)" }', "dd4", "verified"),
    ("level-support", '{ lower = "-3*2^k", upper = "3*2^k" }', "dd4", "refuted"),
    ("parametrisation", '{ offset = "(1 - 2^-k)/2" }', "chaikin", "verified"),
    ("parametrisation", '{ offset = "0" }', "chaikin", "refuted"),
    ("parameter-shift", '{ shift = "1/2" }', "chaikin", "verified"),
    ("parameter-shift", '{ shift = "0" }', "dd4", "verified"),
    ("mask", '{ difference = 1, steps = 1, factor = "1/2", lowest = -1, coefficients = "[1, 2, 1]/4" }', "chaikin", "verified"),
    ("mask", '{ difference = 1, steps = 1, factor = "1/4", lowest = -1, coefficients = "[1, 2, 1]/4" }', "chaikin", "discrepancy"),
    ("mask", '{ difference = 1, steps = 2, lowest = -3, coefficients = "[1, 2, 3, 4, 3, 2, 1]/16" }', "chaikin", "verified"),
    ("mask", '{ difference = 1, steps = 2, lowest = -3, coefficients = "[1, 2, 3, 5, 3, 2, 1]/16" }', "chaikin", "refuted"),
    ("holder-exponent", "{ value = 2 }", "chaikin", "verified"),
    ("holder-exponent", '{ value = { approx = "2.0" } }', "dd4", "verified"),
    ("holder-exponent", '{ value = { approx = "1.9" } }', "dd4", "refuted"),
    ("holder-norm-formula", "{ difference = 3, offset = 2 }", "chaikin", "verified"),
    ("holder-norm-formula", "{ difference = 2, offset = 1 }", "chaikin", "inconclusive"),
])
def test_verdicts(tmp_path, kind, stated, scheme, expected):
    assert verdict(tmp_path, claim(kind, stated, scheme)).verdict.value == expected


def test_refuted_mask_gives_the_correct_value(tmp_path):
    r = verdict(tmp_path, claim("mask", '{ lowest = -3, coefficients = "[-1, 0, 9, 15, 9, 0, -1]/16" }'))
    assert "1" in r.correction and "position 3: stated 15/16, derived 1" in " ".join(r.evidence)


def test_parametric_family_at_a_point(tmp_path):
    # w = 1/16 is the Dubuc-Deslauriers scheme
    r = verdict(tmp_path, claim("reproduction", '{ degree = 3 }', "fam", 'at = { w = "1/16" }'))
    assert r.verdict.value == "verified"
    r = verdict(tmp_path, claim("reproduction", '{ degree = 2 }', "fam", 'at = { w = "1/32" }'))
    assert r.verdict.value == "refuted"


def test_range_claims(tmp_path):
    # the 4-point family -w, 1/2 + w, 1/2 + w, -w: C^1 on (0, 1/8) (Dyn, Gregory, Levin 1987)
    r = verdict(tmp_path, claim("smoothness", "{ class = 1 }", "fam", 'domain = { w = "(0, 1/8)" }'))
    assert r.verdict.value == "verified" and r.method.value == "exact"
    # C^2 fails: the family has only 4 smoothing factors at w = 1/16 and fewer elsewhere
    r = verdict(tmp_path, claim("smoothness", "{ class = 2 }", "fam", 'domain = { w = "(0, 1/8)" }'))
    assert r.verdict.value != "verified"


def test_comparison(tmp_path):
    stated = '{ support = "smaller", peers = [{ scheme = "dd4" }] }'
    assert verdict(tmp_path, claim("comparison", stated, "chaikin")).verdict.value == "verified"
    assert verdict(tmp_path, claim("comparison", stated.replace("smaller", "larger"), "chaikin")).verdict.value == "refuted"


def test_lagrange_kinds(tmp_path):
    basis = '{ nodes = [0, 1], polynomials = { "0" = "1 - x", "1" = "x" } }'
    assert verdict(tmp_path, claim("lagrange-basis", basis)).verdict.value == "verified"
    wrong = '{ nodes = [0, 1], polynomials = { "0" = "1 + x" } }'
    assert verdict(tmp_path, claim("lagrange-basis", wrong)).verdict.value == "refuted"
    assert verdict(tmp_path, claim("lagrange-reproduction", "{ nodes = [0, 1, 2], degree = 2 }")).verdict.value == "verified"
    assert verdict(tmp_path, claim("lagrange-reproduction", "{ nodes = [0, 1, 2], degree = 3 }")).verdict.value == "refuted"


def test_bspline_basis(tmp_path):
    cubic = '{ degree = 3, polynomials = { "0" = "(1-w)^3/6", "1" = "(3*w^3 - 6*w^2 + 4)/6" } }'
    assert verdict(tmp_path, claim("bspline-basis", cubic)).verdict.value == "verified"
    wrong = '{ degree = 3, polynomials = { "1" = "(3*w^3 - 6*w^2 + 5)/6" } }'
    assert verdict(tmp_path, claim("bspline-basis", wrong)).verdict.value == "refuted"


def test_uncheckable_keeps_its_reason(tmp_path):
    r = verdict(tmp_path, claim("uncheckable", '{ reason = "a figure" }'))
    assert r.verdict.value == "uncheckable" and r.evidence == ("a figure",)


def test_verified_needs_a_rigorous_method():
    from verify.claims.verdict import Method, Result, Verdict
    with pytest.raises(ValueError):
        Result(Verdict.VERIFIED, Method.NUMERICAL)


DIVERGENT = (scheme_toml("grow", symbol="3*(1 + z)^4/(16*z^2)")
             + scheme_toml("big", symbol="(1 + z)^40/(2^39*z^20)"))


def verdict_extra(tmp_path, schemes, claim_text):
    (result,) = audit_toml(tmp_path, HEADER + schemes + claim_text)
    return result


@pytest.mark.parametrize("kind, stated, expected", [
    ("convergence", "{}", "refuted"),                       # sums 3/2: constants blow up
    ("smoothness", "{ class = 2 }", "refuted"),
    ("not-smooth", "{ class = 2 }", "verified"),
    ("holder-exponent", '{ value = "3 - log(3)/log(2)" }', "refuted"),
])
def test_schemes_without_sum_rules_have_no_smoothness(tmp_path, kind, stated, expected):
    assert verdict_extra(tmp_path, DIVERGENT, claim(kind, stated, "grow")).verdict.value == expected


def test_factor_counts_are_not_capped(tmp_path):
    # the degree-39 B-spline: 40 factors, generation degree 39
    assert verdict_extra(tmp_path, DIVERGENT, claim("smoothing-factors", "{ exactly = 40 }", "big")).verdict.value == "verified"
    assert verdict_extra(tmp_path, DIVERGENT, claim("generation", '{ degree = 39, relation = "exactly" }', "big")).verdict.value == "verified"
    # beyond the difference-test budget (C^16) the exact exponent 39 of the B-spline decides C^30
    assert verdict_extra(tmp_path, DIVERGENT, claim("smoothness", "{ class = 30 }", "big")).verdict.value == "verified"


def test_contractivity_of_a_difference_scheme_that_does_not_exist(tmp_path):
    assert verdict(tmp_path, claim("contractivity", "{ difference = 5, contractive = false }")).verdict.value == "refuted"


def test_wrong_attached_support_formula_is_refuted(tmp_path):
    r = verdict(tmp_path, claim("attached-support", '{ expression = "1000*k + 7*S" }', "chaikin"))
    assert r.verdict.value == "refuted"


def test_holder_value_above_the_exponent_of_stable_shifts_is_refuted(tmp_path):
    # the 4-point scheme's shifts are stable, so Rioul's value 2 is its exponent: 2.5 is false
    assert verdict(tmp_path, claim("holder-exponent", '{ value = { approx = "2.5" } }')).verdict.value == "refuted"


def optimal(value, domain='{ w = "(0, 1/8)" }', compare=""):
    extra = f"domain = {domain}" if domain else ""
    return claim("optimal-parameter", f'{{ parameter = "w", value = "{value}"{compare} }}', "fam", extra)


def test_optimal_parameter_of_the_four_point_family(tmp_path):
    """w = 1/16 is the smoothest 4-point scheme (Hoelder exponent 2, Daubechies-Lagarias)."""
    r = verdict(tmp_path, optimal("1/16"))
    assert r.verdict.value == "verified" and r.method.value == "exact"
    assert r.derived["covering"]["not_covered"] == []
    assert r.derived["covering"]["special_points"][0][0] == "1/16"
    ts = [row[0] for row in r.derived["profile"]]
    assert "1/16" in ts and len(ts) >= 16
    assert all(float(lo) <= 2 + 1e-9 for _, lo, _ in r.derived["profile"])


def test_wrong_optimal_parameter_is_refuted_with_a_smoother_value(tmp_path):
    r = verdict(tmp_path, optimal("1/20", compare=', compare_with = ["1/16"]'))
    assert r.verdict.value == "refuted" and "w = 1/16" in r.correction
    r = verdict(tmp_path, optimal("3/64"))      # the samples alone need not hit 1/16
    assert r.verdict.value == "refuted"


def test_optimal_parameter_without_a_range_is_inconclusive(tmp_path):
    r = verdict(tmp_path, optimal("1/16", domain=None))
    assert r.verdict.value == "inconclusive"
    assert any("domain" in e for e in r.evidence)


def test_optimal_parameter_outside_its_range_is_a_claim_error(tmp_path):
    from verify.core.errors import InputError
    with pytest.raises(InputError, match="not in the claimed range"):
        verdict(tmp_path, optimal("1/4"))


def test_false_range_claim_is_refuted_at_a_certified_counterexample(tmp_path):
    """The 4-point scheme is C^1 exactly for 0 < w < 0.19273 (Hechler, Moessner, Reif 2009)."""
    wide = scheme_toml("fam4", parameters={"w": None}, rules=FAM_RULES)      # fam without its domain
    r = verdict_extra(tmp_path, wide, claim("smoothness", "{ class = 1 }", "fam4", 'domain = { w = "(0, 1/4)" }'))
    assert r.verdict.value == "refuted" and r.method.value == "certified-interval"
    w = sympy.Rational(r.derived["counterexample"].split("=")[1])
    assert sympy.Rational(19273, 100000) < w < sympy.Rational(1, 4)
    for piece in r.derived["certified"]:
        assert sympy.Rational(piece.strip("[]").split(",")[1]) < sympy.Rational(19273, 100000)


def test_optimal_parameter_comparisons_outside_the_claimed_range_do_not_refute(tmp_path):
    r = verdict(tmp_path, optimal("1/20", domain='{ w = "(0, 1/20]" }', compare=', compare_with = ["1/16"]'))
    assert r.verdict.value != "refuted" and "w=1/16" in r.derived


def test_optimal_parameter_widening_stays_inside_the_parameter_domain(tmp_path):
    # distance to 1/16 doubled: 1/64 -> 1/32 fits in (0, 1/8); 1/16 would reach its open ends
    r = verdict(tmp_path, optimal("1/16", domain='{ w = "(3/64, 5/64)" }'))
    assert r.verdict.value == "verified"
    assert r.derived["certified_range"] == ["1/32", "3/32"]
    assert "certified_range" not in verdict(tmp_path, optimal("1/16", domain='{ w = "(1/32, 3/32)" }')).derived
