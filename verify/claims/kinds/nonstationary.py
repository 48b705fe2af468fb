"""Claims about non-stationary schemes with level-dependent weights a^k(alpha), arity m.

Statements quantified over alpha in a domain (or one value, 'at') and all levels k >= kmin
are decided by :class:`verify.analysis.nonstationary.LevelScheme` over the exact set of
h = alpha/m^k that occur (with its closed ends, its gaps, the points of 'at', and h = 0 when
alpha = 0 is in the domain): exactly when they depend on alpha/m^k only, level by level with
certified boxes otherwise.  A relation on an undefined value (a pole of lhs or rhs) is not
true.  One rule in every kind says where an expression is defined: it stands for its reduced
rational function of t = tan(h/(2N)), so a removable singularity is its continuous extension
(sin(h)^2/sin(h) = sin h and cot(h) tan(h) = 1 everywhere, sin(2h)/sin(h) = 2 at h = 0), and
it is undefined exactly at its poles.  An identity that cannot be decided is inconclusive,
never 'not identical'; it is refuted only at a point of the set where the difference is
certified nonzero (or undefined), which is given as the counterexample.

Kinds that speak about the masks a^k (smoothness, series of ||S_{a^k} - S_a||, symbols,
factors, support, symmetry) first certify that every weight is finite at every alpha of the
domain and every level (and every coefficient of a stated symbol or quotient, as
level-relation refutes X = X at a pole of X): the masks must exist for the statement, and for
the theorem behind it, to make sense.  Smoothness is judged by asymptotic equivalence with the
limit (stationary) scheme (Dyn and Levin 1995, Theorem 8), verified only when every hypothesis
is certified, among them that the limit scheme is C^n through contractivity of its own
(1/m) S_{n+1} (so that its divided-difference scheme S_{a_n} converges; phi_a in C^n through
a stable generator is not enough); where one fails the verdict is 'gap' naming it, with a
numerical regularity estimate beside it when asked for.
"""
from __future__ import annotations

import flint
import mpmath
import sympy

from ...analysis.arbeval import NotEvaluable, arb_value
from ...analysis.halfangle import NotReducible, Undecided
from ...analysis.jsr import _max_enclosure
from ...analysis.nonstationary import RELATIONS, H, LevelScheme, NoLimit, domain_text, exact_text
from ...analysis.stationary import StationaryAnalysis
from ...core.errors import InputError, Where
from ...core.expr import ExprError, parse_expr_safe
from ...core.laurent import Laurent
from ...core.loader import Z, laurent_terms
from ...core.precision import working_precision
from ...core.scheme import Domain
from ..base import Kind, bad, gap, inconclusive, refuted, register, verified
from ..verdict import Method

DYN_LEVIN_1995 = (
    "Dyn and Levin, 'Analysis of asymptotically equivalent binary subdivision schemes', J. Math. "
    "Anal. Appl. 193 (1995) 594-621, Theorem 8 (p. 607; the m-ary form as quoted in "
    "Siddiqi-Younis, Theorem 2.1): if the masks a^k and a have finite support in one common "
    "index set, S_a is C^n and sum_k m^(n k) ||S_{a^k} - S_a||_inf < oo, then {S_{a^k}} is C^n")
DIVIDED_DIFFERENCES = (
    "for n >= 1 the argument runs through the n-th divided-difference schemes a_n^k = m^n a^k / "
    "sigma^n, sigma = 1 + z + ... + z^(m-1), which exist only when sigma(z)^n | a^k(z) at every "
    "level, and which must be asymptotically equivalent to S_{a_n} (sum_k ||S_{a_n^k} - S_{a_n}|| "
    "< oo); with an exact factor at every level this follows from the weighted condition, since "
    "a_n^k - a_n = m^n (a^k - a)/sigma^n; and S_{a_n} itself must converge: the limit scheme C^n "
    "by contractivity of its own (1/m) S_{n+1}, not merely phi_a in C^n (through a stable "
    "generator, say)")


def level_scheme(scheme) -> LevelScheme:
    if "level-analysis" not in scheme._cache:
        scheme._cache["level-analysis"] = LevelScheme(scheme)
    return scheme._cache["level-analysis"]


def _check_scheme(claim, scheme):
    """The level-* kinds read a^k as functions of h = alpha/m^k: one parameter is needed."""
    if scheme is None:
        return
    names = list(scheme.parameters)
    if len(names) != 1:
        raise InputError(Where(claim.file, claim.id, scheme.key, "parameters"),
                         f"the level-* kinds need a non-stationary scheme with exactly one parameter "
                         f"(alpha, entering the weights as alpha/{scheme.arity}^{scheme.level}); "
                         f"scheme {scheme.key} has "
                         + (f"{len(names)}: {', '.join(names)}" if names else
                            "none (weights in the level alone are not supported)"))


def _symbols(scheme, with_z=False):
    syms = {p.name: p.symbol for p in scheme.parameters.values()}
    syms[scheme.level.name] = scheme.level
    syms.update(scheme.weights)
    if with_z:
        syms["z"] = Z
    return syms


def _expr(reader, key, claim, scheme, required=True, with_z=False):
    text = reader.string(key, required=required)
    if text is None:
        return None
    try:
        return parse_expr_safe(text, _symbols(scheme, with_z), scheme.functions)
    except ExprError as err:
        bad(claim, f"stated.{key}", str(err))


def _is_laurent_in_z(e) -> bool:
    """Whether e, as written, is a Laurent polynomial in z (z only in integer powers, never
    in a denominator other than z^-n nor inside a function)."""
    if not e.has(Z):
        return True
    if e == Z:
        return True
    if e.is_Pow:
        if not e.exp.is_Integer:
            return False
        if e.base == Z:
            return True
        return int(e.exp) >= 0 and _is_laurent_in_z(e.base)
    if e.is_Add or e.is_Mul:
        return all(_is_laurent_in_z(a) for a in e.args)
    return False


def _laurent(claim, key, e):
    if e is not None and not _is_laurent_in_z(e):
        bad(claim, f"stated.{key}", f"{e} is not a Laurent polynomial in z: write a finite sum of "
            "terms c*z^n (n an integer, c free of z)")
    return e


def _domain(claim, scheme) -> Domain:
    name = next(iter(scheme.parameters))
    if name in claim.domain:
        return claim.domain[name]
    if name in claim.at:
        v = claim.at[name]
        return Domain(v, v, True, True)
    return scheme.parameters[name].domain


def _method(d):
    return Method.EXACT if d.method == "exact" else (
        Method.CERTIFIED if d.method == "certified-interval" else Method.NONE)


def _witness(d):
    """{alpha, k} of a counterexample, alpha exact; alpha_approx beside a closed form."""
    if d.witness is None:
        return None
    out = {"alpha": d.witness[0], "k": d.witness[1]}
    if d.approx is not None:
        out["alpha_approx"] = d.approx
    return out


def _point(d) -> str:
    return d.counterexample.removeprefix("counterexample: ")


def _masks_exist(ls, dom):
    """(None, evidence) when every weight is certified finite on the set of h; else
    (a refuted or inconclusive Result, evidence)."""
    key = ("masks-defined", str(dom))
    if key not in ls.scheme._cache:
        ls.scheme._cache[key] = ls.masks_defined(dom)
    d = ls.scheme._cache[key]
    name = ls.parameter.name
    if d.status == "holds":
        return None, [f"hypothesis: every level-k mask a^k exists: every weight a_i^k is finite for "
                      f"every {name} in {domain_text(dom)} and every k >= 0 (certified over the exact set of "
                      f"h = {name}/{ls.m}^k)"]
    if d.status == "fails":
        derived = {"mask_undefined_at": _witness(d)}
        return refuted(derived, ["the masks a^k do not exist at every level: a weight has a pole "
                                 "at an (alpha, k) of the claimed range"] + d.evidence,
                       f"the scheme is not defined at {_point(d)}; "
                       "the claim can hold at most where every weight is finite"), []
    return inconclusive({}, ["could not certify that every weight a_i^k is finite at every level "
                             "(the masks must exist for the claim to make sense)"] + d.evidence), []


def _has_zero(ls, dom) -> bool:
    return dom is not None and dom.lower == 0 and dom.lower_closed


def _has_positive(dom) -> bool:
    return dom is not None and dom.upper != 0


MAX_KMIN = 100              # h = alpha/m^k below 2^-100 adds nothing a smaller kmin does not show


class _LevelKind(Kind):
    needs_instance = False
    free_parameters_allowed = True
    nonstationary = True

    def parse(self, reader, claim, scheme, paper):
        _check_scheme(claim, scheme)
        return self.read(reader, claim, scheme, paper)

    def read(self, reader, claim, scheme, paper):
        raise NotImplementedError

    def _where(self, claim, scheme):
        dom = _domain(claim, scheme)
        k = scheme.level.name
        name = next(iter(scheme.parameters))
        if dom is not None and dom.lower == dom.upper:
            return f"for {name} = {exact_text(dom.lower)} and {k} >= "
        return f"for all {name} in {domain_text(dom) if dom is not None else dom} and {k} >= "


@register
class LevelRelationKind(_LevelKind):
    name = "level-relation"
    summary = "lhs REL rhs for all parameter values in a domain and all levels k >= kmin"

    def read(self, reader, claim, scheme, paper):
        out = {"lhs": _expr(reader, "lhs", claim, scheme),
               "relation": reader.string("relation", choices=set(RELATIONS)),
               "rhs": _expr(reader, "rhs", claim, scheme),
               "kmin": reader.integer("kmin", required=False, default=0, minimum=0, maximum=MAX_KMIN)}
        out["text"] = f"{reader.raw('lhs')} {out['relation']} {reader.raw('rhs')}"
        corr = reader.sub("correction", required=False)
        if corr is not None:
            out["correction"] = {"lhs": _expr(corr, "lhs", claim, scheme),
                                 "relation": corr.string("relation", choices=set(RELATIONS)),
                                 "rhs": _expr(corr, "rhs", claim, scheme),
                                 "kmin": corr.integer("kmin", required=False, default=0, minimum=0, maximum=MAX_KMIN)}
            out["correction"]["text"] = (f"{corr.raw('lhs')} {out['correction']['relation']} "
                                         f"{corr.raw('rhs')}")
            corr.finish()
        return out

    def check(self, ctx, stated):
        ls = level_scheme(ctx.scheme)
        dom = _domain(ctx.claim, ctx.scheme)
        d = ls.decide(stated["lhs"], stated["relation"], stated["rhs"], dom, stated["kmin"])
        text = stated["text"]
        derived = {"statement": text, "region_of_failure": d.region}
        if d.witness is not None:
            derived["counterexample"] = _witness(d)
        scope = self._where(ctx.claim, ctx.scheme) + str(stated["kmin"])
        method = _method(d)
        if d.status == "holds":
            return verified(derived, [f"{text} {scope}"] + d.evidence, method)
        if d.status == "undecided":
            return inconclusive(derived, d.evidence + ["raise: nothing to raise for k beyond the "
                                                       "box levels; an asymptotic argument is needed"])
        correction = None
        if "correction" in stated:
            c = stated["correction"]
            dc = ls.decide(c["lhs"], c["relation"], c["rhs"], dom, c["kmin"])
            ctext = f"{c['text']} (k >= {c['kmin']})"
            correction = (f"{ctext}: " + ("verified" if dc.status == "holds" else
                                          f"the suggested correction also {dc.status}"))
            d.evidence.append("suggested correction " + correction + "; " + "; ".join(dc.evidence[-2:]))
        return refuted(derived, d.evidence, correction or "the statement fails where stated", method)


def _rate_text(r, name, m):
    return r.describe(name) + f" (h = alpha/{m}^k)"


@register
class LevelLimitKind(_LevelKind):
    name = "level-limit"
    summary = "lim_{k->oo} of a level-k expression, optionally with the rate |f - L| <= K m^(-p k)"

    def read(self, reader, claim, scheme, paper):
        return {"of": _expr(reader, "of", claim, scheme),
                "limit": reader.exact("limit", rational=True),
                "order": reader.integer("order", required=False, minimum=1)}

    def check(self, ctx, stated):
        ls = level_scheme(ctx.scheme)
        dom = _domain(ctx.claim, ctx.scheme)
        m, name = ls.m, ls.parameter.name
        of = stated["of"]
        f = ls.to_h(of)
        if not ls.is_h_only(f):
            return inconclusive({}, [f"{of} does not depend on alpha/{m}^k alone"])
        try:
            r = ls.rate(f, dom)
        except (NotReducible, Undecided, ZeroDivisionError) as err:
            return inconclusive({}, [f"the limit could not be derived exactly: {err}"])
        # where the terms exist: a pole at an (alpha, k) of the set (h = 0 included)
        d = ls.defined({str(of): of}, dom)
        if r.diverges:
            derived = {"limit": None, "order": r.order, "coefficient": str(r.coefficient)}
            ev = [_rate_text(r, str(of), m) + ": exact (half-angle rational function at t = 0)"]
            if d.status == "fails" and d.witness is not None and d.witness[0] == "0":
                ev.append(f"{name} = 0 is in the domain: there h = 0 at every level and every term "
                          f"is undefined (the pole at h = 0)")
            if _has_positive(dom):
                side = "+oo" if r.coefficient > 0 else "-oo"
                ev.append(f"for every fixed {name} > 0, h = {name}/{m}^k -> 0 and {of} = "
                          f"({r.coefficient}) {name}^{r.order} {m}^({-r.order} k) (1 + o(1)) -> {side}")
            return refuted(derived, ev, f"the limit does not exist: |{of}| -> oo as k -> oo "
                           f"(a pole of order {-r.order} at h = 0)")
        limit = sympy.Rational(int(r.limit.p), int(r.limit.q))
        derived = {"limit": str(limit), "order": r.order,
                   "coefficient": str(r.coefficient) if r.coefficient is not None else None}
        ev = [_rate_text(r, str(of), m) + ": exact (half-angle rational function at t = 0)"]
        if _has_zero(ls, dom):
            ev.append(f"{name} = 0 is in the domain: there h = 0 at every level, and every term is the "
                      f"value {limit} of the (continuous extension of the) expression at h = 0")
        if limit != stated["limit"]:
            return refuted(derived, ev, f"the limit is {limit}")
        if d.status == "fails":
            derived["undefined_at"] = _witness(d)
            if stated["order"] is not None:
                # |f - L| <= K m^(-p k) at every level needs f finite at every level
                return refuted(derived, ev + d.evidence, f"{of} is undefined at {_point(d)}: the "
                               "bound cannot hold at that level")
            ev.append(f"{of} is undefined at {_point(d)} (a pole, met at finitely many levels "
                      f"for a fixed {name}): the limit is a property of the tail of the sequence")
        elif d.status != "holds" and stated["order"] is not None:
            return inconclusive(derived, ev + ["could not certify that the expression is finite "
                                               "at every level"] + d.evidence)
        if stated["order"] is not None and ls.only_zero(dom):
            ev.append(f"the set of h is the single point h = 0 ({name} = 0 only): every term is "
                      f"{limit}, so |f - L| = 0 <= K {m}^(-p k) at every level, for every p")
        elif stated["order"] is not None:
            p = stated["order"]
            ev.append(f"for fixed alpha, h^v = alpha^v {m}^(-v k): |f - L| <= K {m}^(-v k) with K "
                      "independent of k (f is finite at every h = alpha/m^k, certified, and "
                      "|f - L| = O(h^v) as h -> 0)")
            if r.order is not None and r.order < p:
                return refuted(derived, ev, f"the rate is {m}^(-{r.order} k), not {m}^(-{p} k)")
        return verified(derived, ev)


@register
class LevelSeriesKind(_LevelKind):
    name = "level-series"
    summary = "convergence of sum_k m^(n k) |of_k| (an expression) or sum_k m^(n k) ||S_{a^k} - S_a||"

    def read(self, reader, claim, scheme, paper):
        out = {"weight": reader.integer("weight", minimum=0),
               "converges": reader.boolean("converges"),
               "of": _expr(reader, "of", claim, scheme, required=False),
               "symbol": _laurent(claim, "symbol",
                                  _expr(reader, "symbol", claim, scheme, required=False, with_z=True)),
               "limit_symbol": reader.exact("limit_symbol", required=False, symbols={"z": Z})}
        _laurent(claim, "limit_symbol", out["limit_symbol"])
        if out["limit_symbol"] is not None:
            for v in laurent_terms(sympy.expand(out["limit_symbol"]),
                                   claim.where("stated.limit_symbol")).values():
                if not getattr(v, "is_Rational", False):
                    bad(claim, "stated.limit_symbol", f"the coefficient {v} is not a rational "
                        "number (the limit mask of a stationary scheme)")
        out["norm"] = reader.boolean("norm", required=False, default=False)
        if (out["of"] is None) == (not out["norm"]):
            bad(claim, "stated", "give exactly one of 'of' (an expression) and norm = true "
                                 "(||S_{a^k} - S_a||)")
        if not out["norm"] and (out["symbol"] is not None or out["limit_symbol"] is not None):
            bad(claim, "stated", "'symbol' and 'limit_symbol' describe the masks of norm = true "
                                 "(||S_{c^k} - S_c||); they do not apply to 'of'")
        return out

    def check(self, ctx, stated):
        ls = level_scheme(ctx.scheme)
        dom = _domain(ctx.claim, ctx.scheme)
        n, m, name = stated["weight"], ls.m, ls.parameter.name
        # every term of the series must exist: the expression, or the masks c^k compared
        # (the scheme's weights, or the stated symbol's coefficients), at every level
        if stated["of"] is not None:
            d = ls.defined({str(stated["of"]): stated["of"]}, dom)
            if d.status == "fails":
                return refuted({"undefined_at": _witness(d)}, d.evidence,
                               f"a term of the series is undefined ({_point(d)})")
            if d.status != "holds":
                return inconclusive({}, ["could not certify that every term is finite"] + d.evidence)
            pre = []
        elif stated["symbol"] is not None:
            failed, pre = _coefficients_exist(ls, dom, {"the stated symbol": stated["symbol"]},
                                              ctx.claim)
            if failed is not None:
                return failed
        else:
            failed, pre = _masks_exist(ls, dom)
            if failed is not None:
                return failed
        try:
            if stated["of"] is not None:
                f = ls.to_h(stated["of"])
                r = ls.rate(f, dom)
                what = f"|{stated['of']}|"
                v, lead, ev = _order_of(r) + ([_rate_text(r, str(stated["of"]), m)],)
            else:
                v, lead, what, ev = self._norm_order(ctx, ls, dom, stated)
        except (NotReducible, Undecided, ZeroDivisionError) as err:
            return inconclusive({}, pre + [f"the rate could not be derived exactly: {err}"])
        ev = pre + ev
        derived = {"order": v, "leading": str(lead)}
        terms = f"{m}^({n} k) {what}"
        # the terms for a fixed alpha > 0 (h = alpha/m^k -> 0), and at alpha = 0 (h = 0)
        if v == "pole":
            derived["order"] = None
            converges_pos, converges_zero = False, False
            ev.append(f"{what} -> oo as h -> 0: for every fixed {name} > 0 the terms {terms} tend to "
                      "infinity (the series diverges)")
        elif v is None:
            converges_pos = converges_zero = True
            ev.append(f"{what} vanishes on the whole set of h: every term is 0")
        else:
            converges_pos, converges_zero = v > n, v > 0
            ev.append(f"{what} = ({lead}) {name}^{v} {m}^(-{v} k) (1 + o(1)) for fixed {name} > 0, so "
                      f"the terms {terms} behave like ({lead}) {name}^{v} {m}^({n - v} k): "
                      + ("a convergent geometric series" if converges_pos else
                         "they do not tend to 0 (the series diverges)"))
        has_zero, has_pos = _has_zero(ls, dom), _has_positive(dom)
        if has_zero:
            ev.append(f"{name} = 0 is in the domain: there h = 0 at every level and every term is "
                      + (f"{m}^({n} k) times {lead} != 0 (the series diverges)" if v == 0 else
                         "0 (the series converges)"))
        cases = ([("pos", converges_pos)] if has_pos else []) + ([("zero", converges_zero)] if has_zero else [])
        if stated["converges"]:
            wrong = [c for c, ok in cases if not ok]
        else:
            wrong = [c for c, ok in cases if ok]
        if not wrong:
            return verified(derived, ev)
        where = wrong[0]
        if where == "zero":
            derived["counterexample"] = {"alpha": "0"}
            if converges_zero:
                return refuted(derived, ev, f"at {name} = 0 (in the domain) every term is 0: the series "
                               "converges there, so it does not diverge for every value")
            return refuted(derived, ev, f"at {name} = 0 (in the domain) the terms are {m}^({n} k) "
                           f"times {lead}: the series diverges there")
        derived["counterexample"] = {"alpha": exact_text(_inside(dom))}
        return refuted(derived, ev, "the series " + (
            f"converges for every {name} > 0" if converges_pos else
            f"diverges for every {name} > 0: the terms do not tend to 0"))

    def _norm_order(self, ctx, ls, dom, stated):
        """(v, lead, what, evidence) of ||S_{c^k} - S_c||: c^k the weights a^k or the stated
        symbol's coefficients; c the stated limit_symbol, else lim c^k."""
        if stated["symbol"] is None:
            coefficients, what, c = None, "||S_{a^k} - S_a||", "a"
        else:
            terms = laurent_terms(sympy.expand(stated["symbol"]), ctx.claim.where("stated.symbol"))
            coefficients = {i: ls.to_h(e) for i, e in terms.items()}
            what, c = "||S_{c^k} - S_c||", "c"
            mixed = [i for i, e in coefficients.items() if not ls.is_h_only(e)]
            if mixed:
                raise NotReducible(f"the coefficient(s) of z^{mixed} of the stated symbol depend on "
                                   f"{ls.alpha} and k separately")
        target = None
        if stated["limit_symbol"] is not None:
            terms = laurent_terms(sympy.expand(stated["limit_symbol"]),
                                  ctx.claim.where("stated.limit_symbol"))
            target = Laurent.from_dict({i: _fmpq(v, ctx.claim) for i, v in terms.items()})
        try:
            v, lead, r = ls.difference_order(dom, target, coefficients)
        except NoLimit as err:
            label = f"a_{err.index}^k" if coefficients is None else f"c_{err.index}^k"
            return "pole", "oo", what, [
                f"{label} has no finite limit: " + err.rate.describe(label)
                + f"; for every fixed mask {c}, ||S_{{{c}^k}} - S_{c}|| >= |{label}| - |{c}_{err.index}| -> oo"]
        source = ("the weights a_i^k" if coefficients is None else
                  "c^k = the stated symbol's coefficients")
        if target is None:
            limit = ls.limit_mask(dom, coefficients)
            ev = [f"{source}; {c} = lim {c}^k = {limit} (no limit_symbol stated: the target is the "
                  "limit of the compared masks)"]
        else:
            ev = [f"{source}; {c} = the stated limit_symbol {target}"]
        if v == 0:
            ev.append(f"some coefficient of {c}^k does not tend to the one of {c}: "
                      + r.describe("c_i^k - c_i"))
        if ls.only_zero(dom):
            ev.append(f"the set of h is the single point h = 0: {c}^k is its value there at every level")
        return v, lead, what, ev


def _fmpq(v, claim):
    return flint.fmpq(int(v.p), int(v.q))          # rational: checked when the claim is read


def _coefficients_exist(ls, dom, symbols: dict, claim, pre=()):
    """(None, evidence) when every coefficient of every stated Laurent polynomial (label ->
    expression in z) is certified finite on the set of h; else (refuted / inconclusive
    Result, evidence).  The same rule as level-relation: a stated object that is undefined
    at a point of the set (a pole) makes the statement false there."""
    exprs = {}
    for label, e in symbols.items():
        for i, c in sorted(laurent_terms(sympy.expand(e), claim.where("stated")).items()):
            if c.free_symbols:
                exprs[f"{label}, coefficient of z^{i}"] = c
    if not exprs:
        return None, []
    d = ls.defined(exprs, dom)
    name = ls.parameter.name
    what = " and ".join(symbols)
    if d.status == "holds":
        return None, [f"every coefficient of {what} is finite for every {name} in "
                      f"{domain_text(dom)} and every k >= 0 (certified over the exact set of h)"]
    if d.status == "fails":
        return refuted({"undefined_at": _witness(d)},
                       list(pre) + [f"a coefficient of {what} is undefined (a pole) at a point of "
                                    "the claimed range: the stated object does not exist there"]
                       + d.evidence, f"a coefficient of {what} is undefined at {_point(d)}",
                       _method(d)), []
    return inconclusive({}, list(pre) + [f"could not certify that every coefficient of {what} is "
                                         "finite at every level"] + d.evidence), []


def _order_of(r):
    """(v, lead) of |f| as h -> 0: 'pole', 0 (a nonzero limit), None (f = 0) or the order."""
    if r.diverges:
        return "pole", "oo"
    if r.limit != 0:
        return 0, abs(r.limit)
    if r.order is None:
        return None, 0
    return r.order, abs(r.coefficient)


def _inside(dom):
    """A value of the domain other than 0 (its midpoint, or its one value)."""
    return dom.upper if dom.lower == dom.upper or dom.upper_closed else (dom.lower + dom.upper) / 2


def _identities(ls, exprs: dict, dom):
    """Decide label -> expr = 0 on the set: (failures, undecided) as lists of (label, Decision)."""
    fails, unknown = [], []
    for label, e in exprs.items():
        d = ls.identity(e, dom)
        if d.status == "fails":
            fails.append((label, d))
        elif d.status != "holds":
            unknown.append((label, d))
    return fails, unknown


@register
class LevelSymbolKind(_LevelKind):
    name = "level-symbol"
    summary = "an identity of level-k symbols: a^k(z) (or a stated symbol) = factor(z) * quotient(z)"

    def read(self, reader, claim, scheme, paper):
        out = {"symbol": _expr(reader, "symbol", claim, scheme, required=False, with_z=True),
               "factor": reader.exact("factor", required=False, default=sympy.Integer(1),
                                      symbols={"z": Z}),
               "quotient": _expr(reader, "quotient", claim, scheme, with_z=True)}
        for key in ("symbol", "factor", "quotient"):
            _laurent(claim, key, out[key])
        return out

    def check(self, ctx, stated):
        ls = level_scheme(ctx.scheme)
        dom = _domain(ctx.claim, ctx.scheme)
        m = ls.m
        failed, pre = _masks_exist(ls, dom)
        if failed is not None:
            return failed
        # both sides must exist at every point of the set (as in level-relation, where
        # X = X is refuted at a pole of X): the difference below may cancel a pole away
        given = {"the stated quotient": stated["quotient"]}
        if stated["symbol"] is not None:
            given = {"the stated symbol": stated["symbol"], **given}
        failed, more = _coefficients_exist(ls, dom, given, ctx.claim, pre)
        if failed is not None and failed.verdict.value == "refuted":
            return failed
        # an undecided finiteness still lets a certified failing point refute the identity
        open_def = failed
        pre = pre + more
        left = (stated["symbol"] if stated["symbol"] is not None
                else sympy.Add(*[c * Z ** i for i, c in ctx.scheme.mask.items()]))
        right = sympy.expand(stated["factor"] * stated["quotient"])
        terms = laurent_terms(sympy.expand(left - right), ctx.claim.where("stated"))
        fails, unknown = _identities(ls, {i: terms[i] for i in sorted(terms)}, dom)
        name = "the stated symbol" if stated["symbol"] is not None else "a^k(z)"
        ev = pre + [f"{name} - ({stated['factor']}) * quotient, coefficient by coefficient as exact "
                    f"functions of h = alpha/{m}^k (each difference must vanish at every (alpha, k) "
                    "of the set)"]
        derived = {"differing_coefficients": len(fails)}
        if fails:
            wrong = []
            for i, d in fails:
                e = terms[i]
                shown = sympy.simplify(e) if len(str(e)) < 120 else "..."
                wrong.append(f"z^{i}: the difference {shown} is not 0 at every point: {_point(d)}")
            derived["counterexample"] = _witness(fails[0][1])
            i, d = fails[0]
            return refuted(derived, ev + wrong, f"the identity fails at {_point(d)} (coefficient of "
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


@register
class LevelFactorKind(_LevelKind):
    name = "level-factor"
    summary = "whether (1 + z + ... + z^(m-1)) divides a^k(z) at every level"

    def read(self, reader, claim, scheme, paper):
        return {"divides": reader.boolean("divides")}

    def check(self, ctx, stated):
        ls = level_scheme(ctx.scheme)
        dom = _domain(ctx.claim, ctx.scheme)
        failed, pre = _masks_exist(ls, dom)
        if failed is not None:
            return failed
        try:
            fd = ls.smoothing_factor(dom)
        except (NotReducible, Undecided, ZeroDivisionError) as err:
            return inconclusive({}, pre + [f"the sub-mask sums could not be compared exactly: {err}"])
        ev = pre + ["sigma(z) = 1 + ... + z^(m-1) divides a^k(z) iff the m sub-mask sums coincide"]
        for r, s in enumerate(fd.sums):
            try:
                rt = ls.rate(s, dom)
            except (NotReducible, Undecided, ZeroDivisionError):
                continue
            ev.append(f"residue {r}: " + _rate_text(rt, f"sum_i a^k_({ls.m}i+{r})", ls.m))
        derived = {"divides": fd.status == "holds" if fd.status != "undecided" else None}
        if fd.status == "holds":
            ev.append("the sub-mask sums are the same function of h (exact): sigma(z) divides a^k(z) "
                      "at every (alpha, k)" if fd.identical else
                      "the sub-mask sums are different functions of h but agree at every h of the "
                      "set (decided exactly over the set): sigma(z) divides a^k(z) at every (alpha, k) "
                      "of the claim")
            if stated["divides"]:
                return verified(derived, ev)
            return refuted(derived, ev, "sigma(z) divides a^k(z) at every level")
        if fd.status == "undecided":
            return inconclusive(derived, ev + [f"residues 0 and {r}: the sub-mask sums could not be "
                                               "compared at every point of the set: "
                                               + "; ".join(d.evidence[-2:]) for r, d in fd.undecided])
        r, d = fd.failure
        derived["counterexample"] = _witness(d)
        ev += [f"residues 0 and {r}: " + e for e in d.evidence[-2:]]
        fact = (f"sigma(z) does not divide a^k(z) at {_point(d)}: the sub-mask sums of residues 0 "
                f"and {r} differ there (certified)")
        ev.append(fact)
        if not stated["divides"]:
            return verified(derived, ev, _method(d))
        return refuted(derived, ev, fact, _method(d))


@register
class LevelSmoothnessKind(_LevelKind):
    name = "level-smoothness"
    summary = "C^n of a non-stationary scheme by asymptotic equivalence with its limit scheme"

    def read(self, reader, claim, scheme, paper):
        at = reader.exact("evidence_at", required=False)
        dom = _domain(claim, scheme)
        if at is not None and (not at.is_number or dom is None or not dom.contains(at)):
            bad(claim, "stated.evidence_at", f"{at} is not a value of the claim's domain {dom}")
        return {"class": reader.integer("class", minimum=0),
                "evidence_at": at,
                "evidence_levels": reader.integer("evidence_levels", required=False, default=6,
                                                  minimum=2, maximum=12)}

    def check(self, ctx, stated):
        ls = level_scheme(ctx.scheme)
        dom = _domain(ctx.claim, ctx.scheme)
        n, m = stated["class"], ls.m
        # Dyn-Levin needs every S_{a^k} to exist: every weight finite at every level
        failed, pre = _masks_exist(ls, dom)
        if failed is not None:
            return failed
        try:
            limit = ls.limit_mask(dom)
        except NoLimit as err:
            ev = pre + [str(err), "there is no stationary limit scheme S_a to be asymptotically "
                        f"equivalent to: {DYN_LEVIN_1995} does not apply"]
            return self._unproved({"limit_class": None}, ev, stated, ls,
                                  f"the proof does not establish C^{n}: the weights have no limit "
                                  "scheme (a_i^k -> oo)")
        except (NotReducible, Undecided, ZeroDivisionError) as err:
            return inconclusive({}, pre + [f"the limit scheme could not be derived exactly: {err}"])
        an = StationaryAnalysis(limit, m, ctx.budget)
        dec = an.regularity.decide(n)                 # the regularity facade of the limit scheme
        v, lead, _ = ls.difference_order(dom, limit)
        derived = {"limit_class": an.regularity.lower_class[0], "difference_order": v}
        ev = pre + [f"limit scheme a = lim a^k = {limit}: C^{n} "
                    + {True: "certified", False: "certified false", None: "undecided"}[dec.holds]
                    + (f" ({dec.lines[-1]})" if dec.lines else "")]
        if _has_zero(ls, dom):
            ev.append(f"{ls.parameter.name} = 0 is in the domain: there h = 0 and a^k = a at every level")
        if v is None:
            # the level masks are the limit mask on the set of h: the stationary scheme S_a
            ev.append(("the set of h is the single point h = 0 (alpha = 0 only): a^k is the value "
                       "of the weights at h = 0, a^k = a" if ls.only_zero(dom) else
                       "a^k - a vanishes identically in h")
                      + ": S_{a^k} = S_a at every level, so the scheme is the stationary scheme S_a")
            derived["factor_every_level"] = None
            if dec.holds is True:
                return verified(derived, ev, _method(dec))
            if dec.holds is False:
                return refuted(derived, ev, f"S_{{a^k}} = S_a at every level and S_a is not C^{n}",
                               _method(dec))
            return inconclusive(derived, ev + [f"raise: {dec.hint}" if dec.hint else
                                               "C^n of the limit scheme was not decided"])
        ev.append(f"||S_{{a^k}} - S_a|| = Theta(h^{v}) = Theta({m}^(-{v} k)) for fixed alpha > 0 "
                  f"(exact leading coefficient {lead})")
        try:
            sup = ls.support(dom)
        except (NotReducible, Undecided, ZeroDivisionError):
            sup = None
        if sup is not None and sup.certified:
            zero = (f"; a_i^k vanishes identically for i in {list(sup.zero)}" if sup.zero else "")
            ev.append(f"the masks a^k and a are supported in [{sup.lower}, {sup.upper}] (the outermost "
                      f"weights that are not identically zero{zero}): one common finite support")
        else:
            ev.append(f"the masks a^k and a are supported within the index range [{min(ls.mask_h)}, "
                      f"{max(ls.mask_h)}] of the rules (one common finite support, by construction)")
        failed_hyps, open_hyps = [], []
        # (i) sigma^n | a^k(z) identically in h
        if n >= 1:
            try:
                dm = ls.difference_masks(dom, n)
            except (NotReducible, Undecided, ZeroDivisionError) as err:
                dm = None
                open_hyps.append(f"(i) sigma(z)^{n} | a^k(z) at every level could not be decided: {err}")
            derived["factor_every_level"] = None if dm is None else dm.divides
            if dm is not None and dm.divides:
                ev.append(f"(i) sigma(z)^{n} | a^k(z) identically in h (exact division over Q(t), "
                          f"remainders 0): a_{n}^k = {m}^{n} a^k / sigma^{n} exists at every level, "
                          f"with limit a_{n} = {dm.limit} and ||S_{{a_{n}^k}} - S_{{a_{n}}}|| = "
                          + ("0" if dm.order is None else f"Theta(h^{dm.order})"))
            elif dm is not None:
                j = dm.failed_at
                failed_hyps.append(f"(i) sigma(z)^{n} does not divide a^k(z) identically in h: "
                                   + (f"sigma^{j - 1} does, " if j > 1 else "")
                                   + f"sigma^{j} does not (exact division over Q(t) leaves a nonzero "
                                   f"remainder), so the divided-difference masks a_{n}^k do not exist "
                                   "at every level")
        else:
            derived["factor_every_level"] = True
            dm = None
        # (ii) sum_k m^(nk) ||S_{a^k} - S_a|| < oo
        if v > n:
            ev.append(f"(ii) sum_k {m}^({n} k) ||S_{{a^k}} - S_a|| < oo: the terms are "
                      f"Theta({m}^(-{v - n} k)) (order {v} > {n})")
            if dm is not None and dm.divides and dm.order is not None and dm.order < 1:
                failed_hyps.append("(ii) the divided-difference schemes are not asymptotically equivalent")
        else:
            failed_hyps.append(f"(ii) sum_k {m}^({n} k) ||S_{{a^k}} - S_a|| diverges (order {v} <= {n})")
        # (iii) the limit scheme is C^n through its own difference schemes: the argument uses
        # that S_a and its divided-difference schemes S_{a_1}, ..., S_{a_n} converge, i.e. that
        # (1/m) S_{n+1} of a itself is contractive; phi_a in C^n (e.g. through a stable
        # generator) does not give that
        sm = an.smoothness
        own = sm.certified_class
        derived["limit_own_class"] = own
        if dec.holds is True and own >= n:
            ev.append(f"(iii) the limit scheme S_a is C^{n} by contractivity of its own (1/{m}) "
                      f"S_{n + 1} (certified C^{own} that way), so S_a and its divided-difference "
                      f"schemes up to S_{{a_{n}}} converge, as the argument needs")
        elif dec.holds is False:
            failed_hyps.append(f"(iii) the limit scheme S_a is certified not C^{n}")
        elif dec.holds is True:
            t = sm.next_test
            status = None if t is None else t.status
            own_text = (f"S_a is C^{own} by its own contractivity only" if own >= 0 else
                        "the convergence of S_a is not certified by its own (1/m) S_1")
            if status in ("not-contractive", "no-difference-scheme"):
                why = ("is certified not contractive (a product of transition matrices with "
                       "spectral radius >= 1)" if status == "not-contractive" else
                       f"does not exist (a(z) has only {an.factors} smoothing factor(s))")
                failed_hyps.append(
                    f"(iii) the limit's divided-difference scheme S_{{a_{n}}} does not converge: "
                    f"(1/{m}) S_{own + 2} of a {why}, so {own_text}; phi_a is C^{n} (by the "
                    f"limit's regularity facade, see above), but the divided-difference argument "
                    f"needs S_{{a_{n}}} itself to converge, i.e. (1/{m}) S_{n + 1} of a contractive")
            else:
                open_hyps.append(
                    f"(iii) phi_a is C^{n}, but whether the limit's own (1/{m}) S_{n + 1} is "
                    f"contractive (so that S_{{a_{n}}} converges, as the argument needs) was not "
                    f"decided: {own_text} (raise: "
                    + ("--max-class" if sm.capped else "--max-steps or --max-word-length") + ")")
        else:
            open_hyps.append(f"(iii) C^{n} of the limit scheme S_a was not decided"
                             + (f" (raise: {dec.hint})" if dec.hint else ""))
        if not failed_hyps and not open_hyps:
            ev.append(DYN_LEVIN_1995 + (f"; {DIVIDED_DIFFERENCES}" if n >= 1 else "")
                      + f": every hypothesis is certified, so the scheme is C^{n}")
            return verified(derived, ev, _method(dec))
        ev.append(DYN_LEVIN_1995 + (f"; {DIVIDED_DIFFERENCES}" if n >= 1 else ""))
        if failed_hyps:
            ev += ["hypothesis not satisfied: " + h for h in failed_hyps] + open_hyps
            return self._unproved(derived, ev, stated, ls, f"the proof does not establish C^{n}: "
                                  + "; ".join(failed_hyps))
        result = self._unproved(derived, ev + open_hyps, stated, ls, None)
        return inconclusive(result.derived, result.evidence)

    def _unproved(self, derived, ev, stated, ls, correction):
        at = stated["evidence_at"]
        if at is not None:
            try:
                estimates = regularity_estimate(ls, at, stated["evidence_levels"])
            except (NotEvaluable, ZeroDivisionError) as err:
                ev.append(f"numerical evidence at alpha = {at} not available: {err}")
            else:
                ev.append(f"numerical evidence (mpmath, alpha = {at}, delta data): Hoelder estimates "
                          f"log_{ls.m}(max|D^5 p^k| / max|D^5 p^(k+1)|) by level: "
                          + ", ".join(f"{e:.3f}" for e in estimates))
                derived["numerical_holder_estimates"] = [f"{e:.4f}" for e in estimates]
        return gap(derived, ev, correction)


def regularity_estimate(ls: LevelScheme, alpha, levels: int, order: int = 5):
    """Numerical Hoelder estimates from the decay of order-th differences (evidence only)."""
    with mpmath.workdps(40):
        return _regularity_estimate(ls, alpha, levels, order)


def _mpf(x: flint.arb) -> mpmath.mpf:
    """The midpoint of a ball as an mpmath number, exactly (no decimal string)."""
    man, exp = x.mid().man_exp()
    return mpmath.mpf((int(man), int(exp)))


def _regularity_estimate(ls, alpha, levels, order):
    m = ls.m
    p = {0: mpmath.mpf(1)}
    maxima = []
    for k in range(levels):
        mask = {}
        with working_precision(160):
            h = arb_value(alpha, {}) / m ** k
            for i, c in ls.mask_h.items():
                mask[i] = _mpf(arb_value(c, {H: h}))
        q = {}
        for j, pj in p.items():
            for i, w in mask.items():
                q[m * j + i] = q.get(m * j + i, 0) + w * pj
        p = q
        lo, hi = min(p), max(p)
        seq = [p.get(i, 0) for i in range(lo - order, hi + order + 1)]
        for _ in range(order):
            seq = [b - a_ for a_, b in zip(seq, seq[1:])]
        maxima.append(max(abs(x) for x in seq))
    return [float(mpmath.log(maxima[i] / maxima[i + 1], m)) for i in range(len(maxima) - 1)]


@register
class LevelSupportKind(_LevelKind):
    name = "nonstationary-support"
    summary = "support of the basic limit function (or, object = \"mask\", of the masks a^k) of a non-stationary scheme"

    def read(self, reader, claim, scheme, paper):
        return {"lower": reader.exact("lower", rational=True),
                "upper": reader.exact("upper", rational=True),
                "object": reader.string("object", required=False, default="limit-function",
                                        choices={"limit-function", "mask"})}

    def check(self, ctx, stated):
        ls = level_scheme(ctx.scheme)
        dom = _domain(ctx.claim, ctx.scheme)
        m = ls.m
        of_mask = stated["object"] == "mask"
        failed, pre = _masks_exist(ls, dom)
        if failed is not None:
            return failed
        mask = ctx.scheme.mask
        # the end indices: the outermost weights that are not identically zero on the set
        sup = ls.support(dom)
        skipped = list(sup.zero)
        if sup.lower is None:
            return inconclusive({}, pre + ["every weight vanishes identically: the scheme has no "
                                           "basic limit function"])
        lo_i, hi_i = sup.lower, sup.upper
        lo, hi = sympy.Rational(lo_i, m - 1), sympy.Rational(hi_i, m - 1)
        derived = {"mask_support": [lo_i, hi_i], "lower": str(lo), "upper": str(hi)}
        ev = pre + ([f"a_i^k vanishes identically for i in {sorted(skipped)}"] if skipped else [])
        ev.append(f"the support of the level-k masks lies in [{lo_i}, {hi_i}]; the basic limit function "
                  f"is supported in [sum_k l_k/{m}^(k+1), sum_k r_k/{m}^(k+1)], l_k and r_k the lowest "
                  f"and highest index with a nonzero weight at level k, which is "
                  f"[{lo_i}/(m-1), {hi_i}/(m-1)] = [{lo}, {hi}] when the end weights a_{lo_i}^k and "
                  f"a_{hi_i}^k are nonzero at every level (interior weights do not matter)")
        ends_ok, problems = True, []
        for i in (lo_i, hi_i):
            d = ls.decide(mask[i], "!=", sympy.Integer(0), dom)
            if d.status == "holds":
                ev.append(f"end weight a_{i}^k != 0 for every (alpha, k) of the set (certified)")
            else:
                ends_ok = False
                problems.append((i, d))
        stated_pair = (stated["lower"], stated["upper"])
        target = (lo_i, hi_i) if of_mask else (lo, hi)
        if not ends_ok:
            zero = [(i, d) for i, d in problems if d.status == "fails"]
            if zero and stated_pair == target:
                i, d = zero[0]
                derived["counterexample"] = _witness(d)
                return refuted(derived, ev + [f"end weight a_{i}^k = 0 at {_point(d)}"],
                               f"at {_point(d)} the end weight a_{i}^k vanishes: there the level-{d.witness[1]} "
                               f"mask is shorter and the support is strictly inside [{lo}, {hi}]",
                               _method(d))
            return inconclusive(derived, ev + [f"end weight a_{i}^k could not be certified nonzero at "
                                               f"every level: " + "; ".join(d.evidence[-1:])
                                               for i, d in problems])
        if of_mask:
            ev.append(f"every level-k mask a^k is supported on [{lo_i}, {hi_i}] (its end weights are "
                      "nonzero at every level)")
            if stated_pair == (lo_i, hi_i):
                return verified(derived, ev)
            extra = (" (the stated interval is the support of the basic limit function)"
                     if stated_pair == (lo, hi) else "")
            return refuted(derived, ev + [f"stated [{stated['lower']}, {stated['upper']}]{extra}"],
                           f"the masks are supported on [{lo_i}, {hi_i}]")
        ev.append(f"the basic limit function is supported on [{lo}, {hi}] (points i/m^k at level k: "
                  "the standard parametrisation)")
        if stated_pair == (lo, hi):
            return verified(derived, ev)
        extra = (" (the stated interval is the support of the mask)"
                 if stated_pair == (lo_i, hi_i) else "")
        return refuted(derived, ev + [f"stated [{stated['lower']}, {stated['upper']}]{extra}"],
                       f"the support is [{lo}, {hi}]")


@register
class LevelSymmetryKind(_LevelKind):
    name = "level-symmetry"
    summary = "symmetry of the basic limit function: a_i^k = a_{c-i}^k at every level"

    def read(self, reader, claim, scheme, paper):
        return {"center": reader.exact("center", rational=True)}

    def check(self, ctx, stated):
        ls = level_scheme(ctx.scheme)
        dom = _domain(ctx.claim, ctx.scheme)
        m = ls.m
        failed, pre = _masks_exist(ls, dom)
        if failed is not None:
            return failed
        # the centre from the support: the outermost weights that are not identically zero on
        # the set (a weight such as sin(2h) - 2 sin(h) cos(h) printed at an end is no end)
        sup = ls.support(dom)
        if sup.lower is None:
            return inconclusive({}, pre + ["every weight vanishes identically: the scheme has no "
                                           "basic limit function"])
        if sup.undecided:
            return inconclusive({}, pre + [f"whether a_{i}^k vanishes identically could not be decided, "
                                           "so the end of the support (and the centre) is not known: "
                                           + "; ".join(d.evidence[:2]) for i, d in sup.undecided])
        c = sup.lower + sup.upper
        mask = ctx.scheme.mask
        if sup.zero:
            pre = pre + [f"a_i^k vanishes identically on the set for i in {list(sup.zero)}: the "
                         f"support of the masks is [{sup.lower}, {sup.upper}], whose centre is "
                         f"{sympy.Rational(c, 2)}"]
        fails, unknown = _identities(
            ls, {i: mask[i] - mask.get(c - i, sympy.Integer(0)) for i in sorted(mask)}, dom)
        if fails:
            i, d = fails[0]
            return refuted({"symmetric_mask": False, "counterexample": _witness(d)},
                           pre + [f"a_{j}^k != a_{c - j}^k at {_point(e)}" for j, e in fails],
                           "the mask is not symmetric", _method(d))
        if unknown:
            return inconclusive({}, pre + [f"a_{i}^k = a_{c - i}^k could not be decided: "
                                           + "; ".join(d.evidence[:2]) for i, d in unknown])
        center = sympy.Rational(c, 2 * (m - 1))
        derived = {"mask_center": str(sympy.Rational(c, 2)), "center": str(center)}
        ev = pre + [f"a_i^k = a_({c}-i)^k identically for every i and every level (exact)",
                    f"so phi(x) = sum_i a_i phi({m} x - i) is symmetric about c/(2(m-1)) = {center} in "
                    f"the parametrisation F(i/{m}^n) = p_i^n that the proof uses (points i/m^n: the standard one)"]
        if center == stated["center"]:
            return verified(derived, ev)
        return refuted(derived, ev, f"the basic limit function is symmetric about x = {center}")


def _largest_is(cp: flint.fmpq_poly, q: flint.fmpq) -> bool:
    """Every eigenvalue other than +-q has a modulus certified below q (so rho = q exactly)."""
    rest = flint.fmpz_poly(cp.numer().coeffs())
    for root in (q, -q):
        factor = flint.fmpz_poly([-int(root.p), int(root.q)])
        while rest.degree() > 0 and rest % factor == 0:
            rest = rest // factor
    if rest.degree() <= 0:
        return True
    with working_precision(256):
        return all(abs(r) < flint.arb(q) for r, _ in rest.complex_roots())


@register
class MatrixKind(Kind):
    name = "matrix"
    summary = "stated matrices: their construction from coefficients, spectral radius and infinity norm"
    needs_scheme = False
    needs_instance = False

    def parse(self, reader, claim, scheme, paper):
        raw = reader.raw("matrices")
        if not isinstance(raw, list) or not raw:
            bad(claim, "stated.matrices", "expected a list of matrices (lists of rows)")
        mats = []
        for n, rows in enumerate(raw):
            if not isinstance(rows, list) or not rows or not all(isinstance(r, list) for r in rows) \
                    or len({len(r) for r in rows}) != 1 or len(rows) != len(rows[0]) or len(rows) > 12:
                bad(claim, f"stated.matrices[{n}]", "expected a square matrix of at most 12 rows")
            sub = type(reader)({"r": [x for r in rows for x in r]}, claim.where(f"stated.matrices[{n}]"))
            flat = sub.exact_list("r", rational=True)
            size = len(rows)
            mats.append(sympy.Matrix(size, size, flat))
        return {"matrices": mats,
                "spectral_radius": reader.exact("spectral_radius", required=False, rational=True),
                "norm": reader.exact("norm", required=False, rational=True)}

    def check(self, ctx, stated):
        radii, norms, ev = [], [], []
        with working_precision(256):
            for n, M in enumerate(stated["matrices"]):
                A = flint.fmpq_mat(M.rows, M.cols, [flint.fmpq(int(x.p), int(x.q)) for x in M])
                cp = A.charpoly()
                roots = flint.fmpz_poly(cp.numer().coeffs()).complex_roots()
                rho = _max_enclosure([abs(r) for r, _ in roots])      # certified, no float ties
                rational = cp.roots()
                norm = max(sum(abs(x) for x in M.row(i)) for i in range(M.rows))
                radii.append((rho, cp))
                norms.append(norm)
                ev.append(f"A_{n}: characteristic polynomial {cp}; rational eigenvalues "
                          f"{', '.join(str(r) for r, _ in rational) or 'none'}; spectral radius in "
                          f"{rho.str(12)}; ||A_{n}||_inf = {norm} (exact)")
        derived = {"spectral_radii": [r.str(12) for r, _ in radii], "norm": str(max(norms))}
        wrong, undecided = [], []
        target = stated["spectral_radius"]
        if target is not None:
            q = flint.fmpq(int(target.p), int(target.q))
            for n, (rho, cp) in enumerate(radii):
                if not rho.overlaps(flint.arb(q)):
                    wrong.append(f"the spectral radius of A_{n} is {rho.str(30)}, not {target}")
                elif cp(q) != 0 and cp(-q) != 0:
                    undecided.append(f"A_{n}: +-{target} is not an eigenvalue, but the enclosure touches it")
                elif not _largest_is(cp, q):
                    undecided.append(f"A_{n}: +-{target} is an eigenvalue, but another eigenvalue is not "
                                     f"certified to have a smaller modulus")
        if stated["norm"] is not None and max(norms) != stated["norm"]:
            wrong.append(f"max ||A_i||_inf = {max(norms)}, not {stated['norm']}")
        if wrong:
            return refuted(derived, ev + wrong, "; ".join(wrong), Method.CERTIFIED)
        if undecided:
            return inconclusive(derived, ev + undecided)
        return verified(derived, ev + ["each stated spectral radius is an exact eigenvalue (up to "
                                       "sign) and the certified maximum modulus"], Method.CERTIFIED)
