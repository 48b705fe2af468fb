"""The audit of schemes/ is deterministic and its verdicts are the reviewed ones.

Two `check --no-timing` runs in subprocesses, at the same time (the two cores do them in
parallel), under different PYTHONHASHSEED values.  Between them they audit every paper of
schemes/, and the verdicts are compared with baseline/verdicts.json claim by claim, readings
included (two runs of a wrong engine would agree with each other, not with the baseline).

The paper TWICE, and a small file of level-* claims on the level-dependent schemes of
tests/helpers.py (the decisions over sets of h, the code with the most sets, dicts and sympy
orderings), are in both runs, first in one and last in the other: their JSON records and HTML
pages must be byte-identical (set or dict ordering, a hash seed, or state left by the papers
audited before leaking into a report would show up here).  Running a part of the corpus twice
instead of all of it saves about a third of the test's CPU time.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from helpers import LEVEL_HEADER, claims_toml, write_toml

ROOT = Path(__file__).resolve().parents[1]
TWICE = "ko2007.toml"
SEEDS = ("0", "12345")
LEVEL_CLAIMS = claims_toml(
    ("level-factor", "{ divides = false }", "e3"),
    ("level-symmetry", "{ center = 0 }", "e3"),
    ("level-symmetry", "{ center = 0 }", "asym"),
    ("level-symbol", '{ factor = "1 + z", quotient = "(1/2)/z + 1/2 + s" }', "asym"),
    ("level-series", "{ weight = 0, converges = true, norm = true }", "asym"),
    ("nonstationary-support", "{ lower = -1, upper = 1 }", "half"),
    ("level-smoothness", "{ class = 1 }", "e3"),
    ("level-relation", '{ lhs = "c", relation = ">", rhs = "1/2" }', "e3"),
    ("level-limit", '{ of = "s", limit = 0, order = 1 }', "asym"))


def split_corpus(level_file: Path) -> list[list[str]]:
    """TWICE and the level file in both runs (first in one, last in the other), the other
    papers alternately in one run or the other."""
    others = sorted(p.name for p in (ROOT / "schemes").glob("*.toml") if p.name != TWICE)
    twice = [f"schemes/{TWICE}", str(level_file)]
    return [twice + [f"schemes/{name}" for name in others[0::2]],
            [f"schemes/{name}" for name in others[1::2]] + twice[::-1]]


def _start(tmp_path: Path, seed: str, paths: list[str]):
    env = dict(os.environ, PYTHONHASHSEED=seed,
               PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = tmp_path / seed
    proc = subprocess.Popen(
        [sys.executable, "-m", "verify", "check", *paths, "--quiet", "--no-timing",
         "--json", str(out / "v.json"), "--html", str(out / "index.html")],
        cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return out, proc


def verdicts(doc: dict) -> dict[str, str]:
    """{'paper/claim': verdict, 'paper/claim#reading': verdict}, read from the JSON here
    rather than through the engine's own baseline code."""
    out = {}
    for paper in doc["papers"]:
        for claim in paper["claims"]:
            out[f"{paper['id']}/{claim['id']}"] = claim["verdict"]
            for reading in claim.get("readings") or ():
                out[f"{paper['id']}/{claim['id']}#{reading['name']}"] = reading["verdict"]
    return out


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("determinism")
    level_file = write_toml(tmp, LEVEL_HEADER.replace('id = "t"', 'id = "levels"', 1) + LEVEL_CLAIMS, "levels.toml")
    started = [_start(tmp, seed, paths) for seed, paths in zip(SEEDS, split_corpus(level_file))]
    for _, proc in started:
        _, stderr = proc.communicate(timeout=900)
        assert proc.returncode == 0, stderr
    return [(out, json.loads((out / "v.json").read_text())) for out, _ in started]


@pytest.mark.slow
def test_the_verdicts_of_schemes_are_the_baselines(runs):
    current = {}
    for _, doc in runs:
        current.update(verdicts(doc))
        assert all(c["seconds"] is None for p in doc["papers"] for c in p["claims"])
    current = {k: v for k, v in current.items() if not k.startswith("levels/")}
    papers = {p["id"] for _, doc in runs for p in doc["papers"]} - {"levels"}
    assert len(papers) == len(list((ROOT / "schemes").glob("*.toml")))
    baseline = json.loads((ROOT / "baseline" / "verdicts.json").read_text())
    changed = {k: (baseline.get(k), current.get(k)) for k in set(baseline) | set(current)
               if baseline.get(k) != current.get(k)}
    assert not changed, f"(baseline, now) differ: {sorted(changed.items())[:20]}"
    assert len(current) > 200


@pytest.mark.slow
def test_reports_are_byte_identical_across_hash_seeds(runs):
    (a, doc_a), (b, doc_b) = runs
    common = {p["id"] for p in doc_a["papers"]} & {p["id"] for p in doc_b["papers"]}
    assert common == {"ko2007", "levels"}
    # each record as written (its claims in order), serialised in the order of its keys
    records = [{p["id"]: json.dumps(p) for p in doc["papers"] if p["id"] in common} for doc in (doc_a, doc_b)]
    for paper in sorted(common):
        assert records[0][paper] == records[1][paper], paper
    pages = sorted(({f.name for f in a.iterdir()} & {f.name for f in b.iterdir()}) - {"index.html", "v.json"})
    assert len(pages) >= len(common), pages
    for name in pages:
        assert (a / name).read_bytes() == (b / name).read_bytes(), name
