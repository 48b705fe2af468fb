"""level-symbol and level-factor: identities of level-k symbols and the smoothing factor.

An identity a^k(z) (or a stated symbol) = factor(z) * quotient(z) holds at every (alpha, k)
of the set iff every coefficient of the difference vanishes there
(:meth:`verify.analysis.nonstationary.LevelAnalysis.identity`); sigma(z) = 1 + ... + z^(m-1)
divides a^k(z) iff the m sub-mask sums agree (:meth:`LevelAnalysis.smoothing_factor`).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy

from ...analysis.ratfun import NotReducible, Undecided
from ...core.symbolic import Z
from ..base import Stated, inconclusive, refuted, register, verified
from ..level_base import (
    LevelKind,
    coefficients_exist,
    identities,
    laurent_coefficients,
    laurent_expr,
    level_analysis,
    level_domain,
    level_expr,
    masks_exist,
    method_of,
    point,
    rate_text,
    witness,
)


@dataclass(frozen=True)
class SymbolStated(Stated):
    symbol: sympy.Expr | None                  # None: the scheme's own a^k(z)
    factor: sympy.Expr
    quotient: sympy.Expr
    given: dict                                # label -> coefficients of the stated symbol / quotient
    difference: dict                           # index -> coefficient of left - factor * quotient


@register
class LevelSymbolKind(LevelKind):
    name = "level-symbol"
    summary = "an identity of level-k symbols: a^k(z) (or a stated symbol) = factor(z) * quotient(z)"

    def read(self, reader, claim, scheme, paper) -> SymbolStated:
        symbol = level_expr(reader, "symbol", claim, scheme, required=False, with_z=True)
        factor = reader.exact("factor", required=False, default=sympy.Integer(1), symbols={"z": Z})
        quotient = level_expr(reader, "quotient", claim, scheme, with_z=True)
        for key, e in (("symbol", symbol), ("factor", factor), ("quotient", quotient)):
            laurent_expr(claim, key, e)
        given = {"the stated quotient": laurent_coefficients(quotient, claim)}
        if symbol is not None:
            given = {"the stated symbol": laurent_coefficients(symbol, claim), **given}
        left = symbol if symbol is not None else sympy.Add(*[c * Z ** i for i, c in scheme.mask.items()])
        right = sympy.expand(factor * quotient)
        difference = laurent_coefficients(left - right, claim)
        return SymbolStated(symbol, factor, quotient, given, difference)

    def check(self, ctx, stated: SymbolStated):
        la = level_analysis(ctx.scheme)
        dom = level_domain(ctx.claim, ctx.scheme)
        failed, pre = masks_exist(la, dom)
        if failed is not None:
            return failed
        # both sides must exist at every point of the set (as in level-relation, where
        # X = X is refuted at a pole of X): the difference below may cancel a pole away
        failed, more = coefficients_exist(la, dom, stated.given, pre)
        if failed is not None and failed.verdict.value == "refuted":
            return failed
        # an undecided finiteness still lets a certified failing point refute the identity
        open_def = failed
        pre = pre + more
        terms = stated.difference
        fails, unknown = identities(la, {i: terms[i] for i in sorted(terms)}, dom)
        name = "the stated symbol" if stated.symbol is not None else "a^k(z)"
        ev = pre + [f"{name} - ({stated.factor}) * quotient, coefficient by coefficient as exact "
                    f"functions of h = alpha/{la.m}^k (each difference must vanish at every (alpha, k) "
                    "of the set)"]
        derived: dict[str, Any] = {"differing_coefficients": len(fails)}
        if fails:
            wrong = []
            for i, d in fails:
                e = terms[i]
                shown = sympy.simplify(e) if len(str(e)) < 120 else "..."
                wrong.append(f"z^{i}: the difference {shown} is not 0 at every point: {point(d)}")
            derived["counterexample"] = witness(fails[0][1])
            i, d = fails[0]
            return refuted(derived, ev + wrong, f"the identity fails at {point(d)} (coefficient of "
                           f"z^{i}); see the differing coefficients")
        undecided = ([e for e in open_def.evidence if e not in ev] if open_def is not None else [])
        if unknown:
            return inconclusive(derived, ev + undecided + [
                f"z^{i}: the difference {terms[i]} could not be decided: "
                + "; ".join(d.evidence[:2]) for i, d in unknown])
        if open_def is not None:
            return inconclusive(derived, ev + ["every coefficient of the difference vanishes "
                                               "identically (exact), but"] + undecided)
        return verified(derived, ev + ["every coefficient vanishes identically (exact)"])


@dataclass(frozen=True)
class FactorStated(Stated):
    divides: bool


@register
class LevelFactorKind(LevelKind):
    name = "level-factor"
    summary = "whether (1 + z + ... + z^(m-1)) divides a^k(z) at every level"

    def read(self, reader, claim, scheme, paper) -> FactorStated:
        return FactorStated(reader.boolean("divides"))

    def check(self, ctx, stated: FactorStated):
        la = level_analysis(ctx.scheme)
        dom = level_domain(ctx.claim, ctx.scheme)
        failed, pre = masks_exist(la, dom)
        if failed is not None:
            return failed
        try:
            fd = la.smoothing_factor(dom)
        except (NotReducible, Undecided, ZeroDivisionError) as err:
            return inconclusive({}, pre + [f"the sub-mask sums could not be compared exactly: {err}"])
        ev = pre + ["sigma(z) = 1 + ... + z^(m-1) divides a^k(z) iff the m sub-mask sums coincide"]
        for r, s in enumerate(fd.sums):
            try:
                rt = la.rate(s, dom)
            except (NotReducible, Undecided, ZeroDivisionError):
                continue
            ev.append(f"residue {r}: " + rate_text(rt, f"sum_i a^k_({la.m}i+{r})", la.m))
        derived: dict[str, Any] = {"divides": fd.status == "holds" if fd.status != "undecided" else None}
        if fd.status == "holds":
            ev.append("the sub-mask sums are the same function of h (exact): sigma(z) divides a^k(z) "
                      "at every (alpha, k)" if fd.identical else
                      "the sub-mask sums are different functions of h but agree at every h of the "
                      "set (decided exactly over the set): sigma(z) divides a^k(z) at every (alpha, k) "
                      "of the claim")
            if stated.divides:
                return verified(derived, ev)
            return refuted(derived, ev, "sigma(z) divides a^k(z) at every level")
        if fd.status == "undecided":
            return inconclusive(derived, ev + [f"residues 0 and {r}: the sub-mask sums could not be "
                                               "compared at every point of the set: "
                                               + "; ".join(d.evidence[-2:]) for r, d in fd.undecided])
        r, d = fd.failure
        derived["counterexample"] = witness(d)
        ev += [f"residues 0 and {r}: " + e for e in d.evidence[-2:]]
        fact = (f"sigma(z) does not divide a^k(z) at {point(d)}: the sub-mask sums of residues 0 "
                f"and {r} differ there (certified)")
        ev.append(fact)
        if not stated.divides:
            return verified(derived, ev, method_of(d))
        return refuted(derived, ev, fact, method_of(d))
