"""Benchmark (not a test): certified Hoelder enclosures of every catalogue scheme and of
the schemes of the audited papers, with the time and the width of each.

Target (issue 3): every enclosure exact or of width <= 1e-10, in <= 10 s in total.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from verify.analysis.holder import holder_exponent  # noqa: E402
from verify.core.loader import load_paper  # noqa: E402

# (file, scheme, parameter values): each scheme at the parameters the papers use
CASES = [
    ("ko2007.toml", "dd4", {}), ("ko2007.toml", "weissman6", {"theta": "3/256"}),
    ("ko2007.toml", "dfh4", {}), ("ko2007.toml", "hassan3", {"a": "-1/15"}),
    ("ko2007.toml", "hassan4", {"mu": "1/11"}), ("ko2007.toml", "ko", {}),
    ("siddiqi-rehan.toml", "chaikin", {}), ("siddiqi-rehan.toml", "sr6", {}),
]


def main() -> int:
    import sympy
    total = 0.0
    print(f"{'scheme':<22} {'seconds':>8} {'width':>10}  exponent")
    for file, key, at in CASES:
        paper = load_paper(ROOT / "schemes" / file)
        scheme = paper.schemes[key]
        a = scheme.laurent({k: sympy.Rational(v) for k, v in at.items()})
        start = time.perf_counter()
        h = holder_exponent(a, scheme.arity)
        seconds = time.perf_counter() - start
        total += seconds
        label = key + "".join(f" {k}={v}" for k, v in at.items())
        shown = f"{h.exact_form} = {h.lower}" if h.exact_form is not None else f"[{h.lower.lower()}, {h.upper.upper()}]"
        width = "exact" if h.exact_form is not None else f"{h.width:.2e}"
        print(f"{label:<22} {seconds:>8.3f} {width:>10}  {shown}")
    print(f"total {total:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
