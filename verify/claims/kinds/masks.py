"""Claims about masks and symbols: coefficient tables, rules, sub-mask sums, symbol
values at the roots of unity, smoothing factors, interpolating or approximating."""
from __future__ import annotations

from dataclasses import dataclass

import sympy

from ...core.laurent import Laurent, to_fmpq
from ...core.reader import ValueReader
from ...core.symbolic import MAX_INDEX
from ..base import Kind, Stated, bad, discrepancy, fmt, matches, rat, refuted, register, verified
from ..verdict import Result


@dataclass(frozen=True)
class MaskStated(Stated):
    order: int                            # 0: the mask a; n: the divided-difference mask a_n
    coefficients: tuple[sympy.Expr, ...]  # rational, already times the stated 'scale'
    lowest: int | None                    # None: only the coefficient sequence is compared
    steps: int | None                     # L of b^[n,L] = a_n^[L] / m^L
    factor: sympy.Expr | None             # a formula printed beside the list: b = factor * a_n
    times: sympy.Expr = sympy.Integer(1)  # compare with times * the derived mask (a departure)


@dataclass(frozen=True)
class RulesStated(Stated):
    rules: tuple[tuple[int, dict], ...]   # (residue, {offset t: weight w_t}) per stated rule


@dataclass(frozen=True)
class SubmaskSumsStated(Stated):
    order: int
    values: tuple[sympy.Expr, ...]        # one per residue


@dataclass(frozen=True)
class SymbolValuesStated(Stated):
    order: int
    at_one: sympy.Expr | None
    at_roots: sympy.Expr | None           # the value at every nontrivial m-th root of unity


@dataclass(frozen=True)
class FactorsStated(Stated):
    at_least: int | None
    exactly: int | None


@dataclass(frozen=True)
class TypeStated(Stated):
    type: str                             # 'interpolating' | 'approximating'


def _difference_order(reader, claim):
    return reader.integer("difference", required=False, default=0, minimum=0)


def _derived_mask(ctx, order: int) -> Laurent | None:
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


def _compare_lists(stated_coeffs, stated_lowest, derived: Laurent):
    """('same' | 'shifted' | 'differs', lines): a stated coefficient list against a mask."""
    scoeffs = [sympy.Rational(c) for c in stated_coeffs]
    lowest = stated_lowest
    while scoeffs and scoeffs[0] == 0:            # a table may pad with zeros
        scoeffs.pop(0)
        lowest = None if lowest is None else lowest + 1
    while scoeffs and scoeffs[-1] == 0:
        scoeffs.pop()
    dcoeffs = [rat(c) for c in derived.coeffs()]
    if scoeffs == dcoeffs:
        if lowest is None:
            return "same", ["the claim gives no lowest index, so only the coefficient sequence is compared; it agrees"]
        if lowest == derived.low:
            return "same", []
        return "shifted", [f"stated lowest index {lowest}, derived {derived.low}"]
    lines = []
    if scoeffs == dcoeffs[::-1]:
        lines.append("the stated list is the mirror image of the derived mask")
    if len(scoeffs) == len(dcoeffs):
        lines.append("differences: " + "; ".join(
            f"position {i}: stated {a}, derived {b}" for i, (a, b) in enumerate(zip(scoeffs, dcoeffs)) if a != b))
    else:
        lines.append(f"stated {len(scoeffs)} coefficients, derived {len(dcoeffs)}")
    return "differs", lines


@register
class MaskKind(Kind):
    """A coefficient list of the mask a, of a_n, or of b^[n,L] = a_n^[L] / m^L.

    ``factor`` records a formula the paper writes beside the list (``b = factor * a_n``);
    it is checked separately from the list.
    """
    name = "mask"
    summary = "a mask, a divided-difference mask a_n, or b^[n,L] = a_n^[L]/m^L, as a coefficient list"

    def parse(self, reader, claim, scheme, paper):
        order = _difference_order(reader, claim)
        coeffs = reader.exact_list("coefficients", min_length=1)
        scale = reader.exact("scale", required=False, default=sympy.Integer(1))
        coeffs = _rational_list([sympy.expand(c * scale) for c in coeffs], claim, "stated.coefficients")
        lowest = reader.integer("lowest", required=False)
        steps = reader.integer("steps", required=False, minimum=1)
        if steps is not None and steps > 8:
            bad(claim, "stated.steps", "L > 8 is beyond the size limit of a stated coefficient list")
        times = reader.exact("times", required=False, default=sympy.Integer(1), rational=True)
        factor = reader.exact("factor", required=False)
        if factor is not None and not factor.is_Rational:
            bad(claim, "stated.factor", f"expected an exact rational factor, got {factor}")
        return MaskStated(order, tuple(coeffs), lowest, steps, factor, times)

    def departures(self, stated: MaskStated):
        if stated.times != 1:
            return [f"stated.times = {stated.times}: the coefficients are compared with a multiple "
                    "of the derived mask, not with the mask itself"]
        return []

    def check(self, ctx, stated: MaskStated):
        order, steps = stated.order, stated.steps
        base = _derived_mask(ctx, order)
        if base is None:
            return _no_difference(ctx, order)
        m = ctx.analysis().m
        name = _mask_name(order)
        if stated.times != 1:
            base = base * to_fmpq(stated.times)
            name = f"({stated.times}) {name}"
        if steps is None:
            target, label, power = base, name, base
        else:
            power = ctx.analysis().iterated_difference(order, steps)    # (c b)^[L] = c^L b^[L]
            if stated.times != 1:
                power = power * to_fmpq(stated.times) ** steps
            target, label = power / m ** steps, f"b^[{order},{steps}] = {name}^[{steps}]/{m}^{steps}"
        info = {"mask": label, "lowest": target.low, "highest": target.high,
                "coefficients": fmt(target.coeffs())}
        evidence = [f"{label} derived from the scheme's definition: lowest index {target.low}, "
                    f"coefficients {fmt(target.coeffs())}"]
        status, lines = _compare_lists(stated.coefficients, stated.lowest, target)
        evidence += lines
        factor_ok = True
        if stated.factor is not None:
            claimed = power * to_fmpq(stated.factor)
            factor_ok = claimed == target
            evidence.append(f"the stated formula {stated.factor} * {name}"
                            + (f"^[{steps}]" if steps else "")
                            + (" agrees with the definition" if factor_ok else
                               f" gives {fmt(claimed.coeffs())}, not the displayed coefficients"))
        if status == "same" and factor_ok:
            return verified(info, evidence)
        if status == "same":
            return discrepancy(info, evidence, f"the displayed coefficients are those of {label}; "
                                               f"the factor {stated.factor} is wrong")
        if status == "shifted":
            return discrepancy(info, evidence, f"{label} starts at index {target.low}")
        return refuted(info, evidence, f"{label} = {fmt(target.coeffs())} from index {target.low}")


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
            sub = ValueReader(spec, reader.where.at(f"rules[{n}]"))
            residue = sub.integer("residue", minimum=0)
            if residue >= scheme.arity:
                bad(claim, f"stated.rules[{n}].residue", f"must be in 0..{scheme.arity - 1}")
            offsets = sub.integer_list("offsets", min_length=1)
            if any(abs(t) > MAX_INDEX // scheme.arity for t in offsets):
                bad(claim, f"stated.rules[{n}].offsets", f"an offset beyond the limit {MAX_INDEX // scheme.arity}")
            weights = _rational_list(sub.exact_list("weights", min_length=1), claim,
                                     f"stated.rules[{n}].weights")
            if len(offsets) != len(weights):
                bad(claim, f"stated.rules[{n}].weights", f"{len(weights)} weights for {len(offsets)} offsets")
            repeated = sorted({t for t in offsets if offsets.count(t) > 1})
            if repeated:        # a dict would keep one weight per offset and drop the others
                bad(claim, f"stated.rules[{n}].offsets", "offset(s) " + ", ".join(map(str, repeated))
                    + " given more than once: give each offset once, with its weight")
            if residue in [r for r, _ in rules]:
                bad(claim, f"stated.rules[{n}].residue", f"residue {residue} is given twice")
            sub.finish()
            rules.append((residue, dict(zip(offsets, weights))))
        return RulesStated(tuple(rules))

    def check(self, ctx, stated: RulesStated):
        an = ctx.analysis()
        a, m = an.a, an.m
        evidence, wrong = [], []
        derived_rules = {}
        for residue, weights in stated.rules:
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
        missing = sorted(set(range(m)) - set(derived_rules))
        if missing:         # a partial statement is checked as stated, and says so
            evidence.append("only the rule(s) for residue(s) " + ", ".join(map(str, sorted(derived_rules)))
                            + " are stated; residue(s) " + ", ".join(map(str, missing)) + " are not checked")
        if not wrong:
            return verified(info, evidence)
        return refuted(info, evidence + wrong, "; ".join(wrong))


@register
class SubmaskSumsKind(Kind):
    name = "submask-sums"
    summary = "sum_j a_{r + m j} for every residue r (equal to 1 for convergent schemes)"

    def parse(self, reader, claim, scheme, paper):
        order = _difference_order(reader, claim)
        value = reader.exact("value", required=False, rational=True)
        values = reader.exact_list("values", required=False, rational=True)
        if (value is None) == (values is None):
            bad(claim, "stated", "give either 'value' (all sums equal) or 'values' (one per residue)")
        if values is not None and len(values) != scheme.arity:
            bad(claim, "stated.values", f"expected {scheme.arity} values, one per residue")
        return SubmaskSumsStated(order, tuple(values or [value] * scheme.arity))

    def check(self, ctx, stated: SubmaskSumsStated):
        an = ctx.analysis()
        derived = _derived_mask(ctx, stated.order)
        if derived is None:
            return _no_difference(ctx, stated.order)
        sums = an.difference_submask_sums(stated.order)
        info = {"mask": _mask_name(stated.order), "submask_sums": [str(s) for s in sums]}
        evidence = [f"sum_j {_mask_name(stated.order)}_({an.m}j+{r}) = {s}" for r, s in enumerate(sums)]
        wrong = [r for r, (s, d) in enumerate(zip(stated.values, sums)) if not matches(s, d)]
        if not wrong:
            return verified(info, evidence)
        return refuted(info, evidence, "sub-mask sums are " + fmt(sums))


@register
class SymbolValuesKind(Kind):
    name = "symbol-values"
    summary = "a(1) and a at the nontrivial m-th roots of unity, exactly"

    def parse(self, reader, claim, scheme, paper):
        order = _difference_order(reader, claim)
        at_one = reader.exact("at_one", required=False, rational=True)
        at_roots = reader.exact("at_roots", required=False, rational=True)
        if at_one is None and at_roots is None:
            bad(claim, "stated", "give 'at_one' and/or 'at_roots'")
        return SymbolValuesStated(order, at_one, at_roots)

    def check(self, ctx, stated: SymbolValuesStated):
        an = ctx.analysis()
        derived = _derived_mask(ctx, stated.order)
        if derived is None:
            return _no_difference(ctx, stated.order)
        m = an.m
        values = [derived.at_root_of_unity(m, j) for j in range(m)]
        name = _mask_name(stated.order)
        evidence = [f"{name}(1) = {values[0]}"] + [
            f"{name}(e^(2 pi i {j}/{m})) = {v} (exact, reduced modulo the cyclotomic polynomial "
            f"Phi_{v.order})" for j, v in enumerate(values) if j]
        info = {"at_one": str(values[0]), "at_roots": [str(v) for v in values[1:]]}
        wrong = []
        if stated.at_one is not None and not matches(stated.at_one, values[0].rational()):
            wrong.append(f"{name}(1) = {values[0]}")
        if stated.at_roots is not None:
            for j, v in enumerate(values[1:], start=1):
                r = v.rational()
                if r is None or not matches(stated.at_roots, r):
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
        return FactorsStated(at_least, exactly)

    def check(self, ctx, stated: FactorsStated):
        an = ctx.analysis()
        k = an.factors
        remainder = an.chain.blocked_remainder
        evidence = [f"(1+...+z^{an.m - 1})^{k} divides a(z) exactly"]
        if remainder is not None:
            evidence.append(f"dividing once more leaves the remainder {remainder}")
        info = {"smoothing_factors": k}
        ok = k >= stated.at_least if stated.at_least is not None else k == stated.exactly
        if ok:
            return verified(info, evidence)
        return refuted(info, evidence, f"the symbol has exactly {k} smoothing factor(s)")


@register
class TypeKind(Kind):
    name = "type"
    summary = "interpolating or approximating"

    def parse(self, reader, claim, scheme, paper):
        return TypeStated(reader.string("type", choices={"interpolating", "approximating"}))

    def check(self, ctx, stated: TypeStated):
        an = ctx.analysis()
        found = an.interpolating
        derived = "interpolating" if found else "approximating"
        if found:
            r, i = found
            evidence = [f"rule {r} copies an old point: a_{i} = 1 and a_({i}+{an.m}j) = 0 for j != 0"]
        else:
            evidence = ["no rule has a single coefficient equal to 1: no old point is kept"]
        info = {"type": derived}
        if derived == stated.type:
            return verified(info, evidence)
        return refuted(info, evidence, f"the scheme is {derived}")
