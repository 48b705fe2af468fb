"""Benchmark (not a test): certify C^2 of Weissman's 6-point family for every theta in
(0, 0.02) (issue 6 target: <= 30 s), and the widest range the same method reaches; C^1 of the
4-point family [-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w] on (0, 19/100) (issue 16 target: <= 1 s)
beside the previous implementation (a Sturm sequence built per question, kept below), three
runs each, medians, with the certificates compared; then the optimality coverings of the two
ternary families of Ko-Lee-Yoon (2007), on the claimed ranges and on [-1, 1]."""
from __future__ import annotations

import itertools
import statistics
import sys
import time
from pathlib import Path

import flint

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from verify.analysis import families  # noqa: E402
from verify.analysis.families import RangeResult, certify_smoothness_range  # noqa: E402
from verify.analysis.norms import iterated_symbol  # noqa: E402
from verify.analysis.optimality import cover_optimality, exponent_at  # noqa: E402
from verify.analysis.symbol import NotDivisible, difference_scheme, residue_classes, submask_sums  # noqa: E402
from verify.core.laurent import QQ_T, Laurent  # noqa: E402
from verify.core.loader import load_paper  # noqa: E402

X = flint.fmpq_poly([0, 1])


# ----------------------------------------------------------------- the previous implementation
def old_sturm_count(p, lo, hi) -> int:
    p = families._squarefree(p)
    if p.degree() <= 0:
        return 0
    seq = [p, p.derivative()]
    while True:
        r = -(seq[-2] % seq[-1])
        if r.is_zero():
            break
        seq.append(r)
    return families._sign_changes(seq, lo) - families._sign_changes(seq, hi)


def old_sign_on(p, lo, hi):
    if p.is_zero():
        return 0
    if old_sturm_count(families._strip_end_roots(p, lo, hi), lo, hi):
        return None
    return 1 if p((lo + hi) / 2) > 0 else -1


def old_positive_on(g, lo, hi, zero_ok_lo, zero_ok_hi) -> bool:
    if g.is_zero():
        return False
    if zero_ok_lo:
        while g(lo) == 0:
            g = g // (X - lo)
    if zero_ok_hi:
        while g(hi) == 0:
            g = g // (hi - X)
    if g(lo) <= 0 or g(hi) <= 0:
        return False
    return old_sturm_count(g, lo, hi) == 0


def old_norm_below_one(bl, modulus, lo, hi, open_lo, open_hi, max_patterns=3):
    mid = (lo + hi) / 2
    classes = []
    for terms in residue_classes(bl, modulus).values():
        at_mid = sum((abs(c(mid)) for c in terms.values()), flint.fmpq(0))
        if at_mid >= 1:
            return False
        classes.append((at_mid, list(terms.values())))
    classes.sort(key=lambda entry: entry[0], reverse=True)
    for _, coeffs in classes:
        fixed, loose = flint.fmpq_poly([]), []
        for c in coeffs:
            s = old_sign_on(c, lo, hi)
            if s is None:
                loose.append(c)
            else:
                fixed = fixed + c * s
        if len(loose) > max_patterns:
            return None
        for signs in itertools.product((1, -1), repeat=len(loose)):
            g = 1 - fixed - sum((c * s for c, s in zip(loose, signs)), flint.fmpq_poly([]))
            if not old_positive_on(g, lo, hi, open_lo, open_hi):
                return None if loose else False
    return True


def old_certify_smoothness_range(a, m, k, lo, hi, open_lo, open_hi, max_steps=8,
                                 min_width=flint.fmpq(1, 10 ** 6), max_intervals=120, max_classes=2 ** 12):
    result = RangeResult("t", k + 1)
    if any(s != 1 for s in submask_sums(a, m)):
        result.failed.append((lo, hi, "the sub-mask sums are not identically 1 in the parameter"))
        return result
    try:
        b = difference_scheme(a, m, k + 1)
    except NotDivisible:
        result.failed.append((lo, hi, "not divisible"))
        return result
    powers: dict = {}
    queue = [(flint.fmpq(lo), flint.fmpq(hi), open_lo, open_hi)]
    while queue:
        a_lo, a_hi, o_lo, o_hi = queue.pop(0)
        result.intervals_examined += 1
        done = False
        for L in range(1, max_steps + 1):
            if m ** L > max_classes:
                break
            if L not in powers:
                powers[L] = iterated_symbol(b, m, L)
            if old_norm_below_one(powers[L], m ** L, a_lo, a_hi, o_lo, o_hi):
                result.certified.append((a_lo, a_hi, L))
                done = True
                break
        if done:
            continue
        if a_hi - a_lo > min_width and result.intervals_examined + len(queue) < max_intervals:
            mid = (a_lo + a_hi) / 2
            queue.append((a_lo, mid, o_lo, False))
            queue.append((mid, a_hi, False, o_hi))
        else:
            result.failed.append((a_lo, a_hi, f"no L <= {max_steps} certifies this piece"))
    result.failed.sort(key=lambda piece: piece[0])
    return result


# ----------------------------------------------------------------- the figures
def four_point_range(repeats: int = 3) -> None:
    """Old and new on the same range, alternating, each new run with a cold root cache."""
    half = flint.fmpq(1, 2)
    family = Laurent.from_dict({-3: -X, -1: half + X, 0: flint.fmpq_poly([1]), 1: half + X, 3: -X}, QQ_T)
    args = (family, 2, 1, flint.fmpq(0), flint.fmpq(19, 100), True, True)
    times: dict[str, list[float]] = {"old": [], "new": []}
    results = {}
    for _ in range(repeats):
        for name, run in (("old", old_certify_smoothness_range), ("new", certify_smoothness_range)):
            families._ROOTS.clear()
            start = time.perf_counter()
            results[name] = run(*args)
            times[name].append(time.perf_counter() - start)
    old, new = (statistics.median(times[n]) for n in ("old", "new"))
    same = all(getattr(results["old"], f) == getattr(results["new"], f)
               for f in ("certified", "failed", "intervals_examined"))
    r = results["new"]
    print(f"4-point C^1 on (0, 19/100): new {new:.3f} s, previous {old:.3f} s (medians of {repeats}, "
          f"x{old / new:.1f}); {r.intervals_examined} pieces examined, certified "
          f"{[(str(a), str(b)) for a, b in r.merged()]}, {len(r.failed)} pieces not certified; "
          f"certificates {'identical' if same else 'DIFFER'}")


def main() -> int:
    four_point_range()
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
