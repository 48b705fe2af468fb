"""Claim kind `symbol-values`: a(1) and a at the nontrivial m-th roots of unity, exactly.
By hand: the linear B-spline (1 + z)^2/(2z): a(1) = 2, a(-1) = 0; the ternary (1 + z + z^2)^2/(3 z^2):
a(1) = 3 and a(w) = 0 at w = e^(2 pi i/3), e^(4 pi i/3) (roots of 1 + z + z^2); a(z) = 1 + z
with m = 3 gives a(w) = 1 + w = 1/2 + i sqrt(3)/2, not rational."""
from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml, scheme_toml

HEADER = (paper_toml()
          + scheme_toml("hat", symbol="(1 + z)^2/(2*z)")
          + scheme_toml("t2", 3, symbol="(1 + z + z^2)^2/(3*z^2)")
          + scheme_toml("odd", 3, symbol="1 + z"))


def run(tmp_path, *claims):
    return audit_toml(tmp_path, HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(tmp_path,
                  ("symbol-values", "{ at_one = 2, at_roots = 0 }", "hat"),
                  ("symbol-values", "{ at_one = 1 }", "hat"),
                  ("symbol-values", "{ at_one = 3, at_roots = 0 }", "t2"),
                  ("symbol-values", "{ at_roots = 1 }", "t2"),
                  ("symbol-values", "{ at_roots = 0 }", "odd"),         # 1 + w != 0
                  # the first difference mask of the hat: 2 a/(1 + z) = (1 + z)/z: at 1 it is 2, at -1 it is 0
                  ("symbol-values", "{ difference = 1, at_one = 2, at_roots = 0 }", "hat"))
    assert [r.verdict.value for r in results] == ["verified", "refuted", "verified", "refuted", "refuted", "verified"]
    assert results[0].derived["at_one"] == "2"


BAD_INPUT = [
    ("{}", "stated", "at_one"),
    ('{ at_one = "sqrt(2)" }', "stated.at_one", "rational"),
    ("{ at_roots = 0.0 }", "stated.at_roots", "float"),
    ("{ at_one = 2, difference = -1 }", "stated.difference", None),
    ("{ at_one = 2, at_zero = 0 }", "stated.at_zero", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "symbol-values", HEADER, "hat", BAD_INPUT,
    cli=("{}", "t.toml: claim c0: field 'stated'"))
