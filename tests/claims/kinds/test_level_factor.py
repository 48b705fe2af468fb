"""Claim kind `level-factor`: whether 1 + z + ... + z^(m-1) divides a^k(z) at every level
(the schemes and their sub-mask sums: tests/helpers.py)."""
import pytest
import sympy
from helpers import LEVEL_HEADER, assert_input_error, audit_toml, claims_toml, cli_check


def run(tmp_path, *claims):
    return audit_toml(tmp_path, LEVEL_HEADER + claims_toml(*claims))


def test_the_hand_sub_mask_sums():
    c = sympy.Symbol("c")
    w0, w1, w2 = 3 * (4 * c**2 - 1) / (1 + 2 * c)**2, 6 * c / (1 + 2 * c)**2, 3 / (1 + 2 * c)**2
    r0, r1 = sympy.cancel(w0), sympy.cancel(w1 + w2)
    assert sympy.simplify(r0 - 3 * (2 * c - 1) / (2 * c + 1)) == 0 and sympy.simplify(r1 - 3 / (2 * c + 1)) == 0
    assert sympy.solve(sympy.Eq(r0, r1), c) == [1]             # equal only at h = 0


def test_verdicts(tmp_path):
    results = run(tmp_path,
                  ("level-factor", "{ divides = true }", "asym"),     # sums 1 and 1, identically
                  ("level-factor", "{ divides = false }", "asym"),
                  ("level-factor", "{ divides = false }", "e3"),      # the sums differ for every alpha > 0
                  ("level-factor", "{ divides = true }", "e3"),
                  # alpha = 0 only: h = 0 at every level, c = 1, all sums 1
                  ("level-factor", "{ divides = true }", "e3", 'at = { alpha = "0" }'),
                  ("level-factor", "{ divides = true }", "pole"),     # a^k does not exist at h = 2 pi/3
                  ("level-factor", "{ divides = true }", "root"))     # finiteness of d undecided
    assert [r.verdict.value for r in results] == [
        "verified", "refuted", "verified", "refuted", "verified", "refuted", "inconclusive"]
    assert results[0].derived == {"divides": True}
    assert results[3].derived["divides"] is False
    # the counterexample lies in the set: alpha in [0, pi), k >= 0, and the sums differ there
    alpha, k = sympy.sympify(results[3].derived["counterexample"]["alpha"]), results[3].derived["counterexample"]["k"]
    assert 0 < alpha < sympy.pi
    cval = sympy.cos(alpha / 3 ** (k + 1))
    assert sympy.simplify(3 * (2 * cval - 1) / (2 * cval + 1) - 3 / (2 * cval + 1)) != 0
    assert results[5].derived["mask_undefined_at"] == {"alpha": "2*pi/3", "k": 0}


@pytest.mark.parametrize("stated, scheme, field, match", [
    ("{}", "asym", "stated.divides", "missing"),
    ('{ divides = "yes" }', "asym", "stated.divides", "true or false"),
    ("{ divides = true, exactly = 1 }", "asym", "stated.exactly", "unknown field"),
    ("{ divides = true }", "noparam", "parameters", "exactly one parameter"),
    ("{ divides = true }", "twoparam", "parameters", "exactly one parameter"),
])
def test_bad_input_names_file_claim_and_field(tmp_path, stated, scheme, field, match):
    err = assert_input_error(tmp_path, LEVEL_HEADER + claims_toml(("level-factor", stated, scheme)), field, match)
    if field == "parameters":
        assert err.where.scheme == scheme


def test_a_stationary_scheme_is_refused(tmp_path):
    from helpers import scheme_toml
    assert_input_error(tmp_path, LEVEL_HEADER + scheme_toml("hat", symbol="(1 + z)^2/(2*z)")
                       + claims_toml(("level-factor", "{ divides = true }", "hat")), "kind", "stationary")


def test_bad_input_exits_2_from_the_cli(tmp_path, capsys):
    status, err = cli_check(tmp_path, LEVEL_HEADER + claims_toml(("level-factor", "{ divides = 1 }", "asym")), capsys)
    assert status == 2
    assert "t.toml: claim c0: field 'stated.divides': expected true or false" in err
