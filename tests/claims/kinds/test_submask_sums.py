"""Claim kind `submask-sums`: sum_j a_(r + m j) for each residue r.
By hand: DD4, residue 0: a_0 = 1; residue 1: (-1 + 9 + 9 - 1)/16 = 1.  Chaikin [1, 3, 3, 1]/4 from
-2: residue 0 (a_-2, a_0): (1 + 3)/4 = 1, residue 1 (a_-1, a_1): 1.  The ternary [1, 2, 3, 2, 1]/3
from 0: residue 0 (a_0, a_3): 1, 1 (a_1, a_4): 1, 2 (a_2): 1.  A lopsided [1, 1, 2]/2 from 0:
residue 0: (1 + 2)/2 = 3/2, residue 1: 1/2.  Chaikin's a_1 = 2 a/(1 + z) = (1 + z)^2/(2 z^2):
[1, 2, 1]/2 from -2, sums (1 + 1)/2 = 1 and 2/2 = 1."""
from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml, scheme_toml

HEADER = (paper_toml()
          + scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3)
          + scheme_toml("chaikin", symbol="(1 + z)^3/(4*z^2)")
          + scheme_toml("t3", 3, mask="[1, 2, 3, 2, 1]/3", lowest=0)
          + scheme_toml("lop", mask="[1, 1, 2]/2", lowest=0))


def run(tmp_path, *claims):
    return audit_toml(tmp_path, HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(tmp_path,
                  ("submask-sums", "{ value = 1 }", "dd4"),
                  ("submask-sums", "{ values = [1, 1] }", "chaikin"),
                  ("submask-sums", "{ values = [1, 1, 1] }", "t3"),
                  ("submask-sums", '{ values = ["3/2", "1/2"] }', "lop"),
                  ("submask-sums", "{ value = 1 }", "lop"),
                  ("submask-sums", '{ values = ["1/2", "3/2"] }', "lop"),          # residues swapped
                  ("submask-sums", "{ difference = 1, value = 1 }", "chaikin"),
                  # a_4 of Chaikin does not exist (3 smoothing factors)
                  ("submask-sums", "{ difference = 4, value = 1 }", "chaikin"))
    assert [r.verdict.value for r in results] == [
        "verified", "verified", "verified", "verified", "refuted", "refuted", "verified", "refuted"]


BAD_INPUT = [
    ("{}", "stated", "give either 'value'"),
    ("{ value = 1, values = [1, 1] }", "stated", "give either 'value'"),
    ("{ values = [1, 1, 1] }", "stated.values", "expected 2 values"),
    ('{ value = "sqrt(2)" }', "stated.value", "rational"),
    ("{ value = 1.0 }", "stated.value", "float"),
    ('{ values = [1, "pi"] }', "stated.values[1]", "rational"),
    ("{ value = 1, residue = 0 }", "stated.residue", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "submask-sums", HEADER, "dd4", BAD_INPUT,
    cli=("{ value = 1.0 }", "t.toml: claim c0: field 'stated.value'"))
