"""Claims about norms of the difference schemes and their contractivity (Dyn-Levin 2002)."""
from __future__ import annotations

import operator
from dataclasses import dataclass

import sympy

from ...analysis.derivations import describe_test
from ..base import Kind, Stated, bad, discrepancy, fmt, inconclusive, matches, rat, refuted, register, verified
from ..evidence import BUDGET_HINT, no_difference
from ..verdict import Method

RELATIONS = {"< 1": operator.lt, "<= 1": operator.le, "> 1": operator.gt, ">= 1": operator.ge}


@dataclass(frozen=True)
class NormStated(Stated):
    order: int                          # n of (1/m) S_n; 0: the scheme S itself
    steps: int                          # L of ||(.)^L||
    value: sympy.Expr | None
    sums: tuple[sympy.Expr, ...] | None
    relation: str | None                # a key of RELATIONS


@dataclass(frozen=True)
class ContractivityStated(Stated):
    order: int
    contractive: bool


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
        return NormStated(order, steps, value, None if sums is None else tuple(sums), relation)

    def check(self, ctx, stated: NormStated):
        an = ctx.analysis()
        n, L, m = stated.order, stated.steps, an.m
        if n > an.factors:
            return refuted({"smoothing_factors": an.factors}, [no_difference(n, an.factors)],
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
        if stated.value is not None and not matches(stated.value, result.value):
            wrong.append(f"{name} = {result.value}, stated {fmt(stated.value)}")
        if stated.sums is not None:
            ssums = sorted(set(sympy.Rational(s) for s in stated.sums))
            if ssums != [rat(s) for s in distinct]:
                wrong.append(f"the class sums are {fmt(distinct)}, stated {fmt(ssums)}")
        relation_ok = True
        if stated.relation is not None:
            relation_ok = RELATIONS[stated.relation](rat(result.value), 1)
            evidence.append(f"{result.value} {stated.relation}: "
                            + ("holds" if relation_ok else "does not hold"))
        if not relation_ok:
            return refuted(info, evidence + wrong,
                           f"{name} = {result.value}, which is not {stated.relation}")
        if wrong:
            if stated.relation is not None:
                return discrepancy(info, evidence + wrong, "; ".join(wrong))
            return refuted(info, evidence + wrong, "; ".join(wrong))
        return verified(info, evidence)


@register
class ContractivityKind(Kind):
    name = "contractivity"
    summary = "(1/m) S_n is contractive (some ||((1/m) S_n)^L|| < 1) or not (no such L)"

    def parse(self, reader, claim, scheme, paper):
        return ContractivityStated(reader.integer("difference", minimum=1), reader.boolean("contractive"))

    def check(self, ctx, stated: ContractivityStated):
        an = ctx.analysis()
        t = an.test(stated.order)
        evidence = describe_test(t, an.m)
        info = {"status": t.status}
        if t.contractivity is not None and t.contractivity.is_contractive:
            info["contractive_at_L"] = t.contractivity.contractive_at
        if t.lower_bound is not None:
            info["jsr_lower_bound"] = str(t.lower_bound.ball)
        method = Method.CERTIFIED if t.status == "not-contractive" else Method.EXACT
        if t.status == "undecided":
            return inconclusive(info, evidence + [BUDGET_HINT])
        if t.status == "no-difference-scheme":   # a statement about an object that does not exist
            return refuted(info, evidence, f"S_{stated.order} does not exist: only {an.factors} "
                                           "smoothing factor(s)")
        holds = t.status == "contractive"
        if holds == stated.contractive:
            return verified(info, evidence, method)
        return refuted(info, evidence, f"(1/{an.m}) S_{stated.order} is "
                       + ("contractive" if holds else "not contractive"), method)
