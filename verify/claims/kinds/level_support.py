"""nonstationary-support and level-symmetry: the support and the symmetry of the masks a^k.

The end indices of the level masks are the outermost weights that are not identically zero
on the set of h (:meth:`verify.analysis.nonstationary.LevelAnalysis.support`); the basic limit
function is supported on [l/(m-1), r/(m-1)] when the end weights are nonzero at every level,
and symmetric about c/(2(m-1)) when a_i^k = a_(c-i)^k identically.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy

from ..base import Stated, inconclusive, refuted, register, verified
from ..level_base import LevelKind, identities, level_analysis, level_domain, masks_exist, method_of, point, witness


@dataclass(frozen=True)
class SupportStated(Stated):
    lower: sympy.Expr
    upper: sympy.Expr
    object: str                                # 'limit-function' | 'mask'


@dataclass(frozen=True)
class SymmetryStated(Stated):
    center: sympy.Expr


@register
class LevelSupportKind(LevelKind):
    name = "nonstationary-support"
    summary = "support of the basic limit function (or, object = \"mask\", of the masks a^k) of a non-stationary scheme"

    def read(self, reader, claim, scheme, paper) -> SupportStated:
        return SupportStated(reader.exact("lower", rational=True),
                             reader.exact("upper", rational=True),
                             reader.string("object", required=False, default="limit-function",
                                           choices={"limit-function", "mask"}))

    def check(self, ctx, stated: SupportStated):
        la = level_analysis(ctx.scheme)
        dom = level_domain(ctx.claim, ctx.scheme)
        m = la.m
        of_mask = stated.object == "mask"
        failed, pre = masks_exist(la, dom)
        if failed is not None:
            return failed
        mask = la.mask
        # the end indices: the outermost weights that are not identically zero on the set
        sup = la.support(dom)
        skipped = list(sup.zero)
        if sup.lower is None:
            return inconclusive({}, pre + ["every weight vanishes identically: the scheme has no "
                                           "basic limit function"])
        lo_i, hi_i = sup.lower, sup.upper
        lo, hi = sympy.Rational(lo_i, m - 1), sympy.Rational(hi_i, m - 1)
        derived: dict[str, Any] = {"mask_support": [lo_i, hi_i], "lower": str(lo), "upper": str(hi)}
        ev = pre + ([f"a_i^k vanishes identically for i in {sorted(skipped)}"] if skipped else [])
        ev.append(f"the support of the level-k masks lies in [{lo_i}, {hi_i}]; the basic limit function "
                  f"is supported in [sum_k l_k/{m}^(k+1), sum_k r_k/{m}^(k+1)], l_k and r_k the lowest "
                  f"and highest index with a nonzero weight at level k, which is "
                  f"[{lo_i}/(m-1), {hi_i}/(m-1)] = [{lo}, {hi}] when the end weights a_{lo_i}^k and "
                  f"a_{hi_i}^k are nonzero at every level (interior weights do not matter)")
        ends_ok, problems = True, []
        for i in (lo_i, hi_i):
            d = la.decide(mask[i], "!=", sympy.Integer(0), dom)
            if d.status == "holds":
                ev.append(f"end weight a_{i}^k != 0 for every (alpha, k) of the set (certified)")
            else:
                ends_ok = False
                problems.append((i, d))
        stated_pair = (stated.lower, stated.upper)
        target = (lo_i, hi_i) if of_mask else (lo, hi)
        if not ends_ok:
            zero = [(i, d) for i, d in problems if d.status == "fails"]
            if zero and stated_pair == target:
                i, d = zero[0]
                derived["counterexample"] = witness(d)
                return refuted(derived, ev + [f"end weight a_{i}^k = 0 at {point(d)}"],
                               f"at {point(d)} the end weight a_{i}^k vanishes: there the level-{d.witness[1]} "
                               f"mask is shorter and the support is strictly inside [{lo}, {hi}]",
                               method_of(d))
            return inconclusive(derived, ev + [f"end weight a_{i}^k could not be certified nonzero at "
                                               f"every level: " + "; ".join(d.evidence[-1:])
                                               for i, d in problems])
        return self._compare(stated, derived, ev, (lo_i, hi_i), (lo, hi))

    @staticmethod
    def _compare(stated: SupportStated, derived, ev, mask_pair, limit_pair):
        """The stated interval against the certified support of the masks or of phi."""
        (lo_i, hi_i), (lo, hi) = mask_pair, limit_pair
        stated_pair = (stated.lower, stated.upper)
        if stated.object == "mask":
            ev.append(f"every level-k mask a^k is supported on [{lo_i}, {hi_i}] (its end weights are "
                      "nonzero at every level)")
            if stated_pair == (lo_i, hi_i):
                return verified(derived, ev)
            extra = (" (the stated interval is the support of the basic limit function)"
                     if stated_pair == (lo, hi) else "")
            return refuted(derived, ev + [f"stated [{stated.lower}, {stated.upper}]{extra}"],
                           f"the masks are supported on [{lo_i}, {hi_i}]")
        ev.append(f"the basic limit function is supported on [{lo}, {hi}] (points i/m^k at level k: "
                  "the standard parametrisation)")
        if stated_pair == (lo, hi):
            return verified(derived, ev)
        extra = (" (the stated interval is the support of the mask)"
                 if stated_pair == (lo_i, hi_i) else "")
        return refuted(derived, ev + [f"stated [{stated.lower}, {stated.upper}]{extra}"],
                       f"the support is [{lo}, {hi}]")


@register
class LevelSymmetryKind(LevelKind):
    name = "level-symmetry"
    summary = "symmetry of the basic limit function: a_i^k = a_{c-i}^k at every level"

    def read(self, reader, claim, scheme, paper) -> SymmetryStated:
        return SymmetryStated(reader.exact("center", rational=True))

    def check(self, ctx, stated: SymmetryStated):
        la = level_analysis(ctx.scheme)
        dom = level_domain(ctx.claim, ctx.scheme)
        m = la.m
        failed, pre = masks_exist(la, dom)
        if failed is not None:
            return failed
        # the centre from the support: the outermost weights that are not identically zero on
        # the set (a weight such as sin(2h) - 2 sin(h) cos(h) printed at an end is no end)
        sup = la.support(dom)
        if sup.lower is None:
            return inconclusive({}, pre + ["every weight vanishes identically: the scheme has no "
                                           "basic limit function"])
        if sup.undecided:
            return inconclusive({}, pre + [f"whether a_{i}^k vanishes identically could not be decided, "
                                           "so the end of the support (and the centre) is not known: "
                                           + "; ".join(d.evidence[:2]) for i, d in sup.undecided])
        c = sup.lower + sup.upper
        mask = la.mask
        if sup.zero:
            pre = pre + [f"a_i^k vanishes identically on the set for i in {list(sup.zero)}: the "
                         f"support of the masks is [{sup.lower}, {sup.upper}], whose centre is "
                         f"{sympy.Rational(c, 2)}"]
        fails, unknown = identities(
            la, {i: mask[i] - mask.get(c - i, sympy.Integer(0)) for i in sorted(mask)}, dom)
        if fails:
            i, d = fails[0]
            return refuted({"symmetric_mask": False, "counterexample": witness(d)},
                           pre + [f"a_{j}^k != a_{c - j}^k at {point(e)}" for j, e in fails],
                           "the mask is not symmetric", method_of(d))
        if unknown:
            return inconclusive({}, pre + [f"a_{i}^k = a_{c - i}^k could not be decided: "
                                           + "; ".join(d.evidence[:2]) for i, d in unknown])
        center = sympy.Rational(c, 2 * (m - 1))
        derived: dict[str, Any] = {"mask_center": str(sympy.Rational(c, 2)), "center": str(center)}
        ev = pre + [f"a_i^k = a_({c}-i)^k identically for every i and every level (exact)",
                    f"so phi(x) = sum_i a_i phi({m} x - i) is symmetric about c/(2(m-1)) = {center} in "
                    f"the parametrisation F(i/{m}^n) = p_i^n that the proof uses (points i/m^n: the standard one)"]
        if center == stated.center:
            return verified(derived, ev)
        return refuted(derived, ev, f"the basic limit function is symmetric about x = {center}")
