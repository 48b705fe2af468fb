"""Claim kind `level-series`: convergence of sum_k m^(n k) |of_k| or sum_k m^(n k) ||S_{c^k} - S_c||.
For fixed alpha > 0 a term ~ C h^v = C alpha^v m^(-v k) gives a geometric series of ratio
m^(n - v): it converges iff v > n (the schemes: LEVEL_HEADER in tests/helpers.py)."""
import sympy
from helpers import LEVEL_HEADER, audit_toml, bad_input_tests, claims_toml

HAT = "(1/z + 2 + z)/2"          # the limit of asym's masks, the linear B-spline


def test_the_orders_by_sympy():
    h = sympy.Symbol("h", positive=True)
    # of = s = sin(h)/4 ~ h/4 (v = 1); ||S_{a^k} - S_a|| = |s| + |s| (indices -1 and 1, one class) ~ h/2
    assert sympy.limit(sympy.sin(h) / 4 / h, h, 0) == sympy.Rational(1, 4)
    assert sympy.limit(2 * sympy.sin(h) / 4 / h, h, 0) == sympy.Rational(1, 2)
    # e3: c - 1 = cos(h/3) - 1 ~ -h^2/18 (v = 2)
    assert sympy.limit((sympy.cos(h / 3) - 1) / h**2, h, 0) == sympy.Rational(-1, 18)
    # 2^k |s_k| = 2^k sin(alpha/2^k)/4 -> alpha/4 != 0: the terms of the n = 1 series do not tend to 0
    k = sympy.Symbol("k", positive=True)
    assert sympy.limit(2**k * sympy.sin(1 / 2**k) / 4, k, sympy.oo) == sympy.Rational(1, 4)


def run(tmp_path, *claims):
    return audit_toml(tmp_path, LEVEL_HEADER + claims_toml(*claims))


def test_expression_series(tmp_path):
    results = run(tmp_path,
                  ("level-series", '{ weight = 0, converges = true, of = "s" }', "asym"),     # v = 1 > 0
                  ("level-series", '{ weight = 1, converges = true, of = "s" }', "asym"),     # v = 1 = n
                  ("level-series", '{ weight = 1, converges = false, of = "s" }', "asym"),
                  ("level-series", '{ weight = 1, converges = true, of = "c - 1" }', "e3"),   # v = 2 > 1
                  # alpha = 0 is in [0, pi): the terms there are 0, so 'diverges' fails there too
                  ("level-series", '{ weight = 1, converges = false, of = "c - 1" }', "e3"),
                  # 3/(1 + 2c)^2 - 1/3 -> 0 like h^2, but has a pole at h = 2 pi/3 (1 + 2 cos h = 0)
                  ("level-series", '{ weight = 0, converges = true, of = "3/(1 + 2*c)^2 - 1/3" }', "pole"),
                  ("level-series", '{ weight = 0, converges = true, of = "d" }', "root"))      # finiteness undecided
    assert [r.verdict.value for r in results] == [
        "verified", "refuted", "verified", "verified", "refuted", "refuted", "inconclusive"]
    assert (results[0].derived["order"], results[0].derived["leading"]) == (1, "1/4")
    assert (results[3].derived["order"], results[3].derived["leading"]) == (2, "1/18")
    assert results[5].derived["undefined_at"] == {"alpha": "2*pi/3", "k": 0}


def test_norm_series(tmp_path):
    results = run(tmp_path,
                  ("level-series", "{ weight = 0, converges = true, norm = true }", "asym"),
                  ("level-series", "{ weight = 1, converges = true, norm = true }", "asym"),
                  ("level-series", f'{{ weight = 0, converges = true, norm = true, limit_symbol = "{HAT}" }}', "asym"),
                  # a wrong target: a^k - c -> (1/4)/z + 1/2 + (1/4) z, norm -> max(1/2, 1/4 + 1/4) = 1/2 (v = 0)
                  ("level-series", '{ weight = 0, converges = true, norm = true, limit_symbol = "(1/z + 2 + z)/4" }', "asym"),
                  # the stated masks c^k = hat + s^2 z^2 -> hat like h^2: with n = 1 the series converges
                  ("level-series", f'{{ weight = 1, converges = true, norm = true, symbol = "{HAT} + s^2*z^2" }}', "asym"))
    assert [r.verdict.value for r in results] == ["verified", "refuted", "verified", "refuted", "verified"]
    assert (results[0].derived["order"], results[0].derived["leading"]) == (1, "1/2")
    assert (results[3].derived["order"], results[3].derived["leading"]) == (0, "1/2")
    assert results[4].derived["order"] == 2


BAD_INPUT = [
    ('{ converges = true, of = "s" }', "stated.weight", "missing"),
    ('{ weight = -1, converges = true, of = "s" }', "stated.weight", ">= 0"),
    ('{ weight = "1", converges = true, of = "s" }', "stated.weight", "integer"),
    ('{ weight = 0, of = "s" }', "stated.converges", "missing"),
    ('{ weight = 0, converges = "yes", of = "s" }', "stated.converges", "true or false"),
    ("{ weight = 0, converges = true }", "stated", "exactly one of 'of'"),
    ('{ weight = 0, converges = true, of = "s", norm = true }', "stated", "exactly one of 'of'"),
    ('{ weight = 0, converges = true, of = "s", symbol = "z" }', "stated", "do not apply to 'of'"),
    (f'{{ weight = 0, converges = true, of = "s", limit_symbol = "{HAT}" }}', "stated", "do not apply to 'of'"),
    ('{ weight = 0, converges = true, norm = true, limit_symbol = "pi*z" }', "stated.limit_symbol", "not a rational"),
    ('{ weight = 0, converges = true, norm = true, limit_symbol = "1/(1 + z)" }', "stated.limit_symbol", "Laurent"),
    ('{ weight = 0, converges = true, norm = true, symbol = "1/(1 - s*z)" }', "stated.symbol", "Laurent"),
    ('{ weight = 0, converges = true, of = "q + 1" }', "stated.of", None),
    ('{ weight = 0, converges = true, norm = 1 }', "stated.norm", "true or false"),
    ('{ weight = 0, converges = true, of = "s", rate = 1 }', "stated.rate", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "level-series", LEVEL_HEADER, "asym", BAD_INPUT,
    cli=("{ weight = 0, converges = true }", "t.toml: claim c0: field 'stated':"))
