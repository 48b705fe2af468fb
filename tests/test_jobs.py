"""`check --jobs N`: the claims in a process pool give the same outputs as --jobs 1.

The reference is the sequential run itself (another route to the same verdicts): --no-timing
JSON and JUnit byte-identical, facts included.  The timeout, internal-error and progress tests
patch a checker in the parent; the forked workers inherit the patch (POSIX fork only).
"""
from __future__ import annotations

import json
import multiprocessing
import re
import time
from pathlib import Path

import pytest
from helpers import LEVEL_HEADER, claim_toml, claims_toml, paper_toml, scheme_toml, write_toml

from verify.claims.base import KINDS
from verify.cli import main
from verify.core.limits import time_limits_supported

ROOT = Path(__file__).resolve().parents[1]
FIXTURE = ROOT / "tests" / "render" / "fixture.toml"
FORK = "fork" in multiprocessing.get_all_start_methods()
needs_fork = pytest.mark.skipif(not FORK, reason="the workers inherit the patched checker by fork")

LEVEL_CLAIMS = claims_toml(
    ("level-factor", "{ divides = false }", "e3"),
    ("level-symmetry", "{ center = 0 }", "asym"),
    ("level-symbol", '{ factor = "1 + z", quotient = "(1/2)/z + 1/2 + s" }', "asym"),
    ("nonstationary-support", "{ lower = -1, upper = 1 }", "half"),
    ("level-smoothness", "{ class = 1 }", "e3"),
    ("level-limit", '{ of = "s", limit = 0, order = 1 }', "asym"))

# dd4 is read first, then the 'type' claim (patched to time out) empties the cache, then b3:
# a sequential run's facts hold b3 only, and so must the pool's
TIMEOUT_PAPER = (paper_toml("tiny", "A tiny paper", "tiny.txt")
                 + scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3)
                 + scheme_toml("b3", symbol="(1 + z)^4/(8*z^2)")
                 + claim_toml("smoothness", "{ class = 1 }", "dd4", cid="dd4-c1")
                 + claim_toml("type", '{ type = "interpolating" }', "dd4", cid="type")
                 + claim_toml("smoothness", "{ class = 2 }", "b3", cid="b3-c2"))


def check(capsys, paths, *argv, out: Path):
    """(exit status, stderr, JSON text, JUnit text) of an in-process `check`."""
    capsys.readouterr()
    status = main(["check", *map(str, paths), "--no-timing", "--json", str(out / "v.json"),
                   "--junit", str(out / "v.xml"), *argv])
    err = capsys.readouterr().err
    read = lambda name: (out / name).read_text() if (out / name).exists() else None  # noqa: E731
    return status, err, read("v.json"), read("v.xml")


def same_both_ways(tmp_path, capsys, paths, *argv):
    """The --jobs 1 and --jobs 2 outputs, asserted byte-identical; returns the JSON."""
    runs = []
    for jobs in ("1", "2"):
        out = tmp_path / f"jobs{jobs}"
        status, err, doc, xml = check(capsys, paths, "--quiet", "--jobs", jobs, *argv, out=out)
        assert status == 0, err
        runs.append((doc, xml))
    assert runs[0] == runs[1]
    return json.loads(runs[0][0])


def test_fixture_same_json_as_one_job(tmp_path, capsys):
    doc = same_both_ways(tmp_path, capsys, [FIXTURE])
    assert [c["id"] for c in doc["papers"][0]["claims"]][:2] == ["mask", "c2"]   # file order
    assert doc["papers"][0]["facts"], "the facts of dd4 are computed in the workers"


def test_level_dependent_schemes_and_two_papers(tmp_path, capsys):
    level = write_toml(tmp_path, LEVEL_HEADER + LEVEL_CLAIMS, "level.toml")
    doc = same_both_ways(tmp_path, capsys, [FIXTURE, level])
    assert [p["id"] for p in doc["papers"]] == ["fixture", "t"]           # paper order kept
    assert len(doc["papers"][1]["claims"]) == 6


@needs_fork
@pytest.mark.skipif(not time_limits_supported(), reason="needs POSIX setitimer")
def test_timeout_in_a_worker_is_inconclusive(tmp_path, capsys, monkeypatch):
    kind = KINDS["type"]
    original = kind.check
    monkeypatch.setattr(kind, "check", lambda ctx, stated: time.sleep(60) or original(ctx, stated))
    path = write_toml(tmp_path, TIMEOUT_PAPER, "tiny.toml")
    start = time.monotonic()
    doc = same_both_ways(tmp_path, capsys, [path], "--max-seconds-per-claim", "0.3")
    assert time.monotonic() - start < 30                  # the worker's alarm fired, no 60 s sleep
    claims = {c["id"]: c for c in doc["papers"][0]["claims"]}
    assert claims["type"]["verdict"] == "inconclusive"
    assert "--max-seconds-per-claim" in " ".join(claims["type"]["evidence"])
    assert claims["dd4-c1"]["verdict"] == claims["b3-c2"]["verdict"] == "verified"
    assert [f["scheme"] for f in doc["papers"][0]["facts"]] == ["b3"]   # dd4 went with the timeout


@needs_fork
def test_internal_error_in_a_worker_exits_3_naming_the_claim(tmp_path, capsys, monkeypatch):
    def broken(ctx, stated):
        raise ZeroDivisionError("a bug")
    monkeypatch.setattr(KINDS["type"], "check", broken)
    path = write_toml(tmp_path, TIMEOUT_PAPER, "tiny.toml")
    for extra in ((), ("--debug",)):
        status, err, doc, _ = check(capsys, [path], "--quiet", "--jobs", "2", *extra, out=tmp_path)
        assert status == 3 and doc is None, err
        assert "tiny.toml: claim type: internal error in the 'type' checker: ZeroDivisionError: a bug" in err
    assert "Traceback" in err                             # --debug: the worker's traceback


def test_progress_lines_one_per_claim(tmp_path, capsys):
    status, err, _, _ = check(capsys, [FIXTURE], "--jobs", "2", out=tmp_path)
    claims = len(json.loads((tmp_path / "v.json").read_text())["papers"][0]["claims"])
    assert status == 0, err
    assert "fixture.toml: " in err
    numbers = re.findall(rf"\[\s*(\d+)/{claims}\] fixture ", err)
    assert sorted(map(int, numbers)) == list(range(1, claims + 1))


def test_input_error_before_any_work(tmp_path, capsys):
    bad = write_toml(tmp_path, paper_toml() + claims_toml(("no-such-kind", "{ a = 1 }")), "bad.toml")
    status, err, doc, _ = check(capsys, [FIXTURE, bad], "--jobs", "2", out=tmp_path)
    assert status == 2 and doc is None, err
    assert "bad.toml: claim c0: field 'kind'" in err and "[" not in err.split("bad.toml")[0]


@pytest.mark.parametrize("value", ["0", "-2"])
def test_jobs_below_one_exits_2(tmp_path, capsys, value):
    status, err, doc, _ = check(capsys, [FIXTURE], "--jobs", value, out=tmp_path)
    assert status == 2 and doc is None and "--jobs must be >= 1" in err


@pytest.mark.parametrize("value", ["two", "1.5", ""])
def test_jobs_not_an_integer_exits_2(tmp_path, capsys, value):
    with pytest.raises(SystemExit) as stop:
        main(["check", str(FIXTURE), "--jobs", value])
    assert stop.value.code == 2
    assert "argument --jobs: invalid int value" in capsys.readouterr().err


def test_readme_commands_document_jobs():
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    commands = readme.split("## Commands", 1)[1].split("\n## ", 1)[0]
    usage = commands.split("```", 2)[1]
    assert "[--jobs N]" in usage
    assert "--jobs N" in commands.split("```", 2)[2]         # and a sentence says what it does


def test_spawned_workers_load_the_files_again(tmp_path, capsys, monkeypatch):
    """The start method of platforms without fork: the same JSON as --jobs 1."""
    from verify.claims import engine
    monkeypatch.setattr(engine, "_pool_context", lambda: multiprocessing.get_context("spawn"))
    same_both_ways(tmp_path, capsys, [FIXTURE])
