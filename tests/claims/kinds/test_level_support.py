"""Claim kind `level-support`: supp(S^k delta) = ((m^k - 1)/(m - 1)) supp(a), as formulas in k.
By hand: supp(S^(k+1) delta) = supp(a) + m supp(S^k delta), so with supp(a) = [l, r] the ends
are l (1 + m + ... + m^(k-1)) = l (m^k - 1)/(m - 1) and likewise for r; checked by refinement
below (the number of nonzero values of S^k delta, from the definition)."""
from fractions import Fraction

from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml, scheme_toml

HEADER = (paper_toml()
          + scheme_toml("chaikin", symbol="(1 + z)^3/(4*z^2)")                    # supp(a) = [-2, 1]
          + scheme_toml("t3", 3, mask="[1, 2, 3, 2, 1]/3", lowest=0))              # supp(a) = [0, 4]


def refine(mask: dict, m: int, levels: int) -> dict:
    """S^k delta from f^(k+1)_i = sum_j a_(i - m j) f^k_j."""
    f = {0: Fraction(1)}
    for _ in range(levels):
        out: dict = {}
        for j, v in f.items():
            for idx, c in mask.items():
                out[m * j + idx] = out.get(m * j + idx, 0) + c * v
        f = {i: v for i, v in out.items() if v != 0}
    return f


def test_refinement_gives_the_formula():
    chaikin = {-2: Fraction(1, 4), -1: Fraction(3, 4), 0: Fraction(3, 4), 1: Fraction(1, 4)}
    for k in range(1, 5):
        f = refine(chaikin, 2, k)
        assert (min(f), max(f)) == (-2 * (2**k - 1), 2**k - 1)


def run(tmp_path, *claims):
    return audit_toml(tmp_path, HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(tmp_path,
                  ("level-support", '{ lower = "-2*(2^k - 1)", upper = "2^k - 1" }', "chaikin"),
                  ("level-support", '{ lower = "2 - 2^(k+1)", upper = "2^k - 1" }', "chaikin"),    # the same, rewritten
                  ("level-support", '{ lower = "-2*2^k", upper = "2^k" }', "chaikin"),
                  ("level-support", '{ lower = 0, upper = "2*(3^k - 1)" }', "t3"),                 # 4 (3^k - 1)/2
                  ("level-support", '{ lower = 0, upper = "4*(3^k - 1)" }', "t3"))
    assert [r.verdict.value for r in results] == ["verified", "verified", "refuted", "verified", "refuted"]


BAD_INPUT = [
    ('{ upper = "2^k - 1" }', "stated.lower", "missing"),
    ('{ lower = 0 }', "stated.upper", "missing"),
    ('{ lower = "-2*(2^n - 1)", upper = "2^k - 1" }', "stated.lower", None),    # n is no variable
    ('{ lower = 0, upper = 1.5 }', "stated.upper", "float"),
    ('{ lower = 0, upper = 1, level = "k" }', "stated.level", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "level-support", HEADER, "chaikin", BAD_INPUT,
    cli=("{ lower = 0 }", "t.toml: claim c0: field 'stated.upper': missing required field"))
