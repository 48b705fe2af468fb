"""Claim kind `mask-support`: the first and last index of the nonzero mask coefficients.
By hand: DD4 [-1, 0, 9, 16, 9, 0, -1]/16 from -3: [-3, 3]; a list with zero ends, [0, 1, 2, 1, 0]/4
from -2: the nonzero run is a_-1..a_1, [-1, 1]; Chaikin's symbol (1 + z)^3/(4 z^2): [-2, 1]."""
from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml, scheme_toml

HEADER = (paper_toml()
          + scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3)
          + scheme_toml("padded", mask="[0, 1, 2, 1, 0]/4", lowest=-2)
          + scheme_toml("chaikin", symbol="(1 + z)^3/(4*z^2)"))


def run(tmp_path, *claims):
    return audit_toml(tmp_path, HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(tmp_path,
                  ("mask-support", "{ lower = -3, upper = 3 }", "dd4"),
                  ("mask-support", "{ lower = -1, upper = 1 }", "padded"),
                  ("mask-support", "{ lower = -2, upper = 2 }", "padded"),    # the zero ends are no support
                  ("mask-support", "{ lower = -2, upper = 1 }", "chaikin"),
                  ("mask-support", "{ lower = -1, upper = 2 }", "chaikin"))
    assert [r.verdict.value for r in results] == ["verified", "verified", "refuted", "verified", "refuted"]
    assert results[2].derived == {"mask_support": "[-1, 1]"}


BAD_INPUT = [
    ("{ upper = 3 }", "stated.lower", "missing"),
    ("{ lower = -3 }", "stated.upper", "missing"),
    ('{ lower = "-3", upper = 3 }', "stated.lower", "integer"),
    ("{ lower = -3, upper = 3.0 }", "stated.upper", "float"),
    ("{ lower = -3, upper = 3, size = 6 }", "stated.size", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "mask-support", HEADER, "dd4", BAD_INPUT,
    cli=("{ upper = 3 }", "t.toml: claim c0: field 'stated.lower': missing required field"))
