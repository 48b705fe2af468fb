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
from .core.laurent import Laurent, to_fmpq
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
    if not isinstance(paper, Paper):
        paper = load_paper(paper)
    return _audit(paper, budget, progress=progress, max_seconds=max_seconds)


def analyze(mask: Laurent | str | Iterable, arity: int, *, lowest: int | None = None,
            scale=1, budget: Budget | None = None) -> StationaryAnalysis:
    """The analysis facade of one mask: a :class:`Laurent`, a polynomial in z as text (read by
    the scheme files' own safe parser, never evaluated as code), or a list of exact
    coefficients starting at index ``lowest`` (default: centred), all times ``scale``."""
    from .core.loader import scheme_from_text
    if arity < 2:
        raise InputError(WHERE.at("arity"), f"arity must be >= 2, got {arity}")
    if isinstance(mask, Laurent):
        a = mask
    elif isinstance(mask, str):
        a = scheme_from_text(arity, mask, lowest).laurent()
    else:
        coeffs = [_exact(c, "mask") for c in mask]
        a = Laurent.from_coeffs(coeffs, -(len(coeffs) // 2) if lowest is None else lowest)
    if scale != 1:
        a = a * _exact(scale, "scale")
    if a.is_zero():
        raise InputError(WHERE.at("mask"), "the mask is empty or all zero")
    return StationaryAnalysis(a, arity, budget or Budget())


def analyze_family(mask: str, arity: int, parameter: str, interval: str | None = None, *,
                   lowest: int | None = None, budget: Budget | None = None) -> FamilyAnalysis:
    """The facade of a one-parameter family: ``mask`` is a list or a polynomial in z whose
    coefficients are polynomials in ``parameter`` over Q, ``interval`` the range its claims
    are about (e.g. "(0, 1/8]"; None: questions about single members only)."""
    from .core.loader import scheme_from_text
    from .core.reader import parse_domain
    scheme = scheme_from_text(arity, mask, lowest, parameter=parameter)
    domain = None if interval is None else parse_domain(interval, WHERE.at("interval"))
    return FamilyAnalysis(scheme, arity, parameter, domain, budget or Budget())


def _exact(value, name: str):
    """An exact rational from an int, Fraction, fmpq, sympy Rational or a text like "9/16"."""
    from .core.expr import ExprError, parse_expr_safe
    try:
        return to_fmpq(parse_expr_safe(value, {}) if isinstance(value, str) else value)
    except (ExprError, TypeError) as err:
        raise InputError(WHERE.at(name), f"{value!r} is not an exact rational ({err})") from None
