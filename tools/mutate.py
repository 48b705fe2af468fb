"""Mutation testing of the claim engine's soundness.

For every claim of schemes/*.toml the stated value is perturbed (a digit of a rational, a
sign, an exponent, two coefficients swapped, an integer moved by one, a flag or relation
negated; a claimed optimum moved inside its range) and the single mutated claim is re-checked
in-process (loader + engine, nothing rewritten on disk).  A mutant that changes the
mathematics of a *verified* claim states something false, so the engine must not verify it
("killed").  Mutants that cannot be
required to die are excluded with the reason:

- equivalent: the mutated value is the same exact number as the original, or the mutated
  statement holds by an independent computation (Fractions for norms and sub-mask sums;
  for level-dependent weights, sympy evalf at 28 sampled (alpha, k): evidence only, which
  is enough to excuse a mutant, never to verify a claim);
- weaker: implied by the original (C^2 -> C^1, 'at least 3' -> 'at least 2', a rate
  O(3^-2k) -> O(3^-k), a constant lower bound lowered);
- undetermined: a strengthening of an inequality (C^1 -> C^2 may well be true), or a
  mutant of a claim whose original verdict is not 'verified' (a wrong statement can be
  mutated into a right one).

Usage: python tools/mutate.py [--report reports/mutation.txt] [--only PAPER/CLAIM ...]
Exit status 1 when a mutant survives or an unmutated verdict differs from the baseline.
"""
from __future__ import annotations

import argparse
import copy
import dataclasses
import json
import re
import sys
import time
from collections import defaultdict
from fractions import Fraction
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from verify.analysis.stationary import Budget  # noqa: E402
from verify.claims.base import CheckContext  # noqa: E402
from verify.claims.engine import audit, prepare, timed_out  # noqa: E402
from verify.core.errors import InputError  # noqa: E402
from verify.core.expr import ExprError, parse_expr_safe  # noqa: E402
from verify.core.limits import TimeLimitExceeded, time_limit  # noqa: E402
from verify.core.loader import load_paper  # noqa: E402

NEGATIONS = {"interpolating": "approximating", "approximating": "interpolating",
             "< 1": ">= 1", ">= 1": "< 1", "> 1": "<= 1", "<= 1": "> 1",
             "smaller": "larger", "larger": "smaller", "natural": "standard",
             "standard": "natural"}
# fields whose mutants cannot be required to die: no mathematical content, or thresholds
SKIP_FIELDS = {"reason", "check_steps", "compare_with", "parameter", "peers", "smoothness",
               "scheme", "n", "scheme_n", "maximal"}


@dataclasses.dataclass
class Mutant:
    paper: str
    claim: str
    field: str
    operator: str
    original: object
    mutated: object
    stated: dict
    status: str = ""             # killed | survived | excluded
    verdict: str = ""
    reason: str = ""


# ----------------------------------------------------------------------------- operators
def _digit_change(text: str) -> str | None:
    """The first digit d of a numeral -> d + 1 (9 -> 8)."""
    m = re.search(r"\d", text)
    if not m:
        return None
    d = int(m.group())
    return text[:m.start()] + str(d + 1 if d < 9 else 8) + text[m.end():]


def _exponent_change(text: str) -> str | None:
    m = re.search(r"(\^|\*\*)\s*\(?(-?\d+)", text)
    if not m:
        return None
    return text[:m.start(2)] + str(int(m.group(2)) + 1) + text[m.end(2):]


def string_mutants(text: str):
    out = []
    if (t := _digit_change(text)) is not None:
        out.append(("digit", t))
    out.append(("sign", f"-({text})"))
    if (t := _exponent_change(text)) is not None:
        out.append(("exponent", t))
    return out


def value_mutants(value):
    """(operator, mutated value) pairs for one TOML value."""
    if isinstance(value, bool):
        return [("flip", not value)]
    if isinstance(value, int):
        return [("plus-one", value + 1), ("minus-one", value - 1)] + (
            [("sign", -value)] if value else [])
    if isinstance(value, str):
        if value in NEGATIONS:
            return [("negate", NEGATIONS[value])]
        if value == "exactly" or value == "at-least" or value == "higher":
            return []
        return string_mutants(value)
    if isinstance(value, dict) and set(value) == {"approx"}:
        t = _digit_change(value["approx"])
        return [("approx-digit", {"approx": t})] if t else []
    if isinstance(value, list) and value and all(not isinstance(v, (dict, list)) for v in value):
        out = []
        for i in range(len(value) - 1):           # the first two unequal entries swapped
            j = next((j for j in range(i + 1, len(value)) if value[j] != value[i]), None)
            if j is not None:
                swapped = list(value)
                swapped[i], swapped[j] = swapped[j], swapped[i]
                out.append(("swap", swapped))
                break
        for op, v in value_mutants(value[0]):     # the first entry perturbed
            if op in ("digit", "plus-one", "sign"):
                out.append((f"entry-{op}", [v] + list(value[1:])))
        return out
    return []


def kind_mutants(claim, field, value):
    """Mutants that stay inside what the kind accepts: an optimum moved by 1/8 of its distance
    to each end of the claimed range (the generic digit and sign mutants leave the range)."""
    if claim.kind != "optimal-parameter" or field != "value" or not claim.domain:
        return []
    (dom,) = claim.domain.values()
    v = _exact(value)
    if v is None:
        return []
    return [(f"nudge-{side}", str(v + (end - v) / 8)) for side, end in (("down", dom.lower), ("up", dom.upper))]


def leaves(stated, prefix=""):
    """(path, value) of every mutable field; lists of scalars are one leaf."""
    if isinstance(stated, dict) and set(stated) != {"approx"}:
        for k, v in stated.items():
            yield from leaves(v, f"{prefix}.{k}" if prefix else k)
    elif isinstance(stated, list) and any(isinstance(v, (dict, list)) for v in stated):
        for i, v in enumerate(stated):
            yield from leaves(v, f"{prefix}[{i}]")
    else:
        yield prefix, stated


def set_path(stated, path, value):
    out = copy.deepcopy(stated)
    parts = re.findall(r"[^.\[\]]+|\[\d+\]", path)
    target = out
    for p in parts[:-1]:
        target = target[int(p[1:-1])] if p.startswith("[") else target[p]
    last = parts[-1]
    if last.startswith("["):
        target[int(last[1:-1])] = value
    else:
        target[last] = value
    return out


# ----------------------------------------------------------------------------- classification
def _exact(v):
    if isinstance(v, bool):
        return None
    if isinstance(v, int):
        return v
    if isinstance(v, str):
        try:
            return parse_expr_safe(v, {"k": __import__("sympy").Symbol("k"),
                                       "S": __import__("sympy").Symbol("S"),
                                       "x": __import__("sympy").Symbol("x"),
                                       "w": __import__("sympy").Symbol("w")})
        except ExprError:
            return None
    if isinstance(v, list):
        items = [_exact(x) for x in v]
        return None if any(i is None for i in items) else items
    return None


def exclusion(kind: str, field: str, op: str, original, mutated, stated: dict) -> str | None:
    """Why a mutant need not die (None: it must)."""
    import sympy
    leaf = field.split(".")[-1].split("[")[0]
    if leaf in SKIP_FIELDS or field.startswith("peers"):
        return f"field '{leaf}' has no exact content or is a search threshold"
    a, b = _exact(original), _exact(mutated)
    if a is not None and b is not None:
        same = (all(sympy.simplify(x - y) == 0 for x, y in zip(a, b)) and len(a) == len(b)
                if isinstance(a, list) else sympy.simplify(a - b) == 0)
        if same:
            return "equivalent: the same exact value"
    if op == "swap" and (kind.startswith("lagrange") and leaf == "nodes" or kind == "norm" and leaf == "sums"):
        return f"equivalent: '{leaf}' is a set, its order does not matter"
    if kind == "lagrange-reproduction" and leaf == "degree" and not up_move(op, original):
        return "weaker: implied by the original"
    up = op in ("plus-one", "entry-plus-one") or (op == "sign" and isinstance(original, int)
                                                  and original < 0)
    if kind in ("smoothness", "convergence") and leaf == "class" and not stated.get("maximal"):
        return "undetermined: a higher class may hold too" if up else "weaker: implied by the original"
    if kind == "not-smooth" and leaf == "class":
        return "weaker: implied by the original" if up else "undetermined: a lower class may fail too"
    if kind == "smoothing-factors" and leaf == "at_least":
        return "undetermined: more factors may divide too" if up else "weaker: implied by the original"
    if kind in ("reproduction", "generation") and leaf == "degree" and stated.get("relation") != "exactly":
        return "undetermined: a higher degree may hold too" if up else "weaker: implied by the original"
    if kind == "contractivity" and leaf == "difference":
        return "undetermined: another order may be contractive (or not) too"
    if kind == "norm" and leaf in ("difference", "steps") and "value" not in stated and "sums" not in stated:
        return "undetermined: only a relation is stated, which another order or L may satisfy too"
    if kind == "lagrange-system" and leaf in ("n", "index_sign"):
        return "undetermined: another construction may give a valid mask too"
    if leaf == "relation" and mutated in ("exactly", "at-least"):
        return "undetermined: a different relation"
    if kind == "level-limit" and leaf == "order" and isinstance(a, int) and isinstance(b, int) and b < a:
        return "weaker: a lower rate is implied by the original"
    if kind == "level-relation" and leaf in ("lhs", "rhs") and a is not None and b is not None \
            and a.is_number and b.is_number and stated.get("relation") in ("<", "<=", ">", ">="):
        below = stated["relation"] in ("<", "<=")          # lhs below rhs
        if (leaf == "lhs") == below and b < a or (leaf == "lhs") != below and b > a:
            return "weaker: a looser constant bound is implied by the original"
    return None


def up_move(op, original) -> bool:
    return op in ("plus-one", "entry-plus-one") or (op == "sign" and isinstance(original, int)
                                                    and original < 0)


# ----------------------------------------------------------------------------- oracle
def _divided(a: dict, m: int, n: int):
    """a_n = (m z^(m-1)/(1 + ... + z^(m-1)))^n a by long division over Fractions; None if inexact."""
    for _ in range(n):
        lo, hi = min(a), max(a)
        rem = {i: a.get(i, Fraction(0)) for i in range(lo, hi + 1)}
        q = {}
        for top in range(hi, lo + m - 2, -1):        # divide by 1 + z + ... + z^(m-1)
            c = rem.get(top, Fraction(0))
            if c:
                q[top - (m - 1)] = c
                for t in range(m):
                    rem[top - t] = rem.get(top - t, Fraction(0)) - c
        if any(rem.values()):
            return None
        a = {i + m - 1: m * c for i, c in q.items() if c}
    return a


LEVEL_SAMPLES = [(j, k) for j in range(1, 8) for k in range(4)]   # alpha = j/8 of the range


def level_oracle(paper, claim, stated) -> bool | None:
    """Does a mutated level-relation or level-limit statement hold at sampled (alpha, k)?
    sympy evalf at 30 digits on the weights' formulas: evidence, not proof, and no engine code
    beyond the loader.  None when the statement has anything else in it."""
    import sympy
    scheme = paper.schemes.get(claim.scheme)
    if scheme is None or claim.kind not in ("level-relation", "level-limit") \
            or not getattr(scheme, "weights", None) or len(scheme.parameters) != 1:
        return None
    (param,), (dom,) = scheme.parameters.values(), [d for d in claim.domain.values()] or [None]
    if dom is None:
        return None
    names = {n: sympy.Symbol(n) for n in scheme.weights}
    alpha, k = param.symbol, sympy.Symbol("k")

    def value(text, a, level):
        try:
            e = parse_expr_safe(str(text), {**names, param.name: alpha, "k": k})
        except ExprError:
            return None
        if e.free_symbols - set(names.values()) - {alpha, k}:
            return None
        e = e.subs({names[n]: w for n, w in scheme.weights.items()})
        at = {alpha.name: a, "k": level}                  # the loader's k may carry assumptions
        return e.evalf(30, subs={x: at[x.name] for x in e.free_symbols if x.name in at})

    lo, hi = dom.lower, dom.upper
    if claim.kind == "level-relation":
        ops = {"<": lambda x, y: x < y, "<=": lambda x, y: x <= y, ">": lambda x, y: x > y,
               ">=": lambda x, y: x >= y, "=": lambda x, y: abs(x - y) < 1e-20}
        if stated.get("relation") not in ops:
            return None
        for j, level in LEVEL_SAMPLES:
            a = lo + (hi - lo) * sympy.Rational(j, 8)
            x, y = value(stated["lhs"], a, level), value(stated["rhs"], a, level)
            if x is None or y is None or not (x.is_number and y.is_number):
                return None
            if not ops[stated["relation"]](x, y):
                return False
        return True
    limit, order = stated.get("limit"), stated.get("order", 0)
    if limit is None or not isinstance(order, int):
        return None
    a = lo + (hi - lo) / 2
    errors = []
    for level in (20, 21):
        w, l_ = value(stated["of"], a, level), value(limit, a, level)
        if w is None or l_ is None:
            return None
        errors.append(abs(w - l_))
    if errors[0] > 1e-8:
        return False
    return order == 0 or errors[1] == 0 or errors[0] / errors[1] > 3 ** order * 0.99


def oracle_holds(paper, claim, stated) -> bool | None:
    """Does a mutated norm or submask-sums statement hold?  Plain Fractions, no engine code."""
    scheme = paper.schemes.get(claim.scheme)
    if scheme is None or scheme.parameters or claim.kind not in ("norm", "submask-sums"):
        return None
    a = {i: Fraction(int(c.p), int(c.q)) for i, c in scheme.mask.items()}
    m, n = scheme.arity, int(stated.get("difference", 0))
    if n < 0 or stated.get("steps", 1) != 1:
        return None
    an = _divided(a, m, n)
    if an is None:
        return False                                # a_n does not exist: a false statement

    def frac(v):
        return Fraction(str(_exact(v))) if _exact(v) is not None else None
    if claim.kind == "submask-sums":
        sums = [sum(c for i, c in an.items() if i % m == r) for r in range(m)]
        wanted = [frac(stated["value"])] * m if "value" in stated else [frac(v) for v in stated["values"]]
        return sums == wanted
    scale = Fraction(1, m) if n else Fraction(1)
    classes = [scale * sum(abs(c) for i, c in an.items() if i % m == r) for r in range(m)]
    norm = max(classes)
    ok = True
    if "value" in stated:
        ok &= not isinstance(stated["value"], dict) and frac(stated["value"]) == norm
    if "sums" in stated:
        ok &= sorted({frac(v) for v in stated["sums"]}) == sorted(set(classes))
    if "relation" in stated:
        ok &= {"< 1": norm < 1, "<= 1": norm <= 1, "> 1": norm > 1, ">= 1": norm >= 1}[stated["relation"]]
    return ok


# ----------------------------------------------------------------------------- running
def check_one(paper, claim, stated, budget, cache, max_seconds):
    """The verdict of one claim with a substituted stated table (or 'input-error')."""
    mutated_claim = dataclasses.replace(claim, stated=stated, depends_on=())
    single = dataclasses.replace(paper, claims=[mutated_claim])
    try:
        (item,) = prepare(single)
    except InputError as err:
        return "input-error", str(err)
    ctx = CheckContext(single, mutated_claim, budget, cache)
    try:
        with time_limit(max_seconds):
            result = item.kind.check(ctx, item.stated)
    except TimeLimitExceeded:
        cache.clear()
        result = timed_out(max_seconds)
    return result.verdict.value, ""


def run(files, baseline, only=None, budget=None, max_seconds=60.0, out=print):
    budget = budget or Budget()
    mutants, baseline_diffs = [], []
    for f in files:
        paper = load_paper(f)
        verdicts = {o.claim.id: o.result.verdict.value for o in audit(paper, budget).outcomes}
        for cid, v in verdicts.items():
            key = f"{paper.id}/{cid}"
            if baseline is not None and baseline.get(key) != v:
                baseline_diffs.append(f"{key}: baseline {baseline.get(key)}, now {v}")
        cache: dict = {}
        for claim in paper.claims:
            key = f"{paper.id}/{claim.id}"
            if only and key not in only:
                continue
            if claim.kind == "uncheckable":
                continue
            for field, value in leaves(claim.stated):
                for op, new in value_mutants(value) + kind_mutants(claim, field, value):
                    stated = set_path(claim.stated, field, new)
                    m = Mutant(paper.id, claim.id, field, op, value, new, stated)
                    reason = exclusion(claim.kind, field, op, value, new, claim.stated)
                    if reason is None and verdicts[claim.id] != "verified":
                        reason = f"undetermined: the original verdict is {verdicts[claim.id]}"
                    m.verdict, detail = check_one(paper, claim, stated, budget, cache, max_seconds)
                    if reason is not None:
                        m.status, m.reason = "excluded", reason
                    elif m.verdict == "verified" and oracle_holds(paper, claim, stated):
                        m.status, m.reason = "excluded", ("equivalent: the mutated statement holds "
                                                          "(independent computation over Fractions)")
                    elif m.verdict == "verified" and level_oracle(paper, claim, stated):
                        m.status, m.reason = "excluded", ("equivalent: the mutated statement holds at "
                                                          "28 sampled (alpha, k) (numerical oracle)")
                    elif m.verdict == "verified":
                        m.status = "survived"
                    else:
                        m.status = "killed"
                        m.reason = detail
                    mutants.append(m)
    return mutants, baseline_diffs


def summary(mutants, baseline_diffs) -> str:
    rows = defaultdict(lambda: defaultdict(int))
    for m in mutants:
        rows[m.paper][m.status] += 1
    lines = ["Mutation testing of the claim engine (tools/mutate.py)", "",
             f"{'paper':<24} {'mutants':>8} {'killed':>7} {'survived':>9} {'excluded':>9} {'kill rate':>10}"]
    total = defaultdict(int)
    for paper, r in sorted(rows.items()):
        n = sum(r.values())
        decided = r["killed"] + r["survived"]
        rate = f"{100 * r['killed'] / decided:.1f}%" if decided else "-"
        lines.append(f"{paper:<24} {n:>8} {r['killed']:>7} {r['survived']:>9} {r['excluded']:>9} {rate:>10}")
        for k, v in r.items():
            total[k] += v
    decided = total["killed"] + total["survived"]
    lines.append(f"{'all':<24} {sum(total.values()):>8} {total['killed']:>7} {total['survived']:>9} "
                 f"{total['excluded']:>9} {(100 * total['killed'] / decided if decided else 0):>9.1f}%")
    killed_by_input = sum(1 for m in mutants if m.status == "killed" and m.verdict == "input-error")
    lines.append(f"(killed as bad input: {killed_by_input}; the rest by a verdict other than verified)")
    reasons = defaultdict(int)
    for m in mutants:
        if m.status == "excluded":
            reasons[m.reason.split(":")[0]] += 1
    lines += ["", "excluded: " + ", ".join(f"{k} {v}" for k, v in sorted(reasons.items()))]
    survivors = [m for m in mutants if m.status == "survived"]
    lines += ["", f"surviving mutants: {len(survivors)}"]
    for m in survivors:
        lines.append(f"  {m.paper}/{m.claim}: {m.field} {m.operator}: {m.original!r} -> {m.mutated!r}: {m.verdict}")
    lines += ["", "unmutated verdicts against the baseline: "
              + ("all match" if not baseline_diffs else f"{len(baseline_diffs)} differ")]
    lines += [f"  {d}" for d in baseline_diffs]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("paths", nargs="*", default=[str(ROOT / "schemes")])
    ap.add_argument("--baseline", default=str(ROOT / "baseline" / "verdicts.json"))
    ap.add_argument("--report", default=str(ROOT / "reports" / "mutation.txt"))
    ap.add_argument("--only", nargs="*", help="PAPER-ID/CLAIM-ID keys to mutate (default: all)")
    ap.add_argument("--max-seconds-per-claim", type=float, default=60.0)
    args = ap.parse_args(argv)
    files = []
    for p in map(Path, args.paths):
        files += sorted(p.glob("*.toml")) if p.is_dir() else [p]
    baseline = json.loads(Path(args.baseline).read_text()) if args.baseline else None
    start = time.perf_counter()
    mutants, diffs = run(files, baseline, set(args.only) if args.only else None,
                         max_seconds=args.max_seconds_per_claim)
    text = summary(mutants, diffs) + f"\n{len(mutants)} mutants in {time.perf_counter() - start:.1f} s\n"
    print(text, end="")
    if args.report:
        Path(args.report).parent.mkdir(parents=True, exist_ok=True)
        Path(args.report).write_text(text, encoding="utf-8")
    return 1 if diffs or any(m.status == "survived" for m in mutants) else 0


if __name__ == "__main__":
    sys.exit(main())
