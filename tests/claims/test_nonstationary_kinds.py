"""Verdicts of the level-* kinds on binary and ternary level-dependent schemes whose facts are
checked by hand in the comments (exact trigonometric values, the set of h = alpha/m^k)."""
import pytest
import sympy
from helpers import audit_toml, claim_toml, claims_toml, input_error, level_scheme_toml, paper_toml

# binary, 4-point-like: w = 1/16 + s, v = 9/16 + s, s = sin(h)^2/(1 - 2 cos h), h = alpha/2^k.
# s -> 0 like -h^2, so the limit mask is the 4-point scheme [-1, 0, 9, 16, 9, 0, -1]/16.
# 1 - 2 cos h = 0 at h = pi/3: the weights have a pole at alpha = pi/3, k = 0.
B4_WEIGHTS = {"w": "1/16 + sin(alpha/2^k)^2/(1 - 2*cos(alpha/2^k))",
              "v": "9/16 + sin(alpha/2^k)^2/(1 - 2*cos(alpha/2^k))"}
B4_RULES = [(0, [0], ["1"]), (1, [-1, 0, 1, 2], ["-w", "v", "v", "-w"])]
# ternary exponential B-spline of order 2 with c = cos(alpha/3^(k+1)): a^k(z) =
# 3 (1 + 2c z + (4c^2 - 1) z^2 + 2c z^3 + z^4)/((1 + 2c)^2 z^2); its limit (c = 1) is the
# ternary linear B-spline (1 + z + z^2)^2/(3 z^2), C^0 with Hoelder exponent 1.  1 + 2c > 0
# for alpha < 2 pi: no pole on (0, pi).  With c = cos(alpha/3^k) (e3p): 1 + 2c = 0 at
# alpha = 2 pi/3, k = 0.
# the 4-point rules with a free weight w: p_2i = p_i, p_2i+1 = -w p_(i-1) + (1/2 + w)(p_i + p_(i+1)) - w p_(i+2)
FOUR_POINT_RULES = [(0, [0], ["1"]), (1, [-1, 0, 1, 2], ["-w", "1/2 + w", "1/2 + w", "-w"])]
E3_RULES = [(0, [0], ["3*(4*c^2 - 1)/(1 + 2*c)^2"]), (1, [0, 1], ["6*c/(1 + 2*c)^2", "3/(1 + 2*c)^2"]),
            (2, [0, 1], ["3/(1 + 2*c)^2", "6*c/(1 + 2*c)^2"])]


def e3(domain="(0, pi)", key="e3", c="cos(alpha/3^(k+1))"):
    return level_scheme_toml(key, 3, E3_RULES, {"c": c}, domain)


HEADER = (paper_toml() + level_scheme_toml("b4", 2, B4_RULES, B4_WEIGHTS, "(0, pi]") + e3()
          + e3(key="e3p", c="cos(alpha/3^k)"))


def claim(kind, stated, scheme, extra=""):
    return claim_toml(kind, stated, scheme, extra)


def result(tmp_path, text):
    (r,) = audit_toml(tmp_path, HEADER + text)
    return r


def relation(tmp_path, lhs, rel, rhs, scheme, extra):
    return result(tmp_path, claim("level-relation", f'{{ lhs = "{lhs}", relation = "{rel}", rhs = "{rhs}" }}',
                                  scheme, extra))


# ---------------------------------------------------------------- level-relation over the h-set
@pytest.mark.parametrize("lhs, rel, rhs, domain, expected, witness", [
    # (0, pi/2] is closed: h = pi/2 occurs at k = 0, alpha = pi/2; sin(pi/2) = 1, cos(pi/2) = 0
    ("sin(alpha/3^k)", "<", "1", "(0, pi/2]", "refuted", ("pi/2", 0)),
    ("cos(alpha/3^k)", ">", "0", "(0, pi/2]", "refuted", ("pi/2", 0)),
    ("1/cos(alpha/3^k)", ">=", "1", "(0, pi/2]", "refuted", ("pi/2", 0)),      # undefined
    # open at pi/2: every h lies in (0, pi/2)
    ("sin(alpha/3^k)", "<", "1", "(0, pi/2)", "verified", None),
    # h in (3pi/5, 4pi/5) at k = 0, h <= 4pi/15 for k >= 1: h never equals pi/2
    ("cos(alpha/3^k)", "!=", "0", "(3*pi/5, 4*pi/5)", "verified", None),
    ("cos(alpha/3^k)^2", ">", "0", "(3*pi/5, 4*pi/5)", "verified", None),
    ("1/cos(alpha/3^k)^2", ">=", "1", "(3*pi/5, 4*pi/5)", "verified", None),
])
def test_ternary_relations(tmp_path, lhs, rel, rhs, domain, expected, witness):
    r = relation(tmp_path, lhs, rel, rhs, "e3", f'domain = {{ alpha = "{domain}" }}')
    assert r.verdict.value == expected, r.evidence
    if witness:
        assert r.derived["counterexample"] == {"alpha": witness[0], "k": witness[1]}
        assert f"k = {witness[1]}, alpha = {witness[0]} " in " ".join(r.evidence)


def test_at_is_the_one_parameter_value(tmp_path):
    # alpha = pi/2: h = pi/2 at k = 0, and sin(pi/2) = 1
    r = relation(tmp_path, "sin(alpha/2^k)", "<", "1", "b4", 'at = { alpha = "pi/2" }')
    assert r.verdict.value == "refuted"
    assert r.derived["counterexample"] == {"alpha": "pi/2", "k": 0}
    # alpha = pi/4: h = pi/4, pi/8, ...: sin(h) < 1 at every point
    r = relation(tmp_path, "sin(alpha/2^k)", "<", "1", "b4", 'at = { alpha = "pi/4" }')
    assert r.verdict.value == "verified"
    assert any("for alpha = pi/4 and k >= 0" in e for e in r.evidence)
    assert any("the points h = (pi/4)/2^k" in e for e in r.evidence)


def test_binary_closed_end(tmp_path):
    # cos(2 pi/3) = -1/2 exactly: h = 2 pi/3 at k = 0
    r = relation(tmp_path, "cos(alpha/2^k)", ">", "-1/2", "b4", 'domain = { alpha = "(0, 2*pi/3]" }')
    assert r.verdict.value == "refuted"
    assert r.derived["counterexample"] == {"alpha": "2*pi/3", "k": 0}
    assert any("(0, 2*pi/3]" in e for e in r.evidence)


@pytest.mark.parametrize("domain, expected, witness", [
    ("[pi/2, pi)", "verified", None),           # [pi/2, pi) U [pi/4, pi/2) U ... = (0, pi)
    ("(0, pi]", "refuted", ("pi", 0)),          # cos(pi) = -1
])
def test_range_reaching_pi_is_decided(tmp_path, domain, expected, witness):
    r = relation(tmp_path, "cos(alpha/2^k)", ">", "-1", "b4", f'domain = {{ alpha = "{domain}" }}')
    assert r.verdict.value == expected, r.evidence
    if witness:
        assert r.derived["counterexample"] == {"alpha": witness[0], "k": witness[1]}


def test_relation_on_a_weight_with_a_pole(tmp_path):
    # w is undefined at alpha = pi/3, k = 0: "w < 1" is not true there
    r = relation(tmp_path, "w", "<", "1", "b4", 'domain = { alpha = "(0, pi/2)" }')
    assert r.verdict.value == "refuted"
    assert r.derived["counterexample"] == {"alpha": "pi/3", "k": 0}


# ---------------------------------------------------------------- kinds that need the masks
def test_smoothness_needs_every_mask(tmp_path):
    r = result(tmp_path, claim("level-smoothness", "{ class = 0 }", "b4", 'domain = { alpha = "(0, pi/2)" }'))
    assert r.verdict.value == "refuted"
    assert r.derived["mask_undefined_at"] == {"alpha": "pi/3", "k": 0}
    # on (0, pi/4) every weight is finite (1 - 2 cos h < 0 for h < pi/3): Dyn-Levin applies
    r = result(tmp_path, claim("level-smoothness", "{ class = 0 }", "b4", 'domain = { alpha = "(0, pi/4)" }'))
    assert r.verdict.value == "verified"
    assert any("2^(-2 k)" in e for e in r.evidence)
    # (2pi/5, 3pi/5): the levels (2pi/5, 3pi/5), (pi/5, 3pi/10), ... leave out pi/3
    r = result(tmp_path, claim("level-smoothness", "{ class = 0 }", "b4", 'domain = { alpha = "(2*pi/5, 3*pi/5)" }'))
    assert r.verdict.value == "verified"


def test_ternary_smoothness_and_poles(tmp_path):
    r = result(tmp_path, claim("level-smoothness", "{ class = 0 }", "e3"))
    assert r.verdict.value == "verified"
    assert any("3^(-2 k)" in e for e in r.evidence)
    r = result(tmp_path, claim("level-smoothness", "{ class = 0 }", "e3p"))
    assert r.verdict.value == "refuted"
    assert r.derived["mask_undefined_at"] == {"alpha": "2*pi/3", "k": 0}
    # every kind that speaks about the masks refuses a scheme that is undefined somewhere
    for kind, stated in (("level-factor", "{ divides = false }"), ("level-symmetry", "{ center = 0 }"),
                         ("nonstationary-support", "{ lower = -1, upper = 1 }"),
                         ("level-series", "{ weight = 0, converges = true, norm = true }")):
        assert result(tmp_path, claim(kind, stated, "e3p")).verdict.value == "refuted", kind


@pytest.mark.parametrize("scheme, m, limit, n", [("b4", 2, 2.0, 2), ("e3", 3, 1.0, 1)])
def test_numerical_regularity_estimate_uses_the_arity(tmp_path, scheme, m, limit, n):
    # the limit masks: the 4-point scheme (Hoelder exponent 2, not C^2) and the ternary linear
    # B-spline (exponent 1, not C^1); the level-k estimates approach them
    r = result(tmp_path, claim("level-smoothness", f'{{ class = {n}, evidence_at = "pi/6", evidence_levels = 8 }}',
                               scheme, 'domain = { alpha = "(0, pi/4)" }'))
    assert r.verdict.value == "gap"
    assert abs(float(r.derived["numerical_holder_estimates"][-1]) - limit) < 0.02
    assert any(f"log_{m}(" in e for e in r.evidence)


@pytest.mark.parametrize("kind, stated, scheme, expected", [
    # w -> 1/16 with w - 1/16 = sin(h)^2/(1 - 2cos h) = -h^2 + O(h^4)
    ("level-limit", '{ of = "w", limit = "1/16", order = 2 }', "b4", "verified"),
    ("level-limit", '{ of = "w", limit = "1/16", order = 3 }', "b4", "refuted"),
    # ||S_{a^k} - S_a|| = Theta(2^(-2k)): sum 2^k ... converges, sum 2^(2k) ... does not
    ("level-series", "{ weight = 1, converges = true, norm = true }", "b4", "verified"),
    ("level-series", "{ weight = 2, converges = true, norm = true }", "b4", "refuted"),
    # sub-mask sums 1 and -w + 2v - w = 1: 1 + z divides a^k(z); not so for e3 (3(2c-1)/(2c+1) != 3/(1+2c))
    ("level-factor", "{ divides = true }", "b4", "verified"),
    ("level-factor", "{ divides = false }", "e3", "verified"),
    ("level-symmetry", "{ center = 0 }", "b4", "verified"),
    ("level-symmetry", "{ center = 0 }", "e3", "verified"),
    # a_i^k > 0 for |i| <= 2 (c > 1/2): support [-2/2, 2/2]
    ("nonstationary-support", "{ lower = -1, upper = 1 }", "e3", "verified"),
    ("level-symbol", '{ quotient = "3*(z^-2 + 2*c*z^-1 + 4*c^2 - 1 + 2*c*z + z^2)/(1 + 2*c)^2" }', "e3", "verified"),
    # a^k(z) = (1 + z) (-w z^-3 + w z^-2 + z^-1/2 + 1/2 + w z - w z^2), since v - w = 1/2
    ("level-symbol", '{ factor = "(1 + z)/2", quotient = "2*(-w*z^-3 + w*z^-2 + (v - w)*z^-1 + (1 - v + w) + w*z - w*z^2)" }', "b4", "verified"),
    ("level-symbol", '{ factor = "(1 + z)/2", quotient = "2*(-w*z^-3 + w*z^-2 + (v - w)*z^-1 + (1 - v + w) + (v - w)*z + w*z^2 - w*z^3)" }', "b4", "refuted"),
])
def test_level_kinds_on_binary_and_ternary(tmp_path, kind, stated, scheme, expected):
    extra = 'domain = { alpha = "(0, pi/4)" }' if scheme == "b4" else ""
    r = result(tmp_path, claim(kind, stated, scheme, extra))
    assert r.verdict.value == expected, r.evidence


def test_limit_with_rate_needs_a_finite_expression(tmp_path):
    # |w - 1/16| <= K 2^(-2k) cannot hold at alpha = pi/3, k = 0, where w is undefined
    r = result(tmp_path, claim("level-limit", '{ of = "w", limit = "1/16", order = 2 }', "b4",
                               'domain = { alpha = "(0, pi/2)" }'))
    assert r.verdict.value == "refuted"
    assert r.derived["undefined_at"] == {"alpha": "pi/3", "k": 0}


def test_quotient_must_be_a_laurent_polynomial(tmp_path):
    err = input_error(tmp_path, HEADER + claim("level-symbol", '{ quotient = "1/(1 + z)" }', "b4",
                                                'domain = { alpha = "(0, pi/4)" }'))
    assert err.where.field == "stated.quotient"
    assert "Laurent polynomial" in err.message



# ---------------------------------------------------------------- review regressions
# A binary 4-point-like scheme with a free weight W (given per test): rules
# p_2i = p_i, p_2i+1 = -W p_(i-1) + (1/2 + W)(p_i + p_(i+1)) - W p_(i+2); symbol
# a(z) = 1 + (1/2 + W)(z + 1/z) - W (z^3 + 1/z^3), which has the factor (1 + z)^2 for every W
# (a(-1) = 0 = a'(-1)), and (1 + z)^4 exactly when W = 1/16 (a''(-1) = 16 W - 1).
def four_point(w, domain, claims):
    return rules_scheme(domain, {"w": w}, FOUR_POINT_RULES) + claims


def claims(*items):
    """[[claims]] tables c0, c1, ... about the scheme s, each given as (kind, stated, extra)."""
    return claims_toml(*((kind, stated, "s", extra) for kind, stated, extra in items))


def results(tmp_path, text):
    return audit_toml(tmp_path, text)


def test_mixed_statement_in_a_narrow_irrational_domain_is_not_refuted(tmp_path):
    # cos(alpha) < 0 holds on (pi/2, pi/2 + 10^-20); boxes from float(pi/2) lay outside it
    (r,) = results(tmp_path, four_point("1/16", "(0, 2)", claims(
        ("level-relation", '{ lhs = "cos(alpha)", relation = "<", rhs = "0" }',
         'domain = { alpha = "(pi/2, pi/2 + 1/10^20)" }'))))
    assert r.verdict.value == "inconclusive", r.evidence


def test_undecided_identity_is_not_a_refutation(tmp_path):
    # w = sin h + cos h = sqrt(2) sin(h + pi/4) exactly; = sin h + sqrt(1 - sin^2 h) where
    # cos h > 0, i.e. on all of (0, pi/2), but that one is not a rational function of t
    half = [(0, [0], ["w"]), (1, [0, 1], ["1/2", "1/2"])]
    a, b = results(tmp_path, rules_scheme("(0, pi/2)", {"w": "sin(alpha/2^k) + cos(alpha/2^k)"}, half) + claims(
        ("level-symbol", '{ quotient = "z^-1/2 + sqrt(2)*sin(alpha/2^k + pi/4) + z/2" }', ""),
        ("level-symbol", '{ quotient = "z^-1/2 + sin(alpha/2^k) + sqrt(1 - sin(alpha/2^k)^2) + z/2" }', "")))
    assert a.verdict.value == "verified", a.evidence
    assert b.verdict.value == "inconclusive", b.evidence
    assert any("could not be decided" in e for e in b.evidence)


def test_alpha_zero_is_in_a_closed_domain(tmp_path):
    # W = 1/16 + 1 - cos h on [0, pi/2): at alpha = 0, h = 0 at every level and W = 1/16, so
    # a^k is the 4-point mask there and every term of both series below is 0
    rs = results(tmp_path, four_point("1/16 + 1 - cos(alpha/2^k)", "[0, pi/2)", claims(
        # 1 - cos h = h^2/2 + ...: 4^k (1 - cos h) -> alpha^2/2 != 0 for alpha > 0, but 0 at alpha = 0
        ("level-series", '{ weight = 2, converges = false, of = "1 - cos(alpha/2^k)" }', ""),
        ("level-series", "{ weight = 2, converges = false, norm = true }", ""),
        ("level-series", "{ weight = 1, converges = true, norm = true }", ""),
        # sin(2h)/sin(h) = 2 cos h: the value 2 at h = 0 (continuous extension), 2 cos h <= 2
        ("level-limit", '{ of = "sin(2*alpha/2^k)/sin(alpha/2^k)", limit = "2" }', ""),
        ("level-relation", '{ lhs = "sin(2*alpha/2^k)/sin(alpha/2^k)", relation = "<=", rhs = "2" }', ""),
        # cot has a pole at h = 0: every term is undefined at alpha = 0
        ("level-limit", '{ of = "cot(alpha/2^k)", limit = "0" }', ""),
        ("level-relation", '{ lhs = "cot(alpha/2^k)", relation = ">", rhs = "0" }', ""))))
    verdicts = [r.verdict.value for r in rs]
    assert verdicts == ["refuted", "refuted", "verified", "verified", "verified", "refuted", "refuted"], \
        [r.evidence for r in rs]
    assert rs[0].derived["counterexample"]["alpha"] == "0"
    assert rs[1].derived["counterexample"]["alpha"] == "0"
    assert rs[6].derived["counterexample"] == {"alpha": "0", "k": 0}


def test_one_rule_for_removable_singularities(tmp_path):
    # sin(h)/sin(h), cot(h) tan(h) and sin(h)^2/sin(h) are 1, 1, sin h wherever written
    # expressions are defined, and have no pole on (0, pi]: every kind reads them the same way
    rs = results(tmp_path, four_point("1/16 + sin(alpha/2^k)^2/sin(alpha/2^k)", "(0, pi]", claims(
        ("level-relation", '{ lhs = "sin(alpha/2^k)/sin(alpha/2^k)", relation = "=", rhs = "1" }', ""),
        ("level-relation", '{ lhs = "cot(alpha/2^k)*tan(alpha/2^k)", relation = "=", rhs = "1" }',
         'domain = { alpha = "(0, pi/2]" }'),
        ("level-relation", '{ lhs = "w", relation = "=", rhs = "1/16 + sin(alpha/2^k)" }', ""),
        ("level-smoothness", "{ class = 0 }", ""),
        # a genuine pole: tan(pi/2) at alpha = pi/2, k = 0, and at alpha = pi, k = 1
        ("level-relation", '{ lhs = "tan(alpha/2^k)", relation = ">", rhs = "0" }', 'domain = { alpha = "(0, pi/2]" }'))))
    assert [r.verdict.value for r in rs] == ["verified"] * 4 + ["refuted"], [r.evidence for r in rs]
    assert rs[4].derived["counterexample"] == {"alpha": "pi/2", "k": 0}


@pytest.mark.parametrize("w, cls, expected, reason", [
    # W -> 1/16 with W - 1/16 = sin^2 h = h^2 + ...: (1+z)^2 | a^k, v = 2 > 1, the 4-point
    # scheme is C^1: every hypothesis of Dyn-Levin holds
    ("1/16 + sin(alpha/2^k)^2", 1, "verified", None),
    # C^2: the 4-point limit is not C^2 and 4^k h^2 does not tend to 0
    ("1/16 + sin(alpha/2^k)^2", 2, "gap", "(ii)"),
    # v = 1 (sin h = h + ...): sum 2^k ||S_{a^k} - S_a|| diverges
    ("1/16 + sin(alpha/2^k)", 1, "gap", "(ii)"),
    # W = 1/16 + (1 - cos h)^2 = 1/16 + h^4/4 + ...: v = 4 > 2 and (1+z)^2 | a^k, but the
    # 4-point limit is not C^2 (Hoelder exponent 2 exactly)
    ("1/16 + (1 - cos(alpha/2^k))^2", 2, "gap", "(iii)"),
    # sin^2 + cos^2 - 1 = 0: the scheme is the 4-point scheme at every level (C^1, not C^2)
    ("1/16 + sin(alpha/2^k)^2 + cos(alpha/2^k)^2 - 1", 1, "verified", None),
    ("1/16 + sin(alpha/2^k)^2 + cos(alpha/2^k)^2 - 1", 2, "refuted", None),
])
def test_smoothness_applies_dyn_levin_with_every_hypothesis(tmp_path, w, cls, expected, reason):
    (r,) = results(tmp_path, four_point(w, "(0, pi/2)", claims(
        ("level-smoothness", f"{{ class = {cls} }}", ""))))
    assert r.verdict.value == expected, r.evidence
    text = " ".join(r.evidence)
    assert "None" not in text
    if expected == "verified" and "identically" not in text:
        assert "Theorem 8" in text and "(i) sigma(z)^1 | a^k(z)" in text
    if reason:
        assert f"hypothesis not satisfied: {reason}" in text


def test_smoothness_needs_the_factor_at_every_level(tmp_path):
    # a ternary scheme whose sub-mask sums differ (e3 above): sigma does not divide a^k, so C^1
    # cannot follow from the divided differences (the limit, the linear B-spline, is not C^1
    # either, but hypothesis (i) is named first)
    r = result(tmp_path, claim("level-smoothness", "{ class = 1 }", "e3"))
    assert r.verdict.value == "gap"
    assert any(e.startswith("hypothesis not satisfied: (i)") for e in r.evidence)


def test_a_pole_at_zero_has_no_limit(tmp_path):
    # cot h = 1/h + ...: cot(alpha/2^k) ~ 2^k/alpha -> oo for every alpha > 0
    rs = results(tmp_path, four_point("1/16", "(0, pi/2)", claims(
        ("level-limit", '{ of = "cot(alpha/2^k)", limit = "0" }', ""),
        ("level-series", '{ weight = 0, converges = false, of = "cot(alpha/2^k)" }', ""),
        ("level-series", '{ weight = 0, converges = true, of = "cot(alpha/2^k)" }', ""))))
    assert [r.verdict.value for r in rs] == ["refuted", "verified", "refuted"], [r.evidence for r in rs]
    assert rs[0].derived["limit"] is None and rs[0].derived["order"] == -1


def test_weights_without_a_limit_do_not_crash(tmp_path):
    # W = cot h is finite on (0, pi/2) (every mask exists) but tends to infinity
    rs = results(tmp_path, four_point("cot(alpha/2^k)", "(0, pi/2)", claims(
        ("level-smoothness", "{ class = 0 }", ""),
        ("level-series", "{ weight = 0, converges = true, norm = true }", ""),
        ("level-series", "{ weight = 0, converges = false, norm = true }", ""),
        # sub-mask sums 1 and -2 cot h + 2(1/2 + cot h) = 1: (1 + z) | a^k at every level
        ("level-factor", "{ divides = true }", ""))))
    assert [r.verdict.value for r in rs] == ["gap", "refuted", "verified", "verified"], [r.evidence for r in rs]


def test_factor_correction_says_where_it_fails(tmp_path):
    # residue 0: the one weight cot h; residue 1: 1/2 + 1/2 = 1.  cot h = 1 at h = pi/4 only,
    # so 1 + z divides a^0(z) at alpha = pi/4 and nowhere else at level 0
    cot = [(0, [0], ["cot(alpha/2^k)"]), (1, [0, 1], ["1/2", "1/2"])]
    (r,) = results(tmp_path, rules_scheme("(0, pi/2)", None, cot) + claims(("level-factor", "{ divides = true }", "")))
    assert r.verdict.value == "refuted"
    assert "for any level" not in r.correction
    alpha, k = r.derived["counterexample"]["alpha"], r.derived["counterexample"]["k"]
    assert "does not divide a^k(z) at k = " in r.correction
    # the certified point is not alpha = pi/4 at level 0, where the sums agree
    assert (alpha, k) != ("pi/4", 0)


def test_level_series_summary_says_what_is_summed():
    from verify.claims.base import KINDS
    assert "|of_k|" in KINDS["level-series"].summary and "f_k - L" not in KINDS["level-series"].summary


@pytest.mark.parametrize("parameters", [{}, {"alpha": "(0, pi/2)", "beta": "(0, 1)"}], ids=["none", "two"])
def test_level_schemes_need_exactly_one_parameter(tmp_path, parameters):
    rules = [(0, [0], [1]), (1, [-1, 0, 1, 2], ["-w", "1/2 + w", "1/2 + w", "-w"])]
    text = (paper_toml("p", "t") + level_scheme_toml("s", 2, rules, {"w": "1/16 + 1/4^k"}, parameters=parameters)
            + claims(("level-relation", '{ lhs = "w", relation = ">", rhs = "0" }', "")))
    err = input_error(tmp_path, text, "p.toml")
    assert err.where.file.endswith("p.toml") and err.where.scheme == "s"
    assert "exactly one parameter" in err.message


def test_support_from_the_end_weights(tmp_path):
    # e3 with c = cos(alpha/3^(k+1)); at alpha = 3 pi/2, k = 0: c = cos(pi/2) = 0, so the interior
    # weights a_(+-1)^0 = 6c/(1 + 2c)^2 vanish, the end weights a_(+-2)^0 = 3/(1 + 2c)^2 = 3 do not
    (r,) = audit_toml(tmp_path, paper_toml() + e3("(0, 7*pi/4)") + claim(
        "nonstationary-support", "{ lower = -1, upper = 1 }", "e3", 'at = { alpha = "3*pi/2" }'))
    assert r.verdict.value == "verified", r.evidence
    # W = cos(h)/16 vanishes at alpha = pi/2, k = 0: the end weights a_(+-3)^0 = -W are 0 there,
    # the level-0 mask is shorter and the support is strictly inside [-3, 3]
    (r,) = results(tmp_path, four_point("cos(alpha/2^k)/16", "(0, pi/2]", claims(
        ("nonstationary-support", "{ lower = -3, upper = 3 }", ""))))
    assert r.verdict.value == "refuted" and r.derived["counterexample"] == {"alpha": "pi/2", "k": 0}


# ---------------------------------------------------------------- second review regressions
def rules_scheme(domain, weights, rules, arity=2):
    """A paper with one scheme s: the named weights (a dict) and the given rules."""
    return paper_toml("r", "review") + level_scheme_toml("s", arity, rules, weights, domain)



@pytest.mark.parametrize("phantom", [
    "sin(2*alpha/2^k) - 2*sin(alpha/2^k)*cos(alpha/2^k)",        # double angle: 0 for every h
    "sin(alpha/2^k)^2 + cos(alpha/2^k)^2 - 1",                   # Pythagoras: 0 for every h
])
def test_symmetry_centre_from_the_weights_that_do_not_vanish(tmp_path, phantom):
    # the 4-point rules and a fifth weight (from p_(i+3), i.e. a_(-5)) that is identically 0:
    # a^k = a_(-3) .. a_3 with a_i = a_(-i) (a_(+-1) = 1/2 + w, a_(+-3) = -w, a_0 = 1): centre 0,
    # support [-3, 3]; the printed index range [-5, 3] would give the centre -1
    rules = [(0, [0], ["1"]), (1, [-1, 0, 1, 2, 3], ["-w", "1/2 + w", "1/2 + w", "-w", phantom])]
    text = rules_scheme("(0, pi/2)", {"w": "1/16 + sin(alpha/2^k)^2"}, rules) + claims(
        ("level-symmetry", "{ center = 0 }", ""),
        ("level-symmetry", '{ center = "-1" }', ""),
        ("nonstationary-support", "{ lower = -3, upper = 3 }", ""),
        ("level-smoothness", "{ class = 1 }", ""))
    sym, wrong, supp, smooth = results(tmp_path, text)
    assert sym.verdict.value == "verified", sym.evidence
    assert sym.derived["center"] == "0"
    assert wrong.verdict.value == "refuted" and "x = 0" in wrong.correction
    assert supp.verdict.value == "verified", supp.evidence
    assert smooth.verdict.value == "verified", smooth.evidence
    assert any("supported in [-3, 3]" in e for e in smooth.evidence)
    assert not any("[-5, 3]" in e for e in smooth.evidence)


POLE_SCHEME = rules_scheme("(0, pi/2]", {"w": "1/16 + sin(alpha/2^k)^2"}, FOUR_POINT_RULES)


@pytest.mark.parametrize("kind, stated", [
    # tan(h) is undefined at h = pi/2, which occurs at alpha = pi/2 (closed end), k = 0
    ("level-series", '{ weight = 1, converges = true, norm = true, symbol = "1/16 + tan(alpha/2^k)^2*z", limit_symbol = "1/16" }'),
    ("level-series", '{ weight = 1, converges = true, norm = true, symbol = "1/16 + tan(alpha/2^k)^2*z" }'),
    ("level-symbol", '{ symbol = "z*tan(alpha/2^k) + 1", quotient = "z*tan(alpha/2^k) + 1" }'),
])
def test_stated_objects_must_exist_on_the_set_of_h(tmp_path, kind, stated):
    (r,) = results(tmp_path, POLE_SCHEME + claims((kind, stated, "")))
    assert r.verdict.value == "refuted", r.evidence
    assert r.derived["undefined_at"] == {"alpha": "pi/2", "k": 0}
    # level-relation says the same of X = X at the pole
    (rel,) = results(tmp_path, POLE_SCHEME + claims(
        ("level-relation", '{ lhs = "tan(alpha/2^k) + 1", relation = "=", rhs = "tan(alpha/2^k) + 1" }', "")))
    assert rel.verdict.value == "refuted"
    assert rel.derived["counterexample"] == {"alpha": "pi/2", "k": 0}


def test_the_same_stated_objects_without_the_pole(tmp_path):
    # on (0, pi/2) every tan(h) is finite: tan(h)^2 = h^2 + ..., so the terms are
    # 2^k tan(h)^2 ~ alpha^2 2^(-k) (converges) and 4^k tan(h)^2 ~ alpha^2 (diverges)
    text = rules_scheme("(0, pi/2)", {"w": "1/16 + sin(alpha/2^k)^2"}, FOUR_POINT_RULES) + claims(
        ("level-series", '{ weight = 1, converges = true, norm = true, symbol = "1/16 + tan(alpha/2^k)^2*z", limit_symbol = "1/16" }', ""),
        # no limit_symbol: the target is lim c^k = 1/16 (tan(h)^2 -> 0)
        ("level-series", '{ weight = 1, converges = true, norm = true, symbol = "1/16 + tan(alpha/2^k)^2*z" }', ""),
        ("level-series", '{ weight = 2, converges = true, norm = true, symbol = "1/16 + tan(alpha/2^k)^2*z" }', ""),
        ("level-symbol", '{ symbol = "z*tan(alpha/2^k) + 1", quotient = "z*tan(alpha/2^k) + 1" }', ""))
    a, b, c, d = results(tmp_path, text)
    assert [r.verdict.value for r in (a, b, c, d)] == ["verified", "verified", "refuted", "verified"]
    assert a.derived["order"] == b.derived["order"] == 2
    assert any("lim c^k = (1/16)" in e for e in b.evidence)


def test_limit_symbol_alone_is_the_target_of_the_scheme_masks(tmp_path):
    # a^k - a with a the 4-point mask: the weights differ by sin(h)^2 ~ h^2; a wrong target
    # (-1/8 at z^+-3) leaves |a_3^k - (-1/8)| -> 1/16: the terms do not tend to 0
    four = "(-1/16)*z^-3 + (9/16)*z^-1 + 1 + (9/16)*z - (1/16)*z^3"
    wrong = "(-1/8)*z^-3 + (9/16)*z^-1 + 1 + (9/16)*z - (1/8)*z^3"
    text = rules_scheme("(0, pi/2)", {"w": "1/16 + sin(alpha/2^k)^2"}, FOUR_POINT_RULES) + claims(
        ("level-series", f'{{ weight = 1, converges = true, norm = true, limit_symbol = "{four}" }}', ""),
        ("level-series", f'{{ weight = 1, converges = true, norm = true, limit_symbol = "{wrong}" }}', ""))
    good, bad_ = results(tmp_path, text)
    assert good.verdict.value == "verified" and good.derived["order"] == 2
    assert bad_.verdict.value == "refuted" and bad_.derived["order"] == 0


def test_symbol_fields_belong_to_the_norm_series(tmp_path):
    err = input_error(tmp_path, POLE_SCHEME + claims(
        ("level-series", '{ weight = 1, converges = true, of = "w - 1/16", symbol = "1 + z" }', "")))
    assert err.where.field == "stated"


def test_counterexamples_are_exact_points(tmp_path):
    text = rules_scheme("(0, 4)", {"w": "1/16 + sin(alpha/2^k)^2"}, FOUR_POINT_RULES) + claims(
        # cos(h) > 0 on (pi/2 - 10^-20, pi/2): the point must lie inside, below pi/2
        ("level-relation", '{ lhs = "cos(alpha/2^k)", relation = "<", rhs = "0" }',
         'domain = { alpha = "(pi/2 - 1/10^20, pi/2)" }'),
        # cos(h) = 1/3 at h = arccos(1/3) = 2 atan(1/sqrt(2)) in (1, 2) (cos(2 atan x) =
        # (1 - x^2)/(1 + x^2) = 1/3 for x^2 = 1/2)
        ("level-relation", '{ lhs = "cos(alpha/2^k)", relation = "!=", rhs = "1/3" }',
         'domain = { alpha = "(1, 2)" }'))
    narrow, root = results(tmp_path, text)
    assert narrow.verdict.value == root.verdict.value == "refuted"
    ce = narrow.derived["counterexample"]
    x = sympy.Rational(ce["alpha"])
    assert ce["k"] == 0 and sympy.pi / 2 - sympy.Rational(1, 10 ** 20) < x < sympy.pi / 2
    assert narrow.derived["region_of_failure"][0].startswith("k = 0: alpha in (pi/2 - 1/10^20, pi/2)")
    assert any("((pi/2 - 1/10^20)/2^k, (pi/2)/2^k)" in e for e in narrow.evidence)
    exact = 2 * sympy.atan(1 / sympy.sqrt(2))
    assert sympy.simplify(sympy.cos(exact) - sympy.Rational(1, 3)) == 0
    assert root.derived["counterexample"] == {"alpha": str(exact), "k": 0, "alpha_approx": "1.230959417"}
    assert "approximate" in " ".join(root.evidence)


def test_a_pole_that_is_no_pi_multiple_is_named_exactly(tmp_path):
    # 3 cos(h) - 1 = 0 at h = arccos(1/3) ~ 1.2309594 in (0, 4).  Here t = tan(h/4) (N = 2):
    # tan(h/2) = 1/sqrt(2) = 2t/(1 - t^2) gives t = sqrt(3) - sqrt(2), a root of
    # t^4 - 10 t^2 + 1 (irreducible: its roots are +-sqrt(2) +- sqrt(3))
    text = rules_scheme("(0, 4)", {"w": "1/16 + 1/(3*cos(alpha/2^k) - 1)"}, FOUR_POINT_RULES) + claims(
        ("level-factor", "{ divides = true }", ""))
    (r,) = results(tmp_path, text)
    assert r.verdict.value == "refuted"
    at = r.derived["mask_undefined_at"]
    assert at["k"] == 0 and at["alpha"].startswith("4*atan(t0) with t0 the root of t^4 - 10*t^2 + 1 in [")
    lo, hi = (sympy.Rational(x) for x in at["alpha"].split("[")[1].rstrip("]").split(", "))
    t0 = sympy.sqrt(3) - sympy.sqrt(2)
    assert lo <= t0 <= hi and not lo <= sympy.sqrt(3) + sympy.sqrt(2) <= hi
    assert abs(float(at["alpha_approx"]) - float(sympy.acos(sympy.Rational(1, 3)))) < 1e-8


E3_AND_FOUR_POINT = rules_scheme("[0, pi)", {"c": "cos(alpha/3^(k+1))"}, E3_RULES, arity=3)


def test_alpha_zero_alone_is_the_stationary_scheme(tmp_path):
    # at alpha = 0, c = 1 at every level: a^k = (1 + z + z^2)^2/(3 z^2), sub-mask sums
    # 3*3/9 = 1, 6/9 + 3/9 = 1, 3/9 + 6/9 = 1: sigma | a^k (the sums differ as functions of h)
    (f,) = results(tmp_path, E3_AND_FOUR_POINT + claims(
        ("level-factor", "{ divides = true }", 'at = { alpha = "0" }')))
    assert f.verdict.value == "verified", f.evidence
    # the 4-point rules with W = 1/16 + sin h: at alpha = 0 the (stationary) 4-point scheme
    # (Dyn-Gregory-Levin 1987): C^1, not C^2; and w = 1/16 at every level, |w - 1/16| = 0
    text = rules_scheme("[0, pi/2)", {"w": "1/16 + sin(alpha/2^k)"}, FOUR_POINT_RULES) + claims(
        ("level-smoothness", "{ class = 1 }", 'at = { alpha = "0" }'),
        ("level-smoothness", "{ class = 2 }", 'at = { alpha = "0" }'),
        ("level-series", "{ weight = 5, converges = true, norm = true }", 'at = { alpha = "0" }'),
        ("level-limit", '{ of = "w", limit = "1/16", order = 3 }', 'at = { alpha = "0" }'),
        # on the whole domain the rate is sin(h) ~ h: order 3 fails, C^1 is not established
        ("level-limit", '{ of = "w", limit = "1/16", order = 3 }', ""),
        ("level-smoothness", "{ class = 1 }", ""))
    c1, c2, series, lim0, lim, c1_all = results(tmp_path, text)
    assert [r.verdict.value for r in (c1, c2, series, lim0, lim, c1_all)] == \
        ["verified", "refuted", "verified", "verified", "refuted", "gap"]
    assert c1.derived["difference_order"] is None
    assert any("single point h = 0" in e for e in c1.evidence)


def test_dyn_levin_needs_the_limits_own_difference_scheme_to_converge(tmp_path):
    # g2: a^k = a + sin(h)^4 (1 + z)^3 z^2, a = -(1+z)^4 (z^2 - z + 1)^2 (z^4 - 2z^3 - 14z^2 - 2z + 1)
    # /(128 z^3): phi_a is C^3 through a stable generator, but a's own (1/2) S_4 is not
    # contractive, so S_{a_3} does not converge and the divided-difference argument fails
    limit = ("(-1/128)*z^-3 + (17/128)*z^-1 + (15/64) + (17/128)*z + (17/64)*z^2 + (31/64)*z^3 + "
             "(17/64)*z^4 + (17/128)*z^5 + (15/64)*z^6 + (17/128)*z^7 + (-1/128)*z^9")
    text = (paper_toml("g2", "generator route")
            + level_scheme_toml("s", 2, [], {"w": "sin(alpha/2^k)^4"}, "(0, pi/2)",
                                symbol=f"{limit} + w*(1 + z)^3*z^2")
            + claims(("level-smoothness", "{ class = 3 }", ""), ("level-smoothness", "{ class = 2 }", "")))
    c3, c2 = results(tmp_path, text)
    # independently: b = (1/2) a_4 = 8 a/(1 + z)^4 and its transition matrix
    # A_0 = (b_(2i - j))_(i,j = 0..7) has spectral radius 13/8 >= 1 (exact eigenvalue)
    z = sympy.Symbol("z")
    a = sympy.expand(z ** 3 * parse_limit(limit, z))
    q, r = sympy.div(sympy.Poly(a, z), sympy.Poly((1 + z) ** 4, z))
    assert r.is_zero
    b = [8 * x for x in q.all_coeffs()[::-1]]
    A0 = sympy.Matrix(8, 8, lambda i, j: b[2 * i - j] if 0 <= 2 * i - j < len(b) else 0)
    assert max(abs(e) for e in A0.eigenvals()) >= 1
    assert c3.verdict.value == "gap", c3.evidence
    assert "(iii)" in c3.correction and "S_{a_3}" in c3.correction
    assert c3.derived["limit_own_class"] == 2
    # C^2: the own (1/2) S_3 is contractive, v = 4 > 2, sigma^2 | a^k: every hypothesis holds
    assert c2.verdict.value == "verified", c2.evidence


def parse_limit(text, z):
    from verify.core.expr import parse_expr_safe
    return parse_expr_safe(text, {"z": z}, {})
