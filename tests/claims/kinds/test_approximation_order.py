"""Claim kind `approximation-order`: 1 + the degree the limit reproduces, for a convergent scheme.
Textbook: DD4 reproduces cubics (order 4); the B-splines reproduce only linear functions
(order 2: Chaikin, the cubic B-spline); the hat dilated by 3 does not converge (no order; see
test_convergence.py)."""
from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml, scheme_toml

HEADER = (paper_toml()
          + scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3)
          + scheme_toml("chaikin", symbol="(1 + z)^3/(4*z^2)")
          + scheme_toml("b3", symbol="(1 + z)^4/(8*z^2)")
          + scheme_toml("dil3", symbol="(1 + z^3)^2/(2*z^3)"))


def run(tmp_path, *claims):
    return audit_toml(tmp_path, HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(tmp_path,
                  ("approximation-order", "{ order = 4 }", "dd4"),
                  ("approximation-order", "{ order = 2 }", "chaikin"),
                  ("approximation-order", "{ order = 3 }", "chaikin"),
                  ("approximation-order", "{ order = 2 }", "b3"),
                  ("approximation-order", "{ order = 4 }", "b3"),            # generation of cubics is not reproduction
                  ("approximation-order", "{ order = 2 }", "dil3"))
    assert [r.verdict.value for r in results] == ["verified", "verified", "refuted", "verified", "refuted", "refuted"]
    assert results[0].derived["approximation_order"] == 4
    assert "does not converge" in results[5].correction


BAD_INPUT = [
    ("{}", "stated.order", "missing"),
    ("{ order = -1 }", "stated.order", ">= 0"),
    ('{ order = "4" }', "stated.order", "integer"),
    ("{ order = 4, degree = 3 }", "stated.degree", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "approximation-order", HEADER, "dd4", BAD_INPUT,
    cli=("{ order = -1 }", "t.toml: claim c0: field 'stated.order': must be >= 0"))
