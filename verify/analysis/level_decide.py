"""The decision of a relation (or of finiteness) over the exact set of h = alpha/m^k.

:func:`judge` runs over S itself: levels k = kmin..K-1 one by one, each level interval with
its exact ends placed on the :class:`~verify.analysis.signchart.SignChart` of lhs - rhs, and
one interval (0, b/m^K] that contains every higher level and lies below the first zero or
pole (so one exact sign decides all of it).  A closed end is decided exactly (an endpoint that
is a zero is recognised exactly), a point where lhs or rhs is undefined (a pole) is a point
where the relation fails, and a failure is reported with the (alpha, k) at which it occurs
(:mod:`verify.analysis.level_failures`).

Statements in which alpha or k survive separately (cos(alpha) next to cos(alpha/m^k)) are
checked level by level with certified arb boxes for k <= K (:func:`decide_boxes`), built
inside the domain from certified balls of its exact ends (closed ends as exact points); that
can refute them, with a point that certainly lies in the domain, never verify them for every k.
"""
from __future__ import annotations

import flint
import sympy

from ..core.precision import working_precision
from .arbeval import NotEvaluable, arb_from_sympy, arb_value
from .exacttext import domain_text, exact_text, interval_ball, interval_text, short_decimal_inside, span_text
from .halfangle import HalfAngle
from .hset import H, HSet, inner_span
from .level_failures import Failure, describe_failure
from .level_results import Decision
from .ratfun import MAX_PREC, Undecided
from .signchart import SignChart

__all__ = ["judge", "decide_exact", "decide_boxes", "relation_holds", "certainly",
           "MAX_BISECTIONS", "MAX_LEVELS", "MAX_REGIONS"]

MAX_BISECTIONS = 6           # an undecided alpha-box is halved at most this often
MAX_LEVELS = 200             # explicit levels before the tail interval (0, b/m^K]
MAX_REGIONS = 8              # failing regions listed in the evidence


def relation_holds(sign: int, rel: str) -> bool:
    return {"<=": sign <= 0, "<": sign < 0, ">=": sign >= 0, ">": sign > 0,
            "=": sign == 0, "!=": sign != 0}[rel]


def certainly(v: flint.arb, rel: str, holds: bool) -> bool:
    nonzero = not v.contains(0)
    if holds:
        return {"<=": v <= 0, "<": v < 0, ">=": v >= 0, ">": v > 0, "=": False, "!=": nonzero}[rel]
    return {"<=": v > 0, "<": v >= 0, ">=": v < 0, ">": v <= 0, "=": nonzero, "!=": False}[rel]


def _levels(chart: SignChart, hs: HSet) -> int:
    """K: the first level whose whole upper range (0, b/m^K] lies below the first root
    of the chart (so that one cell holds every level >= K)."""
    k = hs.kmin
    while chart.roots and chart.locate(hs.level(k)[1]).position > 0:
        k += 1
        if k - hs.kmin > MAX_LEVELS:
            raise Undecided(f"the first zero or pole lies below {hs.sup}/{hs.m}^{MAX_LEVELS}")
    return k


def judge(chart: SignChart, hs: HSet, rel: str | None, ha: HalfAngle) -> Decision:
    """rel None: only definedness (no pole) is decided."""
    K = _levels(chart, hs)
    failures: list[Failure] = []
    met: set[int] = set()
    for k in range(hs.kmin, K):
        lo, hi, lc, hc = hs.level(k)
        start, end = chart.locate(lo), chart.locate(hi)
        for p in chart.positions(lo, hi, lc, hc, start, end):
            met.add(p)
            fail = _fails_at(chart, p, rel)
            if fail:
                failures.append(Failure(k, p, fail[0], fail[1], fail[2], (lo, hi, lc, hc, start, end)))
    tail = ([0] if hs.domain.upper != 0 else []) + ([-1] if hs.contains_zero else [])
    for p in tail:
        met.add(p)
        fail = _fails_at(chart, p, rel)
        if fail and not (p == -1 and any(f.position == -1 for f in failures)):
            lo, hi, lc, hc = hs.level(K)
            failures.append(Failure(K, p, fail[0], fail[1], fail[2], (lo, hi, lc, hc, None, None), True))
    what = "lhs - rhs" if rel is not None else "the expressions"
    ev = [f"h = {hs.name}/{hs.m}^k for {hs.name} "
          + (f"= {exact_text(hs.domain.lower)}" if hs.is_point else f"in {domain_text(hs.domain)}")
          + f" and k >= {hs.kmin} runs over {hs.describe()}; t = tan(h/{2 * ha.N}) is "
          f"finite and increasing there (h/{2 * ha.N} < pi/2)"]
    explicit = (f"level k = {hs.kmin}" if K == hs.kmin + 1 else f"levels k = {hs.kmin}..{K - 1}")
    scope = (f"{explicit} one by one (the ends of each level's set placed exactly among the "
             f"{len(chart.roots)} positive zero(s) and pole(s) in t), and "
             if K > hs.kmin else "")
    scope += (f"{interval_text(0, hs.level(K)[1], hs.contains_zero, hs.sup_closed)}, which "
              f"contains every level k >= {K} and lies below the first zero or pole")
    ev.append("decided over " + scope)
    if not failures:
        if rel is None:
            ev.append("no pole at any point of the set: every expression is finite "
                      "there (certified)")
        else:
            signs = sorted({_sign_at(chart, p) for p in met})
            ev.append(f"certified: {what} {rel} 0 on every cell and at every closed end or "
                      f"point of the set met (signs {signs}); lhs and rhs are defined "
                      "(no pole) on the whole set")
        return Decision("holds", "exact", ev)
    failures.sort(key=lambda f: (f.k, f.position))
    described = [describe_failure(chart, hs, ha, fail, rel) for fail in failures[:MAX_REGIONS]]
    region = [text for text, _, _ in described]
    if len(failures) > MAX_REGIONS:
        region.append(f"... and {len(failures) - MAX_REGIONS} more")
    ev.append(("fails" if rel is not None else "undefined") + " for: " + "; ".join(region))
    _, counter, witness = described[0]
    ev.append(counter)
    approx = witness[2] if len(witness) > 2 else None
    return Decision("fails", "exact", ev, region, counter, (witness[0], witness[1]), approx)


def _fails_at(chart: SignChart, p: int, rel: str | None):
    """None, or (reason, sign, labels) where the statement fails at chart position p."""
    if p == -1:
        if chart.undefined_at_origin:
            return "undefined", None, list(chart.undefined_at_origin)
    elif p % 2 == 1 and chart.root_undefined(p // 2):
        return "undefined", None, chart.root_undefined(p // 2)
    if rel is None:
        return None
    sign = _sign_at(chart, p)
    return None if relation_holds(sign, rel) else ("sign", sign, [])


def _sign_at(chart: SignChart, p: int) -> int:
    if chart.f is None:
        return 0
    if p == -1:
        return 0 if chart.zero_at_origin else (1 if chart.f.at_zero() > 0 else -1)
    if p % 2 == 1:
        return 0 if chart.root_zero(p // 2) else chart.cell_sign(p // 2)
    return chart.cell_sign(p // 2)


def decide_exact(lhs_h, rhs_h, diff, rel, hs: HSet) -> Decision:
    ha = HalfAngle(H, hs.sup, hs.sup_closed, [diff, lhs_h, rhs_h])
    f = ha.ratfun(diff)
    conditions = {"lhs": ha.convert(lhs_h)[1], "rhs": ha.convert(rhs_h)[1]}
    chart = SignChart(ha, f, conditions)
    d = judge(chart, hs, rel, ha)
    d.evidence.insert(1, f"lhs - rhs is an exact rational function of t (numerator degree "
                         f"{max(f.num.degree(), 0)}, denominator degree {f.den.degree()})"
                      if not f.is_zero else "lhs - rhs is identically zero")
    return d


def decide_boxes(lhs, rel: str, rhs, hs: HSet, symbol: sympy.Symbol, level: sympy.Symbol,
                 max_level: int, boxes: int) -> Decision:
    """Level by level, k = kmin..max_level, with certified arb evaluation: on exact points
    (a closed end, an 'at' value) and on boxes [x_j, x_(j+1)] with rational ends inside
    [a, b], a >= inf D and b <= sup D certified from balls of the exact ends.  A box where
    the statement certainly fails holds points that certainly lie in D (its interior), and
    the counterexample is such a point.  It can refute, never verify.  symbol: the
    parameter alpha; level: the level k."""
    d = hs.domain
    points = [d.lower] if hs.is_point else [e for e, closed in ((d.lower, d.lower_closed),
                                                                (d.upper, d.upper_closed)) if closed]
    span = None if hs.is_point else inner_span(d)
    last = max(max_level, hs.kmin)
    failed, unknown, held = None, 0, 0
    for k in range(hs.kmin, last + 1):
        f = sympy.expand_power_exp((lhs - rhs).subs(level, k))
        failed, u, c = _boxes_at_level(f, rel, symbol, points, span, boxes, k)
        unknown, held = unknown + u, held + c
        if failed:
            break
    if hs.is_point:
        ev = [f"levels k = {hs.kmin}..{last} at {hs.name} = {d.lower} (an exact ball): "
              f"{held} level(s) certified, {unknown} undecided"]
    elif span is None:
        ev = [f"the domain {domain_text(d)} is too narrow to place rational boxes inside it at "
              f"{MAX_PREC} bits; closed ends checked: {held} certified, {unknown} undecided"]
    else:
        ev = [f"levels k = {hs.kmin}..{last}, {boxes} {hs.name}-boxes each, covering a rational "
              f"interval certified inside the domain {domain_text(d)} ({span_text(*span)} rounded inward), "
              f"bisected up to "
              f"{MAX_BISECTIONS} times, and the closed ends as exact points: {held} certified, "
              f"{unknown} undecided"]
    if failed:
        k, what, x0, x1, v = failed
        if what == "point":
            alpha, where = str(x0), f"{hs.name} = {x0}"
            counter = (f"counterexample: k = {k}, {hs.name} = {x0} (exact), where lhs - rhs lies "
                       f"in {interval_ball(v)} (certified)")
        else:
            alpha = short_decimal_inside(x0, x1)
            where = f"{hs.name} in {span_text(x0, x1)}"
            counter = (f"counterexample: k = {k}, {hs.name} = {alpha} (an exact decimal inside "
                       f"the domain; the statement fails at every {hs.name} of a rational box "
                       f"around it, {span_text(x0, x1)} rounded inward), where lhs - rhs lies in "
                       f"{interval_ball(v)} (certified)")
        return Decision("fails", "certified-interval", ev + [counter], [f"k = {k}, {where}"],
                        counter, (alpha, k))
    ev.append(f"no asymptotic argument for k > {last}: undecided beyond")
    return Decision("undecided", "none", ev)


def _boxes_at_level(f, rel: str, symbol, points, span, boxes: int, k: int):
    """(the first certain failure (k, 'point' | 'box', x0, x1, ball) or None, undecided count,
    certified count) of f REL 0 at level k on the exact points and the bisected boxes."""
    failed, unknown, held = None, 0, 0
    todo = [("point", p, None, MAX_BISECTIONS) for p in points]
    if span is not None:
        a, b = span
        todo += [("box", a + (b - a) * j / boxes, a + (b - a) * (j + 1) / boxes, 0)
                 for j in range(boxes)]
    while todo:
        what, x0, x1, depth = todo.pop()
        with working_precision(128):
            ball = arb_from_sympy(x0) if what == "point" else flint.arb(x0).union(flint.arb(x1))
            try:
                v = arb_value(f, {symbol: ball})
            except (NotEvaluable, ZeroDivisionError):
                v = None
        if v is not None and certainly(v, rel, True):
            held += 1
        elif v is not None and certainly(v, rel, False):
            if failed is None:
                failed = (k, what, x0, x1, v)
        elif what == "box" and depth < MAX_BISECTIONS:
            mid = (x0 + x1) / 2
            todo += [("box", x0, mid, depth + 1), ("box", mid, x1, depth + 1)]
        else:
            unknown += 1
    return failed, unknown, held
