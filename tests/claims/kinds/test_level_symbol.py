"""Claim kind `level-symbol`: symbol = factor * quotient as an identity of level-k symbols
(the scheme asym of tests/helpers.py: a^k(z) = (1/2 - s)/z + 1 + (1/2 + s) z)."""
import sympy
from helpers import LEVEL_HEADER, assert_input_error, audit_toml, bad_input_tests, claims_toml

QUOTIENT = "(1/2 - s)/z + 1/2 + s"
WRONG = "(1/2)/z + 1/2 + s"           # (1 + z) WRONG = 1/(2z) + (1 + s) + (1/2 + s) z: z^-1, z^0 off by -s
UNDECIDED = QUOTIENT + " + sqrt(1 - sin(alpha/2^k)^2) - cos(alpha/2^k)"     # + 0 on (0, pi/2), undecidable


def test_the_factorisation_by_sympy():
    z, s = sympy.symbols("z s")
    symbol = (sympy.Rational(1, 2) - s) / z + 1 + (sympy.Rational(1, 2) + s) * z
    assert sympy.expand(symbol - (1 + z) * ((sympy.Rational(1, 2) - s) / z + sympy.Rational(1, 2) + s)) == 0
    diff = sympy.expand(symbol - (1 + z) * (sympy.Rational(1, 2) / z + sympy.Rational(1, 2) + s))
    assert sympy.expand(diff) == -s / z - s          # z^1 agrees; z^0 and z^-1 are off by -s


def run(tmp_path, *claims):
    return audit_toml(tmp_path, LEVEL_HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(
        tmp_path,
        ("level-symbol", f'{{ factor = "1 + z", quotient = "{QUOTIENT}" }}', "asym"),
        # the symbol stated explicitly, and a factor 1 (the default): symbol = quotient
        ("level-symbol", f'{{ symbol = "(1 + z)*({QUOTIENT})", quotient = "(1/2 - s)/z + 1 + (1/2 + s)*z" }}', "asym"),
        ("level-symbol", f'{{ factor = "1 + z", quotient = "{WRONG}" }}', "asym"),
        ("level-symbol", f'{{ factor = "1 + z", quotient = "{UNDECIDED}" }}', "asym"),
        ("level-symbol", '{ quotient = "1" }', "pole"))             # a^k undefined at h = 2 pi/3
    assert [r.verdict.value for r in results] == ["verified", "verified", "refuted", "inconclusive", "refuted"]
    assert results[0].derived == {"differing_coefficients": 0}
    assert results[2].derived["differing_coefficients"] == 2
    cx = results[2].derived["counterexample"]
    alpha = sympy.sympify(cx["alpha"])
    assert 0 < alpha < sympy.pi / 2 and sympy.sin(alpha / 2 ** cx["k"]) != 0      # -s != 0 there
    assert results[4].derived["mask_undefined_at"] == {"alpha": "2*pi/3", "k": 0}


BAD_INPUT = [
    ('{ factor = "1 + z" }', "stated.quotient", "missing"),
    ('{ quotient = "1/(1 + z)" }', "stated.quotient", "Laurent polynomial"),
    ('{ quotient = "sin(z)" }', "stated.quotient", "Laurent polynomial"),
    ('{ quotient = "z^(1/2)" }', "stated.quotient", "Laurent polynomial"),
    ('{ quotient = "1", factor = "1/(1 + z)" }', "stated.factor", "Laurent polynomial"),
    ('{ quotient = "1", symbol = "1/(2 - z)" }', "stated.symbol", "Laurent polynomial"),
    ('{ quotient = "unknown_name*z" }', "stated.quotient", None),
    ('{ quotient = 0.5 }', "stated.quotient", None),
    ('{ quotient = "1", factor = 0.5 }', "stated.factor", "float"),
    ('{ quotient = "1", divisor = "1 + z" }', "stated.divisor", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "level-symbol", LEVEL_HEADER, "asym", BAD_INPUT,
    cli=('{ quotient = "1/(1 + z)" }', "t.toml: claim c0: field 'stated.quotient'", "Laurent polynomial"))


def test_the_scheme_needs_one_parameter(tmp_path):
    err = assert_input_error(tmp_path, LEVEL_HEADER + claims_toml(("level-symbol", '{ quotient = "1" }', "twoparam")),
                             "parameters", "has 2: alpha, beta")
    assert err.where.scheme == "twoparam"
