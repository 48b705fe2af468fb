"""Claim kind `parameter-shift`: psi = phi(. + c), c = -tau/(m - 1), tau = a'(1)/m."""
from fractions import Fraction

from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml, scheme_toml

HEADER = (paper_toml()
          + scheme_toml("chaikin", symbol="(1 + z)^3/(4*z^2)")
          + scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3)
          # ternary, a = [1, 2, 3, 2, 1]/3 from index 0: tau = (0 + 2 + 6 + 6 + 4)/3/3 = 2, c = -2/2 = -1
          + scheme_toml("t3", 3, mask="[1, 2, 3, 2, 1]/3", lowest=0))


def shift(coeffs, lowest, m):
    tau = sum((lowest + i) * Fraction(c) for i, c in enumerate(coeffs)) / m
    return -tau / (m - 1)


def test_the_shifts_by_hand():
    assert shift([Fraction(c, 4) for c in (1, 3, 3, 1)], -2, 2) == Fraction(1, 2)      # tau = -1/2
    assert shift([Fraction(c, 3) for c in (1, 2, 3, 2, 1)], 0, 3) == -1
    assert shift([Fraction(c, 16) for c in (-1, 0, 9, 16, 9, 0, -1)], -3, 2) == 0        # symmetric


def run(tmp_path, *claims):
    return audit_toml(tmp_path, HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(tmp_path, ("parameter-shift", '{ shift = "1/2" }', "chaikin"),
                  ("parameter-shift", '{ shift = "-1/2" }', "chaikin"),
                  ("parameter-shift", "{ shift = -1 }", "t3"),
                  ("parameter-shift", "{ shift = 1 }", "t3"),
                  ("parameter-shift", "{ shift = 0 }", "dd4"))
    assert [r.verdict.value for r in results] == ["verified", "refuted", "verified", "refuted", "verified"]
    assert results[1].derived == {"shift": "1/2"} and results[3].derived == {"shift": "-1"}


BAD_INPUT = [
    ("{}", "stated.shift", "missing"),
    ('{ shift = "pi" }', "stated.shift", "rational"),
    ("{ shift = 0.5 }", "stated.shift", "float"),
    ("{ shift = 0, tau = 0 }", "stated.tau", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "parameter-shift", HEADER, "chaikin", BAD_INPUT,
    cli=('{ shift = "pi" }', "t.toml: claim c0: field 'stated.shift'"))
