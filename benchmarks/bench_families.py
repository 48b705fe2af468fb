"""Benchmark (not a test): certify C^2 of Weissman's 6-point family for every theta in
(0, 0.02) (issue 6 target: <= 30 s), and the widest range the same method reaches."""
from __future__ import annotations

import sys
import time
from pathlib import Path

import flint

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from verify.analysis.families import PolyLaurent, certify_smoothness_range  # noqa: E402
from verify.core.loader import load_paper  # noqa: E402


def main() -> int:
    scheme = load_paper(ROOT / "schemes" / "ko2007.toml").schemes["weissman6"]
    family = PolyLaurent.from_scheme(scheme, "theta")
    for lo, hi in [((0, 1), (1, 50)), ((0, 1), (1, 20))]:
        start = time.perf_counter()
        r = certify_smoothness_range(family, 2, 2, flint.fmpq(*lo), flint.fmpq(*hi), True, True)
        seconds = time.perf_counter() - start
        print(f"C^2 on ({flint.fmpq(*lo)}, {flint.fmpq(*hi)}): {seconds:.3f} s, "
              f"{r.intervals_examined} pieces examined; certified {[(str(a), str(b)) for a, b in r.merged()]}"
              + ("" if r.complete else f"; {len(r.failed)} pieces not certified"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
