"""Benchmark (not a test): certified Hoelder enclosures of every catalogue scheme and of
the schemes of the audited papers, and of the Dubuc-Deslauriers 2n-point schemes, with the
time and the width of each; beside each DD scheme, a numpy float brute force over products
of length <= 8 (the uncertified tool a user would write).

Targets: issue 3, every catalogue enclosure exact or of width <= 1e-10 in <= 10 s in total;
issue 16, DD 2n-point n = 2..8 certified to width <= 1e-9 (or exact), each <= 5 s, all <= 20 s.
"""
from __future__ import annotations

import itertools
import math
import sys
import time
from fractions import Fraction
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from verify.analysis.holder import _pieces, holder_exponent  # noqa: E402
from verify.core.laurent import Laurent  # noqa: E402
from verify.core.loader import load_paper  # noqa: E402

# (file, scheme, parameter values): each scheme at the parameters the papers use
CASES = [
    ("ko2007.toml", "dd4", {}), ("ko2007.toml", "weissman6", {"theta": "3/256"}),
    ("ko2007.toml", "dfh4", {}), ("ko2007.toml", "hassan3", {"a": "-1/15"}),
    ("ko2007.toml", "hassan4", {"mu": "1/11"}), ("ko2007.toml", "ko", {}),
    ("siddiqi-rehan.toml", "chaikin", {}), ("siddiqi-rehan.toml", "sr6", {}),
]


def dubuc_deslauriers(n: int) -> Laurent:
    """The 2n-point mask: a_0 = 1, a_{1-2x} = the Lagrange weight of node x at 1/2, x = -n+1..n."""
    nodes = range(-n + 1, n + 1)
    coeffs = {0: Fraction(1)}
    for x in nodes:
        w = Fraction(1)
        for y in nodes:
            if y != x:
                w *= Fraction(1, 2) - y
                w /= x - y
        coeffs[1 - 2 * x] = w
    return Laurent.from_dict(coeffs)


def float_brute_force(a: Laurent, m: int, max_length: int = 8) -> tuple[float, float, float]:
    """(seconds, alpha_low, alpha_high) of the float brute force: max rho^(1/L) and min
    ||.||^(1/L) over products of length <= max_length; no rounding is controlled."""
    import numpy as np
    n, mats, _ = _pieces(a, m)
    start = time.perf_counter()
    M = [np.array([[float(t[i, j]) for j in range(t.ncols())] for i in range(t.nrows())]) for t in mats]
    lo, hi = 0.0, math.inf
    for length in range(1, max_length + 1):
        norm = 0.0
        for w in itertools.product(range(m), repeat=length):
            P = M[w[0]]
            for e in w[1:]:
                P = M[e] @ P
            lo = max(lo, float(np.max(np.abs(np.linalg.eigvals(P)))) ** (1 / length))
            norm = max(norm, float(np.abs(P).sum(axis=1).max()))
        hi = min(hi, norm ** (1 / length))
    seconds = time.perf_counter() - start
    return seconds, (n - 1) - math.log(hi, m), (n - 1) - math.log(lo, m)


def _row(label: str, seconds: float, h) -> str:
    shown = f"{h.exact_form} = {h.lower}" if h.exact_form is not None else f"[{h.lower.lower()}, {h.upper.upper()}]"
    width = "exact" if h.exact_form is not None else f"{h.width:.2e}"
    return f"{label:<22} {seconds:>8.3f} {width:>10}  {shown}"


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
        print(_row(key + "".join(f" {k}={v}" for k, v in at.items()), seconds, h))
    print(f"total {total:.2f} s")
    dd_total = 0.0
    for n in range(2, 9):
        a = dubuc_deslauriers(n)
        start = time.perf_counter()
        h = holder_exponent(a, 2)
        seconds = time.perf_counter() - start
        dd_total += seconds
        print(_row(f"DD {2 * n}-point", seconds, h))
        fs, flo, fhi = float_brute_force(a, 2)
        print(f"{'  float, L <= 8':<22} {fs:>8.3f} {fhi - flo:>10.2e}  [{flo:.12f}, {fhi:.12f}] (uncertified)")
    print(f"DD total {dd_total:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
