"""Benchmark (not a test): exact ||((1/3) S_3)^L||_inf of the Ko-Lee-Yoon mask, L = 1..14,
against a plain sympy implementation of the same norm and the previous engine (the whole
L-step symbol in fmpz_poly, |coefficients| summed per class in Python), and the whole audit
of the paper.

Run with ``make bench``.  Targets: >= 50x faster than sympy at L = 8, L = 12 in under 2 s
(issue 2); L = 14 in <= 3 s and <= 500 MiB peak RSS (issue 16). Times are medians of three
runs (one for the previous engine at L >= 13); peak RSS is ru_maxrss of a fresh process that
computes only that norm (the interpreter and imports included, shown as the 'idle' row).
"""
from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import flint
import sympy

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from verify.analysis.norms import iterated_norm  # noqa: E402
from verify.analysis.symbol import difference_mask  # noqa: E402
from verify.claims.engine import audit  # noqa: E402
from verify.core.laurent import Laurent  # noqa: E402
from verify.core.loader import load_paper  # noqa: E402

KO = [-35, -81, -55, 231, 729, 1155, 1155, 729, 231, -55, -81, -35]


def sympy_norm(coeffs: list[sympy.Rational], lowest: int, m: int, steps: int) -> sympy.Rational:
    """The baseline: b^[L](z) = prod_j b(z^(m^j)) with sympy Poly, then residue-class sums."""
    z = sympy.Symbol("z")
    b = sympy.Poly(sum(c * z ** i for i, c in enumerate(coeffs)), z, domain="QQ")  # z^-lowest b
    product = sympy.Poly(1, z, domain="QQ")
    for j in range(steps):
        product = product * b.compose(sympy.Poly(z ** (m ** j), z))
    modulus = m ** steps
    offset = lowest * (modulus - 1) // (m - 1)
    sums: dict[int, sympy.Rational] = {}
    for (power,), c in product.terms():
        r = (power + offset) % modulus
        sums[r] = sums.get(r, sympy.Integer(0)) + abs(c)
    return max(sums.values())


def previous_norm(b: Laurent, m: int, steps: int) -> flint.fmpq:
    """The engine before issue 16: the whole b^[L] in fmpz_poly, per-class sums of fmpz."""
    modulus = m ** steps
    numer, denom = b.integer_form()
    product = numer
    for _ in range(1, steps):
        product = numer * product.inflate(m)
    coeffs = [abs(c) for c in product.coeffs()]
    coeffs.extend([flint.fmpz(0)] * ((-len(coeffs)) % modulus))
    rows = [coeffs[i:i + modulus] for i in range(0, len(coeffs), modulus)]
    return flint.fmpq(max(sum(col, flint.fmpz(0)) for col in zip(*rows)), denom ** steps)


def measure_in_subprocess(which: str, steps: int, repeat: int) -> tuple[float, float, str]:
    """(median seconds, peak RSS MiB, norm) of one norm computed in a fresh process."""
    code = (f"import sys; sys.path.insert(0, {str(ROOT)!r}); import benchmarks.bench_norms as b; "
            f"b.print_measure({which!r}, {steps}, {repeat})")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.split()
    return float(out[0]), float(out[1]), out[2]


def print_measure(which: str, steps: int, repeat: int) -> None:
    import resource
    b = ko_third_difference()
    fn = {"engine": lambda: iterated_norm(b, 3, steps).value,
          "previous": lambda: previous_norm(b, 3, steps), "idle": lambda: flint.fmpq(0)}[which]
    value, seconds = timed(fn, repeat)
    print(seconds, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024, value)


def baseline_in_subprocess(ground_types: str, max_steps: int) -> dict[int, float]:
    """Time the sympy baseline with the given SYMPY_GROUND_TYPES (fixed at sympy import)."""
    env = dict(os.environ, SYMPY_GROUND_TYPES=ground_types)
    code = (f"import sys; sys.path.insert(0, {str(ROOT)!r}); import benchmarks.bench_norms as b; "
            f"b.print_baseline({max_steps})")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         check=True).stdout
    return {int(L): float(t) for L, t in (line.split() for line in out.splitlines())}


def print_baseline(max_steps: int) -> None:
    b = ko_third_difference()
    coeffs = [sympy.Rational(int(c.p), int(c.q)) for c in b.coeffs()]
    for L in range(1, max_steps + 1):
        start = time.perf_counter()
        sympy_norm(coeffs, b.low, 3, L)
        print(L, time.perf_counter() - start)


def ko_third_difference() -> Laurent:
    return difference_mask(Laurent.from_coeffs(KO, -6) / 1296, 3, 3) / 3


def timed(fn, repeat=3):
    """(value, median seconds of ``repeat`` runs)."""
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        value = fn()
        times.append(time.perf_counter() - start)
    return value, statistics.median(times)


def main() -> int:
    b = ko_third_difference()
    coeffs = [sympy.Rational(int(c.p), int(c.q)) for c in b.coeffs()]
    plain = baseline_in_subprocess("python", 8)
    print("exact ||((1/3) S_3)^L||_inf of the Ko-Lee-Yoon mask")
    print("baseline: sympy Poly over QQ; 'flint' = sympy's default ground types with python-flint "
          "installed, 'python' = SYMPY_GROUND_TYPES=python (plain sympy); 'previous' = the engine "
          "before issue 16 (whole L-step symbol, Python sums per class)")
    _, idle, _ = measure_in_subprocess("idle", 1, 1)
    print(f"peak RSS of a process that only imports: {idle:.0f} MiB")
    print(f"{'L':>3} {'engine s':>9} {'MiB':>5} {'previous s':>11} {'MiB':>6} {'x prev':>7} "
          f"{'sympy(flint) s':>15} {'sympy(python) s':>16} {'x flint':>8} {'x python':>9}  norm")
    for L in range(1, 15):
        if L >= 9:                       # fresh processes: peak RSS per norm
            engine, rss, value_text = measure_in_subprocess("engine", L, 3)
            previous, prev_rss, prev_text = measure_in_subprocess("previous", L, 3 if L < 13 else 1)
            assert value_text == prev_text, "engine and previous engine disagree"
            value = flint.fmpq(*map(int, value_text.split("/")))
            mem = f"{rss:>5.0f} {previous:>11.4f} {prev_rss:>6.0f} {previous / engine:>6.1f}x"
        else:
            value, engine = timed(lambda: iterated_norm(b, 3, L).value)
            previous = timed(lambda: previous_norm(b, 3, L))[1]
            assert value == previous_norm(b, 3, L), "engine and previous engine disagree"
            mem = f"{'-':>5} {previous:>11.4f} {'-':>6} {previous / engine:>6.1f}x"
        if L <= 8:
            ref, base = timed(lambda: sympy_norm(coeffs, b.low, 3, L), repeat=1)
            assert sympy.Rational(int(value.p), int(value.q)) == ref, "engine and sympy disagree"
            print(f"{L:>3} {engine:>9.4f} {mem} {base:>15.4f} {plain[L]:>16.4f} {base / engine:>7.0f}x "
                  f"{plain[L] / engine:>8.0f}x  {float(value):.6e}")
        else:
            print(f"{L:>3} {engine:>9.4f} {mem} {'-':>15} {'-':>16} {'-':>8} {'-':>9}  {float(value):.6e}")
    paper = load_paper(ROOT / "schemes" / "ko2007.toml")
    _, seconds = timed(lambda: audit(load_paper(ROOT / "schemes" / "ko2007.toml")), repeat=1)
    print(f"whole audit of {paper.file} ({len(paper.claims)} claims): {seconds:.2f} s")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
