"""Claims the engine cannot turn into mathematics: figures, motivation, cited theorems.

The file author says why; the verdict is 'uncheckable' with that reason.
"""
from __future__ import annotations

from dataclasses import dataclass

from ..base import Kind, Stated, bad, register
from ..verdict import Method, Result, Verdict


@dataclass(frozen=True)
class UncheckableStated(Stated):
    reason: str                  # why the claim cannot be checked, shown as the evidence


@register
class UncheckableKind(Kind):
    name = "uncheckable"
    summary = "informal or underspecified statements (a reason is required)"
    needs_scheme = False
    needs_instance = False

    def parse(self, reader, claim, scheme, paper):
        reason = reader.string("reason")
        if not reason.strip():
            bad(claim, "stated.reason", "say why the claim cannot be checked")
        return UncheckableStated(reason)

    def check(self, ctx, stated: UncheckableStated):
        return Result(Verdict.UNCHECKABLE, Method.NONE, {}, (stated.reason,))
