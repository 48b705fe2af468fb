"""Claim kind `parametrisation`: x_i^k = c_k + i/m^k with c_k = -tau (1 - m^-k)/(m - 1), the points
in which the scheme reproduces linear functions.  By hand: Chaikin, tau = a'(1)/2 = -1/2, so
c_k = (1 - 2^-k)/2 (checked below from the rules f^(k+1)_j = sum_t a_(j - 2t) f^k_t).  The
ternary [1, 2, 3, 2, 1]/3 from 0: tau = 2, c_k = -2 (1 - 3^-k)/2 = -(1 - 3^-k).  A mask whose
sub-mask sums are 3/2 and 1/2 does not even keep constants: no parametrisation of this form."""
from fractions import Fraction

from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml, scheme_toml

HEADER = (paper_toml()
          + scheme_toml("chaikin", symbol="(1 + z)^3/(4*z^2)")
          + scheme_toml("t3", 3, mask="[1, 2, 3, 2, 1]/3", lowest=0)
          + scheme_toml("lop", mask="[1, 1, 2]/2", lowest=0))


def test_chaikin_maps_x_k_to_x_k_plus_1():
    # f^(k+1)_j = sum_t a_(j - 2t) f^k_t with f^k_t = c_k + t/2^k must give c_(k+1) + j/2^(k+1)
    a = {-2: Fraction(1, 4), -1: Fraction(3, 4), 0: Fraction(3, 4), 1: Fraction(1, 4)}
    for k in range(4):
        c, c1 = (1 - Fraction(1, 2**k)) / 2, (1 - Fraction(1, 2**(k + 1))) / 2
        for j in range(-4, 5):
            value = sum(w * (c + Fraction(t, 2**k)) for t in range(-5, 6) for idx, w in a.items() if idx == j - 2 * t)
            assert value == c1 + Fraction(j, 2**(k + 1))


def run(tmp_path, *claims):
    return audit_toml(tmp_path, HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(tmp_path,
                  ("parametrisation", '{ offset = "(1 - 2^-k)/2" }', "chaikin"),
                  ("parametrisation", '{ offset = "1/2 - 1/2^(k+1)" }', "chaikin"),
                  ("parametrisation", '{ offset = "(1 - 2^-(k+1))/2", level_shift = 1 }', "chaikin"),   # c_(k+1)
                  ("parametrisation", '{ offset = "(1 - 2^-(k+1))/2" }', "chaikin"),
                  ("parametrisation", '{ offset = "-(1 - 3^-k)" }', "t3"),
                  ("parametrisation", '{ offset = "0" }', "lop"))
    assert [r.verdict.value for r in results] == ["verified", "verified", "verified", "refuted", "verified", "refuted"]
    assert results[0].derived["tau"] == "-1/2" and results[4].derived["tau"] == "2"
    assert "does not reproduce linear functions" in results[5].correction


BAD_INPUT = [
    ("{}", "stated.offset", "missing"),
    ('{ offset = "1/2^n" }', "stated.offset", None),                 # n is no variable here
    ('{ offset = "0", level_shift = -1 }', "stated.level_shift", ">= 0"),
    ('{ offset = "0", level_shift = 65 }', "stated.level_shift", "above 64"),
    ('{ offset = "0", level_shift = "1" }', "stated.level_shift", "integer"),
    ('{ offset = "0", shift = 1 }', "stated.shift", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "parametrisation", HEADER, "chaikin", BAD_INPUT,
    cli=('{ offset = "0", level_shift = 65 }', "t.toml: claim c0: field 'stated.level_shift'"))
