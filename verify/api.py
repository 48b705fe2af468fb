"""The public API: load and audit scheme files, analyse a mask or a family, from Python.

Everything a notebook needs is here and re-exported by :mod:`verify`; the rest of the package
is internal and may move.  The functions ask the same analysis facades as ``check`` and
``analyze``, so an answer here is the answer the reports give.

>>> import verify
>>> an = verify.analyze("(1 + z)^4/(8*z^2)", arity=2)      # the cubic B-spline
>>> an.regularity.certified_class, an.regularity.exact_class
(2, 2)
>>> verify.analyze([-1, 0, 9, 16, 9, 0, -1], arity=2, lowest=-3, scale="1/16").factors   # (1 + z)^4 (4 - z - 1/z)/16
4
>>> fam = verify.analyze_family("[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]", arity=2, lowest=-3,
...                             parameter="w", interval="(0, 1/8)")
>>> fam.smoothness_range(1)
RangeCertificate(C^1, w in (0, 1/8): certified (0, 1/8))
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable, Iterable

from .analysis.family import FamilyAnalysis
from .analysis.stationary import Budget, StationaryAnalysis
from .claims.engine import PaperAudit
from .claims.engine import audit as _audit
from .claims.verdict import Method, Result, Verdict
from .core.errors import InputError, Where
from .core.laurent import QQ, Laurent, to_fmpq
from .core.loader import load_paper
from .core.scheme import Paper

WHERE = Where("verify.api")

__all__ = ["load_paper", "audit", "analyze", "analyze_family", "Budget", "Verdict", "Method", "Result", "Paper",
           "PaperAudit", "StationaryAnalysis", "FamilyAnalysis", "Laurent", "InputError"]


def audit(paper: Paper | str | Path, budget: Budget | None = None,
          progress: Callable | None = None, max_seconds: float | None = None) -> PaperAudit:
    """Check every claim of a paper (a loaded :class:`Paper` or the path of its scheme file).

    ``max_seconds`` limits one claim's wall-clock time (None: no limit, the default here; the
    CLI's default is 120 s).  Bad input raises :class:`InputError` naming file, claim, field.
    """
    if not isinstance(paper, (Paper, str, Path)):
        raise InputError(WHERE.at("paper"),
                         f"expected a Paper or the path of a scheme file, got {type(paper).__name__}")
    if max_seconds is not None and (isinstance(max_seconds, bool) or not isinstance(max_seconds, (int, float))
                                    or not max_seconds > 0):
        raise InputError(WHERE.at("max_seconds"), f"expected a positive number of seconds or None, got {max_seconds!r}")
    if not isinstance(paper, Paper):
        paper = load_paper(paper)
    return _audit(paper, _checked_budget(budget), progress=progress, max_seconds=max_seconds)


def analyze(mask: Laurent | str | Iterable, arity: int, *, lowest: int | None = None,
            scale=1, budget: Budget | None = None) -> StationaryAnalysis:
    """The analysis facade of one mask: a :class:`Laurent` over Q, a polynomial in z or a list
    as text (read by the scheme files' own safe parser, never evaluated as code), or a list of
    exact coefficients starting at index ``lowest`` (default: centred), all times ``scale``."""
    _check_arity(arity)
    if isinstance(mask, Laurent):
        a = _over_q(mask)
    elif isinstance(mask, str):
        a = _from_text(arity, mask, lowest).laurent()
    elif isinstance(mask, (list, tuple)):
        coeffs = [_exact(c, "mask") for c in mask]
        a = Laurent.from_coeffs(coeffs, -(len(coeffs) // 2) if lowest is None else lowest)
    else:
        raise InputError(WHERE.at("mask"), "expected a Laurent, a text (a list or a polynomial in z) or a "
                                           f"list of exact coefficients, got {type(mask).__name__}")
    if scale != 1:
        a = a * _exact(scale, "scale")
    if a.is_zero():
        raise InputError(WHERE.at("mask"), "the mask is empty or all zero")
    return StationaryAnalysis(a, arity, _checked_budget(budget))


def analyze_family(mask: str, arity: int, parameter: str, interval: str | None = None, *,
                   lowest: int | None = None, budget: Budget | None = None) -> FamilyAnalysis:
    """The facade of a one-parameter family: ``mask`` is a list or a polynomial in z (text)
    whose coefficients are polynomials in ``parameter`` over Q, ``interval`` the range its
    claims are about (e.g. "(0, 1/8]"; None: questions about single members only)."""
    from .core.reader import parse_domain
    _check_arity(arity)
    if not isinstance(parameter, str):
        raise InputError(WHERE.at("parameter"), f"expected one parameter name, got {parameter!r}")
    if not isinstance(mask, str):
        raise InputError(WHERE.at("mask"), "expected the family's mask as text: a list or a polynomial in z")
    scheme = _from_text(arity, mask, lowest, parameter)
    domain = None if interval is None else parse_domain(interval, WHERE.at("interval"))
    return FamilyAnalysis(scheme, arity, parameter, domain, _checked_budget(budget))


def _check_arity(arity) -> None:
    if isinstance(arity, bool) or not isinstance(arity, int) or arity < 2:
        raise InputError(WHERE.at("arity"), f"the arity must be an integer >= 2, got {arity!r}")


def _checked_budget(budget) -> Budget:
    """The budget, with the command line's bounds (a search of no steps decides nothing)."""
    if budget is None:
        return Budget()
    if not isinstance(budget, Budget):
        raise InputError(WHERE.at("budget"), f"expected a verify.Budget, got {type(budget).__name__}")
    for name in ("max_steps", "max_word_length", "max_classes", "max_products"):
        if not isinstance(getattr(budget, name), int) or getattr(budget, name) < 1:
            raise InputError(WHERE.at(f"budget.{name}"), f"must be an integer >= 1, got {getattr(budget, name)!r}")
    if not isinstance(budget.max_class, int) or budget.max_class < 0:
        raise InputError(WHERE.at("budget.max_class"), f"must be an integer >= 0, got {budget.max_class!r}")
    return budget


def _over_q(mask: Laurent) -> Laurent:
    """A mask over Q; a Q[t] polynomial only when no coefficient depends on t."""
    if mask.ring is QQ:
        return mask
    if all(c.degree() <= 0 for c in mask.terms().values()):
        return mask.at(0)
    raise InputError(WHERE.at("mask"), "the mask depends on a parameter: use analyze_family, or fix "
                                       "the parameter first with mask.at(value)")


_FIELDS = {"--mask": "mask", "--lowest": "lowest", "--parameter": "parameter", "--arity": "arity"}


def _from_text(arity: int, mask: str, lowest, parameter: str | None = None):
    """scheme_from_text, its errors naming this API's arguments instead of the CLI's options."""
    from .core.loader import scheme_from_text
    try:
        return scheme_from_text(arity, mask, lowest, parameter=parameter)
    except InputError as err:
        field = err.where.field if isinstance(err.where, Where) else None
        raise InputError(WHERE.at(_FIELDS.get(field or "", field or "mask")), err.message) from None


def _exact(value, name: str):
    """An exact rational from an int, Fraction, fmpq, sympy Rational or a text like "9/16"."""
    from .core.expr import ExprError, parse_expr_safe
    try:
        return to_fmpq(parse_expr_safe(value, {}) if isinstance(value, str) else value)
    except (ExprError, TypeError) as err:
        raise InputError(WHERE.at(name), f"{value!r} is not an exact rational ({err})") from None
