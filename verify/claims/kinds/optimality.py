"""'The parameter value p gives the highest smoothness in the family': Rioul's exponent at p
against the family's, from the family facade (:mod:`verify.analysis.family`: the exponent
profile, the covering alpha(t) <= alpha(p), a smoother member, the covering's extent)."""
from __future__ import annotations

from dataclasses import dataclass

import sympy

from ...analysis.family import EXTENT_DOUBLINGS
from ...core.laurent import to_fmpq
from ...core.precision import interval_text
from ..base import Kind, Stated, bad, gap, inconclusive, refuted, register, verified
from ..evidence import STABLE_SHIFTS_MISSING, class_text, regularity_info
from ..verdict import Method


@dataclass(frozen=True)
class OptimalStated(Stated):
    parameter: str
    value: sympy.Expr                        # p, rational
    others: tuple[sympy.Expr, ...] = ()      # compare_with: values the paper names


@register
class OptimalParameterKind(Kind):
    """'The parameter value p gives the highest smoothness in the family.'

    Rioul's Hoelder exponent at p is certified, sampled over the range (the profile drawn in
    the report: ``derived["profile"]`` = :meth:`verify.analysis.family_results.Profile.rows`,
    also the ``profile`` field of the OptimalityResult), and bounded above by alpha(p) on a covering of the whole range
    (verify.analysis.optimality: exact sign tests of det(r I -+ T_w(t)) piece by piece).
    """
    name = "optimal-parameter"
    summary = "a parameter value that maximises the smoothness of a family"
    needs_instance = False
    free_parameters_allowed = True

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
        if name in claim.domain:
            d = claim.domain[name]
            if not (d.lower.is_Rational and d.upper.is_Rational):
                bad(claim, f"domain.{name}", "the comparison range needs rational ends")
            if not d.contains(value):
                bad(claim, "stated.value", f"{value} is not in the claimed range {d}")
        for field, v in [("value", value)] + [(f"compare_with[{i}]", o) for i, o in enumerate(others)]:
            dom = scheme.parameters[name].domain
            if not v.is_number or (dom is not None and not dom.contains(v)):
                bad(claim, f"stated.{field}", f"{v} is not a number in the parameter's domain {dom}")
            try:                        # every compared member must be a mask over Q
                scheme.laurent({**claim.at, name: v})
            except ValueError as err:
                bad(claim, f"stated.{field}", f"at {name} = {v}: {err}")
        return OptimalStated(name, value, tuple(others))

    def check(self, ctx, stated: OptimalStated):
        name, p = stated.parameter, stated.value
        dom = ctx.claim.domain.get(name)        # a comparison outside the claimed range is evidence only
        fam = ctx.family(name, dom)
        evidence, info = [], {}
        named = sorted(set([p] + list(stated.others)))
        profile = fam.profile(named)
        for v in named:
            an = fam.member(v)
            record = regularity_info(an)
            point = profile.at(v)
            line = f"at {name} = {v}: " + class_text(an)
            if point is not None:
                h = point.exponent
                record["holder"] = [str(h.lower.lower()), str(h.upper.upper())]
                line += (f"; Rioul's exponent in {interval_text(h.lower, h.upper)}"
                         + (f" = {h.exact_form}" if h.exact_form is not None else "")
                         + f"; shifts {record.get('shifts', 'undecided')}")
            info[f"{name}={v}"] = record
            evidence.append(line)
        if profile.points:
            info["profile"] = profile.rows()
        at_p = profile.at(p)
        if at_p is None:
            return inconclusive(info, evidence + [f"the scheme at {name} = {p} has no smoothing "
                                                  "factor: it has no Hoelder exponent to compare"])
        h_p = at_p.exponent
        true_p = fam.member(p).regularity.exponent
        if not at_p.stable and true_p.upper is not None:
            evidence.append(f"at {name} = {p} the shifts are unstable; its Hoelder exponent is its "
                            f"stable generator's, {interval_text(true_p.lower, true_p.upper)}")
        # Rioul's exponent is a lower bound of the true one everywhere; at p the true exponent
        # is bounded above by the regularity facade (stable shifts, or the stable generator)
        found = fam.smoother_sample(p, profile)
        if found is not None:
            v, h = found.value, found.exponent
            evidence.append(f"certified larger Rioul exponents than the exponent at the claimed value "
                            f"at {name} = " + ", ".join(str(x) for x in found.above)
                            + f"; the largest at {name} = {v}: {interval_text(h.lower, h.upper)}")
            correction = f"{name} = {v} is smoother"
            if found.certain:
                evidence.append(f"Rioul's exponent is a lower bound of the Hoelder exponent at {name} = "
                                f"{v}; the exponent at {name} = {p} is at most "
                                f"{interval_text(true_p.lower, true_p.upper)}")
                return refuted(info, evidence, correction, Method.CERTIFIED)
            evidence.append(f"the exponent at {name} = {p} is not bounded above")
            return gap(info, evidence, correction + " by Rioul's exponent", Method.CERTIFIED)
        if dom is None:
            return inconclusive(info, evidence + ["optimality needs a parameter range: give the claim "
                                                  "a domain to cover"])
        return _cover(fam, p, info, evidence, h_p, true_p, profile)


def _cover(fam, p, info, evidence, h_p, true_p, profile):
    """The covering of the range (FamilyAnalysis.optimality) as a verdict."""
    name, dom, m = fam.parameter, fam.domain, fam.m
    try:
        fam.family
    except ValueError as err:
        return inconclusive(info, evidence + [f"{err}: the covering needs a mask polynomial in "
                                              f"{name}"])
    result = fam.optimality(p, h_p, profile)
    cover = result.covering
    info["covering"] = _covering_record(cover)
    evidence += _covering_lines(name, dom, m, p, cover)
    if result.complete:
        exact = cover.target is not None and all(h.exact_form is not None for _, h, _ in cover.special)
        method = Method.EXACT if exact else Method.CERTIFIED
        extent = fam.optimality_extent(p, h_p)
        if extent is not None:
            info["certified_range"] = [str(extent[0]), str(extent[1])]
            evidence.append(f"beyond the claimed range, Rioul's exponent stays at most alpha({p}) "
                            f"for {name} in [{extent[0]}, {extent[1]}] (the same covering, widened "
                            f"until a piece fails or {EXTENT_DOUBLINGS} doublings; members there "
                            "need not converge)")
        evidence += list(result.stability.lines)
        if result.stability.stable:
            return verified(info, evidence, method)
        return gap(info, evidence + [
            f"Rioul's exponent is largest at {name} = {p}; that the true Hoelder exponents "
            f"are too needs stable shifts for every {name}, which is not established"],
            None, method)
    if result.smoother is not None:
        t, h = result.smoother
        info["counterexample"] = {name: str(t), "holder": [str(h.lower.lower()), str(h.upper.upper())]}
        evidence.append(f"at {name} = {t} Rioul's exponent is in "
                        f"{interval_text(h.lower, h.upper)}, above alpha(p)")
        correction = f"{name} = {t} is smoother"
        if result.smoother_certain:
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


def _covering_record(cover) -> dict:
    """The covering as the derived record (the report's figure shades its pieces)."""
    return {"factors": cover.factors,
            "target_rho": str(cover.target) if cover.target is not None else None,
            "pieces": [[str(lo), str(hi), "".join(map(str, w)), "+" if s > 0 else "-"]
                       for lo, hi, w, s in cover.pieces],
            "not_covered": [[str(lo), str(hi)] for lo, hi, _ in cover.failed],
            "special_points": [[str(t), str(h.lower.lower()), str(h.upper.upper())]
                               for t, h, _ in cover.special]}


def _covering_lines(name, dom, m, p, cover) -> list[str]:
    """The covering's argument: the pieces with their words, and the special values."""
    n = cover.factors
    lines = [
        f"covering of {name} in {dom}: (1+...+z^{m - 1})^{n} divides the symbol for every {name}; "
        f"with rho_p = {m}^({n - 1} - alpha(p))"
        + (f" = {cover.target}" if cover.target is not None else " (bounded above)")
        + f", {len(cover.pieces)} piece(s) where a product T_u of transition matrices has a "
        "real eigenvalue of modulus >= rho_p^|u| for every parameter value (exact Sturm sign "
        "tests), so alpha <= alpha(p) there: " + "; ".join(
            f"[{lo}, {hi}] by u = {''.join(map(str, u))}" for lo, hi, u, _ in cover.pieces[:6])
        + (" ..." if len(cover.pieces) > 6 else "")]
    for t, h, below in cover.special:
        lines.append(f"{name} = {t} gains a smoothing factor, so the covering leaves it out; "
                     + ("it is the claimed value" if t == to_fmpq(p) else
                        f"its exponent, in {interval_text(h.lower, h.upper)}, is "
                        + ("not above alpha(p)" if below else "not certified below alpha(p)")))
    return lines


__all__ = ["OptimalParameterKind", "OptimalStated", "STABLE_SHIFTS_MISSING"]
