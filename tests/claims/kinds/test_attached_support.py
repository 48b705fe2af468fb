"""Claim kind `attached-support`: the parameter values c_k + m^-k supp(S^k delta) attached to
the support of S^k delta, as a formula in k and S (S = each endpoint of supp(S^k delta)).

Chaikin, a = [1, 3, 3, 1]/4 from index -2: tau = a'(1)/2 = (-2 - 3 + 0 + 1)/4/2 = -1/2, so
c_k = -tau (1 - 2^-k)/(m - 1) = (1 - 2^-k)/2; supp(S^k delta) = (2^k - 1) [-2, 1]; the attached
values are (1 - 2^-k)/2 + [-2, 1] (1 - 2^-k) = [-3/2, 3/2] (1 - 2^-k)."""
import sympy
from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml, scheme_toml

HEADER = paper_toml() + scheme_toml("chaikin", symbol="(1 + z)^3/(4*z^2)")


def test_the_attached_values_by_sympy():
    k = sympy.Symbol("k", integer=True, nonnegative=True)
    ck = (1 - 2**-k) / 2
    for end, expected in ((-2, sympy.Rational(-3, 2)), (1, sympy.Rational(3, 2))):
        assert sympy.simplify(ck + end * (2**k - 1) / 2**k - expected * (1 - 2**-k)) == 0


def run(tmp_path, *claims):
    return audit_toml(tmp_path, HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(tmp_path,
                  ("attached-support", '{ expression = "(1 - 2^-k)/2 + S/2^k" }', "chaikin"),
                  # S read as supp(a) = [-2, 1]: (1 - 2^-k)/2 + (1 - 2^-k) S is right for S = -2, 1
                  ("attached-support", '{ expression = "(1 - 2^-k)/2 + (1 - 2^-k)*S" }', "chaikin"),
                  # c_k replaced by its limit 1/2: right only as k -> oo (-3/2 + 2^(1-k) ... -> -3/2)
                  ("attached-support", '{ expression = "1/2 + S/2^k" }', "chaikin"),
                  # no offset: the limits are [-2, 1], not [-3/2, 3/2]
                  ("attached-support", '{ expression = "S/2^k" }', "chaikin"))
    assert [r.verdict.value for r in results] == ["verified", "discrepancy", "discrepancy", "refuted"]
    k = sympy.Symbol("k")
    lower, upper = (sympy.sympify(results[0].derived[e].replace("^", "**"), locals={"k": k}) for e in ("lower", "upper"))
    assert sympy.simplify(lower + sympy.Rational(3, 2) * (1 - 2**-k)) == 0
    assert sympy.simplify(upper - sympy.Rational(3, 2) * (1 - 2**-k)) == 0


BAD_INPUT = [
    ("{}", "stated.expression", "missing"),
    ('{ expression = "S/2^n" }', "stated.expression", None),          # n is no variable here
    ("{ expression = 0.5 }", "stated.expression", "float"),
    ('{ expression = "S", lower = 0 }', "stated.lower", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "attached-support", HEADER, "chaikin", BAD_INPUT,
    cli=("{}", "t.toml: claim c0: field 'stated.expression': missing required field"))
