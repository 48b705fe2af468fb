"""Claims about Hoelder regularity (Rioul 1992; Dyn-Levin 2002)."""
from __future__ import annotations

from dataclasses import dataclass

import flint
import sympy

from ...analysis.arbeval import arb_value
from ...core.expr import PrintedDecimal
from ...core.precision import exact_ball, interval_text, working_precision
from ..base import Kind, Stated, bad, discrepancy, fmt, gap, inconclusive, rat, refuted, register, verified
from ..verdict import Method


@dataclass(frozen=True)
class HolderStated(Stated):
    value: sympy.Expr | PrintedDecimal        # the stated exponent (a printed decimal covers its rounding)


@dataclass(frozen=True)
class NormFormulaStated(Stated):
    order: int                   # n of (1/m) S_n in the formula
    offset: sympy.Expr           # c in R_H = c + v^k
    steps: int                   # v^1 .. v^steps are compared


def holder_lines(an) -> tuple[dict, list[str]]:
    """The certified exponent of phi (verify.analysis.regularity) as derived record and lines."""
    ex = an.regularity.exponent
    r = ex.rioul
    enc = r.jsr
    info = {"order": r.order, "holder_lower": str(ex.lower.lower()),
            "holder_upper": str(ex.upper.upper()) if ex.upper is not None else None,
            "holder_exact": str(ex.exact_form) if ex.exact_form is not None else None,
            "rioul_lower": str(r.lower.lower()), "rioul_upper": str(r.upper.upper()),
            "jsr_lower": str(enc.lower), "jsr_upper": str(enc.upper),
            "width": f"{ex.width:.3g}" if ex.width is not None else None,
            "shifts": "stable" if an.regularity.stability.stable else "unstable"}
    return info, list(ex.lines)


def _interval(value):
    """The stated value as an exact interval [lo, hi] (a printed decimal covers its rounding)."""
    if isinstance(value, PrintedDecimal):
        return value.value - value.radius, value.value + value.radius
    return value, value


def _position(exact, lo, hi, bits: int) -> int | None:
    """-1 / 0 / +1: the exact value lies below / inside / above [lo, hi]; None if undecided.
    Decided exactly for rational values and identities, else by arb balls at rising precision."""
    if exact.is_Rational and lo.is_Rational and hi.is_Rational:
        return -1 if exact < lo else 1 if exact > hi else 0
    if lo == hi and sympy.simplify(exact - lo) == 0:
        return 0
    for prec in (bits, 4 * bits, 16 * bits):
        with working_precision(prec):
            v, lo_b, hi_b = _ball(exact), _ball(lo), _ball(hi)
            if v < lo_b:
                return -1
            if v > hi_b:
                return 1
            if lo != hi and v > lo_b and v < hi_b:
                return 0
    return None


def _ball(value) -> flint.arb:
    """A certified ball of an exact stated value (rational, or a closed form such as log(3)/2)."""
    if getattr(value, "is_Rational", False):
        return exact_ball(value)
    with working_precision(160):
        return arb_value(value, {})


@register
class HolderExponentKind(Kind):
    name = "holder-exponent"
    summary = "the Hoelder exponent of the basic limit function, judged against a certified enclosure"

    def parse(self, reader, claim, scheme, paper):
        value = reader.number("value")
        if not isinstance(value, PrintedDecimal) and not value.is_real:
            bad(claim, "stated.value", "expected a real number")
        return HolderStated(value)

    def check(self, ctx, stated: HolderStated):
        an = ctx.analysis()
        if not an.sum_rules:
            sums = ", ".join(str(v) for v in an.submask_sums)
            return refuted({"submask_sums": [str(v) for v in an.submask_sums]},
                           [f"the sub-mask sums are {sums}, not all 1"],
                           "the scheme does not converge: it has no Hoelder exponent")
        info, lines = holder_lines(an)
        ex = an.regularity.exponent
        value = stated.value
        conv = an.regularity.convergence
        if conv.holds is False:      # phi has an exponent, but the scheme has no limit functions
            return refuted(info, list(conv.lines) + lines,
                           "the scheme does not converge, so its limits have no Hoelder exponent (its "
                           f"basic limit function's is {interval_text(ex.lower, ex.upper)})",
                           Method(conv.method))
        lo_s, hi_s = _interval(value)
        # enough bits to tell the stated digits apart (a printed decimal of 60 digits needs ~200)
        bits = 128 + 4 * len(value.text if isinstance(value, PrintedDecimal) else str(value))
        with working_precision(bits):
            lo_b, hi_b = _ball(lo_s), _ball(hi_s)
        method = Method.EXACT if ex.exact_form is not None else Method.CERTIFIED
        if ex.exact_form is not None:
            # a proven closed form is compared with the stated value exactly, or with certified
            # balls at rising precision, never with a rounded float
            where = _position(ex.exact_form, lo_s, hi_s, bits)
            if where == 0:
                return verified(info, lines + ([] if lo_s == hi_s else [
                    f"the exact exponent {ex.exact_form} lies within the stated {fmt(value)} = "
                    f"[{lo_s}, {hi_s}]"]), Method.EXACT)
            if where is not None:
                return refuted(info, lines + [f"the exact exponent {ex.exact_form} lies "
                                              + ("below" if where < 0 else "above")
                                              + f" the stated [{lo_s}, {hi_s}]"],
                               f"the Hoelder exponent is exactly {ex.exact_form} = "
                               f"{interval_text(ex.lower, ex.upper)}", Method.EXACT)
        elif ex.upper is not None and lo_s != hi_s and ex.lower > lo_b and ex.upper < hi_b:
            return verified(info, lines + [f"the enclosure lies within the stated {fmt(value)} = "
                                           f"[{lo_s}, {hi_s}]"], method)
        correct = (f"the Hoelder exponent is in {interval_text(ex.lower, ex.upper)}"
                   + (" (a lower bound only)" if ex.upper is None else "")
                   + (f", exactly {ex.exact_form}" if ex.exact_form is not None else
                      f"; its upper end is {ex.rioul.upper_form}" if ex.upper is not None
                      and ex.generator is None and ex.rioul.upper_form is not None else ""))
        if ex.lower > hi_b:
            return refuted(info, lines + [f"the stated range [{lo_s}, {hi_s}] lies below a certified "
                                          "lower bound of the exponent"], correct, method)
        if ex.upper is not None and ex.upper < lo_b:
            return refuted(info, lines + [f"the stated range [{lo_s}, {hi_s}] lies above the exponent, "
                                          "which Rioul's formula gives exactly for stable shifts"],
                           correct, method)
        if ex.upper is None:
            return gap(info, lines + [f"the stated range [{lo_s}, {hi_s}] is not below the certified "
                                      "lower bound; an upper bound is not established"], correct, method)
        if ex.exact_form is None and lo_s == hi_s and ex.lower < lo_b and ex.upper > hi_b:
            return inconclusive(info, lines + [
                "the enclosure contains the stated exact value, but equality needs a proven closed "
                "form of rho, which is not found (a longer search narrows the enclosure, it cannot "
                "prove an irrational value)"])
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
        if steps > 22 or scheme.arity ** steps > 2 ** 22:      # as a norm claim; no huge power
            bad(claim, "stated.check_steps", f"{scheme.arity}^{steps} residue classes are beyond "
                                             "the exact norm's size limit (2^22)")
        order = reader.integer("difference", minimum=1)
        return NormFormulaStated(order, reader.exact("offset"), steps)

    def check(self, ctx, stated: NormFormulaStated):
        an = ctx.analysis()
        n, m = stated.order, an.m
        if not an.sum_rules:
            return refuted({"submask_sums": [str(v) for v in an.submask_sums]},
                           ["the sub-mask sums are not all 1"],
                           "the scheme does not converge: it has no Hoelder regularity")
        if n > an.factors:
            return refuted({"smoothing_factors": an.factors}, [f"a_{n} does not exist"], f"S_{n} does not exist")
        norms = [an.norm(n, k).value for k in range(1, stated.steps + 1)]
        vs = [-(flint.arb(v).log() / flint.arb(m).log()) / k for k, v in enumerate(norms, start=1)]
        info, lines = holder_lines(an)
        info["v_k"] = [str(v) for v in vs]
        lines = [f"v^{k} = -log_{m} ||((1/{m}) S_{n})^{k}|| / {k} = {v}" for k, v in enumerate(vs, start=1)] + lines
        ex = an.regularity.exponent
        h = ex.rioul
        enc = h.jsr
        norm1 = rat(norms[0])
        if n != h.order or sympy.simplify(stated.offset - (n - 1)) != 0:
            return inconclusive(info, lines + [f"the formula uses S_{n} with offset {stated.offset}; "
                                               f"Rioul's exponent uses the last difference scheme S_{h.order} "
                                               f"with offset {h.order - 1}, so the two are not compared"])
        rho_is_norm = enc.exact is not None and sympy.simplify(enc.exact - norm1) == 0
        if rho_is_norm:
            lines.append(f"rho = ||(1/{m}) S_{n}||_inf = {norm1} exactly, so v^k = v^1 for every k")
            if not an.regularity.stability.stable:
                formula = h.exact_form
                if ex.exact_form is not None and sympy.simplify(ex.exact_form - formula) == 0:
                    lines.append("the shifts are unstable, but the exponent of the stable generator "
                                 "is the same value")
                    return verified(info, lines, Method.EXACT)
                return gap(info, lines, f"R_H = {n - 1} + v^1 is Rioul's exponent of a, only a lower "
                           "bound of the Hoelder regularity with unstable shifts; the exponent is "
                           f"{interval_text(ex.lower, ex.upper)}", Method.EXACT)
            return verified(info, lines, Method.EXACT)
        changing = [k for k, v in enumerate(vs[1:], start=2) if not v.overlaps(vs[0])]
        if changing:
            return discrepancy(info, lines + [f"v^{changing[0]} differs from v^1 (certified): the formula "
                                              "holds only in the limit, and each v^k is a lower bound"],
                               f"R_H = {n - 1} + lim_k v^k = {n - 1} - log_{m} rho", Method.CERTIFIED)
        return inconclusive(info, lines + [f"v^1 .. v^{len(vs)} cannot be told apart and rho = ||(1/{m}) S_{n}|| "
                                           "is not proven: raise check_steps or the JSR budget"])
