"""Claim kind `smoothing-factors`: how often 1 + z + ... + z^(m-1) divides a(z).
By hand: DD4's symbol is (1 + z)^4 (-1 + 4z - z^2)/(16 z^3) (the 4-point scheme's factorisation;
-1 + 4z - z^2 is 2 at z = -1), so exactly 4; the ternary (1 + z + z^2)^2/(3 z^2): exactly 2."""
import sympy
from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml, scheme_toml

HEADER = (paper_toml()
          + scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3)
          + scheme_toml("t2", 3, symbol="(1 + z + z^2)^2/(3*z^2)"))


def test_the_factorisation_by_sympy():
    z = sympy.Symbol("z")
    a = sympy.expand((-1 + 9 * z**2 + 16 * z**3 + 9 * z**4 - z**6) / 16)
    assert sympy.expand((1 + z)**4 * (-1 + 4 * z - z**2) / 16 - a) == 0
    assert (-1 + 4 * z - z**2).subs(z, -1) != 0


def run(tmp_path, *claims):
    return audit_toml(tmp_path, HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(tmp_path,
                  ("smoothing-factors", "{ exactly = 4 }", "dd4"),
                  ("smoothing-factors", "{ at_least = 3 }", "dd4"),
                  ("smoothing-factors", "{ exactly = 3 }", "dd4"),
                  ("smoothing-factors", "{ at_least = 5 }", "dd4"),
                  ("smoothing-factors", "{ exactly = 2 }", "t2"),
                  ("smoothing-factors", "{ at_least = 3 }", "t2"))
    assert [r.verdict.value for r in results] == ["verified", "verified", "refuted", "refuted", "verified", "refuted"]
    assert results[0].derived["smoothing_factors"] == 4


BAD_INPUT = [
    ("{}", "stated", "exactly one of"),
    ("{ exactly = 4, at_least = 2 }", "stated", "exactly one of"),
    ("{ exactly = -1 }", "stated.exactly", ">= 0"),
    ('{ at_least = "2" }', "stated.at_least", "integer"),
    ("{ exactly = 4, factor = 2 }", "stated.factor", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "smoothing-factors", HEADER, "dd4", BAD_INPUT,
    cli=("{}", "t.toml: claim c0: field 'stated': give exactly one of"))
