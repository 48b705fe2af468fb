"""Shared base and helpers of the level-* claim kinds (non-stationary schemes, arity m).

Statements quantified over alpha in a domain (or one value, 'at') and all levels k >= kmin
are decided by :class:`verify.analysis.nonstationary.LevelAnalysis` over the exact set of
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
the theorem behind it, to make sense (:func:`masks_exist`, :func:`coefficients_exist`).

Parsing happens here, in ``parse``: :func:`level_expr` reads an expression of the scheme's
names, :func:`laurent_coefficients` splits a Laurent polynomial in z into its coefficients.
``check`` receives the typed record and only asks the facade.
"""
from __future__ import annotations

from typing import Any, Mapping

import sympy

from ..analysis.exacttext import domain_text, exact_text
from ..analysis.nonstationary import LevelAnalysis
from ..core.errors import InputError, Where
from ..core.expr import ExprError, parse_expr_safe
from ..core.scheme import Claim, Domain, Scheme
from ..core.symbolic import Z, laurent_terms
from .base import Kind, bad, inconclusive, refuted
from .verdict import Method, Result

__all__ = ["LevelKind", "level_analysis", "level_domain", "level_expr", "laurent_expr",
           "laurent_coefficients", "method_of", "witness", "point", "masks_exist",
           "coefficients_exist", "identities", "rate_text", "MAX_KMIN"]

MAX_KMIN = 100              # h = alpha/m^k below 2^-100 adds nothing a smaller kmin does not show


def level_analysis(scheme: Scheme) -> LevelAnalysis:
    """The scheme's LevelAnalysis, built once (memoised on the frozen scheme)."""
    if "level-analysis" not in scheme._cache:
        scheme._cache["level-analysis"] = LevelAnalysis(scheme)
    return scheme._cache["level-analysis"]


def _check_scheme(claim: Claim, scheme: Scheme | None) -> None:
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


def _symbols(scheme: Scheme, with_z: bool = False) -> dict[str, Any]:
    syms: dict[str, Any] = {p.name: p.symbol for p in scheme.parameters.values()}
    syms[scheme.level.name] = scheme.level
    syms.update(scheme.weights)
    if with_z:
        syms["z"] = Z
    return syms


def level_expr(reader, key: str, claim: Claim, scheme: Scheme, required: bool = True,
               with_z: bool = False) -> sympy.Expr | None:
    """The stated field `key` as an expression in the scheme's parameter, level and weights
    (and z), through the whitelist parser; a bad expression names the field."""
    text = reader.string(key, required=required)
    if text is None:
        return None
    try:
        return parse_expr_safe(text, _symbols(scheme, with_z), scheme.functions)
    except ExprError as err:
        bad(claim, f"stated.{key}", str(err))
    return None                               # not reached: bad() raises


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


def laurent_expr(claim: Claim, key: str, e):
    """e unchanged, after checking that it is written as a Laurent polynomial in z."""
    if e is not None and not _is_laurent_in_z(e):
        bad(claim, f"stated.{key}", f"{e} is not a Laurent polynomial in z: write a finite sum of "
            "terms c*z^n (n an integer, c free of z)")
    return e


def laurent_coefficients(e, claim: Claim, field: str = "stated") -> dict[int, sympy.Expr]:
    """index -> coefficient of the (expanded) Laurent polynomial e in z."""
    return dict(laurent_terms(sympy.expand(e), claim.where(field)))


def level_domain(claim: Claim, scheme: Scheme) -> Domain:
    """The claim's domain of the one parameter: its 'domain', its 'at' value, or the scheme's."""
    name = next(iter(scheme.parameters))
    if name in claim.domain:
        return claim.domain[name]
    if name in claim.at:
        v = claim.at[name]
        return Domain(v, v, True, True)
    return scheme.parameters[name].domain


def method_of(d) -> Method:
    return Method.EXACT if d.method == "exact" else (
        Method.CERTIFIED if d.method == "certified-interval" else Method.NONE)


def witness(d) -> dict | None:
    """{alpha, k} of a counterexample, alpha exact; alpha_approx beside a closed form."""
    if d.witness is None:
        return None
    out = {"alpha": d.witness[0], "k": d.witness[1]}
    if d.approx is not None:
        out["alpha_approx"] = d.approx
    return out


def point(d) -> str:
    return d.counterexample.removeprefix("counterexample: ")


def rate_text(r, name: str, m: int) -> str:
    return r.describe(name) + f" (h = alpha/{m}^k)"


def masks_exist(la: LevelAnalysis, dom: Domain) -> tuple[Result | None, list[str]]:
    """(None, evidence) when every weight is certified finite on the set of h; else
    (a refuted or inconclusive Result, evidence)."""
    d = la.masks_defined(dom)
    name = la.parameter.name
    if d.status == "holds":
        return None, [f"hypothesis: every level-k mask a^k exists: every weight a_i^k is finite for "
                      f"every {name} in {domain_text(dom)} and every k >= 0 (certified over the exact set of "
                      f"h = {name}/{la.m}^k)"]
    if d.status == "fails":
        derived = {"mask_undefined_at": witness(d)}
        return refuted(derived, ["the masks a^k do not exist at every level: a weight has a pole "
                                 "at an (alpha, k) of the claimed range"] + d.evidence,
                       f"the scheme is not defined at {point(d)}; "
                       "the claim can hold at most where every weight is finite"), []
    return inconclusive({}, ["could not certify that every weight a_i^k is finite at every level "
                             "(the masks must exist for the claim to make sense)"] + d.evidence), []


def coefficients_exist(la: LevelAnalysis, dom: Domain, symbols: Mapping[str, Mapping[int, sympy.Expr]],
                       pre=()) -> tuple[Result | None, list[str]]:
    """(None, evidence) when every coefficient of every stated Laurent polynomial (label ->
    its coefficients, index -> expression) is certified finite on the set of h; else
    (refuted / inconclusive Result, evidence).  The same rule as level-relation: a stated
    object that is undefined at a point of the set (a pole) makes the statement false there."""
    exprs = {}
    for label, terms in symbols.items():
        for i, c in sorted(terms.items()):
            if c.free_symbols:
                exprs[f"{label}, coefficient of z^{i}"] = c
    if not exprs:
        return None, []
    d = la.defined(exprs, dom)
    name = la.parameter.name
    what = " and ".join(symbols)
    if d.status == "holds":
        return None, [f"every coefficient of {what} is finite for every {name} in "
                      f"{domain_text(dom)} and every k >= 0 (certified over the exact set of h)"]
    if d.status == "fails":
        return refuted({"undefined_at": witness(d)},
                       list(pre) + [f"a coefficient of {what} is undefined (a pole) at a point of "
                                    "the claimed range: the stated object does not exist there"]
                       + d.evidence, f"a coefficient of {what} is undefined at {point(d)}",
                       method_of(d)), []
    return inconclusive({}, list(pre) + [f"could not certify that every coefficient of {what} is "
                                         "finite at every level"] + d.evidence), []


def identities(la: LevelAnalysis, exprs: Mapping, dom: Domain):
    """Decide label -> expr = 0 on the set: (failures, undecided) as lists of (label, Decision)."""
    fails, unknown = [], []
    for label, e in exprs.items():
        d = la.identity(e, dom)
        if d.status == "fails":
            fails.append((label, d))
        elif d.status != "holds":
            unknown.append((label, d))
    return fails, unknown


class LevelKind(Kind):
    """Base of the level-* kinds: one parameter, free over its domain, level-dependent masks.
    parse() checks the scheme and calls read(), which returns the kind's typed record."""
    needs_instance = False
    free_parameters_allowed = True
    nonstationary = True

    def parse(self, reader, claim, scheme, paper):
        _check_scheme(claim, scheme)
        return self.read(reader, claim, scheme, paper)

    def read(self, reader, claim, scheme, paper):
        raise NotImplementedError

    @staticmethod
    def scope(claim: Claim, scheme: Scheme) -> str:
        """'for all alpha in D and k >= ' (or 'for alpha = a and k >= ')."""
        dom = level_domain(claim, scheme)
        k = scheme.level.name
        name = next(iter(scheme.parameters))
        if dom is not None and dom.lower == dom.upper:
            return f"for {name} = {exact_text(dom.lower)} and {k} >= "
        return f"for all {name} in {domain_text(dom) if dom is not None else dom} and {k} >= "
