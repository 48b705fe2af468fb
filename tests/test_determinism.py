"""Reports do not depend on the hash seed: `check schemes --no-timing` run under two values of
PYTHONHASHSEED writes byte-identical JSON and HTML (set or dict ordering leaking into a
report would show up here)."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_reports_are_byte_identical_across_hash_seeds(tmp_path):
    runs = {}
    for seed in ("0", "12345"):          # both at once: the two cores do them in parallel
        env = dict(os.environ, PYTHONHASHSEED=seed,
                   PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
        out = tmp_path / seed
        runs[seed] = (out, subprocess.Popen(
            [sys.executable, "-m", "verify", "check", "schemes", "--quiet", "--no-timing",
             "--json", str(out / "v.json"), "--html", str(out / "index.html")],
            cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True))
    for seed, (out, proc) in runs.items():
        stdout, stderr = proc.communicate(timeout=600)
        assert proc.returncode == 0, stderr
    (a, _), (b, _) = runs.values()
    assert (a / "v.json").read_bytes() == (b / "v.json").read_bytes()
    assert (a / "index.html").read_bytes() == (b / "index.html").read_bytes()
    doc = json.loads((a / "v.json").read_text())
    assert doc["summary"]["claims"] > 100
    assert all(c["seconds"] is None for p in doc["papers"] for c in p["claims"])
