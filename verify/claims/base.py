"""Claim kinds: each parses its 'stated' table and derives a verdict from the mask.

A kind never stores an expected answer: ``check`` derives the value from the scheme
(through the analysis facades, :class:`~verify.analysis.stationary.StationaryAnalysis` and
:class:`~verify.analysis.family.FamilyAnalysis`) and compares it with what the paper states.
The contract every kind follows is on :class:`Kind` and in docs/kinds.md.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, ClassVar

import flint
import sympy

from ..analysis.family import FamilyAnalysis
from ..analysis.stationary import Budget, StationaryAnalysis
from ..core.errors import InputError
from ..core.expr import PrintedDecimal
from ..core.reader import ValueReader
from ..core.scheme import Claim, Paper, Scheme
from .verdict import Method, Result, Verdict

KINDS: dict[str, "Kind"] = {}


def register(cls):
    KINDS[cls.name] = cls()
    return cls


@dataclass(frozen=True)
class Stated:
    """Base of the typed records that ``Kind.parse`` returns (one frozen dataclass per kind);
    fields are read as attributes."""


class Kind:
    """One kind of claim: ``parse`` reads the stated fields once, ``check`` derives the verdict.

    The contract (docs/kinds.md has a worked template):

    * ``parse(reader, claim, scheme, paper)`` is the only place that reads the claim's stated
      fields (through ``reader``, a :class:`~verify.core.reader.ValueReader`, which rejects
      unknown and malformed fields with the file, claim and field in the message: exit 2).  It
      returns a frozen, typed :class:`Stated` record, validated completely: a bad input is an
      :class:`~verify.core.errors.InputError` here (use :func:`bad`), never in ``check``.
    * ``check(ctx, stated)`` never parses and never reads raw fields: it asks a facade
      (``ctx.analysis()``, ``ctx.analysis(key, at)``, ``ctx.family(name)``) and maps the
      structured result to a :class:`~verify.claims.verdict.Result`.  It does no mathematics
      of its own beyond comparing the stated with the derived value.
    * Verdicts: ``verified`` only with every hypothesis of the theorem applied certified
      (exact or certified-interval method); ``gap`` names the missing theorem or hypothesis;
      ``inconclusive`` says what was tried and which budget to raise.  Phrases shared between
      kinds live in :mod:`verify.claims.evidence`; a kind never imports another kind.
    * Register the class with :func:`register`; ``name`` is the ``kind`` string of the scheme
      file, ``summary`` the line ``subdivision-verify kinds`` prints.
    """
    name: ClassVar[str]
    summary: ClassVar[str] = ""
    needs_scheme: ClassVar[bool] = True
    needs_instance: ClassVar[bool] = True      # all parameters fixed by 'at'
    variables: ClassVar[tuple[str, ...]] = ()  # extra names allowed in stated expressions
    free_parameters_allowed: ClassVar[bool] = False  # the kind itself varies a parameter
    nonstationary: ClassVar[bool] = False      # about level-dependent masks a^k

    def parse(self, reader: ValueReader, claim: Claim, scheme: Scheme | None,
              paper: Paper) -> Stated:
        raise NotImplementedError

    def check(self, ctx: "CheckContext", stated: Any) -> Result:
        raise NotImplementedError

    def departures(self, stated: Any) -> list[str]:
        """Stated fields that retarget the claim away from the printed object (for --strict:
        each must be declared in the claim's 'interpretation')."""
        return []


@dataclass
class CheckContext:
    """What a checker may use: the claim, its scheme, and the shared analysis cache."""
    paper: Paper
    claim: Claim
    budget: Budget
    cache: dict = field(default_factory=dict)

    @property
    def scheme(self) -> Scheme:
        return self._scheme(None)

    def _scheme(self, key: str | None) -> Scheme:
        key = key or self.claim.scheme
        if key is None:             # the engine gives a scheme to every kind that needs one
            raise ValueError(f"claim {self.claim.id} names no scheme")
        return self.paper.schemes[key]

    def analysis(self, scheme_key: str | None = None, at=None) -> StationaryAnalysis:
        scheme = self._scheme(scheme_key)
        values = self.claim.at if at is None and scheme_key is None else (at or {})
        key = (scheme.key, tuple(sorted((k, str(v)) for k, v in values.items())))
        if key not in self.cache:
            self.cache[key] = StationaryAnalysis(scheme.laurent(values), scheme.arity, self.budget)
        return self.cache[key]

    def family(self, parameter: str, domain=None, scheme_key: str | None = None) -> FamilyAnalysis:
        """The family facade of the claim's scheme in one parameter (the others fixed by the
        claim's 'at'); its members are the analyses of this context's cache."""
        scheme = self._scheme(scheme_key)
        fixed = dict(self.claim.at)
        return FamilyAnalysis(scheme, scheme.arity, parameter, domain, self.budget, fixed=fixed,
                              member=lambda value: self.analysis(scheme.key, {**fixed, parameter: value}))


# ---------------------------------------------------------------- value helpers
def rat(value) -> sympy.Rational:
    """fmpq / int / sympy Rational -> sympy Rational."""
    if isinstance(value, flint.fmpq):
        return sympy.Rational(int(value.p), int(value.q))
    if isinstance(value, flint.fmpz):
        return sympy.Integer(int(value))
    return sympy.Rational(value)


def fmt(value) -> str:
    """Deterministic text for exact values."""
    if isinstance(value, (flint.fmpq, flint.fmpz)):
        return str(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(fmt(v) for v in value) + "]"
    if isinstance(value, PrintedDecimal):
        return f"{value.text} (printed)"
    return str(value)


def fmt_interval(lo, hi) -> str:
    return f"[{fmt(lo)}, {fmt(hi)}]"


def matches(stated, derived) -> bool:
    """An exact stated value equals the derived one; a printed decimal rounds to it."""
    derived = rat(derived) if isinstance(derived, (flint.fmpq, flint.fmpz, int)) else derived
    if isinstance(stated, PrintedDecimal):
        return stated.contains(derived)
    return sympy.simplify(stated - derived) == 0


def verified(derived=None, evidence=(), method=Method.EXACT) -> Result:
    return Result(Verdict.VERIFIED, method, derived or {}, tuple(evidence))


def refuted(derived, evidence, correction, method=Method.EXACT) -> Result:
    return Result(Verdict.REFUTED, method, derived, tuple(evidence), correction)


def discrepancy(derived, evidence, correction, method=Method.EXACT) -> Result:
    return Result(Verdict.DISCREPANCY, method, derived, tuple(evidence), correction)


def inconclusive(derived, evidence, method=Method.NONE) -> Result:
    return Result(Verdict.INCONCLUSIVE, method, derived, tuple(evidence))


def gap(derived, evidence, correction=None, method=Method.EXACT) -> Result:
    return Result(Verdict.GAP, method, derived, tuple(evidence), correction)


def bad(claim: Claim, field: str, message: str):
    raise InputError(claim.where(field), message)
