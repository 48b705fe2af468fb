"""The readable layout of ``subdivision-verify analyze``."""
from __future__ import annotations

import sympy

from ..analysis.stationary import Budget, StationaryAnalysis
from ..claims.kinds.smoothness import describe_test
from ..core.errors import InputError, Where
from ..core.expr import ExprError, parse_expr_safe, parse_list_safe
from ..core.laurent import Laurent, to_fmpq
from ..core.loader import Z, laurent_terms

WHERE = Where("command line", field="--mask")


def parse_mask(text: str, lowest: int | None) -> Laurent:
    """A coefficient list (with an optional lowest index) or a Laurent polynomial in z."""
    try:
        if text.strip().startswith("["):
            coeffs = parse_list_safe(text)
            low = -(len(coeffs) // 2) if lowest is None else lowest
            terms = {low + i: c for i, c in enumerate(coeffs)}
        else:
            if lowest is not None:
                raise InputError(Where("command line", field="--lowest"),
                                 "--lowest applies to a coefficient list, not to a polynomial in z")
            terms = laurent_terms(parse_expr_safe(text, {"z": Z}), WHERE)
    except ExprError as err:
        raise InputError(WHERE, str(err)) from None
    for i, c in terms.items():
        if not c.is_Rational:
            raise InputError(WHERE, f"coefficient of z^{i} is not an exact rational: {c}")
    a = Laurent.from_dict({i: to_fmpq(c) for i, c in terms.items()})
    if a.is_zero():
        raise InputError(WHERE, "the mask is empty or all zero")
    return a


def analyze_text(arity: int, text: str, lowest: int | None, budget: Budget) -> str:
    if arity < 2:
        raise InputError(Where("command line", field="--arity"), f"arity must be >= 2, got {arity}")
    a = parse_mask(text, lowest)
    an = StationaryAnalysis(a, arity, budget)
    m = arity
    out = [f"Mask (arity {m}): a_{a.low} .. a_{a.high}",
           f"  {[str(c) for c in a.coeffs()]}".replace("'", ""),
           "Sub-mask sums: " + ", ".join(f"r={r}: {s}" for r, s in enumerate(an.submask_sums)),
           "Symbol values: " + "; ".join([f"a(1) = {an.symbol_values[0]}"] +
                                         [f"a(w^{j}) = {v}" for j, v in enumerate(an.symbol_values) if j])]
    interp = an.interpolating
    out.append("Type: " + (f"interpolating (rule {interp[0]} keeps the old points)" if interp
                           else "approximating"))
    out.append(f"Smoothing factors: {an.factors} (1 + ... + z^{m - 1} divides a(z) {an.factors} time(s))")
    out.append("Difference schemes ((1/m) S_n with a_n = (m z^(m-1)/(1+...+z^(m-1)))^n a):")
    for n in range(1, an.factors + 1):
        d = an.difference(n)
        norm = an.norm(n, 1)
        out.append(f"  n={n}: a_{n} from index {d.low}: {[str(c) for c in d.coeffs()]}".replace("'", ""))
        out.append(f"       ||(1/{m}) S_{n}||_inf = {norm.value} ~ {float(norm.value):.6g}; "
                   f"class sums {[str(s) for s in norm.distinct_sums()]}".replace("'", ""))
        for line in describe_test(an.test(n), m):
            out.append("       " + line)
        if an.test(n).status != "contractive":
            break
    sm = an.smoothness
    if sm.certified_class >= 0:
        line = f"Smoothness: C^{sm.certified_class} certified"
        if sm.next_class_refuted_by_test:
            line += f"; the difference test cannot give C^{sm.certified_class + 1}"
        elif sm.next_test is not None and sm.next_test.status == "undecided":
            line += f"; C^{sm.certified_class + 1} undecided within the budget"
        out.append(line)
    else:
        out.append("Smoothness: convergence not certified")
    lo, hi = an.mask_support
    s_lo, s_hi = an.limit_support
    n_lo, n_hi = an.shifted_limit_support
    out.append(f"Support: mask [{lo}, {hi}]; basic limit function [{s_lo}, {s_hi}] "
               f"(points i/{m}^k), [{n_lo}, {n_hi}] (natural parametrisation, tau = {an.tau}); "
               f"size {an.support_size}")
    rep = an.reproduction
    out.append(f"Polynomials: generates degree {rep.generation}, reproduces degree {rep.reproduction} "
               f"(Conti-Hormann, tau = a'(1)/{m} = {rep.tau})")
    order = an.approximation_order
    out.append("Approximation order: " + (str(order) if order is not None
                                          else "not derived (convergence not certified)"))
    return "\n".join(out)
