"""Structured results of the level-dependent analysis (:class:`~verify.analysis.nonstationary.LevelAnalysis`).

Each is a small record a claim kind turns into a verdict and evidence text: a three-valued
:class:`Decision` over the set of h with its exact counterexample, the rate of a weight as
h -> 0, the divided-difference masks, the support of the masks and the smoothing factor.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import flint

from ..core.laurent import Laurent

__all__ = ["RELATIONS", "Rate", "NoLimit", "DifferenceMasks", "MaskSupport", "FactorDecision", "Decision"]

RELATIONS = ("<=", "<", ">=", ">", "=", "!=")


@dataclass(frozen=True)
class Rate:
    """f(h) = limit + coefficient h^order + O(h^(order+1)) as h -> 0 (exact); or, when f has
    a pole at h = 0 (limit None), f = coefficient h^order (1 + O(h)) with order < 0, so that
    |f| -> oo as h -> 0."""
    limit: flint.fmpq | None     # None: a pole at h = 0, |f| -> oo
    order: int | None            # None: f equals its limit identically
    coefficient: flint.fmpq | None

    @property
    def diverges(self) -> bool:
        return self.limit is None

    def describe(self, name="f") -> str:
        if self.limit is None:
            return (f"{name} = ({self.coefficient}) h^{self.order} (1 + O(h)): a pole at h = 0, "
                    f"|{name}| -> oo as h -> 0")
        if self.order is None:
            return f"{name} = {self.limit} identically"
        return f"{name} = {self.limit} + ({self.coefficient}) h^{self.order} + O(h^{self.order + 1})"


class NoLimit(ArithmeticError):
    """A weight has a pole at h = 0: a_i^k has no finite limit as k -> oo."""

    def __init__(self, index: int, rate: Rate):
        super().__init__(f"a_{index}^k has no finite limit as k -> oo: "
                         + rate.describe(f"a_{index}^k"))
        self.index = index
        self.rate = rate


@dataclass(frozen=True)
class DifferenceMasks:
    """sigma(z)^n | a^k(z) identically in h (sigma = 1 + z + ... + z^(m-1)), and then the n-th
    divided-difference masks a_n^k = m^n a^k / sigma^n with their limit a_n and order v_n
    (||S_{a_n^k} - S_{a_n}|| = Theta(h^v_n); None: a_n^k = a_n identically)."""
    n: int
    divides: bool
    failed_at: int | None          # the first power of sigma that does not divide
    limit: Laurent | None = None
    order: int | None = None


@dataclass(frozen=True)
class MaskSupport:
    """The end indices of the level masks on the set of h: lower and upper are the outermost
    indices whose weight is not identically zero there (None: every weight vanishes);
    zero the indices whose weight vanishes identically; undecided the (index, Decision) of a
    weight whose vanishing could not be decided (then lower/upper is only an outer bound)."""
    lower: int | None
    upper: int | None
    zero: tuple[int, ...]
    undecided: tuple = ()

    @property
    def certified(self) -> bool:
        return not self.undecided and self.lower is not None


@dataclass(frozen=True)
class FactorDecision:
    """Whether sigma(z) divides a^k(z) at every (alpha, k) of the set: status 'holds',
    'fails' or 'undecided'; identical: the sub-mask sums are the same function of h;
    failure: (residue r, the Decision with the point where sums 0 and r differ)."""
    status: str
    identical: bool
    sums: list
    failure: tuple | None = None
    undecided: tuple = ()


@dataclass
class Decision:
    """A three-valued decision over the set of h: status 'holds' (certified), 'fails' (with
    the region and an exact counterexample, witness = (alpha, k)) or 'undecided' (never read as
    'fails'); method says how it was reached.  Callers read it; the facade may hand the same
    record to several claims, so it is not to be changed after it is returned."""
    status: str                  # 'holds' | 'fails' | 'undecided'
    method: str                  # 'exact' | 'certified-interval' | 'none'
    evidence: list[str] = field(default_factory=list)
    region: list[str] = field(default_factory=list)     # where it fails, in (alpha, k)
    counterexample: str | None = None
    witness: tuple[str, int] | None = None              # (alpha, k) of the counterexample, exact
    approx: str | None = None        # alpha as a decimal, for reading, when alpha is a closed form

