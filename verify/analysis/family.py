"""The analysis of a one-parameter family a(z; t) over a parameter interval, lazy and cached.

Every decision about a family is made here, once, for the range and optimality claims
(:mod:`verify.claims.kinds.smoothness`, :mod:`verify.claims.kinds.optimality`) and for
``analyze --parameter ... --interval ... [--optimum ...]``, with the budget the caller passes:

* C^k for every t of the range: contractivity of (1/m) S_(k+1) certified exactly piece by piece
  (Sturm sequences over Q, :func:`verify.analysis.families.certify_smoothness_range`), with the
  exact certified set, the uncertified pieces and the widest certified range around the claim;
* counterexamples: the values probed (the special values where one more smoothing factor
  divides, closed ends, the uncertified pieces, the quartiles), each decided by the regularity
  facade of that member (:mod:`verify.analysis.regularity`);
* maximality of C^k over the range, with stable shifts for every member
  (:func:`verify.analysis.regularity.family_stability`);
* optimality of a value p: the exponent profile, the covering alpha(t) <= alpha(p)
  (:mod:`verify.analysis.optimality`), a smoother member, and how far the covering extends.

Members are :class:`~verify.analysis.stationary.StationaryAnalysis` objects; a caller with its
own cache (the claim engine) passes ``member`` so that every member is analysed once.
"""
from __future__ import annotations

from functools import cached_property
from typing import Any, Callable

import flint
import sympy

from ..core.laurent import Laurent, to_fmpq
from ..core.precision import decimal_bounds, working_precision
from ..core.scheme import Scheme
from .families import certify_smoothness_range, range_texts, spread
from .family_results import (
    FamilyStability,
    Maximality,
    OptimalityResult,
    PointDecision,
    Profile,
    ProfilePoint,
    RangeCertificate,
    SmootherSample,
    WidestRange,
)
from .holder import HolderExponent, rioul_lower_bound
from .optimality import cover_optimality, generic_factors, smoother_point, special_points
from .regularity import family_stability
from .stationary import Budget, StationaryAnalysis

__all__ = ["FamilyAnalysis", "RangeCertificate", "WidestRange", "PointDecision", "Maximality",
           "FamilyStability", "ProfilePoint", "Profile", "OptimalityResult", "rational_ends",
           "RANGE_STEPS", "SAMPLES", "EXTENT_DOUBLINGS"]

RANGE_STEPS = 8          # L of ||((1/m) S_n)^L|| over Q[t]: polynomial class sums grow fast
WIDEST_STEPS, WIDEST_INTERVALS = 4, 24     # the cheaper search beyond the claimed range
PROBE_PIECES = 6         # uncertified pieces probed for a counterexample
SAMPLES = 16             # equally spaced interior points of the range in the exponent profile
EXTENT_DOUBLINGS = 3     # the optimality covering is widened at most this often on each side


def rational_ends(dom, outward: bool) -> tuple[flint.fmpq | None, flint.fmpq | None]:
    """Rational ends of a domain (its own ends when rational, None for infinite ones), rounded
    outward (a hull: certifying it certifies the domain) or inward (staying inside it)."""
    from .arbeval import arb_value
    out: list[flint.fmpq | None] = []
    for end, is_lower in ((dom.lower, True), (dom.upper, False)):
        if end.is_infinite:
            out.append(None)
        elif end.is_Rational:
            out.append(to_fmpq(end))
        else:
            with working_precision(128):
                down, up = decimal_bounds(arb_value(end, {}), 12)
            out.append(to_fmpq(sympy.Rational(down if is_lower == outward else up)))
    return out[0], out[1]


def _q(value) -> Any:
    """A rational parameter value as sympy (the key of the claim engine's analysis cache)."""
    if isinstance(value, flint.fmpq):
        return sympy.Rational(int(value.p), int(value.q))
    if isinstance(value, sympy.Basic):      # a domain end such as pi/3 stays exact
        return value
    return sympy.Rational(value)


# ----------------------------------------------------------------------------- the facade
class FamilyAnalysis:
    """A one-parameter family over ``domain`` (a :class:`~verify.core.scheme.Domain`, or None
    for questions about single members only), from a Scheme (its other parameters fixed by
    ``fixed``) or a :class:`~verify.core.laurent.Laurent` over Q[t].

    >>> from verify.core.loader import scheme_from_text
    >>> from verify.core.scheme import Domain
    >>> four = scheme_from_text(2, "[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]", -3, parameter="w")
    >>> fam = FamilyAnalysis(four, 2, "w", Domain(sympy.Integer(0), sympy.Rational(1, 4), False, False))
    >>> fam.smoothness_range(0)
    RangeCertificate(C^0, w in (0, 1/4): certified (0, 1/4))
    >>> fam.smoothness_range(1).complete, fam.counterexample(1).decision.holds
    (False, False)
    """

    def __init__(self, source, arity: int, parameter: str, domain=None, budget: Budget | None = None,
                 *, fixed: dict | None = None, parameter_domain=None,
                 member: Callable[[sympy.Rational], StationaryAnalysis] | None = None):
        self.source = source
        self.m = arity
        self.parameter = parameter
        self.domain = domain
        self.budget = budget or Budget()
        self.fixed = dict(fixed or {})
        if parameter_domain is None and isinstance(source, Scheme):
            parameter_domain = source.parameters[parameter].domain
        self.parameter_domain = parameter_domain
        self._member = member
        self._members: dict = {}
        self._ranges: dict[int, RangeCertificate] = {}
        self._samples: dict = {}

    def __repr__(self) -> str:
        return f"FamilyAnalysis(arity {self.m}, {self.parameter} in {self.domain})"

    # members ----------------------------------------------------------------------
    @cached_property
    def family(self):
        """The mask as a polynomial in the parameter (ValueError when it is not one over Q)."""
        if not isinstance(self.source, Scheme):
            return self.source
        return Laurent.from_scheme(self.source, self.parameter, self.fixed)

    def member_mask(self, value) -> Laurent:
        """The mask at one rational parameter value."""
        if not isinstance(self.source, Scheme):
            return self.source.at(to_fmpq(_q(value)))
        return self.source.laurent({**self.fixed, self.parameter: _q(value)})

    def member(self, value) -> StationaryAnalysis:
        """The analysis facade of the member at a rational value (cached here, or by ``member``)."""
        value = _q(value)
        if self._member is not None:
            return self._member(value)
        if value not in self._members:
            self._members[value] = StationaryAnalysis(self.member_mask(value), self.m, self.budget)
        return self._members[value]

    def decide(self, value, k: int) -> PointDecision:
        return PointDecision(_q(value), self.member(value).regularity.decide(k))

    # range certification ----------------------------------------------------------
    @cached_property
    def hull(self) -> tuple[flint.fmpq, flint.fmpq]:
        lo, hi = rational_ends(self.domain, outward=True)
        if lo is None or hi is None:
            raise ValueError(f"the range {self.domain} is not bounded")
        return lo, hi

    @property
    def rational_domain(self) -> bool:
        return bool(self.domain.lower.is_Rational and self.domain.upper.is_Rational)

    def smoothness_range(self, k: int) -> RangeCertificate:
        """C^k for every member, by contractivity of (1/m) S_(k+1) (L <= min(max_steps, 8))."""
        if k not in self._ranges:
            dom, (lo, hi) = self.domain, self.hull
            open_lo = not dom.lower_closed and dom.lower.is_Rational
            open_hi = not dom.upper_closed and dom.upper.is_Rational
            res = certify_smoothness_range(self.family, self.m, k, lo, hi, open_lo, open_hi,
                                           max_steps=min(self.budget.max_steps, RANGE_STEPS),
                                           parameter=self.parameter)
            ends = None if self.rational_domain else ((dom.lower, dom.lower_closed), (dom.upper, dom.upper_closed))
            certified, uncertified = range_texts(res, lo, hi, open_lo, open_hi, ends)
            self._ranges[k] = RangeCertificate(
                k, self.parameter, dom, lo, hi, not self.rational_domain, open_lo, open_hi,
                tuple(sorted(res.certified, key=lambda c: c[0])), tuple(res.merged()), tuple(res.failed),
                tuple(certified), tuple(uncertified))
        return self._ranges[k]

    def widest_certified(self, k: int) -> WidestRange | None:
        """How far C^k is certified beyond each end of a rational range (half its width,
        inside the parameter's own domain), or None when not beyond it."""
        dom, (lo, hi) = self.domain, self.hull
        width = hi - lo
        outer_lo, outer_hi = lo - width / 2, hi + width / 2
        if self.parameter_domain is not None:      # rational inner ends of the parameter's domain
            inner_lo, inner_hi = rational_ends(self.parameter_domain, outward=False)
            if inner_lo is not None and inner_lo > outer_lo:
                outer_lo = inner_lo
            if inner_hi is not None and inner_hi < outer_hi:
                outer_hi = inner_hi

        def run(a, b, open_a, open_b):
            return certify_smoothness_range(self.family, self.m, k, a, b, open_a, open_b,
                                            max_steps=min(self.budget.max_steps, RANGE_STEPS, WIDEST_STEPS),
                                            max_intervals=WIDEST_INTERVALS, parameter=self.parameter).merged()
        upper = next((b for a, b in run(lo, outer_hi, not dom.lower_closed, True) if a == lo), hi)
        lower = next((a for a, b in run(outer_lo, hi, True, not dom.upper_closed) if b == hi), lo)
        upper, lower = max(upper, hi), min(lower, lo)
        if upper == hi and lower == lo:
            return None
        # the searches leave their outer ends open: an end reached there is not certified itself
        left = (lower < lo and lower != outer_lo) or (lower == lo and dom.lower_closed)
        right = (upper > hi and upper != outer_hi) or (upper == hi and dom.upper_closed)
        return WidestRange(lower, upper, left, right)

    @cached_property
    def generic(self) -> tuple[int, Any]:
        """(n, stage): (1+...+z^(m-1))^n divides the symbol for every t; stage its n-th quotient."""
        return generic_factors(self.family, self.m)

    @cached_property
    def special(self) -> tuple[list[flint.fmpq], int]:
        """Rational values of the hull where one more factor divides, and the irrational count."""
        return special_points(self.generic[1], self.m, *self.hull)

    def _inside(self, t) -> bool:
        return self.domain.contains(_q(t))

    def probes(self, k: int) -> list[flint.fmpq]:
        """Where to look for a counterexample to C^k: the special values (one more smoothing
        factor), the closed ends, the uncertified pieces (spread) and the quartiles."""
        dom, (lo, hi) = self.domain, self.hull
        out = list(self.special[0])
        if dom.lower_closed:
            out.append(lo)
        if dom.upper_closed:
            out.append(hi)
        out += [(a + b) / 2 for a, b, _ in spread(list(self.smoothness_range(k).failed), PROBE_PIECES)]
        out += [lo + (hi - lo) * flint.fmpq(j, 4) for j in (1, 2, 3)]
        seen, ordered = set(), []
        for t in out:
            if t not in seen and self._inside(t):
                seen.add(t)
                ordered.append(t)
        return ordered

    def counterexample(self, k: int) -> PointDecision | None:
        """A probed member certified not C^k (its regularity decision), or None."""
        for t in self.probes(k):
            try:
                found = self.decide(t, k)
            except ValueError:          # an all-zero member has no analysis
                continue
            if found.decision.holds is False:
                return found
        return None

    @cached_property
    def stability(self) -> FamilyStability:
        stable, lines = family_stability(self.family, self.m, self.domain, self.parameter)
        return FamilyStability(stable, tuple(lines))

    def maximality(self, k: int) -> Maximality:
        """'C^k and not C^(k+1)' for every member, once C^k is certified over the range: a
        member certified C^(k+1) among the probes and the certified pieces' ends and middles
        refutes it; otherwise stable shifts, too few generic factors for C^(k+1) and each
        special value decided not C^(k+1) prove it."""
        n_generic = self.generic[0]
        special, irrational = self.special
        merged = self.smoothness_range(k).merged
        more = [(a + b) / 2 for a, b in merged] + [x for a, b in merged for x in (a, b)]
        for t in sorted(set(self.probes(k) + [x for x in more if self._inside(x)])):
            found = self.decide(t, k + 1)
            if found.decision.holds is True:
                return Maximality(k, found, None, n_generic, tuple(special), irrational, (), None)
        stability = self.stability
        undecided: list[sympy.Rational] = []
        if stability.stable and n_generic < k + 2 and not irrational:
            undecided = [_q(t) for t in special
                         if self._inside(t) and self.decide(t, k + 1).decision.holds is not False]
            if not undecided:
                return Maximality(k, None, stability, n_generic, tuple(special), irrational, (), True)
        return Maximality(k, None, stability, n_generic, tuple(special), irrational, tuple(undecided), None)

    # optimality -------------------------------------------------------------------
    def sample_points(self) -> list[sympy.Rational]:
        """SAMPLES equally spaced interior points of the range, rational (between rational ends
        inside irrational ones); none without a bounded range."""
        d = self.domain
        if d is None:
            return []
        lo, hi = rational_ends(d, outward=False)
        if lo is None or hi is None:
            return []
        lo_q, hi_q = _q(lo), _q(hi)
        n = SAMPLES + 1
        return [lo_q + (hi_q - lo_q) * sympy.Rational(j, n) for j in range(1, n)]

    def sample_exponent(self, value) -> HolderExponent | None:
        """Rioul's exponent of a member with the sample budget (a lower bound, stability not
        decided), or None without sum rules or smoothing factors."""
        value = _q(value)
        if value not in self._samples:
            self._samples[value] = rioul_lower_bound(self.member_mask(value), self.m)
        return self._samples[value]

    def profile(self, named=()) -> Profile:
        """Rioul's exponent at the named values (the full budget, stability decided: the
        exponent the covering bounds) and at the sample points."""
        named = {_q(v) for v in named}
        points = []
        for v in sorted(named | set(self.sample_points())):
            if v in named:
                an = self.member(v)
                if an.factors and an.sum_rules:
                    points.append(ProfilePoint(v, an.holder, an.regularity.stability.stable))
            else:
                h = self.sample_exponent(v)
                if h is not None:
                    points.append(ProfilePoint(v, h, False))
        return Profile(tuple(points))

    def smoother_sample(self, p, profile: Profile) -> SmootherSample | None:
        """The profile point certified smoother than p, by the largest Rioul exponent (checked
        before any covering: a sample is the cheapest counterexample), or None."""
        at_p = profile.at(p)
        if at_p is None:
            return None
        true_p = self.member(p).regularity.exponent
        top = true_p.upper if true_p.upper is not None else at_p.exponent.upper
        better = profile.above(top, self.domain)
        if not better:
            return None
        best = max(better, key=lambda pt: pt.exponent.lower)
        return SmootherSample(best.value, best.exponent, tuple(b.value for b in better), true_p,
                              true_p.upper is not None)

    def optimality(self, p, h_p: HolderExponent | None = None, profile: Profile | None = None) -> OptimalityResult:
        """Cover the range by pieces where alpha(t) <= alpha(p) = h_p (Rioul's exponent at p,
        by default that of :meth:`profile`); when the covering does not close, look for a member
        certified smoother (a special value or an open piece).  ``profile`` is kept in the
        result as the record of the samples.  Needs a range with rational ends."""
        dom = self.domain
        if dom is None or not (dom.lower.is_Rational and dom.upper.is_Rational):
            raise ValueError("the optimality covering needs a parameter range with rational ends")
        if h_p is None:
            point = (profile or self.profile([p])).at(_q(p))
            if point is None:
                raise ValueError(f"{self.parameter} = {p} has no Hoelder exponent (no sum rules or "
                                 "no smoothing factor)")
            h_p = point.exponent
        if not isinstance(h_p, HolderExponent):
            raise TypeError("h_p is Rioul's exponent at p (a HolderExponent, e.g. "
                            "profile([p]).at(p).exponent), not the regularity facade's Exponent")
        cover = cover_optimality(self.family, self.m, to_fmpq(_q(p)), h_p, to_fmpq(dom.lower),
                                 to_fmpq(dom.upper), dom.lower_closed, dom.upper_closed)
        smoother = None if cover.complete else smoother_point(self.family, self.m, h_p, cover)
        at_p = None if smoother is None else self.member(p).regularity.exponent
        return OptimalityResult(_q(p), cover, self.stability, smoother, profile, at_p)

    def optimality_extent(self, p, h_p: HolderExponent) -> tuple[flint.fmpq, flint.fmpq] | None:
        """The widest [lo, hi] (distance to p doubled at most EXTENT_DOUBLINGS times on each
        side, kept inside the parameter's own domain) on which the covering still closes, or
        None when it does not reach beyond the range."""
        dom, parameter_domain = self.domain, self.parameter_domain
        p, lo, hi = to_fmpq(_q(p)), to_fmpq(dom.lower), to_fmpq(dom.upper)
        for side in (-1, 1):
            end = lo if side < 0 else hi
            bound, closed = None, True
            if parameter_domain is not None:
                edge = parameter_domain.lower if side < 0 else parameter_domain.upper
                closed = parameter_domain.lower_closed if side < 0 else parameter_domain.upper_closed
                if not edge.is_infinite and not edge.is_Rational:
                    continue                 # an irrational end of the domain: no widening this side
                bound = None if edge.is_infinite else to_fmpq(edge)
            for _ in range(EXTENT_DOUBLINGS):
                wider = p + (end - p) * 2
                if bound is not None:
                    beyond = wider < bound if side < 0 else wider > bound
                    if beyond or (wider == bound and not closed):
                        break                # outside the parameter's own domain
                piece = (wider, end) if side < 0 else (end, wider)
                if not cover_optimality(self.family, self.m, p, h_p, piece[0], piece[1], True, True).complete:
                    break
                end = wider
            lo, hi = (end, hi) if side < 0 else (lo, end)
        if (lo, hi) == (to_fmpq(dom.lower), to_fmpq(dom.upper)):
            return None
        return lo, hi

