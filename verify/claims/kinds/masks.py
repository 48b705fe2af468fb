"""Claims about masks and symbols: coefficient tables, rules, sub-mask sums, symbol
values at the roots of unity, smoothing factors, interpolating or approximating."""
from __future__ import annotations

import sympy

from ...core.laurent import Laurent, to_fmpq
from ..base import (Kind, bad, discrepancy, fmt, matches, rat, refuted, register, verified)
from ..verdict import Method, Result, Verdict


def _difference_order(reader, claim):
    return reader.integer("difference", required=False, default=0, minimum=0)


def _derived_mask(ctx, order: int) -> Laurent:
    an = ctx.analysis()
    if order > an.factors:
        return None
    return an.difference(order)


def _rational_list(items, claim, field):
    out = []
    for i, v in enumerate(items):
        if not v.is_Rational:
            bad(claim, f"{field}[{i}]", f"expected an exact rational number, got {v}")
        out.append(v)
    return out


def _mask_name(order: int) -> str:
    return "a" if order == 0 else f"a_{order}"


def _no_difference(ctx, order) -> Result:
    an = ctx.analysis()
    return refuted({"smoothing_factors": an.factors},
                   [f"(1+...+z^{an.m - 1}) divides a(z) only {an.factors} time(s): "
                    f"{_mask_name(order)} is not a Laurent polynomial"],
                   f"{_mask_name(order)} does not exist")


@register
class MaskKind(Kind):
    name = "mask"
    summary = "a mask (or a divided-difference mask a_n) given as a coefficient list"

    def parse(self, reader, claim, scheme, paper):
        order = _difference_order(reader, claim)
        coeffs = reader.exact_list("coefficients", min_length=1)
        scale = reader.exact("scale", required=False, default=sympy.Integer(1))
        coeffs = _rational_list([sympy.expand(c * scale) for c in coeffs], claim, "stated.coefficients")
        lowest = reader.integer("lowest", required=False)
        return {"order": order, "coefficients": coeffs, "lowest": lowest}

    def check(self, ctx, stated):
        order = stated["order"]
        derived = _derived_mask(ctx, order)
        if derived is None:
            return _no_difference(ctx, order)
        name = _mask_name(order)
        dcoeffs = [rat(c) for c in derived.coeffs()]
        info = {"mask": name, "lowest": derived.low, "highest": derived.high,
                "coefficients": fmt(derived.coeffs())}
        scoeffs = [sympy.Rational(c) for c in stated["coefficients"]]
        lowest = stated["lowest"]
        while scoeffs and scoeffs[0] == 0:            # a table may pad with zeros
            scoeffs.pop(0)
            lowest = None if lowest is None else lowest + 1
        while scoeffs and scoeffs[-1] == 0:
            scoeffs.pop()
        same_sequence = scoeffs == dcoeffs
        evidence = [f"{name}(z) derived from the scheme's definition: lowest index {derived.low}, "
                    f"coefficients {fmt(derived.coeffs())}"]
        if same_sequence and (lowest is None or lowest == derived.low):
            if lowest is None:
                evidence.append("the paper gives no lowest index; the sequences agree")
            return verified(info, evidence)
        if same_sequence:
            return discrepancy(info, evidence + [f"stated lowest index {lowest}, derived {derived.low}"],
                               f"{name} starts at index {derived.low}")
        if scoeffs == dcoeffs[::-1]:
            evidence.append("the stated list is the mirror image of the derived mask")
        if len(scoeffs) == len(dcoeffs):
            diffs = [f"position {i}: stated {s}, derived {d}"
                     for i, (s, d) in enumerate(zip(scoeffs, dcoeffs)) if s != d]
            evidence.append("differences: " + "; ".join(diffs))
        else:
            evidence.append(f"stated {len(scoeffs)} coefficients, derived {len(dcoeffs)}")
        return refuted(info, evidence, f"{name} = {fmt(derived.coeffs())} from index {derived.low}")


@register
class RulesKind(Kind):
    name = "rules"
    summary = "the refinement rules f^{k+1}_{m i + r} = sum_t w_t f^k_{i + t}"

    def parse(self, reader, claim, scheme, paper):
        raw = reader.raw("rules")
        if not isinstance(raw, list) or not raw:
            bad(claim, "stated.rules", "expected a non-empty array of rule tables")
        rules = []
        for n, spec in enumerate(raw):
            from ...core.loader import ValueReader
            sub = ValueReader(spec, reader.where.at(f"rules[{n}]"))
            residue = sub.integer("residue", minimum=0)
            if residue >= scheme.arity:
                bad(claim, f"stated.rules[{n}].residue", f"must be in 0..{scheme.arity - 1}")
            offsets = sub.integer_list("offsets", min_length=1)
            weights = _rational_list(sub.exact_list("weights", min_length=1), claim,
                                     f"stated.rules[{n}].weights")
            if len(offsets) != len(weights):
                bad(claim, f"stated.rules[{n}].weights", f"{len(weights)} weights for {len(offsets)} offsets")
            sub.finish()
            rules.append((residue, dict(zip(offsets, weights))))
        return rules

    def check(self, ctx, stated):
        an = ctx.analysis()
        a, m = an.a, an.m
        evidence, wrong = [], []
        derived_rules = {}
        for residue, weights in stated:
            derived = {}
            for i, c in a.terms().items():
                if (residue - i) % m == 0:
                    derived[(residue - i) // m] = rat(c)
            derived_rules[residue] = derived
            text = " + ".join(f"({w}) f_(i{t:+d})" for t, w in sorted(derived.items()))
            evidence.append(f"rule {residue}: f^(k+1)_({m}i+{residue}) = {text}")
            offsets = set(derived) | set(weights)
            for t in sorted(offsets):
                s, d = weights.get(t, sympy.Integer(0)), derived.get(t, sympy.Integer(0))
                if s != d:
                    wrong.append(f"rule {residue}, f_(i{t:+d}): stated {s}, derived {d}")
        info = {"rules": {str(r): {str(t): str(w) for t, w in sorted(d.items())}
                          for r, d in sorted(derived_rules.items())}}
        if not wrong:
            return verified(info, evidence)
        return refuted(info, evidence + wrong, "; ".join(wrong))


@register
class SubmaskSumsKind(Kind):
    name = "submask-sums"
    summary = "sum_j a_{r + m j} for every residue r (equal to 1 for convergent schemes)"

    def parse(self, reader, claim, scheme, paper):
        order = _difference_order(reader, claim)
        value = reader.exact("value", required=False)
        values = reader.exact_list("values", required=False)
        if (value is None) == (values is None):
            bad(claim, "stated", "give either 'value' (all sums equal) or 'values' (one per residue)")
        if values is not None and len(values) != scheme.arity:
            bad(claim, "stated.values", f"expected {scheme.arity} values, one per residue")
        return {"order": order, "values": values or [value] * scheme.arity}

    def check(self, ctx, stated):
        an = ctx.analysis()
        derived = _derived_mask(ctx, stated["order"])
        if derived is None:
            return _no_difference(ctx, stated["order"])
        from ...analysis.symbol import submask_sums
        sums = submask_sums(derived, an.m)
        info = {"mask": _mask_name(stated["order"]), "submask_sums": [str(s) for s in sums]}
        evidence = [f"sum_j {_mask_name(stated['order'])}_({an.m}j+{r}) = {s}" for r, s in enumerate(sums)]
        wrong = [r for r, (s, d) in enumerate(zip(stated["values"], sums)) if not matches(s, d)]
        if not wrong:
            return verified(info, evidence)
        return refuted(info, evidence, "sub-mask sums are " + fmt(sums))


@register
class SymbolValuesKind(Kind):
    name = "symbol-values"
    summary = "a(1) and a at the nontrivial m-th roots of unity, exactly"

    def parse(self, reader, claim, scheme, paper):
        order = _difference_order(reader, claim)
        at_one = reader.exact("at_one", required=False)
        at_roots = reader.exact("at_roots", required=False)
        if at_one is None and at_roots is None:
            bad(claim, "stated", "give 'at_one' and/or 'at_roots'")
        return {"order": order, "at_one": at_one, "at_roots": at_roots}

    def check(self, ctx, stated):
        an = ctx.analysis()
        derived = _derived_mask(ctx, stated["order"])
        if derived is None:
            return _no_difference(ctx, stated["order"])
        m = an.m
        values = [derived.at_root_of_unity(m, j) for j in range(m)]
        name = _mask_name(stated["order"])
        evidence = [f"{name}(1) = {values[0]}"] + [
            f"{name}(e^(2 pi i {j}/{m})) = {v} (exact, reduced modulo the cyclotomic polynomial "
            f"Phi_{v.order})" for j, v in enumerate(values) if j]
        info = {"at_one": str(values[0]), "at_roots": [str(v) for v in values[1:]]}
        wrong = []
        if stated["at_one"] is not None and not matches(stated["at_one"], values[0].rational()):
            wrong.append(f"{name}(1) = {values[0]}")
        if stated["at_roots"] is not None:
            for j, v in enumerate(values[1:], start=1):
                r = v.rational()
                if r is None or not matches(stated["at_roots"], r):
                    wrong.append(f"{name}(e^(2 pi i {j}/{m})) = {v}")
        if not wrong:
            return verified(info, evidence)
        return refuted(info, evidence, "; ".join(wrong))


@register
class SmoothingFactorsKind(Kind):
    name = "smoothing-factors"
    summary = "how often (1 + z + ... + z^(m-1)) divides a(z)"

    def parse(self, reader, claim, scheme, paper):
        at_least = reader.integer("at_least", required=False, minimum=0)
        exactly = reader.integer("exactly", required=False, minimum=0)
        if (at_least is None) == (exactly is None):
            bad(claim, "stated", "give exactly one of 'at_least' and 'exactly'")
        return {"at_least": at_least, "exactly": exactly}

    def check(self, ctx, stated):
        an = ctx.analysis()
        k = an.factors
        remainder = an.chain.blocked_remainder
        evidence = [f"(1+...+z^{an.m - 1})^{k} divides a(z) exactly"]
        if remainder is not None:
            evidence.append(f"dividing once more leaves the remainder {remainder}")
        info = {"smoothing_factors": k}
        ok = k >= stated["at_least"] if stated["at_least"] is not None else k == stated["exactly"]
        if ok:
            return verified(info, evidence)
        return refuted(info, evidence, f"the symbol has exactly {k} smoothing factor(s)")


@register
class TypeKind(Kind):
    name = "type"
    summary = "interpolating or approximating"

    def parse(self, reader, claim, scheme, paper):
        return reader.string("type", choices={"interpolating", "approximating"})

    def check(self, ctx, stated):
        an = ctx.analysis()
        found = an.interpolating
        derived = "interpolating" if found else "approximating"
        if found:
            r, i = found
            evidence = [f"rule {r} copies an old point: a_{i} = 1 and a_({i}+{an.m}j) = 0 for j != 0"]
        else:
            evidence = ["no rule has a single coefficient equal to 1: no old point is kept"]
        info = {"type": derived}
        if derived == stated:
            return verified(info, evidence)
        return refuted(info, evidence, f"the scheme is {derived}")
