"""The readable layout of ``subdivision-verify analyze``."""
from __future__ import annotations

import sympy

from ..analysis.regularity import describe_test, family_stability
from ..analysis.stationary import Budget, StationaryAnalysis
from ..core.errors import InputError, Where
from ..core.expr import ExprError, parse_expr_safe, parse_list_safe
from ..core.laurent import Laurent, to_fmpq
from ..core.loader import Z, laurent_terms
from ..core.precision import interval_text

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


def parse_family(text: str, lowest: int | None, name: str):
    """A mask polynomial in one parameter, as PolyLaurent."""
    from ..analysis.families import PolyLaurent
    from ..core.loader import _IDENT, RESERVED
    if not _IDENT.match(name) or name in RESERVED:
        raise InputError(Where("command line", field="--parameter"), f"{name!r} cannot be a parameter name")
    t = sympy.Symbol(name)
    try:
        if text.strip().startswith("["):
            coeffs = parse_list_safe(text, {name: t})
            low = -(len(coeffs) // 2) if lowest is None else lowest
            terms = {low + i: c for i, c in enumerate(coeffs)}
        else:
            terms = laurent_terms(parse_expr_safe(text, {"z": Z, name: t}), WHERE)
    except ExprError as err:
        raise InputError(WHERE, str(err)) from None
    import flint
    out = {}
    for i, c in terms.items():
        try:
            poly = sympy.Poly(sympy.expand(c), t)
        except sympy.PolynomialError:
            raise InputError(WHERE, f"coefficient of z^{i} is not a polynomial in {name}") from None
        if not all(v.is_Rational for v in poly.all_coeffs()):
            raise InputError(WHERE, f"coefficient of z^{i} is not a polynomial in {name} over Q")
        out[i] = flint.fmpq_poly([to_fmpq(v) for v in reversed(poly.all_coeffs())])
    family = PolyLaurent(out)
    if not family.terms:
        raise InputError(WHERE, "the mask is empty or all zero")
    return family


def family_text(arity: int, text: str, lowest: int | None, name: str, interval: str,
                budget: Budget) -> str:
    """The certified smoothness range of a one-parameter family over an interval."""
    from ..analysis.families import certify_smoothness_range, range_texts
    from ..core.loader import parse_domain
    if arity < 2:
        raise InputError(Where("command line", field="--arity"), f"arity must be >= 2, got {arity}")
    family = parse_family(text, lowest, name)
    dom = parse_domain(interval, Where("command line", field="--interval"))
    if not (dom.lower.is_Rational and dom.upper.is_Rational):
        raise InputError(Where("command line", field="--interval"), "the interval needs rational ends")
    lo, hi = to_fmpq(dom.lower), to_fmpq(dom.upper)
    out = [f"Family in {name} over {dom} (arity {arity}); C^k by contractivity of (1/{arity}) S_(k+1), "
           "certified exactly (Sturm sequences) piece by piece"]
    for k in range(0, budget.max_class + 1):
        res = certify_smoothness_range(family, arity, k, lo, hi, not dom.lower_closed,
                                       not dom.upper_closed, max_steps=min(budget.max_steps, 8),
                                       parameter=name)
        certified, uncertified = range_texts(res, lo, hi, not dom.lower_closed, not dom.upper_closed)
        if res.complete:
            out.append(f"  C^{k}: certified for every {name} in {dom}")
            continue
        out.append(f"  C^{k}: certified on {', '.join(certified) or 'none'}; not certified on "
                   + ", ".join(uncertified[:8])
                   + (" ..." if len(uncertified) > 8 else "")
                   + (f" ({res.failed[0][2]})" if res.failed else ""))
        witness = _not_ck_witness(family, arity, k, res.failed, budget)
        if witness:
            out.append("  " + witness)
        break
    return "\n".join(out)


def _not_ck_witness(family, arity: int, k: int, failed, budget: Budget, tries: int = 6) -> str | None:
    """A value in the uncertified pieces where C^k certainly fails (the regularity decision at
    that value: stable shifts decided exactly)."""
    from ..analysis.families import spread
    for lo, hi, _ in spread(failed, tries):
        t = (lo + hi) / 2
        terms = {i: c for i, c in family.at(t).items() if c != 0}
        if not terms:
            continue
        d = StationaryAnalysis(Laurent.from_dict(terms), arity, budget).regularity.decide(k)
        if d.holds is False:
            return f"not C^{k} at {t}: " + d.lines[-1]
    return None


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
    reg = an.regularity
    if an.sum_rules:
        st = reg.stability
        out.append("Shifts of the basic limit function: " + ("linearly independent" if st.linearly_independent
                                                           else "stable" if st.stable else "unstable"))
        for line in st.evidence:
            out.append("       " + line)
        if reg.generator is not None:
            out.append(f"  stable generator: a(z) = b(z) c(z^{m})/c(z) with b = {reg.generator.b}, "
                       f"c = {reg.generator.c}")
    k, how = reg.certified_class, reg.lower_class[1]
    if k >= 0:
        line = f"Smoothness: C^{k} certified" + (" (through the stable generator)" if how == "generator" else "")
        if reg.exact_class is not None:
            line += f"; not C^{k + 1} (decided: the class is exactly C^{k})"
        else:
            nxt = reg.decide(k + 1)
            line += (f"; C^{k + 1} undecided ({nxt.missing})" if nxt.missing
                     else f"; C^{k + 1} undecided within the budget")
        out.append(line)
    elif reg.convergence.holds is False:
        out.append("Smoothness: the scheme does not converge (certified)")
    else:
        out.append("Smoothness: convergence not certified")
    if an.sum_rules and an.factors:
        ex = reg.exponent
        out.append("Hoelder exponent: " + (f"{ex.exact_form} = " if ex.exact_form is not None else "")
                   + interval_text(ex.lower, ex.upper))
    lo, hi = an.mask_support
    s_lo, s_hi = an.limit_support
    n_lo, n_hi = an.shifted_limit_support
    out.append(f"Support: mask [{lo}, {hi}]; basic limit function [{s_lo}, {s_hi}] "
               f"(points i/{m}^k), [{n_lo}, {n_hi}] (natural parametrisation, tau = {an.tau}); "
               f"size {an.support_size}")
    rep = an.reproduction
    out.append(f"Polynomials: generates degree {rep.generation}, reproduces degree {rep.reproduction} "
               f"(Conti-Hormann, tau = a'(1)/{m} = {rep.tau})")
    ap = reg.approximation
    out.append("Approximation order: " + (str(ap.order) if ap.order is not None
                                          else "none (the scheme does not converge)" if ap.converges is False
                                          else "not derived (convergence not certified)")
               + (f" (the limit reproduces degree {ap.limit.reproduction}, more than one step's "
                  f"{ap.step_reproduction})" if ap.limit is not None and ap.limit.reproduction != ap.step_reproduction
                  else ""))
    return "\n".join(out)


def optimum_text(arity: int, text: str, lowest: int | None, name: str, interval: str,
                 value: str, samples: int = 8) -> str:
    """Is Rioul's Hoelder exponent of the family largest at ``value`` over the interval?"""
    from ..analysis.optimality import cover_optimality, exponent_at, smoother_point
    from ..core.loader import parse_domain
    if arity < 2:
        raise InputError(Where("command line", field="--arity"), f"arity must be >= 2, got {arity}")
    family = parse_family(text, lowest, name)
    where = Where("command line", field="--optimum")
    dom = parse_domain(interval, Where("command line", field="--interval"))
    if not (dom.lower.is_Rational and dom.upper.is_Rational):
        raise InputError(Where("command line", field="--interval"), "the interval needs rational ends")
    try:
        p = parse_expr_safe(value, {})
    except ExprError as err:
        raise InputError(where, str(err)) from None
    if not p.is_Rational or not dom.contains(p):
        raise InputError(where, f"{value!r} is not a rational number in {dom}")
    lo, hi, p = to_fmpq(dom.lower), to_fmpq(dom.upper), to_fmpq(p)
    try:
        h_p = exponent_at(family, arity, p)
    except ValueError as err:
        return f"{name} = {p}: no Hoelder exponent ({err})"
    out = [f"Rioul's Hoelder exponent against {name} over {dom} (arity {arity})",
           f"  at {name} = {p}: {interval_text(h_p.lower, h_p.upper)}"
           + (f" = {h_p.exact_form}" if h_p.exact_form is not None else "")]
    for j in range(1, samples + 1):
        t = lo + (hi - lo) * j / (samples + 1)
        try:
            h = exponent_at(family, arity, t, quick=True)
            out.append(f"  at {name} = {t}: {interval_text(h.lower, h.upper)}")
        except ValueError as err:
            out.append(f"  at {name} = {t}: no Hoelder exponent ({err})")
    cover = cover_optimality(family, arity, p, h_p, lo, hi, dom.lower_closed, dom.upper_closed)
    out.append(f"  covering ({cover.factors} smoothing factor(s) for every {name}; exact sign tests): "
               + ("; ".join(f"alpha <= alpha({p}) on [{a}, {b}] by the word {''.join(map(str, w))}"
                            for a, b, w, _ in cover.pieces[:8]) or "no piece closed")
               + (" ..." if len(cover.pieces) > 8 else ""))
    for t, h, below in cover.special:
        out.append(f"  {name} = {t} gains a smoothing factor: exponent in "
                   f"{interval_text(h.lower, h.upper)}" + ("" if below else ", not shown <= alpha(p)"))
    if cover.complete:
        stable, why = family_stability(family, arity, dom, name)
        out.append(f"  certified: no {name} in {dom} has a larger exponent than {name} = {p}"
                   + ("" if stable else " (Rioul's exponent: stable shifts are not established)"))
        out.extend("  " + line for line in why)
        return "\n".join(out)
    found = smoother_point(family, arity, h_p, cover)
    if found is not None:
        t, h = found
        terms = {i: c for i, c in family.at(p).items() if c != 0}
        true_p = StationaryAnalysis(Laurent.from_dict(terms), arity).regularity.exponent
        certain = true_p.upper is not None and h.lower > true_p.upper
        out.append(f"  not optimal: at {name} = {t} Rioul's exponent is in "
                   f"{interval_text(h.lower, h.upper)}, "
                   + (f"above the exponent at {name} = {p}, {interval_text(true_p.lower, true_p.upper)} "
                      "(certified)" if certain else
                      f"above Rioul's exponent at {name} = {p} only (its true exponent is not "
                      "bounded by it)"))
    else:
        out.append("  not decided: pieces not covered: "
                   + ", ".join(f"[{a}, {b}]" for a, b, _ in cover.failed[:6])
                   + (" ..." if len(cover.failed) > 6 else ""))
    return "\n".join(out)
