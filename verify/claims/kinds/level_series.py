"""level-series: convergence of sum_k m^(n k) |f_k| or sum_k m^(n k) ||S_{c^k} - S_c||.

For a fixed alpha > 0, h = alpha/m^k -> 0 and a term of order h^v behaves like m^(-v k), so
the series converges iff v > n; at alpha = 0 (h = 0 at every level) every term is the value
at h = 0.  The orders come from :class:`verify.analysis.nonstationary.LevelAnalysis`
(:meth:`~LevelAnalysis.rate`, :meth:`~LevelAnalysis.difference_order`).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import flint
import sympy

from ...analysis.exacttext import exact_text
from ...analysis.level_results import NoLimit
from ...analysis.ratfun import NotReducible, Undecided
from ...core.laurent import Laurent
from ...core.symbolic import Z
from ..base import Stated, bad, inconclusive, refuted, register, verified
from ..level_base import (
    LevelKind,
    coefficients_exist,
    laurent_coefficients,
    laurent_expr,
    level_analysis,
    level_domain,
    level_expr,
    masks_exist,
    point,
    rate_text,
    witness,
)


@dataclass(frozen=True)
class SeriesStated(Stated):
    weight: int
    converges: bool
    of: sympy.Expr | None                       # an expression, or None for the norm series
    symbol: sympy.Expr | None                   # the compared masks c^k (default: the weights)
    limit_symbol: sympy.Expr | None             # the target c (default: lim c^k)
    norm: bool
    symbol_terms: dict | None = None            # index -> coefficient of symbol
    limit: Laurent | None = None                # limit_symbol as an exact Laurent polynomial


@register
class LevelSeriesKind(LevelKind):
    name = "level-series"
    summary = "convergence of sum_k m^(n k) |of_k| (an expression) or sum_k m^(n k) ||S_{a^k} - S_a||"

    def read(self, reader, claim, scheme, paper) -> SeriesStated:
        weight = reader.integer("weight", minimum=0)
        converges = reader.boolean("converges")
        of = level_expr(reader, "of", claim, scheme, required=False)
        symbol = laurent_expr(claim, "symbol", level_expr(reader, "symbol", claim, scheme, required=False,
                                                          with_z=True))
        limit_symbol = reader.exact("limit_symbol", required=False, symbols={"z": Z})
        laurent_expr(claim, "limit_symbol", limit_symbol)
        limit = None
        if limit_symbol is not None:
            terms = laurent_coefficients(limit_symbol, claim, "stated.limit_symbol")
            for v in terms.values():
                if not getattr(v, "is_Rational", False):
                    bad(claim, "stated.limit_symbol", f"the coefficient {v} is not a rational "
                        "number (the limit mask of a stationary scheme)")
            limit = Laurent.from_dict({i: flint.fmpq(int(v.p), int(v.q)) for i, v in terms.items()})
        norm = reader.boolean("norm", required=False, default=False)
        if (of is None) == (not norm):
            bad(claim, "stated", "give exactly one of 'of' (an expression) and norm = true "
                                 "(||S_{a^k} - S_a||)")
        if not norm and (symbol is not None or limit_symbol is not None):
            bad(claim, "stated", "'symbol' and 'limit_symbol' describe the masks of norm = true "
                                 "(||S_{c^k} - S_c||); they do not apply to 'of'")
        symbol_terms = None if symbol is None else laurent_coefficients(symbol, claim, "stated.symbol")
        return SeriesStated(weight, converges, of, symbol, limit_symbol, norm, symbol_terms, limit)

    def check(self, ctx, stated: SeriesStated):
        la = level_analysis(ctx.scheme)
        dom = level_domain(ctx.claim, ctx.scheme)
        # every term of the series must exist: the expression, or the masks c^k compared
        # (the scheme's weights, or the stated symbol's coefficients), at every level
        failed, pre = self._terms_exist(la, dom, stated)
        if failed is not None:
            return failed
        try:
            if stated.of is not None:
                r = la.rate(la.to_h(stated.of), dom)
                what = f"|{stated.of}|"
                v, lead, ev = _order_of(r) + ([rate_text(r, str(stated.of), la.m)],)
            else:
                v, lead, what, ev = self._norm_order(la, dom, stated)
        except (NotReducible, Undecided, ZeroDivisionError) as err:
            return inconclusive({}, pre + [f"the rate could not be derived exactly: {err}"])
        return self._verdict(la, dom, stated, v, lead, what, pre + ev)

    @staticmethod
    def _terms_exist(la, dom, stated: SeriesStated):
        if stated.of is not None:
            d = la.defined({str(stated.of): stated.of}, dom)
            if d.status == "fails":
                return refuted({"undefined_at": witness(d)}, d.evidence,
                               f"a term of the series is undefined ({point(d)})"), []
            if d.status != "holds":
                return inconclusive({}, ["could not certify that every term is finite"] + d.evidence), []
            return None, []
        if stated.symbol_terms is not None:
            return coefficients_exist(la, dom, {"the stated symbol": stated.symbol_terms})
        return masks_exist(la, dom)

    @staticmethod
    def _verdict(la, dom, stated: SeriesStated, v, lead, what, ev):
        """The terms for a fixed alpha > 0 (h = alpha/m^k -> 0), and at alpha = 0 (h = 0)."""
        n, m, name = stated.weight, la.m, la.parameter.name
        derived: dict[str, Any] = {"order": v, "leading": str(lead)}
        terms = f"{m}^({n} k) {what}"
        if v == "pole":
            derived["order"] = None
            converges_pos, converges_zero = False, False
            ev.append(f"{what} -> oo as h -> 0: for every fixed {name} > 0 the terms {terms} tend to "
                      "infinity (the series diverges)")
        elif v is None:
            converges_pos = converges_zero = True
            ev.append(f"{what} vanishes on the whole set of h: every term is 0")
        else:
            converges_pos, converges_zero = v > n, v > 0
            ev.append(f"{what} = ({lead}) {name}^{v} {m}^(-{v} k) (1 + o(1)) for fixed {name} > 0, so "
                      f"the terms {terms} behave like ({lead}) {name}^{v} {m}^({n - v} k): "
                      + ("a convergent geometric series" if converges_pos else
                         "they do not tend to 0 (the series diverges)"))
        has_zero, has_pos = la.contains_zero(dom), la.has_positive(dom)
        if has_zero:
            ev.append(f"{name} = 0 is in the domain: there h = 0 at every level and every term is "
                      + (f"{m}^({n} k) times {lead} != 0 (the series diverges)" if v == 0 else
                         "0 (the series converges)"))
        cases = ([("pos", converges_pos)] if has_pos else []) + ([("zero", converges_zero)] if has_zero else [])
        wrong = [c for c, ok in cases if ok != stated.converges]
        if not wrong:
            return verified(derived, ev)
        if wrong[0] == "zero":
            derived["counterexample"] = {"alpha": "0"}
            if converges_zero:
                return refuted(derived, ev, f"at {name} = 0 (in the domain) every term is 0: the series "
                               "converges there, so it does not diverge for every value")
            return refuted(derived, ev, f"at {name} = 0 (in the domain) the terms are {m}^({n} k) "
                           f"times {lead}: the series diverges there")
        derived["counterexample"] = {"alpha": exact_text(_inside(dom))}
        return refuted(derived, ev, "the series " + (
            f"converges for every {name} > 0" if converges_pos else
            f"diverges for every {name} > 0: the terms do not tend to 0"))

    @staticmethod
    def _norm_order(la, dom, stated: SeriesStated):
        """(v, lead, what, evidence) of ||S_{c^k} - S_c||: c^k the weights a^k or the stated
        symbol's coefficients; c the stated limit_symbol, else lim c^k."""
        if stated.symbol_terms is None:
            coefficients, what, c = None, "||S_{a^k} - S_a||", "a"
        else:
            coefficients = {i: la.to_h(e) for i, e in stated.symbol_terms.items()}
            what, c = "||S_{c^k} - S_c||", "c"
            mixed = [i for i, e in coefficients.items() if not la.is_h_only(e)]
            if mixed:
                raise NotReducible(f"the coefficient(s) of z^{mixed} of the stated symbol depend on "
                                   f"{la.alpha} and k separately")
        target = stated.limit
        try:
            v, lead, r = la.difference_order(dom, target, coefficients)
        except NoLimit as err:
            label = f"a_{err.index}^k" if coefficients is None else f"c_{err.index}^k"
            return "pole", "oo", what, [
                f"{label} has no finite limit: " + err.rate.describe(label)
                + f"; for every fixed mask {c}, ||S_{{{c}^k}} - S_{c}|| >= |{label}| - |{c}_{err.index}| -> oo"]
        source = ("the weights a_i^k" if coefficients is None else
                  "c^k = the stated symbol's coefficients")
        if target is None:
            limit = la.limit_mask(dom, coefficients)
            ev = [f"{source}; {c} = lim {c}^k = {limit} (no limit_symbol stated: the target is the "
                  "limit of the compared masks)"]
        else:
            ev = [f"{source}; {c} = the stated limit_symbol {target}"]
        if v == 0:
            ev.append(f"some coefficient of {c}^k does not tend to the one of {c}: "
                      + r.describe("c_i^k - c_i"))
        if la.only_zero(dom):
            ev.append(f"the set of h is the single point h = 0: {c}^k is its value there at every level")
        return v, lead, what, ev


def _order_of(r):
    """(v, lead) of |f| as h -> 0: 'pole', 0 (a nonzero limit), None (f = 0) or the order."""
    if r.diverges:
        return "pole", "oo"
    if r.limit != 0:
        return 0, abs(r.limit)
    if r.order is None:
        return None, 0
    return r.order, abs(r.coefficient)


def _inside(dom):
    """A value of the domain other than 0 (its midpoint, or its one value)."""
    return dom.upper if dom.lower == dom.upper or dom.upper_closed else (dom.lower + dom.upper) / 2
