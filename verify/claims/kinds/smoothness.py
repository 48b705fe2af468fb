"""Claims about convergence and C^k smoothness, of one scheme or of every member of a family
over a parameter range.  The decisions are the regularity facade's
(:mod:`verify.analysis.regularity`) and the family facade's (:mod:`verify.analysis.family`);
this module maps them to verdicts and evidence."""
from __future__ import annotations

from dataclasses import dataclass

from ..base import Kind, Stated, bad, discrepancy, inconclusive, refuted, register, verified
from ..evidence import BUDGET_HINT, STABLE_SHIFTS_MISSING, class_text, regularity_info, undecided
from ..verdict import Method


@dataclass(frozen=True)
class SmoothnessStated(Stated):
    k: int                   # the class C^k
    maximal: bool = False    # stated as the class: C^k and not C^(k+1)


def _smoothness_result(ctx, k: int, maximal: bool):
    an = ctx.analysis()
    reg = an.regularity
    info = regularity_info(an)
    low = reg.decide(k)
    if low.holds is False:
        return refuted(info, list(low.lines), f"not C^{k}: " + class_text(an), Method(low.method))
    if low.holds is None:
        return undecided(info, low, list(low.lines), class_text(an))
    if not maximal:
        return verified(info, list(low.lines), Method(low.method))
    high = reg.decide(k + 1)
    evidence = list(low.lines) + [line for line in high.lines if line not in low.lines]
    if high.holds is True:
        return discrepancy(info, evidence, f"the scheme is C^{k + 1}, more than the stated C^{k}",
                           Method(high.method))
    if high.holds is None:
        return undecided(info, high, evidence + [f"C^{k} is certified; whether it is C^{k + 1} is "
                                                 "not decided"], class_text(an))
    method = Method.CERTIFIED if "certified-interval" in (low.method, high.method) else Method.EXACT
    return verified(info, evidence + [f"C^{k} and not C^{k + 1}: the class is maximal"], method)


def _single_value(ctx, fam, k: int, maximal: bool, info: dict):
    """A degenerate range [p, p]: one scheme, decided by its regularity facade."""
    name, value = fam.parameter, fam.domain.lower
    try:
        an = fam.member(value)
    except ValueError as err:
        return inconclusive(info, [f"at {name} = {value}: {err}"])
    d = an.regularity.maximal(k) if maximal else an.regularity.decide(k)
    lines = [f"the range is the single value {name} = {value}:"] + list(d.lines)
    if d.holds is True:
        return verified(info, lines, Method(d.method))
    if d.holds is False:
        info["counterexample"] = f"{name} = {value}"
        return (discrepancy if maximal and an.regularity.decide(k).holds else refuted)(
            info, lines, f"at {name} = {value}: " + class_text(an), Method(d.method))
    return undecided(info, d, lines)


def _range_result(ctx, k: int, maximal: bool = False):
    """C^k for every parameter value of a range (FamilyAnalysis.smoothness_range, the
    counterexample search and the maximality decision), as a verdict."""
    (name, dom), = ctx.claim.domain.items()
    fam = ctx.family(name, dom)
    m = fam.m
    info: dict = {"domain": f"{name} in {dom}"}
    try:
        fam.family
    except ValueError as err:
        return inconclusive(info, [f"{err}: range certification needs a mask polynomial in the parameter"])
    if dom.lower == dom.upper:
        return _single_value(ctx, fam, k, maximal, info)
    res = fam.smoothness_range(k)
    hull = f" (certified on the rational hull [{res.lower}, {res.upper}] of the range)" if res.hull else ""
    evidence = [f"((1/{m}) S_{k + 1})^L over {name} in {dom}{hull}: the class sums are "
                f"polynomials in {name} on pieces where no coefficient changes sign; 1 - sum > 0 is "
                "decided by Sturm sequences over Q",
                f"certified pieces: {res.pieces_text()}"]
    info.update({"certified": list(res.certified), "uncertified": list(res.uncertified)})
    where = f"{name} in " + (", ".join(res.certified) or "no piece")
    if not res.hull:
        wider = fam.widest_certified(k)
        if wider is not None:
            text = f"{wider} (the search looks half the claimed width beyond each end)"
            info["widest_certified_around_claim"] = text
            evidence.append(f"the widest interval around the claim certified the same way: {text}")
    if res.complete:
        evidence.append(f"hence C^{k} for every {name} in {dom}")
        return _maximal_result(fam, k, info, evidence) if maximal else verified(info, evidence)
    uncertified = res.uncertified
    evidence.append("not certified: " + ", ".join(uncertified[:6]) + (" ..." if len(uncertified) > 6 else "")
                    + " (" + "; ".join(res.reasons) + ")")
    found = fam.counterexample(k)
    if found is not None:
        d = found.decision
        info["counterexample"] = f"{name} = {found.value}"
        return refuted(info, evidence + [f"at {name} = {found.value}:"] + list(d.lines),
                       f"not C^{k} at {name} = {found.value}; C^{k} is certified for " + where,
                       Method(d.method))
    return inconclusive(info, evidence + [f"no counterexample among {name} = "
                                          + ", ".join(str(t) for t in fam.probes(k)[:10]) + "; " + BUDGET_HINT])


def _maximal_result(fam, k: int, info: dict, evidence: list[str]):
    """'C^k and no more' for every member, C^k being certified over the range."""
    name, m = fam.parameter, fam.m
    mx = fam.maximality(k)
    if mx.smoother is not None:
        value, d = mx.smoother.value, mx.smoother.decision
        info["counterexample"] = f"{name} = {value}"
        return discrepancy(info, evidence + [f"at {name} = {value}:"] + list(d.lines),
                           f"at {name} = {value} the scheme is C^{k + 1}, more than the stated "
                           f"C^{k}", Method(d.method))
    why = list(mx.stability.lines)
    if mx.holds:
        return verified(info, evidence + why + [
            f"(1+...+z^{m - 1})^{mx.generic_factors} is the generic factor, fewer than the "
            f"{k + 2} that C^{k + 1} needs with stable shifts; the values where one more factor "
            "divides (" + (", ".join(str(t) for t in mx.special) or "none") + f") are not C^{k + 1} "
            f"either: C^{k} is the class of every member"], Method.CERTIFIED)
    if mx.undecided_at:
        blocker = "undecided at " + ", ".join(f"{name} = {v}" for v in mx.undecided_at)
    elif not mx.stability.stable:
        blocker = STABLE_SHIFTS_MISSING
    elif mx.irrational_special:
        blocker = (f"{mx.irrational_special} irrational value(s) of {name} gain a smoothing factor and "
                   "are not decided")
    else:
        blocker = (f"the generic factor count is {mx.generic_factors} and rho((1/{m}) S_{k + 2}) >= 1 "
                   "over a range is not certified")
    return inconclusive(info, evidence + why + [
        f"maximality over a range needs 'not C^{k + 1}' for every {name}: " + blocker])


@register
class SmoothnessKind(Kind):
    name = "smoothness"
    summary = "the scheme is C^k (by contractivity of (1/m) S_{k+1}); 'maximal' = stated as its class"
    needs_instance = False

    def parse(self, reader, claim, scheme, paper):
        k = reader.integer("class", minimum=0)
        maximal = reader.boolean("maximal", required=False, default=False)
        if len(claim.domain) > 1:
            bad(claim, "domain", "a range claim varies one parameter: fix the others with 'at'")
        return SmoothnessStated(k, maximal)

    def check(self, ctx, stated: SmoothnessStated):
        if ctx.claim.domain:
            return _range_result(ctx, stated.k, stated.maximal)
        return _smoothness_result(ctx, stated.k, stated.maximal)


@register
class ConvergenceKind(Kind):
    name = "convergence"
    summary = "the scheme converges uniformly ((1/m) S_1 contractive: Dyn-Gregory-Levin, iff)"

    def parse(self, reader, claim, scheme, paper):
        return SmoothnessStated(0)

    def check(self, ctx, stated: SmoothnessStated):
        return _smoothness_result(ctx, 0, False)


@register
class NotSmoothKind(Kind):
    name = "not-smooth"
    summary = "the scheme is not C^k (needs stable shifts, decided exactly, or a non-convergent scheme)"

    def parse(self, reader, claim, scheme, paper):
        return SmoothnessStated(reader.integer("class", minimum=0))

    def check(self, ctx, stated: SmoothnessStated):
        an = ctx.analysis()
        k = stated.k
        info = regularity_info(an)
        d = an.regularity.decide(k)
        if d.holds is True:
            return refuted(info, list(d.lines), f"the scheme is C^{k}", Method(d.method))
        if d.holds is False:
            return verified(info, list(d.lines) + [f"hence not C^{k}"], Method(d.method))
        return undecided(info, d, list(d.lines), class_text(an))
