"""Claims about Hoelder regularity (Rioul 1992; Dyn-Levin 2002)."""
from __future__ import annotations

import flint
import sympy

from ..base import Kind, bad, discrepancy, fmt, gap, inconclusive, rat, refuted, register, verified
from ..verdict import Method
from ...core.expr import PrintedDecimal

RIOUL = ("alpha = (n - 1) - log_m rho, rho the joint spectral radius of the transition matrices "
         "of (1/m) S_n (Rioul 1992): the Hoelder exponent for a basic limit function with stable "
         "shifts, a lower bound otherwise")


def holder_lines(an) -> tuple[dict, list[str]]:
    h = an.holder
    enc = h.jsr
    word = "".join(str(e) for e in enc.word)
    info = {"order": h.order, "holder_lower": str(h.lower.lower()), "holder_upper": str(h.upper.upper()),
            "holder_exact": str(h.exact_form) if h.exact_form is not None else None,
            "jsr_lower": str(enc.lower), "jsr_upper": str(enc.upper), "width": f"{h.width:.3g}"}
    lines = [RIOUL,
             f"n = {h.order} smoothing factors; rho >= rho(T_{word})^(1/{len(enc.word)}) = {enc.lower}"
             + (f" = {enc.lower_form}" if enc.lower_form is not None else ""),
             ]
    if enc.exact is not None:
        lines.append(f"an invariant polytope (exact rational simplex) proves rho = {enc.exact} exactly")
        lines.append(f"alpha = {h.exact_form} = {h.lower}")
    else:
        how = ("an invariant polytope (exact rational simplex)" if enc.complete and enc.products_examined == 0
               else f"branch and bound over {enc.products_examined} products"
               + ("" if enc.complete else " (stopped by the budget)"))
        lines.append(f"rho <= {enc.upper.upper()} by {how}")
        lines.append(f"alpha in [{h.lower.lower()}, {h.upper.upper()}] (width {h.width:.3g})"
                     + (f"; upper end = {h.upper_form}" if h.upper_form is not None else ""))
    return info, lines


def _interval(value):
    """The stated value as an exact interval [lo, hi] (a printed decimal covers its rounding)."""
    if isinstance(value, PrintedDecimal):
        return value.value - value.radius, value.value + value.radius
    return value, value


@register
class HolderExponentKind(Kind):
    name = "holder-exponent"
    summary = "the Hoelder exponent (Rioul's formula), judged against a certified enclosure"

    def parse(self, reader, claim, scheme, paper):
        value = reader.number("value")
        if not isinstance(value, PrintedDecimal) and not value.is_real:
            bad(claim, "stated.value", "expected a real number")
        return {"value": value}

    def check(self, ctx, stated):
        an = ctx.analysis()
        if not an.sum_rules:
            from .smoothness import sum_rule_failure
            info, lines = sum_rule_failure(an)
            return refuted(info, lines, "the scheme does not converge: it has no Hoelder exponent")
        info, lines = holder_lines(an)
        h = an.holder
        lo_s, hi_s = _interval(stated["value"])
        lo_s_b, hi_s_b = flint.arb(str(sympy.N(lo_s, 40))), flint.arb(str(sympy.N(hi_s, 40)))
        method = Method.EXACT if h.exact_form is not None else Method.CERTIFIED
        if h.exact_form is not None and not isinstance(stated["value"], PrintedDecimal):
            if sympy.simplify(h.exact_form - stated["value"]) == 0:
                return verified(info, lines, Method.EXACT)
        inside = h.lower > lo_s_b and h.upper < hi_s_b if lo_s != hi_s else False
        if inside or (h.exact_form is not None and lo_s != hi_s and
                      lo_s <= h.exact_form.evalf(50) <= hi_s):
            return verified(info, lines + [f"the enclosure lies within the stated {fmt(stated['value'])}"
                                           f" = [{lo_s}, {hi_s}]"], method)
        correct = (f"the Hoelder exponent (Rioul) is in [{h.lower.lower()}, {h.upper.upper()}]"
                   + (f", exactly {h.exact_form}" if h.exact_form is not None else ""))
        if h.lower > hi_s_b:
            # Rioul's value is a lower bound of the true exponent in every case
            return refuted(info, lines + [f"the stated range [{lo_s}, {hi_s}] lies below a certified "
                                          "lower bound of the exponent"], correct, method)
        if h.upper < lo_s_b:
            return gap(info, lines + [f"the stated range [{lo_s}, {hi_s}] lies above Rioul's exponent; "
                                      "a larger exponent is possible only if the basic limit function "
                                      "has unstable shifts, which the paper does not argue"], correct, method)
        return inconclusive(info, lines + ["the enclosure straddles the end of the stated range: raise "
                                           "--max-word-length or the product budget"])


@register
class HolderNormFormulaKind(Kind):
    """'R_H = c + v^k for all k >= 1, where m^(-k v^k) = ||((1/m) S_n)^k||'.

    v^k = -log_m ||((1/m) S_n)^k|| / k is a lower bound that tends to -log_m rho; it is the
    same for every k exactly when rho = ||(1/m) S_n||_inf (then rho^k <= ||S^k|| <= ||S||^k).
    """
    name = "holder-norm-formula"
    summary = "R_H = c + v^k with m^(-k v^k) = ||((1/m) S_n)^k||, claimed for every k"

    def parse(self, reader, claim, scheme, paper):
        steps = reader.integer("check_steps", required=False, default=4, minimum=1)
        if scheme.arity ** steps > 2 ** 22:      # the same size limit as a norm claim's steps
            bad(claim, "stated.check_steps", f"{scheme.arity}^{steps} residue classes are beyond "
                                             "the exact norm's size limit (2^22)")
        return {"order": reader.integer("difference", minimum=1),
                "offset": reader.exact("offset"),
                "steps": steps}

    def check(self, ctx, stated):
        an = ctx.analysis()
        n, m = stated["order"], an.m
        if n > an.factors:
            return refuted({"smoothing_factors": an.factors}, [f"a_{n} does not exist"], f"S_{n} does not exist")
        norms = [an.norm(n, k).value for k in range(1, stated["steps"] + 1)]
        vs = [-(flint.arb(v).log() / flint.arb(m).log()) / k for k, v in enumerate(norms, start=1)]
        info, lines = holder_lines(an)
        info["v_k"] = [str(v) for v in vs]
        lines = [f"v^{k} = -log_{m} ||((1/{m}) S_{n})^{k}|| / {k} = {v}" for k, v in enumerate(vs, start=1)] + lines
        h = an.holder
        enc = h.jsr
        norm1 = rat(norms[0])
        if n != h.order or sympy.simplify(stated["offset"] - (n - 1)) != 0:
            return inconclusive(info, lines + [f"the formula uses S_{n} with offset {stated['offset']}; "
                                               f"Rioul's exponent uses the last difference scheme S_{h.order} "
                                               f"with offset {h.order - 1}, so the two are not compared"])
        rho_is_norm = enc.exact is not None and sympy.simplify(enc.exact - norm1) == 0
        if rho_is_norm:
            return verified(info, lines + [f"rho = ||(1/{m}) S_{n}||_inf = {norm1} exactly, so v^k = v^1 "
                                           "for every k"], Method.EXACT)
        changing = [k for k, v in enumerate(vs[1:], start=2) if not v.overlaps(vs[0])]
        if changing:
            return discrepancy(info, lines + [f"v^{changing[0]} differs from v^1 (certified): the formula "
                                              "holds only in the limit, and each v^k is a lower bound"],
                               f"R_H = {n - 1} + lim_k v^k = {n - 1} - log_{m} rho", Method.CERTIFIED)
        return inconclusive(info, lines + [f"v^1 .. v^{len(vs)} cannot be told apart and rho = ||(1/{m}) S_{n}|| "
                                           "is not proven: raise check_steps or the JSR budget"])
