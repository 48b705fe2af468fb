"""The readable layout of ``subdivision-verify analyze``.

Layout only: the mask is read by the scheme files' own reader (:func:`verify.core.loader.
scheme_from_text`), and every answer comes from the analysis facades, StationaryAnalysis for
one mask and FamilyAnalysis for a family, with the budget of the command line, so that
``analyze`` and the claims give one answer to one question.
"""
from __future__ import annotations

from ..analysis.derivations import describe_test
from ..analysis.family import FamilyAnalysis
from ..analysis.stationary import Budget, StationaryAnalysis
from ..claims.evidence import STABLE_SHIFTS_MISSING, shifts_text
from ..core.errors import InputError, Where
from ..core.expr import ExprError, parse_expr_safe
from ..core.laurent import Laurent
from ..core.loader import scheme_from_text
from ..core.precision import interval_text
from ..core.reader import parse_domain

WHERE = Where("command line", field="--mask")
INTERVAL = Where("command line", field="--interval")


def parse_mask(text: str, lowest: int | None, arity: int = 2) -> Laurent:
    """A coefficient list (with an optional lowest index) or a Laurent polynomial in z."""
    a = scheme_from_text(arity, text, lowest).laurent()
    if a.is_zero():
        raise InputError(WHERE, "the mask is empty or all zero")
    return a


def _family_scheme(arity: int, text: str, lowest: int | None, name: str):
    scheme = scheme_from_text(arity, text, lowest, parameter=name)
    if all(c == 0 for c in scheme.mask.values()):
        raise InputError(WHERE, "the mask is empty or all zero")
    return scheme


def _family(arity: int, text: str, lowest: int | None, name: str, interval: str,
            budget: Budget, rational: bool = False) -> FamilyAnalysis:
    """The family facade of ``--mask`` over ``--interval`` (bounded; rational ends for the
    optimality covering, as the optimal-parameter kind requires)."""
    scheme = _family_scheme(arity, text, lowest, name)
    dom = parse_domain(interval, INTERVAL)
    if dom.lower.is_infinite or dom.upper.is_infinite:
        raise InputError(INTERVAL, "the interval needs finite ends")
    if rational and not (dom.lower.is_Rational and dom.upper.is_Rational):
        raise InputError(INTERVAL, "--optimum needs an interval with rational ends")
    return FamilyAnalysis(scheme, arity, name, dom, budget)


def family_text(arity: int, text: str, lowest: int | None, name: str, interval: str,
                budget: Budget) -> str:
    """The certified smoothness range of a one-parameter family over an interval: C^k for
    k = 0, 1, ... until a class is not certified everywhere, then a member where it fails."""
    fam = _family(arity, text, lowest, name, interval, budget)
    dom = fam.domain
    out = [f"Family in {name} over {dom} (arity {arity}); C^k by contractivity of (1/{arity}) S_(k+1), "
           "certified exactly (Sturm sequences) piece by piece"]
    for k in range(0, budget.max_class + 1):
        res = fam.smoothness_range(k)
        if res.complete:
            out.append(f"  C^{k}: certified for every {name} in {dom}")
            continue
        out.append(f"  C^{k}: certified on {', '.join(res.certified) or 'none'}; not certified on "
                   + ", ".join(res.uncertified[:8])
                   + (" ..." if len(res.uncertified) > 8 else "")
                   + (f" ({res.failed[0][2]})" if res.failed else ""))
        found = fam.counterexample(k)
        if found is not None:
            out.append(f"  not C^{k} at {found.value}: " + found.decision.lines[-1])
        break
    return "\n".join(out)


def _regularity_lines(an: StationaryAnalysis) -> list[str]:
    """Shifts, smoothness and the Hoelder exponent, as the regularity facade decides them."""
    m = an.m
    out: list[str] = []
    reg = an.regularity
    if an.sum_rules:
        st = reg.stability
        out.append("Shifts of the basic limit function: " + shifts_text(st))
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
        value = (f"{ex.exact_form} = " if ex.exact_form is not None else "") + interval_text(ex.lower, ex.upper)
        # as the holder-exponent kind says: without convergence the limits have no exponent
        out.append(f"Hoelder exponent: {value}" if reg.convergence.holds is not False else
                   f"Hoelder exponent: none (the scheme does not converge; the basic limit function's is {value})")
    return out


def analyze_text(arity: int, text: str, lowest: int | None, budget: Budget) -> str:
    a = parse_mask(text, lowest, arity)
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
    out += _regularity_lines(an)
    lo, hi = an.mask_support
    s_lo, s_hi = an.limit_support
    n_lo, n_hi = an.shifted_limit_support
    out.append(f"Support: mask [{lo}, {hi}]; basic limit function [{s_lo}, {s_hi}] "
               f"(points i/{m}^k), [{n_lo}, {n_hi}] (natural parametrisation, tau = {an.tau}); "
               f"size {an.support_size}")
    rep = an.reproduction
    out.append(f"Polynomials: generates degree {rep.generation}, reproduces degree {rep.reproduction} "
               f"(Conti-Hormann, tau = a'(1)/{m} = {rep.tau})")
    ap = an.regularity.approximation
    out.append("Approximation order: " + (str(ap.order) if ap.order is not None
                                          else "none (the scheme does not converge)" if ap.converges is False
                                          else "not derived (convergence not certified)")
               + (f" (the limit reproduces degree {ap.limit.reproduction}, more than one step's "
                  f"{ap.step_reproduction})" if ap.limit is not None and ap.limit.reproduction != ap.step_reproduction
                  else ""))
    return "\n".join(out)


def optimum_text(arity: int, text: str, lowest: int | None, name: str, interval: str,
                 value: str, budget: Budget | None = None) -> str:
    """Is Rioul's Hoelder exponent of the family largest at ``value`` over the interval?"""
    fam = _family(arity, text, lowest, name, interval, budget or Budget(), rational=True)
    dom = fam.domain
    where = Where("command line", field="--optimum")
    try:
        p = parse_expr_safe(value, {})
    except ExprError as err:
        raise InputError(where, str(err)) from None
    if not p.is_Rational or not dom.contains(p):
        raise InputError(where, f"{value!r} is not a rational number in {dom}")
    profile = fam.profile([p])
    at_p = profile.at(p)
    if at_p is None:
        return f"{name} = {p}: no Hoelder exponent (no sum rules or no smoothing factor)"
    h_p = at_p.exponent
    out = [f"Rioul's Hoelder exponent against {name} over {dom} (arity {arity})",
           f"  at {name} = {p}: {interval_text(h_p.lower, h_p.upper)}"
           + (f" = {h_p.exact_form}" if h_p.exact_form is not None else "")]
    for t in fam.sample_points():
        point = profile.at(t)
        out.append(f"  at {name} = {t}: " + (interval_text(point.exponent.lower, point.exponent.upper)
                                              if point is not None else
                                              "no Hoelder exponent (no sum rules or no smoothing factor)"))
    found = fam.smoother_sample(p, profile)      # as the optimal-parameter kind: samples first
    if found is not None:
        bound = found.bound
        out.append(f"  not optimal: at {name} = {found.value} Rioul's exponent is in "
                   f"{interval_text(found.exponent.lower, found.exponent.upper)}, "
                   + (f"above the exponent at {name} = {p}, {interval_text(bound.lower, bound.upper)} "
                      "(certified)" if found.certain else
                      f"above Rioul's exponent at {name} = {p} only (its true exponent is not "
                      "bounded by it)"))
        return "\n".join(out)
    out += _covering_lines(fam, fam.optimality(p, h_p, profile), name, dom, p)
    return "\n".join(out)



def _covering_lines(fam: FamilyAnalysis, result, name: str, dom, p) -> list[str]:
    """The optimality covering of the range and what follows from it, as analyze prints it."""
    out: list[str] = []
    cover = result.covering
    out.append(f"  covering ({cover.factors} smoothing factor(s) for every {name}; exact sign tests): "
               + ("; ".join(f"alpha <= alpha({p}) on [{a}, {b}] by the word {''.join(map(str, w))}"
                            for a, b, w, _ in cover.pieces[:8]) or "no piece closed")
               + (" ..." if len(cover.pieces) > 8 else ""))
    for t, h, below in cover.special:
        out.append(f"  {name} = {t} gains a smoothing factor: exponent in "
                   f"{interval_text(h.lower, h.upper)}" + ("" if below else ", not shown <= alpha(p)"))
    if result.complete:
        out.append(f"  certified: no {name} in {dom} has a larger exponent than {name} = {p}"
                   + ("" if result.stability.stable else f" (Rioul's exponent: {STABLE_SHIFTS_MISSING})"))
        out.extend("  " + line for line in result.stability.lines)
        return out
    if result.smoother is not None:
        t, h = result.smoother
        true_p = result.exponent_at_p
        certain = result.smoother_certain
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
    return out
