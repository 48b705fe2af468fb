"""Claim kind `lagrange-system`: the masks of a (2n+2)-point construction, solved from
sum_k a_(j + sign m k) k^e = x_j^e (k = -n..n+1, e = 0..2n+1).  The system's solution is
a_(j + sign m k) = L_k(x_j), the Lagrange polynomials of the nodes -n..n+1 evaluated at the
point of rule j: the expected masks are built that way here, with Fractions."""
from fractions import Fraction

from helpers import (
    assert_input_error,
    audit_toml,
    bad_input_tests,
    bspline,
    claims_toml,
    paper_toml,
    scheme_toml,
)

SCHEMES = (scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3)
           + scheme_toml("chaikin", symbol="(1 + z)^3/(4*z^2)")
           + scheme_toml("t3", 3, symbol="(1 + z + z^2)^2/(3*z^2)"))


def lagrange(k, nodes, x):
    out = Fraction(1)
    for j in nodes:
        if j != k:
            out *= Fraction(x - j, k - j)
    return out


def solution(n, points, sign, m=2):
    """{index: coefficient} with a_(j + sign m k) = L_k(x_j)."""
    nodes = range(-n, n + 2)
    return {j + sign * m * k: lagrange(k, nodes, Fraction(x)) for j, x in enumerate(points) for k in nodes}


def listed(terms):
    """(lowest, coefficients) as the engine prints them: '[c_low, ..., c_high]', zero ends dropped."""
    nonzero = [i for i, c in terms.items() if c != 0]
    lo, hi = min(nonzero), max(nonzero)
    return lo, "[" + ", ".join(str(terms.get(i, 0)) for i in range(lo, hi + 1)) + "]"


def test_the_hand_solutions():
    # x = (0, 1/2), a_(j - 2k): a_0 = L_0(0) = 1 and a_(1 - 2k) = L_k(1/2) = -1/16, 9/16, 9/16, -1/16
    # for k = 2, 1, 0, -1: the four-point scheme of Dubuc-Deslauriers
    assert solution(1, [0, Fraction(1, 2)], -1) == {
        0: 1, 2: 0, -2: 0, -4: 0, 1: Fraction(9, 16), -1: Fraction(9, 16), 3: Fraction(-1, 16), -3: Fraction(-1, 16)}
    # x = (1/4, 3/4): the dual four-point scheme [-5, -7, 35, 105, 105, 35, -7, -5]/128
    dual = solution(1, [Fraction(1, 4), Fraction(3, 4)], -1)
    assert listed(dual) == (-4, "[-5/128, -7/128, 35/128, 105/128, 105/128, 35/128, -7/128, -5/128]")
    # n = 0, x = (0, 1/2): a_0 = 1, a_(+-1) = 1/2: the linear B-spline
    assert solution(0, [0, Fraction(1, 2)], -1) == {0: 1, -2: 0, 1: Fraction(1, 2), -1: Fraction(1, 2)}
    assert [Fraction(str(c)) for c in bspline(2, 1).coeffs()] == [Fraction(1, 2), 1, Fraction(1, 2)]


def run(tmp_path, *claims):
    return audit_toml(tmp_path, paper_toml() + SCHEMES + claims_toml(*claims))


def test_verified(tmp_path):
    dd4, dual = run(tmp_path,
                    ("lagrange-system", '{ n = [0, 1], points = [0, "1/2"], index_sign = -1, scheme_n = 1 }', "dd4"),
                    ("lagrange-system", '{ n = [1], points = ["1/4", "3/4"], index_sign = -1 }', "dd4"))
    assert dd4.verdict.value == dual.verdict.value == "verified"
    assert (dd4.derived["n=1"]["lowest"], dd4.derived["n=1"]["coefficients"]) == listed(
        solution(1, [0, Fraction(1, 2)], -1))
    assert dd4.derived["n=0"]["reproduction_degree"] == 1 and dd4.derived["n=1"]["reproduction_degree"] == 3
    assert (dual.derived["n=1"]["lowest"], dual.derived["n=1"]["coefficients"]) == listed(
        solution(1, [Fraction(1, 4), Fraction(3, 4)], -1))


def test_the_opposite_index_sign_is_a_discrepancy(tmp_path):
    # a_(j + 2k) = L_k(x_j) puts L_k(1/2) at a_(1 + 2k): the odd rule f_(2i+1) = sum_t a_(1 - 2t) f_(i+t)
    # then evaluates at i - 1/2 while the even one copies f_i: no common tau, only constants
    # are reproduced; with a_(j - 2k) the systems give DD4 (degree 3)
    (r,) = run(tmp_path, ("lagrange-system", '{ n = [1], points = [0, "1/2"], scheme_n = 1 }', "dd4"))
    assert r.verdict.value == "discrepancy"
    printed = r.derived["as_printed"]["n=1"]
    assert (printed["lowest"], printed["coefficients"]) == listed(solution(1, [0, Fraction(1, 2)], 1))
    assert printed["reproduction_degree"] == 0
    assert r.derived["corrected"]["n=1"]["reproduction_degree"] == 3


def test_refuted(tmp_path):
    off, other = run(
        tmp_path,
        # (0, 1/3): the even rule samples at i (tau = 0), the odd one at i + 1/3 (tau = 1/3) with
        # a_(j - 2k), at i - 1/3 with a_(j + 2k): neither reproduces linear functions
        ("lagrange-system", '{ n = [1], points = [0, "1/3"], index_sign = -1 }', "dd4"),
        # the system gives DD4, which is not Chaikin's mask
        ("lagrange-system", '{ n = [1], points = [0, "1/2"], index_sign = -1, scheme_n = 1 }', "chaikin"))
    assert off.verdict.value == "refuted"
    assert off.derived["n=1"]["reproduction_degree"] == 0
    assert (off.derived["n=1"]["lowest"], off.derived["n=1"]["coefficients"]) == listed(
        solution(1, [0, Fraction(1, 3)], -1))
    assert other.verdict.value == "refuted"
    assert any("differs from the scheme's mask" in e for e in other.evidence)


def test_a_ternary_system(tmp_path):
    # n = 0, x = (0, 1/3, 2/3), a_(j - 3k): a_0 = 1, a_1 = L_0(1/3) = 2/3, a_(-2) = L_1(1/3) = 1/3,
    # a_2 = 1/3, a_(-1) = 2/3: the ternary linear B-spline (1 + z + z^2)^2/(3 z^2), degree 1
    (r,) = run(tmp_path, ("lagrange-system", '{ n = [0], points = [0, "1/3", "2/3"], index_sign = -1, scheme_n = 0 }', "t3"))
    assert r.verdict.value == "verified"
    assert r.derived["n=0"]["coefficients"] == "[1/3, 2/3, 1, 2/3, 1/3]"


def bad(stated, scheme="dd4"):
    return paper_toml() + SCHEMES + claims_toml(("lagrange-system", stated, scheme))


BAD_INPUT = [
    ('{ points = [0, "1/2"] }', "stated.n", "missing"),
    ('{ n = [], points = [0, "1/2"] }', "stated.n", "at least 1"),
    ('{ n = 1, points = [0, "1/2"] }', "stated.n", "array of integers"),
    ('{ n = [1.0], points = [0, "1/2"] }', "stated.n[0]", "integer"),
    ('{ n = [1, 1], points = [0, "1/2"] }', "stated.n", "once"),
    ('{ n = [7], points = [0, "1/2"] }', "stated.n", "0..6"),
    ('{ n = [-1], points = [0, "1/2"] }', "stated.n", "0..6"),
    ("{ n = [1] }", "stated.points", "missing"),
    ("{ n = [1], points = [] }", "stated.points", "at least 1"),
    ('{ n = [1], points = [0, "1/3", "2/3"] }', "stated.points", "expected 2 evaluation points"),
    ('{ n = [1], points = [0, "pi"] }', "stated.points[1]", "rational"),
    ('{ n = [1], points = [0, 0.5] }', "stated.points[1]", "float"),
    ('{ n = [1], points = [0, "1/2"], index_sign = 2 }', "stated.index_sign", "1 or -1"),
    ('{ n = [1], points = [0, "1/2"], index_sign = "-1" }', "stated.index_sign", "integer"),
    ('{ n = [1], points = [0, "1/2"], scheme_n = "1" }', "stated.scheme_n", "integer"),
    ('{ n = [1], points = [0, "1/2"], sign = -1 }', "stated.sign", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "lagrange-system", paper_toml() + SCHEMES, "dd4", BAD_INPUT,
    cli=('{ n = [1], points = [0] }', "t.toml: claim c0: field 'stated.points': expected 2 evaluation points"))


def test_a_missing_scheme_is_an_input_error(tmp_path):
    assert_input_error(tmp_path, bad('{ n = [1], points = [0, "1/2"] }', None), "scheme", "needs a scheme")


def test_the_correction_of_a_mask_mismatch_names_the_mask(tmp_path):
    (r,) = run(tmp_path, ("lagrange-system", '{ n = [1], points = [0, "1/2"], index_sign = -1, scheme_n = 1 }', "chaikin"))
    assert r.derived["n=1"]["reproduction_degree"] == 3          # the system's solution, DD4, is fine
    assert "do not reproduce" not in r.correction and "not the scheme's mask" in r.correction
