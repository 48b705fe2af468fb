"""level-smoothness: C^n of a non-stationary scheme by asymptotic equivalence with its limit.

Smoothness is judged by asymptotic equivalence with the limit (stationary) scheme (Dyn and
Levin 1995, Theorem 8), verified only when every hypothesis is certified, among them that the
limit scheme is C^n through contractivity of its own (1/m) S_{n+1} (so that its
divided-difference scheme S_{a_n} converges; phi_a in C^n through a stable generator is not
enough); where one fails the verdict is 'gap' naming it, with a numerical regularity estimate
beside it when asked for.  The argument is :mod:`verify.analysis.level_smoothness`; this kind
maps it to a verdict.
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy

from ...analysis.arbeval import NotEvaluable
from ...analysis.level_results import NoLimit
from ...analysis.level_smoothness import DIVIDED_DIFFERENCES, DYN_LEVIN_1995
from ...analysis.ratfun import NotReducible, Undecided
from ..base import Stated, bad, gap, inconclusive, refuted, register, verified
from ..level_base import LevelKind, level_analysis, level_domain, masks_exist, method_of


@dataclass(frozen=True)
class SmoothnessStated(Stated):
    cls: int                                   # the class n of C^n ('class' in the file)
    evidence_at: sympy.Expr | None             # a value of alpha for numerical evidence
    evidence_levels: int


@register
class LevelSmoothnessKind(LevelKind):
    name = "level-smoothness"
    summary = "C^n of a non-stationary scheme by asymptotic equivalence with its limit scheme"

    def read(self, reader, claim, scheme, paper) -> SmoothnessStated:
        at = reader.exact("evidence_at", required=False)
        dom = level_domain(claim, scheme)
        if at is not None and (not at.is_number or dom is None or not dom.contains(at)):
            bad(claim, "stated.evidence_at", f"{at} is not a value of the claim's domain {dom}")
        return SmoothnessStated(reader.integer("class", minimum=0), at,
                                reader.integer("evidence_levels", required=False, default=6,
                                               minimum=2, maximum=12))

    def check(self, ctx, stated: SmoothnessStated):
        la = level_analysis(ctx.scheme)
        dom = level_domain(ctx.claim, ctx.scheme)
        n = stated.cls
        # Dyn-Levin needs every S_{a^k} to exist: every weight finite at every level
        failed, pre = masks_exist(la, dom)
        if failed is not None:
            return failed
        try:
            arg = la.smoothness(dom, n, ctx.budget)
        except NoLimit as err:
            ev = pre + [str(err), "there is no stationary limit scheme S_a to be asymptotically "
                        f"equivalent to: {DYN_LEVIN_1995} does not apply"]
            return self._unproved({"limit_class": None}, ev, stated, la,
                                  f"the proof does not establish C^{n}: the weights have no limit "
                                  "scheme (a_i^k -> oo)")
        except (NotReducible, Undecided, ZeroDivisionError) as err:
            return inconclusive({}, pre + [f"the limit scheme could not be derived exactly: {err}"])
        derived, ev, dec = dict(arg.derived), pre + arg.lines, arg.decision
        if arg.stationary:
            if dec.holds is True:
                return verified(derived, ev, method_of(dec))
            if dec.holds is False:
                return refuted(derived, ev, f"S_{{a^k}} = S_a at every level and S_a is not C^{n}",
                               method_of(dec))
            return inconclusive(derived, ev + [f"raise: {dec.hint}" if dec.hint else
                                               "C^n of the limit scheme was not decided"])
        theorem = DYN_LEVIN_1995 + (f"; {DIVIDED_DIFFERENCES}" if n >= 1 else "")
        if arg.certified:
            return verified(derived, ev + [theorem + f": every hypothesis is certified, so the scheme is C^{n}"],
                            method_of(dec))
        ev.append(theorem)
        if arg.failed:
            ev += ["hypothesis not satisfied: " + h for h in arg.failed] + arg.open
            return self._unproved(derived, ev, stated, la, f"the proof does not establish C^{n}: "
                                  + "; ".join(arg.failed))
        result = self._unproved(derived, ev + arg.open, stated, la, None)
        return inconclusive(result.derived, result.evidence)

    @staticmethod
    def _unproved(derived, ev, stated: SmoothnessStated, la, correction):
        """A gap, with the numerical Hoelder estimates at evidence_at beside it (evidence only)."""
        at = stated.evidence_at
        if at is not None:
            try:
                estimates = la.regularity_estimate(at, stated.evidence_levels)
            except (NotEvaluable, ZeroDivisionError) as err:
                ev.append(f"numerical evidence at alpha = {at} not available: {err}")
            else:
                ev.append(f"numerical evidence (mpmath, alpha = {at}, delta data): Hoelder estimates "
                          f"log_{la.m}(max|D^5 p^k| / max|D^5 p^(k+1)|) by level: "
                          + ", ".join(f"{e:.3f}" for e in estimates))
                derived["numerical_holder_estimates"] = [f"{e:.4f}" for e in estimates]
        return gap(derived, ev, correction)
