"""Claims about norms of difference schemes, contractivity, convergence and C^k."""
from __future__ import annotations

import math
import operator

import flint
import sympy

from ...analysis.regularity import describe_test, rioul_lower_bound
from ...core.laurent import to_fmpq
from ...core.precision import decimal_bounds, interval_text, working_precision
from ..base import Kind, bad, discrepancy, fmt, gap, inconclusive, matches, rat, refuted, register, verified
from ..verdict import Method

RELATIONS = {"< 1": operator.lt, "<= 1": operator.le, "> 1": operator.gt, ">= 1": operator.ge}
BUDGET_HINT = ("raise the budget (--max-steps for ||((1/m) S_n)^L||, --max-word-length for "
               "products of transition matrices)")


def _rational_ends(dom, outward: bool):
    """Rational ends of the domain (its own ends when rational, None for infinite ones), rounded
    outward (a hull: certifying it certifies the domain) or inward (staying inside it)."""
    from ...analysis.arbeval import arb_value
    out = []
    for end, is_lower in ((dom.lower, True), (dom.upper, False)):
        if end.is_infinite:
            out.append(None)
        elif end.is_Rational:
            out.append(to_fmpq(end))
        else:
            with working_precision(128):
                down, up = decimal_bounds(arb_value(end, {}), 12)
            out.append(to_fmpq(sympy.Rational(down if is_lower == outward else up)))
    return out[0], out[1]


def _probe_values(res, dom, lo, hi, special):
    """Where to look for a counterexample: the special values of the family (one more smoothing
    factor), the closed ends, the uncertified pieces (spread) and the quartiles of the range."""
    from ...analysis.families import spread
    out = list(special)
    if dom.lower_closed:
        out.append(lo)
    if dom.upper_closed:
        out.append(hi)
    out += [(a + b) / 2 for a, b, _ in spread(res.failed, 6)]
    out += [lo + (hi - lo) * flint.fmpq(j, 4) for j in (1, 2, 3)]
    seen, ordered = set(), []
    for t in out:
        if t not in seen and dom.contains(sympy.Rational(int(t.p), int(t.q))):
            seen.add(t)
            ordered.append(t)
    return ordered


def _range_result(ctx, k: int, maximal: bool = False):
    """C^k for every parameter value of a range: exact Sturm certification piece by piece;
    values (counterexamples, special values, a degenerate range) are decided by the regularity
    facade at that value."""
    from ...analysis.families import PolyLaurent, bracket_text, certify_smoothness_range, range_texts
    from ...analysis.optimality import generic_factors, special_points
    from ...analysis.regularity import family_stability
    (name, dom), = ctx.claim.domain.items()
    scheme = ctx.scheme
    info = {"domain": f"{name} in {dom}"}

    def at(t):
        value = sympy.Rational(int(t.p), int(t.q))
        return value, ctx.analysis(scheme.key, {**ctx.claim.at, name: value})

    try:
        family = PolyLaurent.from_scheme(scheme, name, ctx.claim.at)
    except ValueError as err:
        return inconclusive(info, [f"{err}: range certification needs a mask polynomial in the parameter"])
    if dom.lower == dom.upper:                 # [p, p]: one scheme
        value = dom.lower
        try:
            an = ctx.analysis(scheme.key, {**ctx.claim.at, name: value})
        except ValueError as err:
            return inconclusive(info, [f"at {name} = {value}: {err}"])
        d = an.regularity.maximal(k) if maximal else an.regularity.decide(k)
        lines = [f"the range is the single value {name} = {value}:"] + list(d.lines)
        if d.holds is True:
            return verified(info, lines, Method(d.method))
        if d.holds is False:
            info["counterexample"] = f"{name} = {value}"
            return (discrepancy if maximal and an.regularity.decide(k).holds else refuted)(
                info, lines, f"at {name} = {value}: " + _class_text(an), Method(d.method))
        return undecided(info, d, lines)
    lo, hi = _rational_ends(dom, outward=True)
    hull = "" if dom.lower.is_Rational and dom.upper.is_Rational else \
        f" (certified on the rational hull [{lo}, {hi}] of the range)"
    open_lo = not dom.lower_closed and dom.lower.is_Rational
    open_hi = not dom.upper_closed and dom.upper.is_Rational
    steps = min(ctx.budget.max_steps, 8)
    res = certify_smoothness_range(family, scheme.arity, k, lo, hi, open_lo, open_hi,
                                   max_steps=steps, parameter=name)
    pieces = ", ".join(bracket_text(a, b, not (a == lo and open_lo), not (b == hi and open_hi))
                       + f" (L = {L})" for a, b, L in sorted(res.certified, key=lambda c: c[0]))
    evidence = [f"((1/{scheme.arity}) S_{k + 1})^L over {name} in {dom}{hull}: the class sums are "
                f"polynomials in {name} on pieces where no coefficient changes sign; 1 - sum > 0 is "
                "decided by Sturm sequences over Q",
                f"certified pieces: {pieces or 'none'}"]
    ends = None if hull == "" else ((dom.lower, dom.lower_closed), (dom.upper, dom.upper_closed))
    certified, uncertified = range_texts(res, lo, hi, open_lo, open_hi, ends)
    info.update({"certified": certified, "uncertified": uncertified})
    where = f"{name} in " + (", ".join(certified) or "no piece")
    if hull == "":
        wider = _widest_certified(family, scheme, k, lo, hi, dom, steps, name)
        if wider is not None:
            info["widest_certified_around_claim"] = wider
            evidence.append(f"the widest interval around the claim certified the same way: {wider}")
    n_generic, stage = generic_factors(family, scheme.arity)
    special, irrational_special = special_points(stage, scheme.arity, lo, hi)
    probes = _probe_values(res, dom, lo, hi, special)

    if res.complete:
        evidence.append(f"hence C^{k} for every {name} in {dom}")
        if not maximal:
            return verified(info, evidence)
        # maximal: a value where C^(k+1) is certified makes "C^k and no more" false there
        merged = res.merged()
        more = [(a + b) / 2 for a, b in merged] + [x for a, b in merged for x in (a, b)]
        undecided_at = []
        for t in sorted(set(probes + [x for x in more if dom.contains(sympy.Rational(int(x.p), int(x.q)))])):
            value, an = at(t)
            d = an.regularity.decide(k + 1)
            if d.holds is True:
                info["counterexample"] = f"{name} = {value}"
                return discrepancy(info, evidence + [f"at {name} = {value}:"] + list(d.lines),
                                   f"at {name} = {value} the scheme is C^{k + 1}, more than the stated "
                                   f"C^{k}", Method(d.method))
        # not C^(k+1) anywhere: stable shifts for every member, too few factors for C^(k+1)
        # except at the special values, and each special value decided
        stable, why = family_stability(family, scheme.arity, dom, name)
        if stable and n_generic < k + 2 and not irrational_special:
            for t in [t for t in special if dom.contains(sympy.Rational(int(t.p), int(t.q)))]:
                value, an = at(t)
                d = an.regularity.decide(k + 1)
                if d.holds is not False:
                    undecided_at.append(f"{name} = {value}")
            if not undecided_at:
                return verified(info, evidence + why + [
                    f"(1+...+z^{scheme.arity - 1})^{n_generic} is the generic factor, fewer than the "
                    f"{k + 2} that C^{k + 1} needs with stable shifts; the values where one more factor "
                    "divides (" + (", ".join(str(t) for t in special) or "none") + f") are not C^{k + 1} "
                    f"either: C^{k} is the class of every member"], Method.CERTIFIED)
        if undecided_at:
            blocker = f"undecided at {', '.join(undecided_at)}"
        elif not stable:
            blocker = "stable shifts are not established"
        elif irrational_special:
            blocker = (f"{irrational_special} irrational value(s) of {name} gain a smoothing factor and "
                       "are not decided")
        else:
            blocker = (f"the generic factor count is {n_generic} and rho((1/{scheme.arity}) S_{k + 2}) >= 1 "
                       "over a range is not certified")
        return inconclusive(info, evidence + why + [
            f"maximality over a range needs 'not C^{k + 1}' for every {name}: " + blocker])
    reasons = sorted({why for _, _, why in res.failed})
    evidence.append("not certified: " + ", ".join(uncertified[:6]) + (" ..." if len(uncertified) > 6 else "")
                    + " (" + "; ".join(reasons) + ")")
    for t in probes:
        value, an = at(t)
        d = an.regularity.decide(k)
        if d.holds is False:
            info["counterexample"] = f"{name} = {value}"
            return refuted(info, evidence + [f"at {name} = {value}:"] + list(d.lines),
                           f"not C^{k} at {name} = {value}; C^{k} is certified for " + where,
                           Method(d.method))
    return inconclusive(info, evidence + [f"no counterexample among {name} = "
                                          + ", ".join(str(t) for t in probes[:10]) + "; " + BUDGET_HINT])


def _widest_certified(family, scheme, k, lo, hi, dom, steps, name):
    """How far the certified range extends beyond each end of the claimed one (half its width)."""
    from ...analysis.families import certify_smoothness_range
    width = hi - lo
    outer_lo, outer_hi = lo - width / 2, hi + width / 2
    pdom = scheme.parameters[name].domain
    if pdom is not None:            # stay inside the parameter's own domain (rational inner ends)
        inner_lo, inner_hi = _rational_ends(pdom, outward=False)
        if inner_lo is not None and inner_lo > outer_lo:
            outer_lo = inner_lo
        if inner_hi is not None and inner_hi < outer_hi:
            outer_hi = inner_hi

    def run(a, b, open_a, open_b):
        return certify_smoothness_range(family, scheme.arity, k, a, b, open_a, open_b,
                                        max_steps=min(steps, 4), max_intervals=24,
                                        parameter=name).merged()
    upper = next((b for a, b in run(lo, outer_hi, not dom.lower_closed, True) if a == lo), hi)
    lower = next((a for a, b in run(outer_lo, hi, True, not dom.upper_closed) if b == hi), lo)
    upper, lower = max(upper, hi), min(lower, lo)
    if upper == hi and lower == lo:
        return None
    # the searches leave their outer ends open: an end reached there is not certified itself
    left = (lower < lo and lower != outer_lo) or (lower == lo and dom.lower_closed)
    right = (upper > hi and upper != outer_hi) or (upper == hi and dom.upper_closed)
    return (("[" if left else "(") + f"{lower}, {upper}" + ("]" if right else ")")
            + " (the search looks half the claimed width beyond each end)")


@register
class NormKind(Kind):
    name = "norm"
    summary = "||((1/m) S_n)^L||_inf (n = 0: ||S^L||), its residue sums, and a comparison with 1"

    def parse(self, reader, claim, scheme, paper):
        order = reader.integer("difference", required=False, default=0, minimum=0)
        steps = reader.integer("steps", required=False, default=1, minimum=1)
        if steps > 22 or scheme.arity ** steps > 2 ** 22:     # 2^23 > 2^22: no power computed
            bad(claim, "stated.steps", f"{scheme.arity}^{steps} residue classes are beyond the "
                                       "exact norm's size limit (2^22)")
        value = reader.number("value", required=False, rational=True)
        sums = reader.exact_list("sums", required=False, rational=True, min_length=1)
        relation = reader.string("relation", required=False, choices=set(RELATIONS))
        if value is None and sums is None and relation is None:
            bad(claim, "stated", "give at least one of 'value', 'sums' and 'relation'")
        return {"order": order, "steps": steps, "value": value, "sums": sums, "relation": relation}

    def check(self, ctx, stated):
        an = ctx.analysis()
        n, L, m = stated["order"], stated["steps"], an.m
        if n > an.factors:
            return refuted({"smoothing_factors": an.factors},
                           [f"a_{n} does not exist: only {an.factors} smoothing factor(s)"],
                           f"S_{n} does not exist")
        result = an.norm(n, L)
        op = f"((1/{m}) S_{n})" if n else "S"
        name = f"||{op}^{L}||_inf" if L > 1 else f"||{op}||_inf"
        distinct = result.distinct_sums()
        info = {"norm": str(result.value), "norm_decimal": f"{float(result.value):.6g}",
                "distinct_residue_sums": [str(s) for s in distinct]}
        evidence = [f"{name} = max over {m ** L} residue classes of the {L}-step symbol = "
                    f"{result.value} (exact); distinct class sums {fmt(distinct)}"]
        wrong = []
        if stated["value"] is not None and not matches(stated["value"], result.value):
            wrong.append(f"{name} = {result.value}, stated {fmt(stated['value'])}")
        if stated["sums"] is not None:
            ssums = sorted(set(sympy.Rational(s) for s in stated["sums"]))
            if ssums != [rat(s) for s in distinct]:
                wrong.append(f"the class sums are {fmt(distinct)}, stated {fmt(ssums)}")
        relation_ok = True
        if stated["relation"] is not None:
            relation_ok = RELATIONS[stated["relation"]](rat(result.value), 1)
            evidence.append(f"{result.value} {stated['relation']}: "
                            + ("holds" if relation_ok else "does not hold"))
        if not relation_ok:
            return refuted(info, evidence + wrong,
                           f"{name} = {result.value}, which is not {stated['relation']}")
        if wrong:
            if stated["relation"] is not None:
                return discrepancy(info, evidence + wrong, "; ".join(wrong))
            return refuted(info, evidence + wrong, "; ".join(wrong))
        return verified(info, evidence)


@register
class ContractivityKind(Kind):
    name = "contractivity"
    summary = "(1/m) S_n is contractive (some ||((1/m) S_n)^L|| < 1) or not (no such L)"

    def parse(self, reader, claim, scheme, paper):
        order = reader.integer("difference", minimum=1)
        contractive = reader.boolean("contractive")
        return {"order": order, "contractive": contractive}

    def check(self, ctx, stated):
        an = ctx.analysis()
        t = an.test(stated["order"])
        evidence = describe_test(t, an.m)
        info = {"status": t.status}
        if t.contractivity is not None and t.contractivity.is_contractive:
            info["contractive_at_L"] = t.contractivity.contractive_at
        if t.lower_bound is not None:
            info["jsr_lower_bound"] = str(t.lower_bound.ball)
        method = Method.CERTIFIED if t.status == "not-contractive" else Method.EXACT
        if t.status == "undecided":
            return inconclusive(info, evidence + [BUDGET_HINT])
        if t.status == "no-difference-scheme":
            return refuted(info, evidence, f"S_{stated['order']} does not exist: only {an.factors} "
                                           "smoothing factor(s)")
        holds = t.status == "contractive"
        if holds == stated["contractive"]:
            return verified(info, evidence, method)
        return refuted(info, evidence, f"(1/{an.m}) S_{stated['order']} is "
                       + ("contractive" if holds else "not contractive"), method)


def regularity_info(an) -> dict:
    """The regularity facts every smoothness claim records (verify.analysis.regularity)."""
    reg = an.regularity
    info = {"certified_class": reg.certified_class, "smoothing_factors": an.factors}
    if an.sum_rules and an.symbol_values[0] == an.m:
        info["shifts"] = ("linearly independent" if reg.stability.linearly_independent else
                          "stable" if reg.stability.stable else "unstable")
    if reg.exact_class is not None:
        info["class"] = reg.exact_class
    return info


def _class_text(an) -> str:
    reg = an.regularity
    k, how = reg.certified_class, reg.lower_class[1]
    if reg.exact_class is not None:
        return (f"the scheme is C^{reg.exact_class} and not C^{reg.exact_class + 1}"
                if reg.exact_class >= 0 else "the scheme does not converge")
    return (f"the scheme is certified C^{k}" + (" (through its stable generator)" if how == "generator" else "")
            if k >= 0 else "convergence is not established")


def undecided(info, decision, evidence, correction=None):
    """A decision that is neither yes nor no: a gap naming the missing step, or inconclusive
    saying what to raise."""
    if decision.missing is not None:
        return gap(info, evidence + [f"not established: {decision.missing}"], correction, Method.EXACT)
    return inconclusive(info, evidence + [decision.hint or BUDGET_HINT])


def _smoothness_result(ctx, k: int, maximal: bool):
    an = ctx.analysis()
    reg = an.regularity
    info = regularity_info(an)
    low = reg.decide(k)
    if low.holds is False:
        return refuted(info, list(low.lines), f"not C^{k}: " + _class_text(an), Method(low.method))
    if low.holds is None:
        return undecided(info, low, list(low.lines), _class_text(an))
    if not maximal:
        return verified(info, list(low.lines), Method(low.method))
    high = reg.decide(k + 1)
    evidence = list(low.lines) + [line for line in high.lines if line not in low.lines]
    if high.holds is True:
        return discrepancy(info, evidence, f"the scheme is C^{k + 1}, more than the stated C^{k}",
                           Method(high.method))
    if high.holds is None:
        return undecided(info, high, evidence + [f"C^{k} is certified; whether it is C^{k + 1} is "
                                                 "not decided"], _class_text(an))
    method = Method.CERTIFIED if "certified-interval" in (low.method, high.method) else Method.EXACT
    return verified(info, evidence + [f"C^{k} and not C^{k + 1}: the class is maximal"], method)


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
        return {"class": k, "maximal": maximal}

    def check(self, ctx, stated):
        if ctx.claim.domain:
            return _range_result(ctx, stated["class"], stated["maximal"])
        return _smoothness_result(ctx, stated["class"], stated["maximal"])


@register
class ConvergenceKind(Kind):
    name = "convergence"
    summary = "the scheme converges uniformly ((1/m) S_1 contractive: Dyn-Gregory-Levin, iff)"

    def parse(self, reader, claim, scheme, paper):
        return {}

    def check(self, ctx, stated):
        return _smoothness_result(ctx, 0, False)


@register
class NotSmoothKind(Kind):
    name = "not-smooth"
    summary = "the scheme is not C^k (needs stable shifts, decided exactly, or a non-convergent scheme)"

    def parse(self, reader, claim, scheme, paper):
        return {"class": reader.integer("class", minimum=0)}

    def check(self, ctx, stated):
        an = ctx.analysis()
        k = stated["class"]
        info = regularity_info(an)
        d = an.regularity.decide(k)
        if d.holds is True:
            return refuted(info, list(d.lines), f"the scheme is C^{k}", Method(d.method))
        if d.holds is False:
            return verified(info, list(d.lines) + [f"hence not C^{k}"], Method(d.method))
        return undecided(info, d, list(d.lines), _class_text(an))


@register
class OptimalParameterKind(Kind):
    """'The parameter value p gives the highest smoothness in the family.'

    Rioul's Hoelder exponent at p is certified, sampled over the range (the profile drawn in
    the report), and bounded above by alpha(p) on a covering of the whole range
    (verify.analysis.optimality: exact sign tests of det(r I -+ T_w(t)) piece by piece).
    """
    name = "optimal-parameter"
    summary = "a parameter value that maximises the smoothness of a family"
    needs_instance = False
    free_parameters_allowed = True

    SAMPLES = 16            # equally spaced interior points of the range, for the profile

    def parse(self, reader, claim, scheme, paper):
        name = reader.string("parameter")
        if name not in scheme.parameters:
            bad(claim, "stated.parameter", f"scheme {scheme.key} has no parameter {name!r}")
        others_free = sorted(set(scheme.parameters) - {name} - set(claim.at))
        if others_free:
            bad(claim, "at", f"fix the other parameter(s) {', '.join(others_free)} of scheme "
                             f"{scheme.key} with 'at'")
        if name in claim.at:
            bad(claim, "at", f"{name} is the parameter the claim varies; do not fix it in 'at'")
        if set(claim.domain) - {name}:
            bad(claim, "domain", f"only the varied parameter {name} may have a range")
        value = reader.exact("value", rational=True)
        others = reader.exact_list("compare_with", required=False, rational=True, min_length=1) or []
        samples = []
        if name in claim.domain:
            d = claim.domain[name]
            if not (d.lower.is_Rational and d.upper.is_Rational):
                bad(claim, f"domain.{name}", "the comparison range needs rational ends")
            if not d.contains(value):
                bad(claim, "stated.value", f"{value} is not in the claimed range {d}")

            n = self.SAMPLES + 1
            samples = [d.lower + (d.upper - d.lower) * sympy.Rational(j, n) for j in range(1, n)]
        for field, v in [("value", value)] + [(f"compare_with[{i}]", o) for i, o in enumerate(others)]:
            dom = scheme.parameters[name].domain
            if not v.is_number or (dom is not None and not dom.contains(v)):
                bad(claim, f"stated.{field}", f"{v} is not a number in the parameter's domain {dom}")
            try:                        # every compared member must be a mask over Q
                scheme.laurent({**claim.at, name: v})
            except ValueError as err:
                bad(claim, f"stated.{field}", f"at {name} = {v}: {err}")
        return {"parameter": name, "value": value, "others": others, "samples": samples}

    def check(self, ctx, stated):
        name, p = stated["parameter"], stated["value"]
        fixed = dict(ctx.claim.at)       # the family's other parameters, if any
        evidence, info, profile = [], {}, []
        points = sorted(set([p] + list(stated["others"]) + list(stated["samples"])))
        exponents = {}
        scheme = ctx.paper.schemes[ctx.claim.scheme]
        for v in points:
            values = {**fixed, name: v}
            if v == p or v in stated["others"]:
                an = ctx.analysis(ctx.claim.scheme, values)
                reg = an.regularity
                record = regularity_info(an)
                if an.factors and an.sum_rules:
                    h = an.holder              # Rioul's exponent: the quantity the covering bounds
                    exponents[v] = (h, reg.stability.stable)
                    record["holder"] = [str(h.lower.lower()), str(h.upper.upper())]
                info[f"{name}={v}"] = record
                line = f"at {name} = {v}: " + _class_text(an)
                if v in exponents:
                    line += (f"; Rioul's exponent in {interval_text(h.lower, h.upper)}"
                             + (f" = {h.exact_form}" if h.exact_form is not None else "")
                             + f"; shifts {record.get('shifts', 'undecided')}")
                evidence.append(line)
            else:       # profile samples: not schemes the paper names (not in the facts), and
                sample = rioul_lower_bound(scheme.laurent(values), scheme.arity)   # a small budget
                if sample is not None:
                    exponents[v] = (sample, False)     # a lower bound only: stability not decided
            if v in exponents:
                h = exponents[v][0]
                profile.append([str(v), _round_down(h.lower), _round_up(h.upper)])
        if profile:
            info["profile"] = profile
        if p not in exponents:
            return inconclusive(info, evidence + [f"the scheme at {name} = {p} has no smoothing "
                                                  "factor: it has no Hoelder exponent to compare"])
        h_p, stable_p = exponents[p]
        true_p = ctx.analysis(ctx.claim.scheme, {**fixed, name: p}).regularity.exponent
        if not stable_p and true_p.upper is not None:
            evidence.append(f"at {name} = {p} the shifts are unstable; its Hoelder exponent is its "
                            f"stable generator's, {interval_text(true_p.lower, true_p.upper)}")
        dom = ctx.claim.domain.get(name)        # a comparison outside the claimed range is evidence only
        # Rioul's exponent is a lower bound of the true one everywhere; at p the true exponent
        # is bounded above by the regularity facade (stable shifts, or the stable generator)
        top = true_p.upper if true_p.upper is not None else h_p.upper
        better = [v for v, (h, _) in exponents.items() if h.lower > top
                  and (dom is None or dom.contains(v))]
        if better:
            v = max(better, key=lambda x: exponents[x][0].lower)
            h, _ = exponents[v]
            evidence.append(f"certified larger Rioul exponents than the exponent at the claimed value "
                            f"at {name} = " + ", ".join(str(x) for x in better)
                            + f"; the largest at {name} = {v}: {interval_text(h.lower, h.upper)}")
            correction = f"{name} = {v} is smoother"
            if true_p.upper is not None:
                evidence.append(f"Rioul's exponent is a lower bound of the Hoelder exponent at {name} = "
                                f"{v}; the exponent at {name} = {p} is at most "
                                f"{interval_text(true_p.lower, true_p.upper)}")
                return refuted(info, evidence, correction, Method.CERTIFIED)
            evidence.append(f"the exponent at {name} = {p} is not bounded above")
            return gap(info, evidence, correction + " by Rioul's exponent", Method.CERTIFIED)
        if name not in ctx.claim.domain:
            return inconclusive(info, evidence + ["optimality needs a parameter range: give the claim "
                                                  "a domain to cover"])
        return self._cover(ctx, stated, info, evidence, h_p, true_p)

    def _cover(self, ctx, stated, info, evidence, h_p, true_p):
        from ...analysis.families import PolyLaurent
        from ...analysis.optimality import cover_optimality, smoother_point
        from ...analysis.regularity import family_stability
        name, p = stated["parameter"], stated["value"]
        scheme = ctx.paper.schemes[ctx.claim.scheme]
        dom = ctx.claim.domain[name]
        try:
            family = PolyLaurent.from_scheme(scheme, name, ctx.claim.at)
        except ValueError as err:
            return inconclusive(info, evidence + [f"{err}: the covering needs a mask polynomial in "
                                                  f"{name}"])
        cover = cover_optimality(family, scheme.arity, to_fmpq(p), h_p, to_fmpq(dom.lower),
                                 to_fmpq(dom.upper), dom.lower_closed, dom.upper_closed)
        info["covering"] = {
            "factors": cover.factors,
            "target_rho": str(cover.target) if cover.target is not None else None,
            "pieces": [[str(lo), str(hi), "".join(map(str, w)), "+" if s > 0 else "-"]
                       for lo, hi, w, s in cover.pieces],
            "not_covered": [[str(lo), str(hi)] for lo, hi, _ in cover.failed],
            "special_points": [[str(t), str(h.lower.lower()), str(h.upper.upper())]
                               for t, h, _ in cover.special]}
        n, m = cover.factors, scheme.arity
        where = f"{name} in {dom}"
        evidence.append(
            f"covering of {where}: (1+...+z^{m - 1})^{n} divides the symbol for every {name}; "
            f"with rho_p = {m}^({n - 1} - alpha(p))"
            + (f" = {cover.target}" if cover.target is not None else " (bounded above)")
            + f", {len(cover.pieces)} piece(s) where a product T_u of transition matrices has a "
            "real eigenvalue of modulus >= rho_p^|u| for every parameter value (exact Sturm sign "
            "tests), so alpha <= alpha(p) there: " + "; ".join(
                f"[{lo}, {hi}] by u = {''.join(map(str, u))}" for lo, hi, u, _ in cover.pieces[:6])
            + (" ..." if len(cover.pieces) > 6 else ""))
        for t, h, below in cover.special:
            evidence.append(f"{name} = {t} gains a smoothing factor, so the covering leaves it out; "
                            + ("it is the claimed value" if t == to_fmpq(p) else
                               f"its exponent, in {interval_text(h.lower, h.upper)}, is "
                               + ("not above alpha(p)" if below else "not certified below alpha(p)")))
        stable, stable_lines = family_stability(family, m, dom, name)
        if cover.complete:
            exact = cover.target is not None and all(h.exact_form is not None for _, h, _ in cover.special)
            method = Method.EXACT if exact else Method.CERTIFIED
            extent = _optimality_extent(family, m, p, h_p, dom, scheme.parameters[name].domain)
            if extent is not None:
                info["certified_range"] = [str(extent[0]), str(extent[1])]
                evidence.append(f"beyond the claimed range, Rioul's exponent stays at most alpha({p}) "
                                f"for {name} in [{extent[0]}, {extent[1]}] (the same covering, widened "
                                f"until a piece fails or {EXTENT_DOUBLINGS} doublings; members there "
                                "need not converge)")
            evidence += stable_lines
            if stable:
                return verified(info, evidence, method)
            return gap(info, evidence + [
                f"Rioul's exponent is largest at {name} = {p}; that the true Hoelder exponents "
                f"are too needs stable shifts for every {name}, which is not established"],
                None, method)
        found = smoother_point(family, m, h_p, cover)
        if found is not None:
            t, h = found
            info["counterexample"] = {name: str(t), "holder": [str(h.lower.lower()), str(h.upper.upper())]}
            evidence.append(f"at {name} = {t} Rioul's exponent is in "
                            f"{interval_text(h.lower, h.upper)}, above alpha(p)")
            correction = f"{name} = {t} is smoother"
            if true_p.upper is not None and h.lower > true_p.upper:
                evidence.append(f"the exponent at {name} = {p} is at most "
                                f"{interval_text(true_p.lower, true_p.upper)} (regularity decision), "
                                f"and Rioul's exponent at {name} = {t} is a lower bound of its own")
                return refuted(info, evidence, correction, Method.CERTIFIED)
            return gap(info, evidence, correction + " by Rioul's exponent", Method.CERTIFIED)
        left = ", ".join(f"({lo}, {hi})" for lo, hi, _ in cover.failed[:4])
        reasons = [f"not covered: {left}" + (" ..." if len(cover.failed) > 4 else "")] if cover.failed else []
        if cover.irrational_special:
            reasons.append(f"{cover.irrational_special} irrational parameter value(s) gain a smoothing "
                           "factor and are not checked")
        return inconclusive(info, evidence + reasons + [
            "finer pieces or longer words (verify.analysis.optimality) may close the covering; "
            "an exponent maximum that no single word attains on a side of p cannot be closed this way"])


EXTENT_DOUBLINGS = 3


def _optimality_extent(family, m, p, h_p, dom, parameter_domain):
    """The widest [lo, hi] (distance to p doubled at most EXTENT_DOUBLINGS times on each side,
    kept inside the parameter's own domain) on which the covering still closes, or None."""
    from ...analysis.optimality import cover_optimality
    p, lo, hi = to_fmpq(p), to_fmpq(dom.lower), to_fmpq(dom.upper)
    for side in (-1, 1):
        end = lo if side < 0 else hi
        bound, closed = None, True
        if parameter_domain is not None:
            bound = parameter_domain.lower if side < 0 else parameter_domain.upper
            closed = parameter_domain.lower_closed if side < 0 else parameter_domain.upper_closed
            if bound.is_infinite:
                bound = None
            elif not bound.is_Rational:
                continue                  # an irrational end of the domain: no widening this side
            else:
                bound = to_fmpq(bound)
        for _ in range(EXTENT_DOUBLINGS):
            wider = p + (end - p) * 2
            if bound is not None:
                beyond = wider < bound if side < 0 else wider > bound
                if beyond or (wider == bound and not closed):
                    break                 # outside the parameter's own domain
            piece = (wider, end) if side < 0 else (end, wider)
            if not cover_optimality(family, m, p, h_p, *piece, True, True).complete:
                break
            end = wider
        lo, hi = (end, hi) if side < 0 else (lo, end)
    if (lo, hi) == (to_fmpq(dom.lower), to_fmpq(dom.upper)):
        return None
    return lo, hi


def _round_down(ball: flint.arb) -> str:
    return str(math.floor(float(ball.lower()) * 10 ** 6 - 1) / 10 ** 6)


def _round_up(ball: flint.arb) -> str:
    return str(math.ceil(float(ball.upper()) * 10 ** 6 + 1) / 10 ** 6)
