"""Claims the engine cannot turn into mathematics: figures, motivation, cited theorems.

The file author says why; the verdict is 'uncheckable' with that reason.
"""
from __future__ import annotations

from ..base import Kind, bad, register
from ..verdict import Method, Result, Verdict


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
        return {"reason": reason}

    def check(self, ctx, stated):
        return Result(Verdict.UNCHECKABLE, Method.NONE, {}, (stated["reason"],))
