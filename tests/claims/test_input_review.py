"""Findings of the certificate and input review of issue 12, each with its truth argued here."""
import flint
import mpmath
import pytest
from helpers import audit_toml, claim_toml, paper_toml, scheme_toml

from verify.analysis.holder import jsr_enclosure
from verify.core.errors import InputError
from verify.core.precision import working_precision
from verify.core.scheme import trig_bspline_function

HEADER = (paper_toml()
          + scheme_toml("near", mask="[1/3 + 1/10^18, 1, 2/3 - 1/10^18]", lowest=-1)
          + scheme_toml("third", mask="[1/3, 1, 2/3]", lowest=-1)
          + scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3))


def run(tmp_path, text):
    return audit_toml(tmp_path, HEADER + text)


def claim(kind, stated, scheme=None, cid="c"):
    return claim_toml(kind, stated, scheme, cid=cid)


def test_an_exact_rational_is_never_rounded_to_a_simple_fraction():
    # a 1x1 matrix has JSR |entry| exactly; sympy's nsimplify turned 1 - 10^-20 into 1
    value = flint.fmpq(10 ** 20 - 1, 10 ** 20)
    enc = jsr_enclosure([flint.fmpq_mat(1, 1, [value])])
    assert enc.exact is None or enc.exact == __import__("sympy").Rational(10 ** 20 - 1, 10 ** 20)
    with working_precision(256):         # the fmpq enters a ball at the working precision
        assert enc.lower.contains(value) and enc.upper.contains(value)


def test_a_near_simple_exponent_is_not_the_simple_one(tmp_path):
    # (1/2) S_1 of [1/3 + e, 1, 2/3 - e] has the 1x1 transition matrices [1/3 + e], [2/3 - e]:
    # alpha = -log_2(2/3 - e) exactly, not log_2(3/2)
    wrong, right = run(tmp_path, claim("holder-exponent", '{ value = "log(3/2)/log(2)" }', "near", "a")
                       + claim("holder-exponent", '{ value = "-log(2/3 - 1/10^18)/log(2)" }', "near", "b"))
    assert wrong.verdict.value == "refuted"
    assert right.verdict.value == "verified"


def test_a_spectral_radius_within_1e_minus_20_of_the_stated_one_is_not_it(tmp_path):
    (r,) = run(tmp_path, claim("matrix", '{ matrices = [[[1, 0], [0, "1 + 1/10^20"]]], spectral_radius = 1 }'))
    assert r.verdict.value == "refuted"           # diagonal: rho = 1 + 10^-20


def test_printed_decimals_of_sixty_digits_are_judged_exactly(tmp_path):
    # alpha = -log_2(2/3) = log_2(3/2) for [1/3, 1, 2/3] (1x1 transition matrices 1/3, 2/3)
    mpmath.mp.dps = 80
    exact = mpmath.log(mpmath.mpf(3) / 2, 2)
    right = mpmath.nstr(exact, 60, strip_zeros=False)
    off = mpmath.nstr(exact + mpmath.mpf(10) ** -52, 60, strip_zeros=False)    # wrong in digit 52
    mpmath.mp.dps = 15
    results = run(tmp_path, claim("holder-exponent", f'{{ value = {{ approx = "{right}" }} }}', "third", "a")
                  + claim("holder-exponent", f'{{ value = {{ approx = "{off}" }} }}', "third", "b"))
    assert [r.verdict.value for r in results] == ["verified", "refuted"]


@pytest.mark.parametrize("prec", [20, 2000])
def test_verdicts_do_not_depend_on_the_callers_precision(tmp_path, prec):
    saved = flint.ctx.prec
    flint.ctx.prec = prec
    try:
        (r,) = run(tmp_path, claim("holder-exponent", '{ value = { approx = "3.0000000000000000000000000000000000000000001" } }', "dd4"))
    finally:
        flint.ctx.prec = saved
    # DD4's exponent is exactly 2 (Daubechies-Lagarias), far from 3
    assert r.verdict.value == "refuted"


def test_a_trig_bspline_point_is_not_rounded():
    import sympy
    h = sympy.Symbol("h", positive=True)
    T = trig_bspline_function(4)
    near = T((sympy.Rational(7, 2) + sympy.Rational(1, 10 ** 16)) * h, h)
    assert sympy.simplify(near - T(sympy.Rational(7, 2) * h, h)) != 0


@pytest.mark.parametrize("kind, stated, scheme, match", [
    ("lagrange-basis", '{ nodes = [0, 1], polynomials = { "0" = "1 - x", "1" = "x + 5", "01" = "x" } }', None, "write 1"),
    ("bspline-basis", '{ degree = 1, polynomials = { "0" = "w + 7", "00" = "1 - w", "1" = "w" } }', None, "write 0"),
    ("norm", "{ difference = 1, steps = 100000000000, relation = \"< 1\" }", "dd4", "2\\^22"),
    ("norm", "{ difference = 1, sums = [] }", "dd4", "at least"),
    ("lagrange-system", '{ n = [1, 1], points = ["1/4", "3/4"] }', "dd4", "once"),
    ("comparison", '{ support = "smaller", peers = [{ scheme = "third" }, { scheme = "third" }] }', "dd4", "twice"),
])
def test_silently_accepted_inputs_are_errors(tmp_path, kind, stated, scheme, match):
    # (optimal-parameter's compare_with needs a family: tests/claims/test_range_claims.py)
    with pytest.raises(InputError, match=match):
        run(tmp_path, claim(kind, stated, scheme))


# (1/2) S_2 of t12 is t/z + (1 - 2t) + t z, t = 10^-12: T_0 has the eigenvalue 1 - 2t, and
# ||(1/2) S_2|| = 1 - 2t, so rho = 1 - 2t exactly and the exponent is 1 - log_2(1 - 2t) > 1.
# ||((1/2) S_3)^2|| of sh0 is 999999999999/10^12 < 1 (by exact arithmetic), so rho < 1 and the
# exponent exceeds 2, and v^k changes with k.  dil3: the hat function dilated by 3: phi =
# hat(x/3)/3 has exponent 1, but data off 3Z never mix.  b30: the B-spline of degree 30:
# exactly C^29, exponent 30.
NEAR = (scheme_toml("t12", symbol="(1+z)^2/2*(1 + (z - 2 + 1/z)/10^12)")
        + scheme_toml("sh0", symbol="(1+z)^3/4*(-(1 - 1/10^12)/(2*z) + (1 - 1/10^12) + (1 + 1/10^12)/2*z)")
        + scheme_toml("dil3", symbol="(1+z^3)^2/(2*z^3)")
        + scheme_toml("b30", symbol="(1+z)^31/(2^30*z^15)"))


def test_exponents_next_to_simple_values_are_not_rounded_to_them(tmp_path):
    results = run(tmp_path, NEAR + claim("holder-exponent", "{ value = 1 }", "t12", "a")
                  + claim("holder-exponent", '{ value = "1 - log(1 - 2/10^12)/log(2)" }', "t12", "b")
                  + claim("holder-norm-formula", "{ difference = 3, offset = 2 }", "sh0", "c")
                  + claim("holder-exponent", "{ value = 2 }", "sh0", "d"))
    assert [r.verdict.value for r in results] == ["refuted", "verified", "discrepancy", "refuted"]


def test_a_divergent_scheme_has_no_holder_exponent_claim(tmp_path):
    (r,) = run(tmp_path, NEAR + claim("holder-exponent", "{ value = 1 }", "dil3"))
    assert r.verdict.value == "refuted" and "does not converge" in r.correction


def test_classes_beyond_the_search_budget_are_decided_by_the_exponent(tmp_path):
    (r,) = run(tmp_path, NEAR + claim("smoothness", "{ class = 29, maximal = true }", "b30"))
    assert r.verdict.value == "verified"
