"""The typed results of :class:`verify.analysis.family.FamilyAnalysis`: frozen records that the
claim kinds and ``analyze`` turn into verdicts and text (they decide nothing themselves)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import flint
import sympy

from .families import bracket_text
from .holder import HolderExponent
from .optimality import OptimalityCovering
from .regularity import ClassDecision

__all__ = ["RangeCertificate", "WidestRange", "PointDecision", "Maximality", "FamilyStability",
           "ProfilePoint", "Profile", "OptimalityResult"]


@dataclass(frozen=True)
class RangeCertificate:
    """C^k for every parameter value of the range, certified on the pieces of ``pieces``
    (lo, hi, L: ||((1/m) S_(k+1))^L|| < 1 there); ``certified`` / ``uncertified`` are the two
    parameter sets as texts with their true ends.  ``hull``: the domain has irrational ends and
    was certified on the rational hull [lower, upper]."""
    k: int
    parameter: str
    domain: Any
    lower: flint.fmpq
    upper: flint.fmpq
    hull: bool
    open_lower: bool
    open_upper: bool
    pieces: tuple[tuple, ...]
    merged: tuple[tuple, ...]
    failed: tuple[tuple, ...]            # (lo, hi, reason)
    certified: tuple[str, ...]
    uncertified: tuple[str, ...]

    @property
    def complete(self) -> bool:
        return not self.failed

    @property
    def reasons(self) -> list[str]:
        return sorted({why for _, _, why in self.failed})

    def pieces_text(self) -> str:
        """The certified pieces with the L that proves each, or 'none'."""
        lo, hi = self.lower, self.upper
        return ", ".join(bracket_text(a, b, not (a == lo and self.open_lower), not (b == hi and self.open_upper))
                         + f" (L = {L})" for a, b, L in self.pieces) or "none"

    def __repr__(self) -> str:
        return (f"RangeCertificate(C^{self.k}, {self.parameter} in {self.domain}: certified "
                f"{', '.join(self.certified) or 'nowhere'}"
                + (f"; not certified {', '.join(self.uncertified[:4])}" if self.uncertified else "") + ")")


@dataclass(frozen=True)
class WidestRange:
    """The widest interval around the claimed range certified the same way (the search looks
    half the claimed width beyond each end); an end the search reached open is not certified."""
    lower: flint.fmpq
    upper: flint.fmpq
    left_closed: bool
    right_closed: bool

    def __str__(self) -> str:
        return bracket_text(self.lower, self.upper, self.left_closed, self.right_closed)


@dataclass(frozen=True)
class PointDecision:
    """The regularity decision of one member of the family."""
    value: sympy.Rational
    decision: ClassDecision

    def __repr__(self) -> str:
        return f"PointDecision(t = {self.value}: C^{self.decision.k} {self.decision.holds})"


@dataclass(frozen=True)
class FamilyStability:
    """Stable shifts for every member (True), or not established (False), with the reasons."""
    stable: bool
    lines: tuple[str, ...]


@dataclass(frozen=True)
class Maximality:
    """'C^k and no more' for every member, given C^k certified on the whole range.

    ``smoother``: a member certified C^(k+1) (the statement is false there).  Otherwise
    ``holds`` is True when every member has stable shifts, the generic factor count is below
    k + 2 and each special value is decided not C^(k+1); None otherwise, the fields saying what
    is missing (``undecided_at``: special values not decided).
    """
    k: int
    smoother: PointDecision | None
    stability: FamilyStability | None
    generic_factors: int
    special: tuple[flint.fmpq, ...]
    irrational_special: int
    undecided_at: tuple[sympy.Rational, ...]
    holds: bool | None


@dataclass(frozen=True)
class ProfilePoint:
    """Rioul's exponent of one member: at a named value with the full budget and its shifts'
    stability decided, at a sample with the small sample budget (a lower bound, not decided)."""
    value: sympy.Rational
    exponent: HolderExponent
    stable: bool

    def row(self) -> list[str]:
        """[value, lower, upper], the enclosure rounded outward to 6 decimals."""
        return [str(self.value), _round_down(self.exponent.lower), _round_up(self.exponent.upper)]


@dataclass(frozen=True)
class Profile:
    """Rioul's exponent against the parameter, in increasing order of the value.

    Its ``rows()`` are ``derived["profile"]`` of an optimal-parameter claim (a list of
    [value, lower, upper] strings), which :mod:`verify.render.figures` draws: the JSON key and
    the row layout are part of the output contract.
    """
    points: tuple[ProfilePoint, ...]

    def rows(self) -> list[list[str]]:
        return [p.row() for p in self.points]

    def at(self, value) -> ProfilePoint | None:
        return next((p for p in self.points if p.value == value), None)

    def above(self, top, domain=None) -> tuple[ProfilePoint, ...]:
        """The points whose exponent is certified above ``top`` (inside ``domain`` if given)."""
        return tuple(p for p in self.points if p.exponent.lower > top
                     and (domain is None or domain.contains(p.value)))


@dataclass(frozen=True)
class SmootherSample:
    """Profile points whose Rioul exponent (a lower bound of their own exponent) is certified
    above the exponent at p: ``bound`` is the regularity facade's upper bound at p (stable
    shifts or the stable generator) when there is one (``certain``), else Rioul's at p."""
    value: sympy.Rational                   # the largest of them
    exponent: HolderExponent
    above: tuple[sympy.Rational, ...]       # every such value, in order
    bound: Any                              # the Exponent at p
    certain: bool

    def __repr__(self) -> str:
        return (f"SmootherSample({self.value}: {'certain' if self.certain else 'by Rioul only'}, "
                f"{len(self.above)} point(s) above)")


@dataclass(frozen=True)
class OptimalityResult:
    """Is Rioul's exponent largest at p over the range?  The covering alpha(t) <= alpha(p)
    piece by piece; the stability of every member (Rioul's exponent is the Hoelder exponent
    only for stable shifts); when the covering does not close, a member certified smoother."""
    value: sympy.Rational
    covering: OptimalityCovering
    stability: FamilyStability
    smoother: tuple[flint.fmpq, HolderExponent] | None
    # the exponent profile the question was asked with: its rows() are derived["profile"] of
    # an optimal-parameter claim, the JSON record verify.render.figures draws (key kept)
    profile: Profile | None = None
    # the regularity facade's exponent at p (stable generator included), with a smoother member
    exponent_at_p: Any = None

    @property
    def complete(self) -> bool:
        return self.covering.complete

    @property
    def smoother_certain(self) -> bool:
        """The smoother member's Rioul exponent (a lower bound of its own) exceeds the true
        exponent at p: p is certainly not optimal, whatever the shifts."""
        if self.smoother is None or self.exponent_at_p is None or self.exponent_at_p.upper is None:
            return False
        return bool(self.smoother[1].lower > self.exponent_at_p.upper)

    def __repr__(self) -> str:
        state = ("covered" if self.complete else
                 f"smoother at {self.smoother[0]}" if self.smoother is not None else "not covered")
        return f"OptimalityResult(p = {self.value}: {state}, stable shifts {self.stability.stable})"


def _round_down(ball: flint.arb) -> str:
    return str(math.floor(float(ball.lower()) * 10 ** 6 - 1) / 10 ** 6)


def _round_up(ball: flint.arb) -> str:
    return str(math.ceil(float(ball.upper()) * 10 ** 6 + 1) / 10 ** 6)
