"""level-relation and level-limit: statements about level-k expressions over the set of h.

lhs REL rhs for every alpha of a domain and every level k >= kmin is decided by
:meth:`verify.analysis.nonstationary.LevelAnalysis.decide` (exactly over the set of h, or
level by level with certified boxes); a limit as k -> oo and its rate are the value and the
order of vanishing at h = 0 (:meth:`LevelAnalysis.rate`).  See :mod:`verify.claims.level_base`.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy

from ...analysis.level_results import RELATIONS
from ...analysis.ratfun import NotReducible, Undecided
from ..base import Stated, inconclusive, refuted, register, verified
from ..level_base import (
    MAX_KMIN,
    LevelKind,
    level_analysis,
    level_domain,
    level_expr,
    method_of,
    point,
    rate_text,
    witness,
)


@dataclass(frozen=True)
class RelationStated(Stated):
    lhs: sympy.Expr
    relation: str
    rhs: sympy.Expr
    kmin: int
    text: str                                  # the statement as printed: lhs REL rhs
    correction: "RelationStated | None" = None


def _relation(reader, claim, scheme) -> RelationStated:
    lhs = level_expr(reader, "lhs", claim, scheme)
    relation = reader.string("relation", choices=set(RELATIONS))
    rhs = level_expr(reader, "rhs", claim, scheme)
    kmin = reader.integer("kmin", required=False, default=0, minimum=0, maximum=MAX_KMIN)
    return RelationStated(lhs, relation, rhs, kmin, f"{reader.raw('lhs')} {relation} {reader.raw('rhs')}")


@register
class LevelRelationKind(LevelKind):
    name = "level-relation"
    summary = "lhs REL rhs for all parameter values in a domain and all levels k >= kmin"

    def read(self, reader, claim, scheme, paper) -> RelationStated:
        stated = _relation(reader, claim, scheme)
        corr = reader.sub("correction", required=False)
        if corr is None:
            return stated
        correction = _relation(corr, claim, scheme)
        corr.finish()
        return RelationStated(stated.lhs, stated.relation, stated.rhs, stated.kmin, stated.text, correction)

    def check(self, ctx, stated: RelationStated):
        la = level_analysis(ctx.scheme)
        dom = level_domain(ctx.claim, ctx.scheme)
        d = la.decide(stated.lhs, stated.relation, stated.rhs, dom, stated.kmin)
        text = stated.text
        derived: dict[str, Any] = {"statement": text, "region_of_failure": d.region}
        if d.witness is not None:
            derived["counterexample"] = witness(d)
        scope = self.scope(ctx.claim, ctx.scheme) + str(stated.kmin)
        method = method_of(d)
        if d.status == "holds":
            return verified(derived, [f"{text} {scope}"] + d.evidence, method)
        if d.status == "undecided":
            return inconclusive(derived, d.evidence + ["raise: nothing to raise for k beyond the "
                                                       "box levels; an asymptotic argument is needed"])
        correction = None
        evidence = list(d.evidence)
        c = stated.correction
        if c is not None:
            dc = la.decide(c.lhs, c.relation, c.rhs, dom, c.kmin)
            ctext = f"{c.text} (k >= {c.kmin})"
            correction = (f"{ctext}: " + ("verified" if dc.status == "holds" else
                                          f"the suggested correction also {dc.status}"))
            evidence.append("suggested correction " + correction + "; " + "; ".join(dc.evidence[-2:]))
        return refuted(derived, evidence, correction or "the statement fails where stated", method)


@dataclass(frozen=True)
class LimitStated(Stated):
    of: sympy.Expr
    limit: sympy.Expr
    order: int | None


@register
class LevelLimitKind(LevelKind):
    name = "level-limit"
    summary = "lim_{k->oo} of a level-k expression, optionally with the rate |f - L| <= K m^(-p k)"

    def read(self, reader, claim, scheme, paper) -> LimitStated:
        return LimitStated(level_expr(reader, "of", claim, scheme),
                           reader.exact("limit", rational=True),
                           reader.integer("order", required=False, minimum=1))

    def check(self, ctx, stated: LimitStated):
        la = level_analysis(ctx.scheme)
        dom = level_domain(ctx.claim, ctx.scheme)
        m, name = la.m, la.parameter.name
        of = stated.of
        f = la.to_h(of)
        if not la.is_h_only(f):
            return inconclusive({}, [f"{of} does not depend on alpha/{m}^k alone"])
        try:
            r = la.rate(f, dom)
        except (NotReducible, Undecided, ZeroDivisionError) as err:
            return inconclusive({}, [f"the limit could not be derived exactly: {err}"])
        # where the terms exist: a pole at an (alpha, k) of the set (h = 0 included)
        d = la.defined({str(of): of}, dom)
        if r.diverges:
            return self._diverges(r, d, la, dom, of)
        limit = sympy.Rational(int(r.limit.p), int(r.limit.q))
        derived: dict[str, Any] = {"limit": str(limit), "order": r.order,
                   "coefficient": str(r.coefficient) if r.coefficient is not None else None}
        ev = [rate_text(r, str(of), m) + ": exact (half-angle rational function at t = 0)"]
        if la.contains_zero(dom):
            ev.append(f"{name} = 0 is in the domain: there h = 0 at every level, and every term is the "
                      f"value {limit} of the (continuous extension of the) expression at h = 0")
        if limit != stated.limit:
            return refuted(derived, ev, f"the limit is {limit}")
        if d.status == "fails":
            derived["undefined_at"] = witness(d)
            if stated.order is not None:
                # |f - L| <= K m^(-p k) at every level needs f finite at every level
                return refuted(derived, ev + d.evidence, f"{of} is undefined at {point(d)}: the "
                               "bound cannot hold at that level")
            ev.append(f"{of} is undefined at {point(d)} (a pole, met at finitely many levels "
                      f"for a fixed {name}): the limit is a property of the tail of the sequence")
        elif d.status != "holds" and stated.order is not None:
            return inconclusive(derived, ev + ["could not certify that the expression is finite "
                                               "at every level"] + d.evidence)
        if stated.order is not None and la.only_zero(dom):
            ev.append(f"the set of h is the single point h = 0 ({name} = 0 only): every term is "
                      f"{limit}, so |f - L| = 0 <= K {m}^(-p k) at every level, for every p")
        elif stated.order is not None:
            p = stated.order
            ev.append(f"for fixed alpha, h^v = alpha^v {m}^(-v k): |f - L| <= K {m}^(-v k) with K "
                      "independent of k (f is finite at every h = alpha/m^k, certified, and "
                      "|f - L| = O(h^v) as h -> 0)")
            if r.order is not None and r.order < p:
                return refuted(derived, ev, f"the rate is {m}^(-{r.order} k), not {m}^(-{p} k)")
        return verified(derived, ev)

    @staticmethod
    def _diverges(r, d, la, dom, of):
        """A pole at h = 0: the limit does not exist."""
        m, name = la.m, la.parameter.name
        derived: dict[str, Any] = {"limit": None, "order": r.order, "coefficient": str(r.coefficient)}
        ev = [rate_text(r, str(of), m) + ": exact (half-angle rational function at t = 0)"]
        if d.status == "fails" and d.witness is not None and d.witness[0] == "0":
            ev.append(f"{name} = 0 is in the domain: there h = 0 at every level and every term "
                      f"is undefined (the pole at h = 0)")
        if la.has_positive(dom):
            side = "+oo" if r.coefficient > 0 else "-oo"
            ev.append(f"for every fixed {name} > 0, h = {name}/{m}^k -> 0 and {of} = "
                      f"({r.coefficient}) {name}^{r.order} {m}^({-r.order} k) (1 + o(1)) -> {side}")
        return refuted(derived, ev, f"the limit does not exist: |{of}| -> oo as k -> oo "
                       f"(a pole of order {-r.order} at h = 0)")
