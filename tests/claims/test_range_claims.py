"""Claims over a parameter range (review of issue 12): each truth is argued beside its test."""
import pytest
from helpers import audit_toml, paper_toml, scheme_toml
from helpers import claim_toml as claim

from verify.core.errors import InputError

HEADER = (paper_toml()
          # the 4-point family: interpolatory; (1+z)^4 divides the symbol only at w = 1/16 (DD4, C^1 not
          # C^2), otherwise (1+z)^2; w = 0 is the hat function (C^0, not C^1); C^1 on (0, 1/8)
          + scheme_toml("fp", mask="[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]", lowest=-3, parameters={"w": None})
          # (1+z)^2/(2z) (1 + 2w - w(z + 1/z)); the last factor is 1 + 4w at z = -1, so a third factor
          # (1+z) divides only at w = -1/4, where the mask is the cubic B-spline (1+z)^4/(8 z^2), C^2;
          # at w = -1/2 it is (1+z)^2 (1+z^2)/(4 z^2) = b(z) (1+z^2)/(1+z) with b = Chaikin's (1+z)^3/(4 z^2):
          # phi = (psi + psi(. - 1))/2 with psi the quadratic B-spline, Hoelder exponent 2
          + scheme_toml("q", symbol="(1+z)^2/(2*z)*(1 + 2*w - w*(z + 1/z))", parameters={"w": None})
          + scheme_toml("two", mask="[-w, 0, 1/2 + v, 1, 1/2 + v, 0, -w]", lowest=-3,
                        parameters={"w": None, "v": None}))


def run(tmp_path, claim_text: str):
    (result,) = audit_toml(tmp_path, HEADER + claim_text)
    return result


def smooth(k, scheme, domain, maximal=False):
    stated = f"{{ class = {k}" + (", maximal = true" if maximal else "") + " }"
    return claim("smoothness", stated, scheme, f"domain = {{ w = \"{domain}\" }}")


def test_a_parameter_in_at_and_domain_is_bad_input(tmp_path):
    # the value in 'at' used to replace the range: only DD4 was certified, "for every w" verified
    text = claim("smoothness", "{ class = 1 }", "fp", 'domain = { w = "(-1/16, 1/4)" }\nat = { w = "1/16" }')
    with pytest.raises(InputError, match="both"):
        run(tmp_path, text)


@pytest.mark.parametrize("domain", ["(1/16, 1/16)", "(0, 0]", "[1/8, 1/8)"])
def test_an_empty_range_is_bad_input(tmp_path, domain):
    with pytest.raises(InputError, match="empty"):
        run(tmp_path, smooth(1, "fp", domain))


def test_a_range_over_two_parameters_is_bad_input(tmp_path):
    text = claim("smoothness", "{ class = 1 }", "two", 'domain = { w = "(0, 1/8)", v = "(0, 1/8)" }')
    with pytest.raises(InputError, match="one parameter"):
        run(tmp_path, text)


def test_a_closed_end_is_probed(tmp_path):
    r = run(tmp_path, smooth(1, "fp", "[0, 1/8]"))
    assert r.verdict.value == "refuted" and r.derived["counterexample"] == "w = 0"


def test_a_generic_member_with_too_few_factors_refutes(tmp_path):
    r = run(tmp_path, smooth(2, "q", "(-1/2, 0)"))
    assert r.verdict.value == "refuted" and r.derived["counterexample"] != "w = -1/4"


def test_a_single_value_range(tmp_path):
    assert run(tmp_path, smooth(2, "q", "[-1/4, -1/4]")).verdict.value == "verified"
    assert run(tmp_path, smooth(3, "q", "[-1/4, -1/4]")).verdict.value == "refuted"


def test_maximality_over_a_range(tmp_path):
    assert run(tmp_path, smooth(1, "fp", "(0, 1/8)", maximal=True)).verdict.value == "verified"
    r = run(tmp_path, smooth(1, "q", "(-3/8, 0)", maximal=True))
    assert r.verdict.value == "discrepancy" and r.derived["counterexample"] == "w = -1/4"


def test_irrational_ends(tmp_path):
    # (sqrt(5) - 1)/8 ~ 0.1545 < 1/6, inside the certified C^1 range; sqrt(2)/4 ~ 0.354 reaches
    # members that are not C^1 (the C^1 range of the 4-point family ends below 0.2)
    assert run(tmp_path, smooth(1, "fp", "(0, (sqrt(5) - 1)/8)")).verdict.value == "verified"
    assert run(tmp_path, smooth(1, "fp", "(0, sqrt(2)/4)")).verdict.value == "refuted"


def test_printed_sets_keep_open_ends(tmp_path):
    r = run(tmp_path, smooth(1, "fp", "(1/32, 3/32)"))
    assert r.verdict.value == "verified"
    # w = 0 (the hat function) is not C^1: the widened interval must not include it
    assert not r.derived["widest_certified_around_claim"].startswith("[0,")
    r = run(tmp_path, smooth(1, "fp", "(0, 1/8)"))
    assert "certified pieces: (0," in " ".join(r.evidence)


def test_optimality_refuted_at_a_value_with_unstable_shifts(tmp_path):
    # at w = -1/2 the exponent is 2 (the stable generator), at w = -1/4 it is 3 (cubic B-spline)
    r = run(tmp_path, claim("optimal-parameter", '{ parameter = "w", value = "-1/2" }', "q",
                            'domain = { w = "[-1/2, 0)" }'))
    assert r.verdict.value == "refuted"
