"""Reproducers of false verdicts on regularity claims (issue 12), each with its truth argued here."""
import pytest
from helpers import audit_toml, paper_toml, scheme_toml, write_toml
from helpers import claim_toml as claim

from verify.core.errors import InputError

HEADER = (paper_toml()
          # phi = phi_4pt(w = 1/32) * chi_[0,3] * chi_[0,3] / 9: the 4-point limit is C^1 for
          # 0 < w < (sqrt(5) - 1)/8, each box convolution adds a derivative: C^3, exponent > 3
          + scheme_toml("fp3", symbol="(-z^(-3)/32 + 17/32*z^(-1) + 1 + 17/32*z - z^3/32)*(1+z^3)^2/4")
          + scheme_toml("sz", mask="[-7, 1, 31, 39, 39, 31, 1, -7]/64", lowest=-1)
          # (1+z)^4/(8 z^2) (1 + 2w - w(z + 1/z)): a_4/2 = 1 + 2w - w(z + 1/z) and
          # a_3/2 = (1+z)(1 + 2w - w(z + 1/z))/2 with residue sums 1/2 + w, 1/2 + w (by hand):
          # (1/2) S_3 is contractive for 0 <= w < 1/2, so every member of (0, 1/4) is C^2
          + scheme_toml("fam", symbol="(1+z)^4/(8*z^2)*(1 + 2*w - w*(z + 1/z))", parameters={"w": "[0, 1]"})
          + scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3))


def run(tmp_path, claim_text: str):
    (result,) = audit_toml(tmp_path, HEADER + claim_text)
    return result


def test_a_box_convolved_four_point_limit_is_not_maximal_c2(tmp_path):
    r = run(tmp_path, claim("smoothness", "{ class = 2, maximal = true }", "fp3"))
    assert r.verdict.value == "discrepancy"            # it is C^3
    assert r.derived["class"] == 3


def test_a_box_convolved_four_point_limit_exponent_is_not_rioul_of_its_mask(tmp_path):
    r = run(tmp_path, claim("holder-exponent", '{ value = { approx = "2.3" } }', "fp3"))
    assert r.verdict.value == "refuted"
    assert r.derived["shifts"] == "unstable"
    assert float(r.derived["holder_lower"].strip("[").split()[0]) > 3


def test_b_approximation_order_from_the_limit(tmp_path):
    # the limit reproduces cubics (tests/analysis/test_regularity.py checks it on exact values)
    assert run(tmp_path, claim("approximation-order", "{ order = 4 }", "sz")).verdict.value == "verified"
    assert run(tmp_path, claim("approximation-order", "{ order = 3 }", "sz")).verdict.value == "refuted"


def test_c_a_range_claim_does_not_ignore_maximal(tmp_path):
    r = run(tmp_path, claim("smoothness", "{ class = 1, maximal = true }", "fam",
                            'domain = { w = "(0, 1/4)" }'))
    assert r.verdict.value != "verified"
    assert r.verdict.value == "discrepancy" and "C^2" in r.correction


def test_c_range_texts_keep_open_ends(tmp_path):
    r = run(tmp_path, claim("smoothness", "{ class = 2 }", "fam", 'domain = { w = "(0, 1/4)" }'))
    assert r.verdict.value == "verified"
    assert all(not text.startswith("[0,") for text in r.derived["certified"])
    assert r.derived["certified"][0].startswith("(0,")


def test_dd4_is_maximal_c1_and_not_c2(tmp_path):
    assert run(tmp_path, claim("smoothness", "{ class = 1, maximal = true }", "dd4")).verdict.value == "verified"
    assert run(tmp_path, claim("not-smooth", "{ class = 2 }", "dd4")).verdict.value == "verified"


def test_e_repeated_offset_in_a_rules_claim_is_bad_input(tmp_path):
    text = """
[[claims]]
id = "c"
kind = "rules"
scheme = "dd4"
location = "here"
quote = "q"
[[claims.stated.rules]]
residue = 0
offsets = [0]
weights = [1]
[[claims.stated.rules]]
residue = 1
offsets = [0, -1, 0, 1, 2]
weights = ["5", "-1/16", "9/16", "9/16", "-1/16"]
"""
    with pytest.raises(InputError, match="offset.*more than once"):
        run(tmp_path, text)


SECOND = (
    # phi_a = (psi + 2 psi(. - 1) + psi(. - 2))/4 with psi the cubic B-spline: a = b c(z^2)/c(z),
    # c = (1+z)^2; the shifts of psi span the cubics, so the limit generates degree 3, while one step
    # keeps only linear data ((1+z)^2 alone divides a)
    scheme_toml("sz2", symbol="(1+z)^2*(1+z^2)^2/8")
    # (1+z)^6 (-3 + 8z - 3z^2)/(64 z^4): (1/2) S_6 has the mask (-3 + 8z - 3z^2)/2 (by hand), whose
    # norm and T_0 eigenvalue are both 4, so rho = 4 = 2^2 and the exponent is 5 - 2 = 3 exactly
    + scheme_toml("rho4", symbol="(1+z)^6*(-3 + 8*z - 3*z^2)/(64*z^4)")
    # at w = sqrt(2)/8, 2 w^2 = 1/16: the member is DD4 (C^1)
    + scheme_toml("fp2", mask="[-2*w^2, 0, 1/2 + 2*w^2, 1, 1/2 + 2*w^2, 0, -2*w^2]", lowest=-3,
                  parameters={"w": None}))


@pytest.mark.parametrize("kind, stated, scheme, expected", [
    # sz: one step reproduces quadratics, the limit cubics (checked on exact values of phi)
    ("reproduction", "{ degree = 3 }", "sz", "uncheckable"),
    ("reproduction", '{ degree = 3, sense = "limit" }', "sz", "verified"),
    ("reproduction", '{ degree = 3, sense = "step" }', "sz", "refuted"),
    ("reproduction", '{ degree = 2, relation = "exactly", sense = "limit" }', "sz", "refuted"),
    ("reproduction", "{ degree = 1 }", "sz", "verified"),          # both readings agree
    ("generation", "{ degree = 3 }", "sz2", "uncheckable"),
    ("generation", '{ degree = 3, sense = "limit" }', "sz2", "verified"),
    ("generation", '{ degree = 1, relation = "exactly", sense = "step" }', "sz2", "verified"),
])
def test_step_and_limit_readings_of_reproduction(tmp_path, kind, stated, scheme, expected):
    assert run(tmp_path, SECOND + claim(kind, stated, scheme)).verdict.value == expected


def test_an_exponent_that_is_an_integer_in_log_form_decides_past_the_class_budget(tmp_path):
    from verify.analysis.stationary import Budget
    from verify.claims.engine import audit
    from verify.core.loader import load_paper
    path = write_toml(tmp_path, HEADER + SECOND + claim("not-smooth", "{ class = 3 }", "rho4", cid="a")
                      + claim("smoothness", "{ class = 2, maximal = true }", "rho4", cid="b"))
    results = [o.result for o in audit(load_paper(path), budget=Budget(max_class=1)).outcomes]
    assert [r.verdict.value for r in results] == ["verified", "verified"]


def test_an_irrational_single_value_with_a_rational_mask(tmp_path):
    r = run(tmp_path, SECOND + claim("smoothness", "{ class = 1, maximal = true }", "fp2",
                                     'domain = { w = "[sqrt(2)/8, sqrt(2)/8]" }'))
    assert r.verdict.value == "verified"
