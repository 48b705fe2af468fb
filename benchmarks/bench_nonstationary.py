"""Benchmark (not a test): the whole audit of the non-stationary Siddiqi-Younis paper
(issue 4 target: <= 60 s), and the slowest claims."""
from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from verify.claims.engine import audit  # noqa: E402
from verify.core.loader import load_paper  # noqa: E402


def main() -> int:
    start = time.perf_counter()
    result = audit(load_paper(ROOT / "schemes" / "siddiqi-younis.toml"))
    total = time.perf_counter() - start
    slowest = sorted(result.outcomes, key=lambda o: -o.seconds)[:5]
    print(f"siddiqi-younis: {len(result.outcomes)} claims in {total:.2f} s (target <= 60 s)")
    for o in slowest:
        print(f"  {o.claim.id:28s} {o.seconds:6.2f} s  {o.result.verdict.value}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
