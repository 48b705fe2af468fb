"""Claims about supports and the parametrisation of a scheme's points."""
from __future__ import annotations

from dataclasses import dataclass

import sympy

from ...analysis.identities import LEVEL, UndecidedIdentity, same_in_k
from ..base import Kind, Stated, bad, discrepancy, fmt_interval, inconclusive, matches, rat, refuted, register, verified

K = LEVEL


@dataclass(frozen=True)
class IntervalStated(Stated):
    lower: sympy.Expr                 # exact, or a printed decimal
    upper: sympy.Expr
    parametrisation: str = "natural"  # 'natural' | 'standard' (support claims)


@dataclass(frozen=True)
class SizeStated(Stated):
    size: sympy.Expr


@dataclass(frozen=True)
class OffsetStated(Stated):
    offset: sympy.Expr               # c_k as a formula in k
    level_shift: int = 0             # the formula is for level k + level_shift


@dataclass(frozen=True)
class ShiftStated(Stated):
    shift: sympy.Expr


@dataclass(frozen=True)
class ExpressionStated(Stated):
    expression: sympy.Expr           # in k and S


def undecided_is_inconclusive(check):
    def wrapper(self, ctx, stated):
        try:
            return check(self, ctx, stated)
        except UndecidedIdentity as err:
            return inconclusive({}, [str(err)])
    return wrapper


@register
class SupportKind(Kind):
    name = "support"
    summary = "support of the basic limit function, in the natural (tau) or standard parametrisation"

    def parse(self, reader, claim, scheme, paper):
        lo = reader.number("lower", rational=True)
        hi = reader.number("upper", rational=True)
        param = reader.string("parametrisation", required=False, default="natural",
                              choices={"natural", "standard"})
        return IntervalStated(lo, hi, param)

    def check(self, ctx, stated: IntervalStated):
        an = ctx.analysis()
        std = an.limit_support
        nat = an.shifted_limit_support
        lo_a, hi_a = an.mask_support
        evidence = [f"supp(a) = [{lo_a}, {hi_a}]; in the parametrisation i/{an.m}^k the basic limit "
                    f"function has support [{lo_a}/{an.m - 1}, {hi_a}/{an.m - 1}] = {fmt_interval(*std)}",
                    f"tau = a'(1)/{an.m} = {an.tau}; the natural parametrisation shifts by "
                    f"-tau/{an.m - 1} = {an.parameter_shift}: support {fmt_interval(*nat)}"]
        info = {"standard": fmt_interval(*std), "natural": fmt_interval(*nat), "tau": str(an.tau)}
        target, other = (nat, std) if stated.parametrisation == "natural" else (std, nat)
        ok = matches(stated.lower, target[0]) and matches(stated.upper, target[1])
        if ok:
            return verified(info, evidence)
        other_ok = matches(stated.lower, other[0]) and matches(stated.upper, other[1])
        if other_ok:
            evidence.append("the stated interval is the support in the other parametrisation")
        elif matches(stated.lower, lo_a) and matches(stated.upper, hi_a):
            evidence.append(f"the stated interval is the support of the mask, supp(a) = [{lo_a}, {hi_a}], "
                            "not that of the limit function")
        return refuted(info, evidence, f"the support is {fmt_interval(*target)} "
                       f"({stated.parametrisation} parametrisation)")


@register
class SupportSizeKind(Kind):
    name = "support-size"
    summary = "length of the support of the basic limit function"

    def parse(self, reader, claim, scheme, paper):
        return SizeStated(reader.number("size", rational=True))

    def check(self, ctx, stated: SizeStated):
        an = ctx.analysis()
        lo, hi = an.mask_support
        size = an.support_size
        evidence = [f"supp(a) = [{lo}, {hi}]; support size ({hi} - ({lo}))/{an.m - 1} = {size}"]
        info = {"size": str(size)}
        if matches(stated.size, size):
            return verified(info, evidence)
        return refuted(info, evidence, f"the support has size {size}")


@register
class MaskSupportKind(Kind):
    name = "mask-support"
    summary = "first and last index of the nonzero mask coefficients (= supp(S delta))"

    def parse(self, reader, claim, scheme, paper):
        lower = reader.integer("lower")
        return IntervalStated(lower, reader.integer("upper"))

    def check(self, ctx, stated: IntervalStated):
        lo, hi = ctx.analysis().mask_support
        info = {"mask_support": f"[{lo}, {hi}]"}
        evidence = [f"the nonzero coefficients of a run from a_{lo} to a_{hi}"]
        if (stated.lower, stated.upper) == (lo, hi):
            return verified(info, evidence)
        return refuted(info, evidence, f"supp(a) = [{lo}, {hi}]")


@register
class LevelSupportKind(Kind):
    name = "level-support"
    summary = "supp(S^k delta) as formulas in the level k"
    variables = ("k",)

    def parse(self, reader, claim, scheme, paper):
        syms = {"k": K}
        lower = reader.exact("lower", symbols=syms)
        return IntervalStated(lower, reader.exact("upper", symbols=syms))

    @undecided_is_inconclusive
    def check(self, ctx, stated: IntervalStated):
        an = ctx.analysis()
        m = an.m
        derived = an.level_support_in_k
        evidence = [f"supp(S^k delta) = supp(a) + {m} supp(S^(k-1) delta) gives "
                    f"[{sympy.simplify(derived[0])}, {sympy.simplify(derived[1])}]"]
        info = {"lower": str(sympy.simplify(derived[0])), "upper": str(sympy.simplify(derived[1]))}
        if same_in_k(stated.lower, derived[0], m) and same_in_k(stated.upper, derived[1], m):
            return verified(info, evidence)
        return refuted(info, evidence, f"supp(S^k delta) = [{info['lower']}, {info['upper']}]")


@register
class ParametrisationKind(Kind):
    name = "parametrisation"
    summary = "x_i^k = c_k + i/m^k, the points in which the scheme reproduces linear functions"
    variables = ("k",)

    def parse(self, reader, claim, scheme, paper):
        shift = reader.integer("level_shift", required=False, default=0, minimum=0)
        if shift > 64:               # m^-(k+s) with a huge s: sympy grinds on the number
            bad(claim, "stated.level_shift", "a level shift above 64 is not supported")
        return OffsetStated(reader.exact("offset", symbols={"k": K}), shift)

    @undecided_is_inconclusive
    def check(self, ctx, stated: OffsetStated):
        an = ctx.analysis()
        m = an.m
        derived = an.level_offset_in_k
        shift = stated.level_shift
        evidence = [f"tau = a'(1)/{m} = {an.tau}; c_k = -tau (1 - {m}^-k)/{m - 1} = {sympy.simplify(derived)}"]
        failing = an.rules_off_the_parametrisation(derived)
        evidence += [f"rule {j} does not map x^k to x^(k+1)" for j in failing]
        rules_ok = not failing
        if rules_ok:
            evidence.append("each of the rules maps x^k to x^(k+1) (symbolic identity in i and k)")
        info = {"offset": str(sympy.simplify(derived)), "tau": str(an.tau)}
        if not rules_ok:
            return refuted(info, evidence, "the scheme does not reproduce linear functions in any "
                                           "parametrisation of this form")
        if shift:
            evidence.append(f"the stated formula is for level k + {shift}: compared with c_(k+{shift})")
        if same_in_k(stated.offset, derived.subs(K, K + shift), m):
            return verified(info, evidence)
        return refuted(info, evidence, f"x_i^k = {info['offset']} + i/{m}^k")


@register
class ParameterShiftKind(Kind):
    name = "parameter-shift"
    summary = "psi = phi(. + c): the shift between the standard and natural parametrisations"

    def parse(self, reader, claim, scheme, paper):
        return ShiftStated(reader.exact("shift", rational=True))

    def check(self, ctx, stated: ShiftStated):
        an = ctx.analysis()
        c = an.parameter_shift
        evidence = [f"x_i^k -> i/{an.m}^k + c with c = -tau/{an.m - 1} = {c} (tau = {an.tau}), "
                    "so psi(t) = phi(t + c)"]
        info = {"shift": str(c)}
        if matches(stated.shift, c):
            return verified(info, evidence)
        return refuted(info, evidence, f"psi = phi(. + {c})")


@register
class AttachedSupportKind(Kind):
    name = "attached-support"
    summary = "the parameter values attached to supp(S^k delta), as a formula in k and S"
    variables = ("k", "S")

    def parse(self, reader, claim, scheme, paper):
        return ExpressionStated(reader.exact("expression", symbols={"k": K, "S": sympy.Symbol("S")}))

    @undecided_is_inconclusive
    def check(self, ctx, stated: ExpressionStated):
        an = ctx.analysis()
        m = an.m
        S = sympy.Symbol("S")
        ck = an.level_offset_in_k
        lo, hi = an.mask_support
        ends = dict(zip(("lower", "upper"), an.level_support_in_k))
        derived = dict(zip(("lower", "upper"), an.attached_ends_in_k))
        expr = stated.expression
        evidence = [f"the values of S^k delta sit at c_k + i/{m}^k, c_k = {sympy.simplify(ck)}, i in supp(S^k delta)"]
        info = {e: str(sympy.simplify(v)) for e, v in derived.items()}
        bad_ends = [e for e in ends if not same_in_k(expr.subs(S, ends[e]), derived[e], m)]
        if not bad_ends:
            return verified(info, evidence)
        evidence.append(f"with S = the endpoints of supp(S^k delta) the stated formula gives "
                        f"[{sympy.simplify(expr.subs(S, ends['lower']))}, "
                        f"{sympy.simplify(expr.subs(S, ends['upper']))}]")
        with_mask = all(same_in_k(expr.subs(S, v), derived[e], m)
                        for e, v in (("lower", lo), ("upper", hi)))
        limits_ok = all(sympy.limit(expr.subs(S, ends[e]), K, sympy.oo) == rat(x)
                        for e, x in zip(("lower", "upper"), an.shifted_limit_support))
        if with_mask:
            evidence.append(f"the formula is right when S stands for supp(a) = [{lo}, {hi}] instead")
            return discrepancy(info, evidence,
                               f"c_k + {m}^-k supp(S^k delta) = c_k + (1 - {m}^-k)/{m - 1} supp(a)")
        if limits_ok:
            return discrepancy(info, evidence, f"the attached values are [{info['lower']}, {info['upper']}]")
        return refuted(info, evidence, f"the attached values are [{info['lower']}, {info['upper']}]")
