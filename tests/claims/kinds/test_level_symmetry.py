"""Claim kind `level-symmetry`: a_i^k = a_(c-i)^k at every level, c = l + r from the support
[l, r] of the masks; the basic limit function is then symmetric about c/(2(m-1))."""
from fractions import Fraction

import sympy
from helpers import LEVEL_HEADER, audit_toml, bad_input_tests, claims_toml, level_scheme_toml

# binary, mask a_0..a_3 = [c, 1 - c, 1 - c, c] with c = cos(h)^2/4 (rules p_2i = (1 - c) p_i +
# c p_(i+1) for a_0, a_2 ... read off as a_(r - 2t)): support [0, 3], l + r = 3, a_i = a_(3-i),
# so phi is symmetric about 3/(2(2 - 1)) = 3/2 (in the standard parametrisation)
SHIFTED = level_scheme_toml("shifted", 2, [(0, [0, -1], ["c", "1 - c"]), (1, [0, -1], ["1 - c", "c"])],
                            {"c": "cos(alpha/2^k)^2/4"}, domain="(0, pi)")


def run(tmp_path, *claims):
    return audit_toml(tmp_path, LEVEL_HEADER + SHIFTED + claims_toml(*claims))


def test_the_shifted_mask_by_hand():
    # residue r, offset t gives a_(r - 2t): r = 0, t = 0, -1 -> a_0 = c, a_2 = 1 - c; r = 1 -> a_1 = 1 - c, a_3 = c
    mask = {0 - 2 * 0: "c", 0 - 2 * -1: "1 - c", 1 - 2 * 0: "1 - c", 1 - 2 * -1: "c"}
    assert all(mask[i] == mask[3 - i] for i in mask)
    assert Fraction(min(mask) + max(mask), 2 * (2 - 1)) == Fraction(3, 2)


def test_verdicts(tmp_path):
    results = run(tmp_path,
                  ("level-symmetry", "{ center = 0 }", "e3"),          # [-2, 2]: c = 0, centre 0/(2*2) = 0
                  ("level-symmetry", '{ center = "1/2" }', "e3"),
                  ("level-symmetry", '{ center = "3/2" }', "shifted"),
                  ("level-symmetry", "{ center = 3 }", "shifted"),     # the mask's centre l + r, not phi's
                  ("level-symmetry", "{ center = 0 }", "asym"),        # a_-1 = 1/2 - s != 1/2 + s = a_1
                  ("level-symmetry", "{ center = 0 }", "pole"),        # a^k undefined at h = 2 pi/3
                  ("level-symmetry", "{ center = 0 }", "root"))        # finiteness of d undecided
    assert [r.verdict.value for r in results] == [
        "verified", "refuted", "verified", "refuted", "refuted", "refuted", "inconclusive"]
    assert results[0].derived == {"mask_center": "0", "center": "0"}
    assert results[2].derived == {"mask_center": "3/2", "center": "3/2"}
    assert "symmetric about x = 3/2" in results[3].correction
    # the counterexample is a point of (0, pi/2) x {k >= 0} where a_-1 - a_1 = -2 s = -sin(h)/2 != 0
    cx = results[4].derived["counterexample"]
    h = sympy.sympify(cx["alpha"]) / 2 ** cx["k"]
    assert 0 < sympy.sympify(cx["alpha"]) < sympy.pi / 2 and sympy.sin(h) != 0
    assert results[4].derived["symmetric_mask"] is False
    assert results[5].derived["mask_undefined_at"] == {"alpha": "2*pi/3", "k": 0}


BAD_INPUT = [
    ("{}", "e3", "stated.center", "missing"),
    ('{ center = "pi" }', "e3", "stated.center", "rational"),
    ("{ center = 0.5 }", "e3", "stated.center", "float"),
    ('{ center = "x" }', "e3", "stated.center", None),
    ("{ center = 0, axis = 0 }", "e3", "stated.axis", "unknown field"),
    ("{ center = 0 }", "noparam", "parameters", "exactly one parameter"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "level-symmetry", LEVEL_HEADER, "e3", BAD_INPUT,
    cli=('{ center = "pi" }', "t.toml: claim c0: field 'stated.center'"),
    argnames="stated, scheme, field, match")
