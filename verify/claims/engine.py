"""Run a paper's claims: validate every claim up front, then derive each verdict, then list
the refuted / gap / inconclusive claims each argument rests on (:mod:`.dependencies`)."""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable

from ..analysis.stationary import Budget
from ..core import loader
from ..core.errors import InputError
from ..core.limits import TimeLimitExceeded, time_limit
from ..core.reader import ValueReader
from ..core.scheme import Claim, Paper
from . import kinds  # noqa: F401  (registers the claim kinds)
from .base import KINDS, CheckContext, Kind, inconclusive
from .dependencies import Dependency, check_graph, claim_rests_on
from .verdict import Result, Verdict


class InternalError(RuntimeError):
    """A bug in a checker (not bad input): reported with the claim it happened in."""


@dataclass(frozen=True)
class PreparedClaim:
    claim: Claim
    kind: Kind
    stated: Any
    readings: tuple[tuple[str, "PreparedClaim"], ...] = ()    # other readings, each prepared


@dataclass(frozen=True)
class ClaimOutcome:
    claim: Claim
    result: Result
    seconds: float
    # refuted / gap / inconclusive claims its argument rests on (see claims.dependencies);
    # never a change of ``result``
    rests_on: tuple[Dependency, ...] = ()
    readings: tuple[tuple[str, Result], ...] = ()    # the verdict of each other reading

    def __repr__(self) -> str:
        return f"ClaimOutcome({self.claim.id}: {self.result.verdict.value}, {self.result.method.value})"


@dataclass(frozen=True)
class PaperAudit:
    paper: Paper
    outcomes: tuple[ClaimOutcome, ...]
    facts: tuple[dict, ...] = ()          # derived facts of every scheme the claims touch

    def __repr__(self) -> str:
        counts: dict[str, int] = {}
        for o in self.outcomes:
            counts[o.result.verdict.value] = counts.get(o.result.verdict.value, 0) + 1
        tally = ", ".join(f"{v.value} {counts[v.value]}" for v in Verdict if v.value in counts)
        return f"PaperAudit({self.paper.id}: {len(self.outcomes)} claims; {tally or 'none'})"


MAX_FACT_MATRIX = 40       # transition matrices larger than this are not analysed for facts
MAX_SECONDS_PER_CLAIM = 120.0   # default wall-clock limit of one claim (and of one scheme's facts)
TIME_HINT = "raise --max-seconds-per-claim"


def scheme_facts(paper: Paper, cache: dict, max_seconds: float | None = None) -> tuple[dict, ...]:
    """Smoothness and Hoelder regularity of each scheme instance the claims touched.

    A fact that cannot be computed (or not within ``max_seconds``) is recorded with the
    reason, never fatal: facts are not claims, and no verdict depends on them.
    """
    from ..analysis.jsr import window_size
    facts = []
    for (key, at), an in sorted(cache.items(), key=lambda item: (item[0][0], item[0][1])):
        record = {"scheme": key, "name": paper.schemes[key].name, "at": dict(at)}
        try:
            with time_limit(max_seconds):
                reg = an.regularity
                record.update({"certified_class": reg.certified_class,
                               "class": reg.exact_class,
                               "support_size": str(an.support_size),
                               "approximation_order": an.approximation_order})
                if not an.sum_rules:
                    record["holder"] = None
                else:
                    record["shifts"] = ("linearly independent" if reg.stability.linearly_independent
                                        else "stable" if reg.stability.stable else "unstable")
                    b = an.normalized_difference(an.factors)
                    size, _ = window_size(b.low, b.high, an.m)
                    if size > MAX_FACT_MATRIX:
                        record["holder"] = {"skipped": f"transition matrices of size {size}"}
                    else:
                        h = reg.exponent
                        record["holder"] = {
                            "lower": str(h.lower.lower()),
                            "upper": str(h.upper.upper()) if h.upper is not None else None,
                            "exact": str(h.exact_form) if h.exact_form is not None else None,
                            "width": f"{h.width:.3g}" if h.width is not None else None,
                            "method": "exact" if h.exact_form is not None else "certified-interval"}
        except (ArithmeticError, ValueError) as err:
            record["error"] = f"{type(err).__name__}: {err}"
        except TimeLimitExceeded:
            record["error"] = f"not computed within {max_seconds:g} s ({TIME_HINT})"
        facts.append(record)
    return tuple(facts)


def prepare(paper: Paper) -> list[PreparedClaim]:
    """Validate the dependency graph, kinds, schemes, parameter values and stated fields;
    raise InputError."""
    check_graph(paper.claims)
    prepared = []
    for claim in paper.claims:
        item = _prepare_one(paper, claim)
        readings = tuple((r.name, _prepare_one(paper, r.claim)) for r in claim.readings)
        prepared.append(PreparedClaim(item.claim, item.kind, item.stated, readings))
    return prepared


def departures(item: PreparedClaim) -> list[str]:
    """Departures from the printed object that the kind can see in the stated fields."""
    return list(item.kind.departures(item.stated))


def _prepare_one(paper: Paper, claim: Claim) -> PreparedClaim:
    kind = KINDS.get(claim.kind)
    if kind is None:
        raise InputError(claim.where("kind"), f"unknown kind {claim.kind!r}; known kinds: "
                         + ", ".join(sorted(KINDS)))
    scheme = paper.schemes.get(claim.scheme) if claim.scheme else None
    if kind.needs_scheme and scheme is None:
        raise InputError(claim.where("scheme"), f"a '{claim.kind}' claim needs a scheme")
    if scheme is not None and kind.needs_scheme and (scheme.level is not None) != kind.nonstationary:
        raise InputError(claim.where("kind"), f"scheme {scheme.key} is "
                         + ("non-stationary: use a level-* kind" if scheme.level is not None
                            else f"stationary: '{claim.kind}' is for non-stationary schemes"))
    if claim.domain and kind.needs_instance:
        raise InputError(claim.where("domain"), f"a '{claim.kind}' claim is about one scheme: "
                         "fix the parameters with 'at' instead of a domain")
    if scheme is not None and kind.needs_scheme:
        free = [p for p in scheme.parameters if p not in claim.at and p not in claim.domain]
        if free and not kind.free_parameters_allowed:
            raise InputError(claim.where("at"), f"scheme {scheme.key} has parameter(s) "
                             f"{', '.join(free)}: give their values in 'at'")
        if not claim.domain and not free and scheme.level is None:
            try:
                scheme.laurent(claim.at)
            except ValueError as err:
                raise InputError(claim.where("at"), str(err)) from None
    reader = ValueReader(claim.stated, claim.where("stated"))
    try:                         # stated values and 'at' go through sympy: bound them like loading
        with time_limit(loader.MAX_LOAD_SECONDS):
            stated = kind.parse(reader, claim, scheme, paper)
    except TimeLimitExceeded:
        raise InputError(claim.where("stated"), f"reading the stated values took longer than "
                         f"{loader.MAX_LOAD_SECONDS} s (simplify them)") from None
    reader.finish()
    return PreparedClaim(claim, kind, stated)


def audit(paper: Paper, budget: Budget | None = None,
          progress: Callable[[int, int, Claim, Result, float], None] | None = None,
          debug: bool = False,
          max_seconds: float | None = MAX_SECONDS_PER_CLAIM) -> PaperAudit:
    """Check every claim; one that runs longer than ``max_seconds`` (None: no limit) is
    inconclusive (POSIX only: see :mod:`verify.core.limits`)."""
    prepared = prepare(paper)
    budget = budget or Budget()
    cache: dict = {}
    outcomes = []
    for n, item in enumerate(prepared, start=1):
        start = time.perf_counter()
        result = _check(paper, item, budget, cache, debug, max_seconds)
        readings = tuple((name, _check(paper, sub, budget, cache, debug, max_seconds))
                         for name, sub in item.readings)
        seconds = time.perf_counter() - start
        outcomes.append(ClaimOutcome(item.claim, result, seconds, (), readings))
        if progress is not None:
            progress(n, len(prepared), item.claim, result, seconds)
    resting = claim_rests_on(paper.claims, {o.claim.id: o.result.verdict for o in outcomes})
    outcomes = [ClaimOutcome(o.claim, o.result, o.seconds, resting[o.claim.id], o.readings)
                for o in outcomes]
    return PaperAudit(paper, tuple(outcomes), scheme_facts(paper, cache, max_seconds))


def _check(paper, item: PreparedClaim, budget, cache, debug, max_seconds) -> Result:
    ctx = CheckContext(paper, item.claim, budget, cache)
    try:
        with time_limit(max_seconds):
            return item.kind.check(ctx, item.stated)
    except TimeLimitExceeded:
        cache.clear()        # the interrupted analysis may hold half-built state: recompute
        return timed_out(max_seconds)
    except Exception as err:
        if debug:
            raise
        raise InternalError(f"{paper.file}: claim {item.claim.id}: internal error in the "
                            f"'{item.claim.kind}' checker: {type(err).__name__}: {err} "
                            "(rerun with --debug for the traceback)") from err


def timed_out(max_seconds: float) -> Result:
    return inconclusive({"time_limit_seconds": max_seconds},
                        [f"the derivation did not finish within {max_seconds:g} s: {TIME_HINT}"])
