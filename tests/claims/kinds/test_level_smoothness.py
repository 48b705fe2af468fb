"""Claim kind `level-smoothness`: C^n of a non-stationary scheme by Dyn and Levin's asymptotic
equivalence (J. Math. Anal. Appl. 193 (1995), Theorem 8), every hypothesis certified (the
schemes: tests/helpers.py)."""
from helpers import LEVEL_HEADER, assert_input_error, audit_toml, bad_input_tests, claims_toml


def run(tmp_path, *claims):
    return audit_toml(tmp_path, LEVEL_HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(
        tmp_path,
        # asym -> the linear B-spline (C^0: (1/2) S_1 = 1/2 (1 + 1/z) has norm 1/2 < 1), with
        # ||S_{a^k} - S_a|| ~ h/2: sum_k 2^(0 k) h_k < oo: C^0
        ("level-smoothness", "{ class = 0 }", "asym"),
        # C^1 needs sum_k 2^k ||S_{a^k} - S_a|| < oo (it diverges: v = 1) and a C^1 limit: gap
        ("level-smoothness", "{ class = 1 }", "asym"),
        # e3: the sub-mask sums differ (tests/helpers.py), so 1 + z + z^2 does not divide a^k:
        # hypothesis (i) fails for n = 1, and the limit (ternary linear B-spline) is not C^1
        ("level-smoothness", "{ class = 1 }", "e3"),
        ("level-smoothness", "{ class = 0 }", "e3"),
        # alpha = 0: the stationary ternary linear B-spline, C^0 and not C^1 (stable shifts)
        ("level-smoothness", "{ class = 0 }", "e3", 'at = { alpha = "0" }'),
        ("level-smoothness", "{ class = 1 }", "e3", 'at = { alpha = "0" }'),
        ("level-smoothness", "{ class = 0 }", "pole"),       # the masks do not exist at h = 2 pi/3
        ("level-smoothness", "{ class = 0 }", "root"))       # whether d is finite is undecided
    assert [r.verdict.value for r in results] == [
        "verified", "gap", "gap", "verified", "verified", "refuted", "refuted", "inconclusive"]
    assert results[0].derived["limit_class"] == 0 and results[0].derived["difference_order"] == 1
    assert "(ii)" in results[1].correction
    assert "(i)" in results[2].correction and results[2].derived["factor_every_level"] is False
    assert results[6].derived["mask_undefined_at"] == {"alpha": "2*pi/3", "k": 0}


def test_numerical_evidence_is_labelled_and_decides_nothing(tmp_path):
    gap, proved = run(tmp_path, ("level-smoothness", '{ class = 1, evidence_at = "1", evidence_levels = 4 }', "asym"),
                      ("level-smoothness", '{ class = 0, evidence_at = "1", evidence_levels = 4 }', "asym"))
    assert gap.verdict.value == "gap" and proved.verdict.value == "verified"
    assert any(e.startswith("numerical evidence") for e in gap.evidence)
    # 4 levels, 3 ratios; they approach the limit's Hoelder exponent, 1 for the linear B-spline
    estimates = [float(e) for e in gap.derived["numerical_holder_estimates"]]
    assert len(estimates) == 3 and abs(estimates[-1] - 1) < 0.1
    assert "numerical_holder_estimates" not in proved.derived


BAD_INPUT = [
    ("{}", "stated.class", "missing"),
    ("{ class = -1 }", "stated.class", ">= 0"),
    ("{ class = 1.0 }", "stated.class", "float"),
    ('{ class = 0, evidence_at = "2" }', "stated.evidence_at", "not a value of the claim's domain"),   # 2 > pi/2
    ('{ class = 0, evidence_at = "x" }', "stated.evidence_at", None),
    ('{ class = 0, evidence_at = "1", evidence_levels = 1 }', "stated.evidence_levels", ">= 2"),
    ('{ class = 0, evidence_at = "1", evidence_levels = 13 }', "stated.evidence_levels", "<= 12"),
    ("{ class = 0, maximal = true }", "stated.maximal", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "level-smoothness", LEVEL_HEADER, "asym", BAD_INPUT,
    cli=("{ class = -1 }", "t.toml: claim c0: field 'stated.class': must be >= 0"))


def test_the_scheme_needs_one_parameter(tmp_path):
    err = assert_input_error(tmp_path, LEVEL_HEADER + claims_toml(("level-smoothness", "{ class = 0 }", "twoparam")),
                             "parameters", "exactly one parameter")
    assert err.where.scheme == "twoparam"
