"""Evidence phrases that more than one claim kind writes, in one place.

The theorems themselves are named by the analysis that applies them
(:mod:`verify.analysis.regularity`: DGL, DYN_LEVIN, STABLE_NECESSARY, RIOUL); here are the
sentences and records the kinds build from the facades' results: the budget hint of an
undecided answer, a missing difference scheme, the class of a scheme in words, and the
regularity facts every smoothness claim records.
"""
from __future__ import annotations

from ..analysis.regularity import BUDGET_HINT, RIOUL
from .base import gap, inconclusive
from .verdict import Method, Result

__all__ = ["BUDGET_HINT", "RIOUL", "STABLE_SHIFTS_MISSING", "NOT_CONVERGENT", "no_difference",
           "class_text", "regularity_info", "undecided", "shifts_text"]

STABLE_SHIFTS_MISSING = "stable shifts are not established"
NOT_CONVERGENT = "the scheme does not converge"


def no_difference(n: int, factors: int) -> str:
    """Why S_n does not exist."""
    return f"a_{n} does not exist: only {factors} smoothing factor(s)"


def shifts_text(stability) -> str:
    """'linearly independent' / 'stable' / 'unstable' for a ShiftStability."""
    return ("linearly independent" if stability.linearly_independent else
            "stable" if stability.stable else "unstable")


def regularity_info(an) -> dict:
    """The regularity facts every smoothness claim records (verify.analysis.regularity)."""
    reg = an.regularity
    info = {"certified_class": reg.certified_class, "smoothing_factors": an.factors}
    if an.sum_rules and an.symbol_values[0] == an.m:
        info["shifts"] = shifts_text(reg.stability)
    if reg.exact_class is not None:
        info["class"] = reg.exact_class
    return info


def class_text(an) -> str:
    """The class of a scheme in words: exact when decided both ways, else what is certified."""
    reg = an.regularity
    k, how = reg.certified_class, reg.lower_class[1]
    if reg.exact_class is not None:
        return (f"the scheme is C^{reg.exact_class} and not C^{reg.exact_class + 1}"
                if reg.exact_class >= 0 else NOT_CONVERGENT)
    return (f"the scheme is certified C^{k}" + (" (through its stable generator)" if how == "generator" else "")
            if k >= 0 else "convergence is not established")


def undecided(info: dict, decision, evidence: list[str], correction: str | None = None) -> Result:
    """A decision that is neither yes nor no: a gap naming the missing step, or inconclusive
    saying what to raise."""
    if decision.missing is not None:
        return gap(info, evidence + [f"not established: {decision.missing}"], correction, Method.EXACT)
    return inconclusive(info, evidence + [decision.hint or BUDGET_HINT])
