"""Run a paper's claims: validate every claim up front, then derive each verdict, then list
the refuted / gap / inconclusive claims each argument rests on (:mod:`.dependencies`)."""
from __future__ import annotations

import multiprocessing
import os
import time
import traceback
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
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
    return tuple(fact_record(paper, key, an, max_seconds)[0]
                 for key, an in sorted(cache.items(), key=lambda item: item[0]))


def fact_record(paper: Paper, key: tuple, an, max_seconds: float | None) -> tuple[dict, bool]:
    """The facts of one cached instance ``key = (scheme, at)``, and whether the time limit
    stopped them (the analysis may then hold half-built state)."""
    from ..analysis.jsr import window_size
    scheme, at = key
    record: dict = {"scheme": scheme, "name": paper.schemes[scheme].name, "at": dict(at)}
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
        return record, True
    return record, False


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


class AnalysisCache(dict):
    """The analyses of one paper's scheme instances, keyed by (scheme, at); records the keys
    each check reads, so that a process pool can rebuild which instances a sequential run
    would still hold at the end (:func:`audit_parallel`)."""

    def __init__(self) -> None:
        super().__init__()
        self.touched: set = set()

    def __getitem__(self, key):
        self.touched.add(key)
        return super().__getitem__(key)

    def __setitem__(self, key, value) -> None:
        self.touched.add(key)
        super().__setitem__(key, value)


# one entry per check of a claim (the claim, then each reading): the keys it read and
# whether it timed out (which empties the cache)
Steps = tuple[tuple[frozenset, bool], ...]


def audit(paper: Paper, budget: Budget | None = None,
          progress: Callable[[int, int, Claim, Result, float], None] | None = None,
          debug: bool = False,
          max_seconds: float | None = MAX_SECONDS_PER_CLAIM) -> PaperAudit:
    """Check every claim; one that runs longer than ``max_seconds`` (None: no limit) is
    inconclusive (POSIX only: see :mod:`verify.core.limits`)."""
    prepared = prepare(paper)
    budget = budget or Budget()
    cache = AnalysisCache()
    outcomes = []
    for n, item in enumerate(prepared, start=1):
        outcome, _ = run_claim(paper, item, budget, cache, debug, max_seconds)
        outcomes.append(outcome)
        if progress is not None:
            progress(n, len(prepared), item.claim, outcome.result, outcome.seconds)
    return assemble(paper, outcomes, scheme_facts(paper, cache, max_seconds))


def run_claim(paper: Paper, item: PreparedClaim, budget: Budget, cache: AnalysisCache,
              debug: bool, max_seconds: float | None) -> tuple[ClaimOutcome, Steps]:
    """One claim and its other readings, timed together, and the cache keys each check read."""
    start = time.perf_counter()
    results, steps = [], []
    for sub in [item] + [r for _, r in item.readings]:
        cache.touched = set()
        result, stopped = _attempt(paper, sub, budget, cache, debug, max_seconds)
        results.append(result)
        steps.append((frozenset(cache.touched), stopped))
    seconds = time.perf_counter() - start
    readings = tuple((name, r) for (name, _), r in zip(item.readings, results[1:]))
    return ClaimOutcome(item.claim, results[0], seconds, (), readings), tuple(steps)


def assemble(paper: Paper, outcomes: list[ClaimOutcome], facts: tuple[dict, ...]) -> PaperAudit:
    """The paper's audit: each outcome with the weak claims its argument rests on."""
    resting = claim_rests_on(paper.claims, {o.claim.id: o.result.verdict for o in outcomes})
    outcomes = [ClaimOutcome(o.claim, o.result, o.seconds, resting[o.claim.id], o.readings)
                for o in outcomes]
    return PaperAudit(paper, tuple(outcomes), facts)


def _attempt(paper, item: PreparedClaim, budget, cache, debug, max_seconds) -> tuple[Result, bool]:
    """The verdict, and whether the time limit stopped the derivation."""
    ctx = CheckContext(paper, item.claim, budget, cache)
    try:
        with time_limit(max_seconds):
            return item.kind.check(ctx, item.stated), False
    except TimeLimitExceeded:
        cache.clear()        # the interrupted analysis may hold half-built state: recompute
        return timed_out(max_seconds), True
    except Exception as err:
        if debug:
            raise
        raise InternalError(f"{paper.file}: claim {item.claim.id}: internal error in the "
                            f"'{item.claim.kind}' checker: {type(err).__name__}: {err} "
                            "(rerun with --debug for the traceback)") from err


# ---------------------------------------------------------------- --jobs N: a process pool
# Each task is a run of claims (with their readings) about one scheme (:func:`_tasks`); a worker
# keeps one AnalysisCache per paper, so claims in the same worker share analyses as they do in
# a sequential run, and reports each claim as it finishes through a queue.  The
# facts are computed in the workers, from the warm caches, for the instances each claim read,
# and the parent keeps those a sequential run would still hold at the end (a timeout empties
# the cache): the parent has no analyses, and recomputing them there would be sequential.
_WORKER: dict = {}


def audit_parallel(papers: list[Paper], paths: list, jobs: int, budget: Budget,
                   progress: Callable[[Paper, Claim, Result, float], None] | None = None,
                   debug: bool = False,
                   max_seconds: float | None = MAX_SECONDS_PER_CLAIM) -> list[PaperAudit]:
    """Every claim of every paper in ``jobs`` worker processes; the same audits as
    :func:`audit` paper by paper (timings aside).  ``paths`` are the papers' files (a spawned
    worker loads them again); ``progress`` is called as each claim finishes, in any order."""
    prepared = [prepare(p) for p in papers]          # every input error before any work
    context = _pool_context()
    source = (papers, prepared) if context.get_start_method() == "fork" else [str(p) for p in paths]
    replies: dict[tuple[int, int], tuple] = {}
    done = context.SimpleQueue() if progress is not None else None     # claims as they finish
    tasks = _tasks(prepared, jobs)
    pool = ProcessPoolExecutor(max(1, min(jobs, len(tasks))), mp_context=context,   # fork starts all
                               initializer=_worker_start, initargs=(source, budget, debug, max_seconds, done))
    try:
        pending = {pool.submit(_worker_claims, pi, cis): (pi, cis) for pi, cis in tasks}
        while pending:
            finished, _ = wait(pending, timeout=0.1, return_when=FIRST_COMPLETED)
            _report(done, progress, papers, prepared)
            for future in finished:
                pi, cis = pending.pop(future)
                for ci, reply in zip(cis, future.result()):
                    if isinstance(reply, str):
                        raise InternalError(reply)
                    replies[pi, ci] = reply
        _report(done, progress, papers, prepared)
    except BaseException:
        _stop(pool)
        raise
    pool.shutdown()
    return [_assemble_parallel(paper, pi, prepared[pi], replies)
            for pi, paper in enumerate(papers)]


def _report(done, progress, papers, prepared) -> None:
    """The progress of the claims the workers have finished since the last call."""
    while done is not None and progress is not None and not done.empty():
        pi, ci, result, seconds = done.get()
        progress(papers[pi], prepared[pi][ci].claim, result, seconds)


def _pool_context():
    """fork on POSIX (the workers inherit the loaded papers), spawn elsewhere."""
    methods = multiprocessing.get_all_start_methods()
    return multiprocessing.get_context("fork" if os.name == "posix" and "fork" in methods else "spawn")


def _stop(pool: ProcessPoolExecutor) -> None:
    """Cancel what has not started and end the workers (a claim may run for minutes)."""
    workers = dict(getattr(pool, "_processes", None) or {})     # no public way to end them
    pool.shutdown(wait=False, cancel_futures=True)
    for process in workers.values():
        process.terminate()


def _assemble_parallel(paper: Paper, pi: int, items: list[PreparedClaim], replies: dict) -> PaperAudit:
    """The outcomes in claim order, and the facts of the instances a sequential run would hold
    at the end: those read since the last timeout (which empties its cache)."""
    outcomes, held, records = [], set(), {}
    for ci, item in enumerate(items):
        result, seconds, readings, steps, facts = replies[pi, ci]
        outcomes.append(ClaimOutcome(item.claim, result, seconds, (),
                                     tuple((name, r) for (name, _), r in zip(item.readings, readings))))
        for keys, stopped in steps:
            held = set() if stopped else held | keys
        for key, record in facts.items():
            records.setdefault(key, record)          # the first claim's, as computed in order
    return assemble(paper, outcomes, tuple(records[key] for key in sorted(held)))


def _worker_start(source, budget: Budget, debug: bool, max_seconds: float | None, done) -> None:
    if isinstance(source, tuple):                    # fork: inherited, already prepared
        papers, prepared = source
    else:                                            # spawn: load again (checked by the parent)
        papers = [loader.load_paper(path) for path in source]
        prepared = [prepare(p) for p in papers]
    _WORKER.update(papers=papers, prepared=prepared, budget=budget, debug=debug,
                   max_seconds=max_seconds, caches={}, facts={}, done=done)


def _tasks(prepared: list[list[PreparedClaim]], jobs: int) -> list[tuple[int, list[int]]]:
    """The claims about one scheme together, in runs of at most one worker's share, so that
    they share one worker's analyses (of the scheme and of its families' members): split into
    single claims, the audit of schemes/ on 2 cores took ~25% more CPU; the largest first."""
    groups: dict[tuple[int, str], list[int]] = {}
    for pi, items in enumerate(prepared):
        for ci, item in enumerate(items):
            groups.setdefault((pi, item.claim.scheme or ""), []).append(ci)
    size = max(1, sum(map(len, prepared)) // jobs)
    runs = [(pi, cis[i:i + size]) for (pi, _), cis in groups.items()
            for i in range(0, len(cis), size)]
    return sorted(runs, key=lambda run: -len(run[1]))


def _worker_claims(pi: int, cis: list[int]) -> list:
    """_worker_claim for each claim; stops at the first internal error."""
    replies: list = []
    for ci in cis:
        replies.append(_worker_claim(pi, ci))
        if isinstance(replies[-1], str):
            break
        if _WORKER["done"] is not None:
            _WORKER["done"].put((pi, ci, replies[-1][0], replies[-1][1]))
    return replies


def _worker_claim(pi: int, ci: int):
    """(result, seconds, reading results, steps, facts by key), or the internal error's text."""
    w = _WORKER
    paper, item = w["papers"][pi], w["prepared"][pi][ci]
    cache = w["caches"].setdefault(pi, AnalysisCache())
    try:
        outcome, steps = run_claim(paper, item, w["budget"], cache, w["debug"], w["max_seconds"])
    except InternalError as err:
        return str(err)
    except Exception as err:                         # --debug: the checker's own exception
        return (f"{paper.file}: claim {item.claim.id}: internal error in the '{item.claim.kind}' "
                f"checker: {type(err).__name__}: {err}\n" + traceback.format_exc())
    facts = {}
    for key in sorted(set().union(*(keys for keys, _ in steps)) & set(cache)):
        if (pi, key) not in w["facts"]:
            record, stopped = fact_record(paper, key, cache[key], w["max_seconds"])
            w["facts"][pi, key] = record
            if stopped:                              # half-built: later claims rebuild it
                del cache[key]
        facts[key] = w["facts"][pi, key]
    return outcome.result, outcome.seconds, tuple(r for _, r in outcome.readings), steps, facts


def timed_out(max_seconds: float) -> Result:
    return inconclusive({"time_limit_seconds": max_seconds},
                        [f"the derivation did not finish within {max_seconds:g} s: {TIME_HINT}"])
