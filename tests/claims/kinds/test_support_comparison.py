"""Claim kind `support-comparison`: the support is smaller (larger) than one peer's, whose
support may be stated.  Sizes and natural supports are derived here from the masks."""
from fractions import Fraction

from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml, scheme_toml

CHAIKIN = [Fraction(c, 4) for c in (1, 3, 3, 1)]       # from index -2
CUBIC = [Fraction(c, 8) for c in (1, 4, 6, 4, 1)]      # from index -2
SCHEMES = (scheme_toml("chaikin", symbol="(1 + z)^3/(4*z^2)")
           + scheme_toml("b3", symbol="(1 + z)^4/(8*z^2)")
           # the 4-point family; w = 1/16 is DD4, mask from -3 to 3
           + scheme_toml("fam", parameters={"w": "(0, 1/8)"},
                         rules=[(0, [0], [1]), (1, [-1, 0, 1, 2], ["-w", "1/2 + w", "1/2 + w", "-w"])]))


def natural_support(coeffs, lowest, m=2):
    """[lowest, highest]/(m - 1) shifted by -tau/(m - 1), tau = a'(1)/m = sum_i i a_i / m."""
    tau = sum(Fraction(lowest + i) * c for i, c in enumerate(coeffs)) / m
    lo, hi = Fraction(lowest, m - 1), Fraction(lowest + len(coeffs) - 1, m - 1)
    return lo - tau / (m - 1), hi - tau / (m - 1)


def test_the_supports_derived_by_hand():
    # Chaikin: tau = (-2*1 - 1*3 + 0*3 + 1*1)/4/2 = -1/2, [-2, 1] + 1/2 = [-3/2, 3/2], size 3;
    # cubic B-spline: symmetric, tau = 0, [-2, 2], size 4; DD4: [-3, 3], size 6
    assert natural_support(CHAIKIN, -2) == (Fraction(-3, 2), Fraction(3, 2))
    assert natural_support(CUBIC, -2) == (-2, 2)


def run(tmp_path, *claims):
    return audit_toml(tmp_path, paper_toml() + SCHEMES + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(
        tmp_path,
        ("support-comparison", '{ peers = [{ scheme = "b3" }], relation = "smaller", peer_lower = -2, peer_upper = 2 }', "chaikin"),
        ("support-comparison", '{ peers = [{ scheme = "b3" }], relation = "smaller", peer_lower = { approx = "-2.0" } }', "chaikin"),
        ("support-comparison", '{ peers = [{ scheme = "fam", at = { w = "1/16" } }], relation = "smaller" }', "chaikin"),
        ("support-comparison", '{ peers = [{ scheme = "chaikin" }], relation = "larger" }', "b3"),
        # 3 < 4: not larger
        ("support-comparison", '{ peers = [{ scheme = "b3" }], relation = "larger" }', "chaikin"),
        # the relation holds, but the peer's support does not start at -3 (nor end at 2.1): a stated
        # value is wrong, the conclusion holds, which docs/scheme-files.md section 4 calls a discrepancy
        ("support-comparison", '{ peers = [{ scheme = "b3" }], relation = "smaller", peer_lower = -3 }', "chaikin"),
        ("support-comparison", '{ peers = [{ scheme = "b3" }], relation = "smaller", peer_upper = { approx = "2.1" } }', "chaikin"),
        # equal sizes are neither smaller nor larger
        ("support-comparison", '{ peers = [{ scheme = "b3" }], relation = "smaller" }', "b3"),
        # both wrong
        ("support-comparison", '{ peers = [{ scheme = "b3" }], relation = "larger", peer_lower = -3 }', "chaikin"))
    assert [r.verdict.value for r in results] == [
        "verified", "verified", "verified", "verified", "refuted", "discrepancy", "discrepancy", "refuted", "refuted"]
    assert results[0].derived == {"own_size": "3", "peer_size": "4", "peer_support": "[-2, 2]"}
    assert results[2].derived["peer_size"] == "6"
    assert "starts at -2" in results[5].correction
    assert "ends at 2" in results[6].correction
    assert "starts at -2" in results[8].correction and "not larger" in results[8].correction


BAD_INPUT = [
    ('{ relation = "smaller" }', "stated.peers", "non-empty array"),
    ('{ peers = "b3", relation = "smaller" }', "stated.peers", "non-empty array"),
    ('{ peers = [], relation = "smaller" }', "stated.peers", "non-empty array"),
    ('{ peers = [{ scheme = "b3" }, { scheme = "fam", at = { w = "1/16" } }], relation = "smaller" }',
     "stated.peers", "exactly one peer"),
    ('{ peers = [{ scheme = "nope" }], relation = "smaller" }', "stated.peers[0].scheme", "unknown scheme"),
    ('{ peers = [{}], relation = "smaller" }', "stated.peers[0].scheme", "missing"),
    ('{ peers = [{ scheme = "b3", size = 1 }], relation = "smaller" }', "stated.peers[0].size", "unknown field"),
    ('{ peers = [{ scheme = "fam" }], relation = "smaller" }', "stated.peers[0].at", "no value for parameter"),
    ('{ peers = [{ scheme = "fam", at = { v = 1 } }], relation = "smaller" }', "stated.peers[0].at.v", "unknown parameter"),
    ('{ peers = [{ scheme = "fam", at = { w = "1/2" } }], relation = "smaller" }', "stated.peers[0].at.w", "domain"),
    ('{ peers = [{ scheme = "fam", at = { w = "pi/64" } }], relation = "smaller" }', "stated.peers[0].at.w", "rational"),
    ('{ peers = [{ scheme = "b3" }] }', "stated.relation", "missing"),
    ('{ peers = [{ scheme = "b3" }], relation = "equal" }', "stated.relation", "expected one of: larger, smaller"),
    ('{ peers = [{ scheme = "b3" }], relation = "smaller", peer_lower = -2.0 }', "stated.peer_lower", "float"),
    ('{ peers = [{ scheme = "b3" }], relation = "smaller", peer_upper = "sqrt(2)" }', "stated.peer_upper", "rational"),
    ('{ peers = [{ scheme = "b3" }], relation = "smaller", peer_upper = { approx = "two" } }',
     "stated.peer_upper.approx", None),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "support-comparison", paper_toml() + SCHEMES, "chaikin", BAD_INPUT,
    cli=('{ peers = [{ scheme = "nope" }], relation = "smaller" }', "t.toml: claim c0: field 'stated.peers[0].scheme'",
         "unknown scheme"))
