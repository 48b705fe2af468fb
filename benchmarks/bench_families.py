"""Benchmark (not a test): certify C^2 of Weissman's 6-point family for every theta in
(0, 0.02) (issue 6 target: <= 30 s), and the widest range the same method reaches; then the
optimality coverings of the two ternary families of Ko-Lee-Yoon (2007), on the claimed
ranges and on [-1, 1]."""
from __future__ import annotations

import sys
import time
from pathlib import Path

import flint

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from verify.analysis.families import certify_smoothness_range  # noqa: E402
from verify.analysis.optimality import cover_optimality, exponent_at  # noqa: E402
from verify.core.laurent import Laurent  # noqa: E402
from verify.core.loader import load_paper  # noqa: E402


def main() -> int:
    scheme = load_paper(ROOT / "schemes" / "ko2007.toml").schemes["weissman6"]
    family = Laurent.from_scheme(scheme, "theta")
    for lo, hi in [((0, 1), (1, 50)), ((0, 1), (1, 20))]:
        start = time.perf_counter()
        r = certify_smoothness_range(family, 2, 2, flint.fmpq(*lo), flint.fmpq(*hi), True, True)
        seconds = time.perf_counter() - start
        print(f"C^2 on ({flint.fmpq(*lo)}, {flint.fmpq(*hi)}): {seconds:.3f} s, "
              f"{r.intervals_examined} pieces examined; certified {[(str(a), str(b)) for a, b in r.merged()]}"
              + ("" if r.complete else f"; {len(r.failed)} pieces not certified"))
    paper = load_paper(ROOT / "schemes" / "ko2007.toml")
    for key, name, value, ranges in [("hassan3", "a", (-1, 15), [((-1, 9), (0, 1)), ((-1, 1), (1, 1))]),
                                     ("hassan4", "mu", (1, 11), [((1, 15), (1, 9)), ((-1, 1), (1, 1))])]:
        scheme = paper.schemes[key]
        family = Laurent.from_scheme(scheme, name)
        for lo, hi in ranges:
            start = time.perf_counter()
            h = exponent_at(family, scheme.arity, flint.fmpq(*value))
            c = cover_optimality(family, scheme.arity, flint.fmpq(*value), h, flint.fmpq(*lo),
                                 flint.fmpq(*hi), False, False)
            seconds = time.perf_counter() - start
            print(f"optimality of {key} {name} = {flint.fmpq(*value)} on ({flint.fmpq(*lo)}, "
                  f"{flint.fmpq(*hi)}): {seconds:.3f} s, {c.intervals_examined} pieces examined, "
                  + ("covered" if c.complete else f"{len(c.failed)} pieces not covered"))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
