"""Claim kind `comparison`: smaller (larger) support and/or higher smoothness than each peer.
Textbook facts: Chaikin (quadratic B-spline) is exactly C^1 with support size 3, the cubic
B-spline exactly C^2 with size 4, DD4 (the 4-point family at w = 1/16) exactly C^1 with size 6;
the family at w = 13/64 is C^0 and not C^1, a certificate that needs products of two or more
transition matrices (tests/claims/test_engine.py), so with --max-word-length 1 it is undecided."""
import json

from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml, scheme_toml, write_toml

from verify.cli import main

HEADER = (paper_toml()
          + scheme_toml("chaikin", symbol="(1 + z)^3/(4*z^2)")
          + scheme_toml("b3", symbol="(1 + z)^4/(8*z^2)")
          + scheme_toml("fam", parameters={"w": "(0, 1/4)"},
                        rules=[(0, [0], [1]), (1, [-1, 0, 1, 2], ["-w", "1/2 + w", "1/2 + w", "-w"])]))


def run(tmp_path, *claims):
    return audit_toml(tmp_path, HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(
        tmp_path,
        ("comparison", '{ peers = [{ scheme = "b3" }], support = "smaller" }', "chaikin"),              # 3 < 4
        ("comparison", '{ peers = [{ scheme = "b3" }], smoothness = "higher" }', "chaikin"),            # C^1 vs C^2
        ("comparison", '{ peers = [{ scheme = "chaikin" }], smoothness = "higher", support = "larger" }', "b3"),
        ("comparison", '{ peers = [{ scheme = "fam", at = { w = "1/16" } }, { scheme = "b3" }], support = "smaller" }',
         "chaikin"),                                                                                   # 3 < 6, 3 < 4
        ("comparison", '{ peers = [{ scheme = "fam", at = { w = "1/16" } }, { scheme = "b3" }], support = "larger" }',
         "b3"),                                                                                        # 4 < 6
        ("comparison", '{ peers = [{ scheme = "chaikin" }], smoothness = "higher" }', "fam", 'at = { w = "13/64" }'))
    assert [r.verdict.value for r in results] == ["verified", "refuted", "verified", "verified", "refuted", "refuted"]
    assert results[0].derived["chaikin"] == {"support_size": "3", "certified_class": 1, "class": 1}
    assert results[0].derived["b3"] == {"support_size": "4", "certified_class": 2, "class": 2}
    assert "not larger than 6" in results[4].correction


def test_undecided_classes_are_inconclusive(tmp_path, capsys):
    path = write_toml(tmp_path, HEADER + claims_toml(
        ("comparison", '{ peers = [{ scheme = "fam", at = { w = "13/64" } }], smoothness = "higher" }', "b3")))
    out = tmp_path / "v.json"
    assert main(["check", str(path), "--quiet", "--json", str(out), "--max-word-length", "1"]) == 0
    (claim,) = json.loads(out.read_text())["papers"][0]["claims"]
    assert claim["verdict"] == "inconclusive"
    assert claim["derived"]["fam (w = 13/64)"]["class"] is None


BAD_INPUT = [
    ('{ peers = [{ scheme = "b3" }] }', "stated", "give 'support' and/or 'smoothness'"),
    ('{ peers = [{ scheme = "b3" }], support = "equal" }', "stated.support", "expected one of: larger, smaller"),
    ('{ peers = [{ scheme = "b3" }], smoothness = "lower" }', "stated.smoothness", "expected one of: higher"),
    ('{ support = "smaller" }', "stated.peers", "non-empty array"),
    ('{ peers = [{ scheme = "b3" }, { scheme = "b3" }], support = "smaller" }', "stated.peers[1]", "twice"),
    ('{ peers = [{ scheme = "nope" }], support = "smaller" }', "stated.peers[0].scheme", "unknown scheme"),
    ('{ peers = [{ scheme = "fam" }], support = "smaller" }', "stated.peers[0].at", "no value for parameter"),
    ('{ peers = [{ scheme = "b3" }], support = "smaller", size = 3 }', "stated.size", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "comparison", HEADER, "chaikin", BAD_INPUT,
    cli=('{ peers = [{ scheme = "b3" }] }', "t.toml: claim c0: field 'stated': give 'support' and/or 'smoothness'"))
