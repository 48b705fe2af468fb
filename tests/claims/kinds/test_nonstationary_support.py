"""Claim kind `nonstationary-support`: the support of the basic limit function, [l/(m-1), r/(m-1)]
from the end weights a_l^k, a_r^k when both are nonzero at every (alpha, k) of the set, or
(object = "mask") the support [l, r] of the masks (the schemes: LEVEL_HEADER in tests/helpers.py)."""
import sympy
from helpers import LEVEL_HEADER, assert_input_error, audit_toml, bad_input_tests, claims_toml


def run(tmp_path, *claims):
    return audit_toml(tmp_path, LEVEL_HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(
        tmp_path,
        # asym: mask [-1, 1], m - 1 = 1: phi on [-1, 1]
        ("nonstationary-support", "{ lower = -1, upper = 1 }", "asym"),
        # e3: mask [-2, 2], m - 1 = 2: phi on [-1, 1]; the masks on [-2, 2]
        ("nonstationary-support", "{ lower = -1, upper = 1 }", "e3"),
        ("nonstationary-support", '{ lower = -2, upper = 2, object = "mask" }', "e3"),
        ("nonstationary-support", '{ lower = -1, upper = 1, object = "limit-function" }', "e3"),
        # the mask's support stated as phi's, and phi's as the mask's
        ("nonstationary-support", "{ lower = -2, upper = 2 }", "e3"),
        ("nonstationary-support", '{ lower = -1, upper = 1, object = "mask" }', "e3"),
        # half: a_-1 = (1 - sin h)/2 = 0 at h = pi/2, which the set contains
        ("nonstationary-support", "{ lower = -1, upper = 1 }", "half"),
        ("nonstationary-support", "{ lower = -1, upper = 1 }", "pole"),
        ("nonstationary-support", "{ lower = -1, upper = 1 }", "root"))
    assert [r.verdict.value for r in results] == [
        "verified", "verified", "verified", "verified", "refuted", "refuted", "refuted", "refuted", "inconclusive"]
    assert results[1].derived == {"mask_support": [-2, 2], "lower": "-1", "upper": "1"}
    assert "[-1, 1]" in results[4].correction
    cx = results[6].derived["counterexample"]
    alpha = sympy.sympify(cx["alpha"])
    assert 0 < alpha <= sympy.pi and sympy.simplify(1 - sympy.sin(alpha / 2 ** cx["k"])) == 0
    assert results[7].derived["mask_undefined_at"] == {"alpha": "2*pi/3", "k": 0}


BAD_INPUT = [
    ("{ upper = 1 }", "stated.lower", "missing"),
    ("{ lower = -1 }", "stated.upper", "missing"),
    ('{ lower = "-pi", upper = 1 }', "stated.lower", "rational"),
    ("{ lower = -1, upper = 1.0 }", "stated.upper", "float"),
    ('{ lower = -1, upper = 1, object = "basis" }', "stated.object", "expected one of: limit-function, mask"),
    ("{ lower = -1, upper = 1, object = 1 }", "stated.object", "string"),
    ('{ lower = -1, upper = 1, parametrisation = "natural" }', "stated.parametrisation", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "nonstationary-support", LEVEL_HEADER, "asym", BAD_INPUT,
    cli=('{ lower = -1, upper = 1, object = "basis" }', "t.toml: claim c0: field 'stated.object'"))


def test_the_scheme_needs_one_parameter(tmp_path):
    err = assert_input_error(tmp_path, LEVEL_HEADER + claims_toml(("nonstationary-support", "{ lower = -1, upper = 1 }",
                                                             "noparam")), "parameters", "none")
    assert err.where.scheme == "noparam"
