"""The verdict model: a claim's verdict and the method that assured it, in one place.

Truth and assurance are separate fields.  ``verified`` needs exact arithmetic or
certified interval arithmetic; numerical evidence alone can never produce it.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Any


class Verdict(str, Enum):
    VERIFIED = "verified"
    DISCREPANCY = "discrepancy"
    REFUTED = "refuted"
    GAP = "gap"
    INCONCLUSIVE = "inconclusive"
    UNCHECKABLE = "uncheckable"


class Method(str, Enum):
    EXACT = "exact"
    CERTIFIED = "certified-interval"
    NUMERICAL = "numerical-evidence"
    NONE = "none"


RIGOROUS = {Method.EXACT, Method.CERTIFIED}


@dataclass(frozen=True)
class Result:
    """What the engine derived for one claim."""
    verdict: Verdict
    method: Method
    derived: dict[str, Any] = field(default_factory=dict)
    evidence: tuple[str, ...] = ()
    correction: str | None = None

    def __post_init__(self):
        if self.verdict in (Verdict.VERIFIED, Verdict.REFUTED, Verdict.DISCREPANCY) \
                and self.method not in RIGOROUS:
            raise ValueError(f"a '{self.verdict.value}' verdict needs an exact or certified "
                             f"method, not {self.method.value}")

