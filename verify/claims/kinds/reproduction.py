"""Claims about polynomial generation, reproduction and approximation order."""
from __future__ import annotations

from dataclasses import dataclass

from ..base import Kind, Stated, inconclusive, refuted, register, verified
from ..verdict import Method, Result, Verdict


@dataclass(frozen=True)
class DegreeStated(Stated):
    degree: int
    relation: str = "at-least"       # 'at-least' | 'exactly'
    sense: str | None = None         # 'step' | 'limit'; None: both readings, which must agree


@dataclass(frozen=True)
class OrderStated(Stated):
    order: int                       # the approximation order


def _conditions(an) -> list[str]:
    rep = an.reproduction
    lines = [f"tau = a'(1)/{an.m} = {rep.tau}",
             f"generation (Conti-Hormann): a(1) = {an.m} and D^j a vanishes at the nontrivial "
             f"roots of unity of order dividing {an.m} for j <= {rep.generation}"
             + (f", not for j = {rep.generation + 1}" if rep.generation >= 0 else "")]
    rows = [f"D^{j}a(1) = {v} (needed {r}{', ok' if v == r else ''})"
            for j, (v, r) in enumerate(zip(rep.derivative_values_at_one, rep.required_values_at_one))]
    lines.append("reproduction needs D^j a(1) = m tau (tau-1)...(tau-j+1): " + "; ".join(rows))
    lines.append(f"hence the scheme generates degree {rep.generation} and reproduces degree "
                 f"{rep.reproduction}")
    return lines


class _DegreeKind(Kind):
    """Two readings of 'the scheme reproduces (generates) degree d': one subdivision step maps
    the samples of every p of degree <= d to samples of p (Conti-Hormann's definition, decided by
    the symbol conditions), or the limit function of those samples is p (decided through the
    Strang-Fix order, verify.analysis.reproduction.limit_reproduction).  They agree when the
    shifts of phi are linearly independent; when they do not and the readings give different
    truths, the claim must say which it means (stated.sense)."""
    attribute = ""
    verb = ""

    def parse(self, reader, claim, scheme, paper):
        degree = reader.integer("degree", minimum=0)
        relation = reader.string("relation", required=False, default="at-least",
                                 choices={"at-least", "exactly"})
        sense = reader.string("sense", required=False, choices={"step", "limit"})
        return DegreeStated(degree, relation, sense)

    def check(self, ctx, stated: DegreeStated):
        an = ctx.analysis()
        step = getattr(an.reproduction, self.attribute)
        limit_report = an.regularity.approximation.limit
        limit = getattr(limit_report, self.attribute) if limit_report is not None else None
        info = {self.attribute + "_degree": step, "tau": str(an.reproduction.tau)}
        evidence = _conditions(an)
        if limit is not None:
            info["limit_" + self.attribute + "_degree"] = limit
            evidence.append(f"the limit function of the samples {self.verb} degree {limit} "
                            f"(Strang-Fix order {limit_report.strang_fix_order})"
                            + ("" if limit == step else ": more than one step, because the shifts "
                               "of the basic limit function are linearly dependent"))
        d, exactly = stated.degree, stated.relation == "exactly"

        def holds(value):
            return value == d if exactly else value >= d
        readings = {"step": step, "limit": limit}
        sense = stated.sense
        if sense is None and limit is not None and holds(step) != holds(limit):
            return Result(Verdict.UNCHECKABLE, Method.NONE, info, tuple(evidence + [
                f"the two readings differ: one step {self.verb} degree {step}, the limit {limit}; "
                "say which the paper means with stated.sense = \"step\" or \"limit\""]))
        sense = sense or "step"
        value = readings[sense]
        if value is None:
            return inconclusive(info, evidence + ["a(1) is not m: the limit reading does not apply"])
        what = "one step of the scheme" if sense == "step" else "the limit of the scheme"
        if holds(value):
            return verified(info, evidence)
        return refuted(info, evidence, f"{what} {self.verb} polynomials of degree <= {value} and no higher")


@register
class ReproductionKind(_DegreeKind):
    name = "reproduction"
    summary = "reproduction of polynomials of degree <= d (Conti-Hormann, with tau = a'(1)/m)"
    attribute = "reproduction"
    verb = "reproduces"


@register
class GenerationKind(_DegreeKind):
    name = "generation"
    summary = "generation of polynomials of degree <= d"
    attribute = "generation"
    verb = "generates"


@register
class ApproximationOrderKind(Kind):
    name = "approximation-order"
    summary = "approximation order = 1 + the degree the limit reproduces, for a convergent scheme"

    def parse(self, reader, claim, scheme, paper):
        return OrderStated(reader.integer("order", minimum=0))

    def check(self, ctx, stated: OrderStated):
        an = ctx.analysis()
        ap = an.regularity.approximation
        evidence = _conditions(an) + list(ap.lines)
        info = {"approximation_order": ap.order, "step_reproduction_degree": ap.step_reproduction}
        if ap.limit is not None:
            info["limit_reproduction_degree"] = ap.limit.reproduction
        if ap.converges is False:
            return refuted(info, evidence, "the scheme does not converge: it has no approximation order",
                           Method(an.regularity.convergence.method))
        if ap.order is None:
            return inconclusive(info, evidence + ["convergence is not certified, so the approximation "
                                                  "order does not follow (raise the budget)"])
        if ap.order == stated.order:
            return verified(info, evidence)
        return refuted(info, evidence, f"the approximation order is {ap.order}")
