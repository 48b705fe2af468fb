"""The command line end to end: exit statuses, the one-line error for bad input, --debug,
the JSON contract, the baseline gate, and `analyze`.

Bad input must give exit status 2 and one line on stderr naming the file, the claim or
scheme, and the field.  The files are small TOML papers written to ``tmp_path``: one binary
scheme ``s`` (the linear B-spline, mask [1/2, 1, 1/2] from index -1) and one ``mask`` claim.
"""
from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest
from helpers import paper_toml

from verify.cli import main

ROOT = Path(__file__).resolve().parents[1]

# ----------------------------------------------------------------------------- helpers
PAPER = paper_toml("tiny", "A tiny paper", "tiny.txt")
HAT = '["1/2", 1, "1/2"]'
HAT_STATED = '{ coefficients = ["1/2", 1, "1/2"], lowest = -1 }'


def scheme(arity="2", coefficients=HAT, key="s", extra=""):
    return (f'\n[schemes.{key}]\narity = {arity}\n{extra}\n'
            f'[schemes.{key}.mask]\nlowest = -1\ncoefficients = {coefficients}\n')


def claim(cid="c1", kind="mask", stated=HAT_STATED, extra="", quote='"the mask is [1/2, 1, 1/2]"'):
    lines = ["", "[[claims]]", f'id = "{cid}"', f'kind = "{kind}"', 'scheme = "s"',
             'location = "Section 1"']
    if quote is not None:
        lines.append(f"quote = {quote}")
    lines.append(f"stated = {stated}")
    if extra:
        lines.append(extra)
    return "\n".join(lines) + "\n"


def paper(top="", paper_table=PAPER, schemes=None, claims=None):
    return (top + paper_table + (scheme() if schemes is None else schemes)
            + (claim() if claims is None else claims))


def write(tmp_path, text, name="x.toml"):
    path = tmp_path / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text, encoding="utf-8")
    return path


def run_main(capsys, *argv):
    status = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return status, out, err


def run_module(*argv, cwd=ROOT):
    """`python -m verify ARGV` in a fresh interpreter."""
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    return subprocess.run([sys.executable, "-m", "verify", *map(str, argv)], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=300)


def assert_one_line_error(err, prefix, fragment=""):
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("subdivision-verify: " + prefix), err
    assert fragment in lines[0], err
    assert "Traceback" not in err


PARAMETRIC = scheme(coefficients='["a", 1, "a"]', extra='[schemes.s.parameters.a]\ndomain = "(0, 1)"\n')

# (file text, expected prefix after "subdivision-verify: ", fragment of the message)
BAD_FILES = {
    "malformed-toml": (PAPER + "[schemes.s\n", "x.toml: ", "malformed TOML"),
    "non-utf8": (b'[paper]\nid = "caf\xe9"\n', "x.toml: ", "not UTF-8"),
    "missing-paper": (paper(paper_table=""), "x.toml: field 'paper': ", "missing [paper]"),
    "unknown-top-level-field": (paper(top="colour = 1\n"), "x.toml: field 'colour': ",
                                "unknown top-level field"),
    "unknown-claim-field": (paper(claims=claim(extra="colour = 1")),
                            "x.toml: claim c1: field 'colour': ", "unknown field"),
    "unknown-kind": (paper(claims=claim(kind="magic")), "x.toml: claim c1: field 'kind': ",
                     "unknown kind 'magic'"),
    "missing-quote": (paper(claims=claim(quote=None)), "x.toml: claim c1: field 'quote': ",
                      "missing required field"),
    "missing-stated-field": (paper(claims=claim(kind="smoothness", stated="{}")),
                             "x.toml: claim c1: field 'stated.class': ", "missing required field"),
    "string-for-integer": (paper(schemes=scheme(arity='"2"')), "x.toml: scheme s: field 'arity': ",
                           "expected an integer, got string"),
    "integer-for-string": (paper(claims=claim(quote="3")), "x.toml: claim c1: field 'quote': ",
                           "expected a string, got integer"),
    "boolean-for-number": (paper(schemes=scheme(coefficients='["1/2", true, "1/2"]')),
                           "x.toml: scheme s: field 'mask.coefficients[1]': ", "boolean"),
    "float-in-mask": (paper(schemes=scheme(coefficients="[0.5, 1, 0.5]")),
                      "x.toml: scheme s: field 'mask.coefficients[0]': ",
                      "a float where an exact value is needed"),
    "float-in-stated": (paper(claims=claim(kind="support-size", stated="{ size = 2.0 }")),
                        "x.toml: claim c1: field 'stated.size': ",
                        "a float where an exact value is needed"),
    "float-in-at": (paper(schemes=PARAMETRIC, claims=claim(extra="at = { a = 0.5 }")),
                    "x.toml: claim c1: field 'at.a': ", "a float where an exact value is needed"),
    "unknown-name": (paper(schemes=scheme(coefficients='["1/2", "half", "1/2"]')),
                     "x.toml: scheme s: field 'mask.coefficients[1]': ", "unknown name 'half'"),
    "unknown-function": (paper(schemes=scheme(coefficients='["1/2", "gamma(1)", "1/2"]')),
                         "x.toml: scheme s: field 'mask.coefficients[1]': ",
                         "unknown function 'gamma'"),
    "import-call": (paper(schemes=scheme(coefficients='["1/2", "__import__(\'os\')", "1/2"]')),
                    "x.toml: scheme s: field 'mask.coefficients[1]': ", "__import__"),
    "attribute-access": (paper(schemes=scheme(coefficients='["1/2", "a.__class__", "1/2"]')),
                         "x.toml: scheme s: field 'mask.coefficients[1]': ", "not allowed"),
    "arity-0": (paper(schemes=scheme(arity="0")), "x.toml: scheme s: field 'arity': ", ">= 2"),
    "arity-1": (paper(schemes=scheme(arity="1")), "x.toml: scheme s: field 'arity': ", ">= 2"),
    "arity-boolean": (paper(schemes=scheme(arity="true")), "x.toml: scheme s: field 'arity': ",
                      "boolean"),
    "empty-mask": (paper(schemes=scheme(coefficients="[]")),
                   "x.toml: scheme s: field 'mask.coefficients': ", "at least 1"),
    "all-zero-mask": (paper(schemes=scheme(coefficients="[0, 0, 0]")),
                      "x.toml: scheme s: field 'mask': ", "all zero"),
    "division-by-zero": (paper(schemes=scheme(coefficients='["1/0", 1, "1/2"]')),
                         "x.toml: scheme s: field 'mask.coefficients[0]': ", "division by zero"),
    "duplicate-claim-id": (paper(claims=claim() + claim()), "x.toml: claim c1: field 'id': ",
                           "duplicate claim id"),
    "unknown-dependency": (paper(claims=claim(extra='depends_on = ["c9"]')),
                           "x.toml: claim c1: field 'depends_on': ", "unknown claim 'c9'"),
    "unknown-scheme": (paper(claims=claim().replace('scheme = "s"', 'scheme = "t"')),
                       "x.toml: claim c1: field 'scheme': ", "unknown scheme 't'"),
    "no-at-value": (paper(schemes=PARAMETRIC), "x.toml: claim c1: field 'at': ", "'at'"),
    "at-outside-domain": (paper(schemes=PARAMETRIC, claims=claim(extra="at = { a = 3 }")),
                          "x.toml: claim c1: field 'at.a': ", "outside the parameter's domain"),
    "at-complex": (paper(schemes=PARAMETRIC, claims=claim(extra='at = { a = "sqrt(-1)" }')),
                   "x.toml: claim c1: field 'at.a': ", "real number"),
    "at-unknown-parameter": (paper(schemes=PARAMETRIC, claims=claim(extra='at = { b = "1/2" }')),
                             "x.toml: claim c1: field 'at.b': ", "unknown parameter 'b'"),
    "rules-missing-residue": (
        paper(schemes='\n[schemes.s]\narity = 2\n[[schemes.s.rules]]\nresidue = 0\n'
                      'offsets = [0]\nweights = [1]\n'),
        "x.toml: scheme s: field 'rules': ", "no rule for residue(s) [1]"),
    "rules-length-mismatch": (
        paper(schemes='\n[schemes.s]\narity = 2\n[[schemes.s.rules]]\nresidue = 0\n'
                      'offsets = [0]\nweights = [1]\n[[schemes.s.rules]]\nresidue = 1\n'
                      'offsets = [0, 1]\nweights = ["1/2"]\n'),
        "x.toml: scheme s: field 'rules[1].weights': ", "1 weights for 2 offsets"),
    "include-missing-file": (paper(top='include = ["nowhere.toml"]\n'),
                             "x.toml: field 'include': ", "nowhere.toml"),
    "include-circular": (paper(top='include = ["x.toml"]\n'), "x.toml: field 'include': ",
                         "circular include"),
}


# ----------------------------------------------------------------------------- bad input
@pytest.mark.parametrize("name", sorted(BAD_FILES))
def test_bad_file_exits_2_with_one_line(tmp_path, capsys, name):
    text, prefix, fragment = BAD_FILES[name]
    status, out, err = run_main(capsys, "check", "--quiet", write(tmp_path, text))
    assert status == 2
    assert_one_line_error(err, prefix, fragment)


def test_bad_file_among_good_ones_stops_before_any_work(tmp_path, capsys):
    write(tmp_path, paper(), "a.toml")
    write(tmp_path, paper(schemes=scheme(arity="1")), "b.toml")
    status, out, err = run_main(capsys, "check", "--json", tmp_path / "out.json", tmp_path)
    assert status == 2
    assert_one_line_error(err, "b.toml: scheme s: field 'arity': ")
    assert not (tmp_path / "out.json").exists()


def test_nonexistent_path(tmp_path, capsys):
    missing = tmp_path / "nowhere.toml"
    status, out, err = run_main(capsys, "check", missing)
    assert status == 2
    assert_one_line_error(err, f"{missing}: ", "no such file")


def test_directory_without_toml_files(tmp_path, capsys):
    (tmp_path / "notes.txt").write_text("not a scheme file\n")
    status, out, err = run_main(capsys, "check", tmp_path)
    assert status == 2
    assert_one_line_error(err, f"{tmp_path}: ", "no *.toml")


def test_missing_baseline_file(tmp_path, capsys):
    status, out, err = run_main(capsys, "check", "--quiet", write(tmp_path, paper()),
                                "--baseline", tmp_path / "none.json")
    assert status == 2
    assert_one_line_error(err, f"{tmp_path / 'none.json'}: ", "baseline file not found")


def test_budget_below_one(tmp_path, capsys):
    status, out, err = run_main(capsys, "check", "--max-steps", "0", write(tmp_path, paper()))
    assert status == 2
    assert len(err.splitlines()) == 1 and "--max-steps" in err


def test_python_m_verify_bad_input_exit_status_and_one_line(tmp_path):
    path = write(tmp_path, paper(schemes=scheme(coefficients="[0.5, 1, 0.5]")))
    proc = run_module("check", path)
    assert proc.returncode == 2
    assert "Traceback" not in proc.stderr
    assert len(proc.stderr.splitlines()) == 1, proc.stderr
    assert proc.stderr.startswith("subdivision-verify: x.toml: scheme s: field 'mask.coefficients[0]': ")


@pytest.mark.parametrize("argv", [
    pytest.param(["--debug", "check"], id="global-option"),
    pytest.param(["check", "--debug"], id="check-option"),
])
def test_debug_shows_the_traceback_of_an_input_error(tmp_path, argv):
    path = write(tmp_path, paper(schemes=scheme(arity="1")))
    proc = run_module(*argv, path)
    assert proc.returncode != 0
    assert "Traceback (most recent call last)" in proc.stderr
    assert "InputError: x.toml: scheme s: field 'arity': " in proc.stderr


def test_without_debug_no_traceback_for_the_same_file(tmp_path):
    proc = run_module("check", write(tmp_path, paper(schemes=scheme(arity="1"))))
    assert proc.returncode == 2 and "Traceback" not in proc.stderr


# ----------------------------------------------------------------------------- success
def test_check_valid_file_exits_0(tmp_path, capsys):
    status, out, err = run_main(capsys, "check", write(tmp_path, paper()))
    assert status == 0
    assert "1 claims" in out
    assert "c1" in err                                   # the progress line


def test_progress_is_numbered_over_the_whole_run_and_quiet_silences_it(tmp_path, capsys):
    first = write(tmp_path, paper(claims=claim("c1") + claim("c2")), "a.toml")
    second = write(tmp_path, paper(paper_table=PAPER.replace('"tiny"', '"other"')), "b.toml")
    status, out, err = run_main(capsys, "check", first, second)
    assert status == 0
    lines = [line.split() for line in err.splitlines() if line.lstrip().startswith("[")]
    assert [(w[0], w[1], w[2]) for w in lines] == [("[1/3]", "tiny", "c1"), ("[2/3]", "tiny", "c2"),
                                                 ("[3/3]", "other", "c1")]
    assert all(re.fullmatch(r"\(\d+\.\d\d", w[-2]) and w[-1] == "s)" for w in lines)
    status, out, err = run_main(capsys, "check", "--quiet", first, second,
                                "--html", tmp_path / "r" / "index.html")
    assert status == 0 and err == ""


def test_check_valid_file_via_python_m_verify(tmp_path):
    proc = run_module("check", "--quiet", write(tmp_path, paper()))
    assert proc.returncode == 0, proc.stderr
    assert proc.stderr == ""


def test_check_directory_of_files(tmp_path, capsys):
    write(tmp_path, paper(), "a.toml")
    write(tmp_path, paper().replace('id = "tiny"', 'id = "other"'), "b.toml")
    status, out, err = run_main(capsys, "check", "--quiet", tmp_path)
    assert status == 0
    assert "2 claims" in out


def test_json_output(tmp_path, capsys):
    out_file = tmp_path / "reports" / "verdicts.json"
    status, out, err = run_main(capsys, "check", "--quiet", write(tmp_path, paper()),
                                "--json", out_file)
    assert status == 0
    doc = json.loads(out_file.read_text(encoding="utf-8"))
    assert {"tool", "papers", "summary"} <= set(doc)
    [p] = doc["papers"]
    assert p["id"] == "tiny"
    [c] = p["claims"]
    assert {"id", "kind", "location", "quote", "stated", "derived", "verdict", "method",
            "evidence", "correction", "depends_on", "seconds"} <= set(c)
    assert (c["id"], c["kind"], c["location"]) == ("c1", "mask", "Section 1")
    assert c["quote"] == "the mask is [1/2, 1, 1/2]"
    assert c["verdict"] == "verified"
    assert isinstance(c["evidence"], list) and c["depends_on"] == []
    assert doc["summary"]["claims"] == 1


def test_json_no_timing_is_reproducible(tmp_path, capsys):
    path = write(tmp_path, paper())
    texts = []
    for n in range(2):
        out_file = tmp_path / f"v{n}.json"
        assert run_main(capsys, "check", "--quiet", "--no-timing", path, "--json", out_file)[0] == 0
        texts.append(out_file.read_text(encoding="utf-8"))
    assert texts[0] == texts[1]
    assert json.loads(texts[0])["papers"][0]["claims"][0]["seconds"] is None


def test_refuted_claim_exits_0_without_strict_and_1_with(tmp_path, capsys):
    wrong = claim(stated='{ coefficients = ["1/4", 1, "1/4"], lowest = -1 }')
    path = write(tmp_path, paper(claims=wrong))
    assert run_main(capsys, "check", "--quiet", path)[0] == 0
    assert run_main(capsys, "check", "--quiet", "--strict", path)[0] == 1


# ----------------------------------------------------------------------------- baseline
def test_update_baseline_writes_one_and_it_then_matches(tmp_path, capsys):
    path = write(tmp_path, paper())
    baseline = tmp_path / "baseline" / "verdicts.json"
    status, out, err = run_main(capsys, "check", "--quiet", path, "--baseline", baseline,
                                "--update-baseline")
    assert status == 0
    assert json.loads(baseline.read_text(encoding="utf-8")) == {"tiny/c1": "verified"}
    status, out, err = run_main(capsys, "check", "--quiet", path, "--baseline", baseline)
    assert status == 0
    assert "match" in out


def test_differing_baseline_exits_1_and_prints_the_claim(tmp_path, capsys):
    path = write(tmp_path, paper(claims=claim() + claim(cid="c2")))
    baseline = tmp_path / "baseline.json"
    baseline.write_text(json.dumps({"tiny/c1": "verified", "tiny/c2": "refuted"}))
    status, out, err = run_main(capsys, "check", "--quiet", path, "--baseline", baseline)
    assert status == 1
    assert "tiny/c2" in out and "refuted" in out
    assert "tiny/c1" not in out


def test_baseline_with_a_claim_that_is_gone(tmp_path, capsys):
    path = write(tmp_path, paper())
    baseline = tmp_path / "baseline.json"
    baseline.write_text(json.dumps({"tiny/c1": "verified", "tiny/old": "verified"}))
    status, out, err = run_main(capsys, "check", "--quiet", path, "--baseline", baseline)
    assert status == 1
    assert "tiny/old" in out and "(absent)" in out


def test_malformed_baseline(tmp_path, capsys):
    baseline = tmp_path / "baseline.json"
    baseline.write_text("{not json")
    status, out, err = run_main(capsys, "check", "--quiet", write(tmp_path, paper()),
                                "--baseline", baseline)
    assert status == 2
    assert_one_line_error(err, f"{baseline}: ", "malformed JSON")


# ----------------------------------------------------------------------------- analyze
@pytest.mark.parametrize("argv, prefix, fragment", [
    pytest.param(["--arity", "1", "--mask", "[1, 2, 1]/2"], "command line: field '--arity': ",
                 ">= 2", id="arity-1"),
    pytest.param(["--arity", "0", "--mask", "[1, 2, 1]/2"], "command line: field '--arity': ",
                 ">= 2", id="arity-0"),
    pytest.param(["--arity", "2", "--mask", "[0, 0, 0]"], "command line: field '--mask': ",
                 "all zero", id="all-zero-mask"),
    pytest.param(["--arity", "2", "--mask", "[1, 2, 1]/0"], "command line: field '--mask': ",
                 "division by zero", id="division-by-zero"),
    pytest.param(["--arity", "2", "--mask", "[0.5, 1, 0.5]"], "command line: field '--mask': ",
                 "float", id="float"),
    pytest.param(["--arity", "2", "--mask", "__import__('os')"], "command line: field '--mask': ",
                 "unknown function '__import__'", id="import-call"),
    pytest.param(["--arity", "2", "--mask", "1/(1 + z)"], "command line: field '--mask': ",
                 "not a Laurent polynomial", id="not-laurent"),
])
def test_analyze_bad_input_exits_2(capsys, argv, prefix, fragment):
    status, out, err = run_main(capsys, "analyze", *argv)
    assert status == 2
    assert_one_line_error(err, prefix, fragment)


@pytest.mark.parametrize("argv", [
    pytest.param(["--arity", "2", "--lowest", "-1", "--mask", "[1, 2, 1]/2"], id="list"),
    pytest.param(["--arity", "2", "--mask", "(1 + z)^2/(2*z)"], id="symbol"),
])
def test_analyze_valid_mask(capsys, argv):
    status, out, err = run_main(capsys, "analyze", *argv)
    assert status == 0
    assert "Smoothness" in out
    assert err == ""


def test_analyze_via_python_m_verify_bad_input():
    proc = run_module("analyze", "--arity", "1", "--mask", "[1, 2, 1]/2")
    assert proc.returncode == 2
    assert len(proc.stderr.splitlines()) == 1 and "Traceback" not in proc.stderr


def test_kinds_lists_the_mask_kind(capsys):
    status, out, err = run_main(capsys, "kinds")
    assert status == 0
    assert any(line.split()[0] == "mask" for line in out.splitlines())


def test_analyze_family_prints_certified_range(capsys):
    rc = main(["analyze", "--arity", "2", "--lowest", "-3", "--mask", "[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]",
               "--parameter", "w", "--interval", "(0, 1/8)"])
    out = capsys.readouterr().out
    assert rc == 0 and "C^1: certified for every w in (0, 1/8)" in out


@pytest.mark.parametrize("extra, fragment", [
    (["--parameter", "w"], "give --parameter and --interval together"),
    (["--parameter", "w", "--interval", "(0, oo)"], "unknown name 'oo'"),
    (["--parameter", "pi", "--interval", "(0, 1)"], "cannot be a parameter name"),
])
def test_analyze_family_bad_input(capsys, extra, fragment):
    rc = main(["analyze", "--arity", "2", "--mask", "[w, 1, w]"] + extra)
    err = capsys.readouterr().err
    assert rc == 2 and fragment in err and len(err.strip().splitlines()) == 1


FOUR_POINT = ["analyze", "--arity", "2", "--lowest", "-3", "--mask", "[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]",
              "--parameter", "w", "--interval", "(0, 1/8)"]


@pytest.mark.slow          # a covering of the whole family: seconds
def test_analyze_optimum_certifies_the_smoothest_four_point_scheme(capsys):
    rc = main(FOUR_POINT + ["--optimum", "1/16"])
    out = capsys.readouterr().out
    assert rc == 0 and "certified: no w in (0, 1/8) has a larger exponent than w = 1/16" in out



@pytest.mark.slow          # the optimal-parameter kind and analyze on the same family
def test_analyze_optimum_names_the_claims_witness(capsys, tmp_path):
    """One question, one answer: the smoother member analyze names is the claim's correction."""
    from helpers import audit_toml, claim_toml, scheme_toml
    text = (paper_toml() + scheme_toml("f", mask="[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]", lowest=-3,
                                       parameters={"w": "(0, 1/8)"})
            + claim_toml("optimal-parameter", '{ parameter = "w", value = "1/20" }', "f",
                         'domain = { w = "(0, 1/8)" }'))
    (result,) = audit_toml(tmp_path, text)
    assert result.verdict.value == "refuted"
    witness = re.search(r"w = (\S+) is smoother", result.correction).group(1)
    rc = main(FOUR_POINT + ["--optimum", "1/20"])
    out = capsys.readouterr().out
    assert rc == 0 and f"not optimal: at w = {witness} " in out and "(certified)" in out


@pytest.mark.parametrize("extra, fragment", [
    (["--optimum", "1/16"], "--optimum needs --parameter and --interval"),
    (["--parameter", "w", "--interval", "(0, 1/8)", "--optimum", "1/2"], "is not a rational number in"),
    (["--parameter", "w", "--interval", "(0, 1/8)", "--optimum", "pi/30"], "is not a rational number in"),
    (["--parameter", "w", "--interval", "(0, 1/8)", "--optimum", "1/"], "--optimum"),
    (["--parameter", "w", "--interval", "(0, pi/30)", "--optimum", "1/100"], "--optimum needs an interval with rational ends"),
])
def test_analyze_optimum_bad_input(capsys, extra, fragment):
    rc = main(["analyze", "--arity", "2", "--mask", "[w, 1, w]"] + extra)
    err = capsys.readouterr().err
    assert rc == 2 and fragment in err and len(err.strip().splitlines()) == 1


@pytest.mark.slow          # a covering of the whole family: seconds
def test_analyze_family_names_a_value_where_the_class_fails(capsys):
    rc = main(FOUR_POINT[:-1] + ["(0, 1/4)"])
    out = capsys.readouterr().out
    assert rc == 0 and "C^0: certified for every w in (0, 1/4)" in out
    witness = next(line for line in out.splitlines() if "not C^1 at" in line)
    w = Fraction(witness.split("not C^1 at ")[1].split(":")[0])
    assert Fraction(19273, 100000) < w < Fraction(1, 4)       # C^1 range (Hechler et al. 2009)


def test_a_mask_that_starts_with_a_minus_is_written_with_equals(capsys):
    """argparse reads '-(...' after --mask as an option; --mask=... is the documented way."""
    rc = main(["analyze", "--arity", "2", "--mask=-(1 + z)^2/(2*z)*(-1)"])
    out = capsys.readouterr().out
    assert rc == 0 and "[1/2, 1, 1/2]" in out
