"""The limits on the command line: --max-seconds-per-claim and the search budgets reach the
claims (inconclusive, exit 0), and bad values are bad input (exit 2)."""
from __future__ import annotations

import json
import time

import pytest
from helpers import claim_toml, paper_toml, scheme_toml

from verify.claims.base import KINDS
from verify.cli import main
from verify.core.limits import time_limits_supported

PAPER = (paper_toml("tiny", "A tiny paper", "tiny.txt")
         + scheme_toml("w13", mask="[-13, 0, 45, 64, 45, 0, -13]/64", lowest=-3)
         + claim_toml("contractivity", "{ difference = 2, contractive = false }", "w13", cid="not-contractive")
         + claim_toml("type", '{ type = "interpolating" }', "w13", cid="type"))


def run(tmp_path, capsys, *argv):
    path = tmp_path / "p.toml"
    path.write_text(PAPER)
    out = tmp_path / "v.json"
    status = main(["check", str(path), "--quiet", "--json", str(out), *argv])
    err = capsys.readouterr().err
    verdicts = ({c["id"]: c for c in json.loads(out.read_text())["papers"][0]["claims"]}
                if out.exists() else None)
    return status, err, verdicts


@pytest.mark.parametrize("value", ["0", "-1", "nan"])
def test_bad_time_limit_exits_2(tmp_path, capsys, value):
    status, err, _ = run(tmp_path, capsys, "--max-seconds-per-claim", value)
    assert status == 2 and "--max-seconds-per-claim must be > 0" in err


@pytest.mark.skipif(not time_limits_supported(), reason="needs POSIX setitimer")
def test_time_limit_on_the_command_line(tmp_path, capsys, monkeypatch):
    kind = KINDS["type"]
    original = kind.check
    monkeypatch.setattr(kind, "check", lambda ctx, stated: time.sleep(60) or original(ctx, stated))
    status, err, verdicts = run(tmp_path, capsys, "--max-seconds-per-claim", "0.2")
    assert status == 0, err
    assert verdicts["type"]["verdict"] == "inconclusive"
    assert "--max-seconds-per-claim" in " ".join(verdicts["type"]["evidence"])
    assert verdicts["not-contractive"]["verdict"] == "verified"


def test_budget_flags_reach_the_claims(tmp_path, capsys):
    status, err, verdicts = run(tmp_path, capsys, "--max-steps", "4", "--max-word-length", "1")
    assert status == 0, err
    assert verdicts["not-contractive"]["verdict"] == "inconclusive"
    assert "--max-word-length" in " ".join(verdicts["not-contractive"]["evidence"])
    status, err, verdicts = run(tmp_path, capsys, "--max-steps", "4", "--max-word-length", "2")
    assert verdicts["not-contractive"]["verdict"] == "verified"
