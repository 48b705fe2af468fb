"""The proof-dependency graph of a paper's claims (their ``depends_on``) and what it propagates.

A claim's argument *rests on* every claim its proof uses, directly or through other claims.
:func:`rests_on` lists, per claim, the claims reached that way whose verdict leaves the
argument unsupported -- refuted (the statement used is false), gap (it is not established)
and inconclusive (the engine could not decide it) -- each with its verdict and the chain of
claims by which it is reached.  Not listed: verified claims, discrepancies (a stated value is
off but the conclusion drawn from it holds, so an argument using the conclusion stands) and
uncheckable claims (informal statements: nothing was derived for or against them).

The list never changes a verdict: a claim's own verdict stands, and the list states what the
paper's argument for it rests on (DESIGN.md: "gap: ... rests on a refuted claim").

:func:`check_graph` makes a bad graph an input error: an unknown id (the loader already
rejects it; checked again for papers built in code) and a cycle, named claim by claim, since
a proof cannot rest on itself.

>>> graph = {"a": ["b"], "b": ["c"], "c": [], "d": ["a", "c"]}
>>> verdicts = {"a": Verdict.VERIFIED, "b": Verdict.VERIFIED, "c": Verdict.REFUTED,
...             "d": Verdict.VERIFIED}
>>> [d.record() for d in rests_on(graph, verdicts)["a"]]
[{'id': 'c', 'verdict': 'refuted', 'via': ['b']}]
>>> [d.record() for d in rests_on(graph, verdicts)["d"]]     # the shortest chain: directly
[{'id': 'c', 'verdict': 'refuted', 'via': []}]
>>> rests_on(graph, verdicts)["c"]                           # its own verdict is not listed
()
>>> find_cycle({"a": ["b"], "b": ["c"], "c": ["a"], "d": []})
['a', 'b', 'c', 'a']
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass
from typing import Iterable, Mapping, Sequence

from ..core.errors import InputError
from ..core.scheme import Claim
from .verdict import Verdict

#: Verdicts that leave an argument using the claim unsupported, in the order reports name them.
UNSETTLED = (Verdict.REFUTED, Verdict.GAP, Verdict.INCONCLUSIVE)


@dataclass(frozen=True)
class Dependency:
    """One entry of a claim's ``rests_on``: the claim ``id`` with its ``verdict``, reached
    through the claims ``via`` (empty when ``id`` is in the claim's own ``depends_on``)."""
    id: str
    verdict: Verdict
    via: tuple[str, ...] = ()

    def record(self) -> dict:
        """The JSON form: {"id", "verdict", "via": [ids]}."""
        return {"id": self.id, "verdict": self.verdict.value, "via": list(self.via)}


def find_cycle(graph: Mapping[str, Sequence[str]]) -> list[str] | None:
    """A cycle of ``graph`` (id -> the ids it depends on) as [a, b, ..., a], or None.

    Deterministic: the search starts at the ids in the mapping's order and follows each
    list in order; the cycle is given from its member that comes first in that order.
    Iterative, so that long chains need no recursion.  Ids not in the mapping are ignored.
    """
    order = {cid: n for n, cid in enumerate(graph)}
    done: set[str] = set()
    for start in graph:
        if start in done:
            continue
        path, on_path = [start], {start}
        stack = [iter(graph[start])]
        while stack:
            child = next(stack[-1], None)
            if child is None:             # every dependency of path[-1] explored: no cycle there
                stack.pop()
                node = path.pop()
                on_path.discard(node)
                done.add(node)
                continue
            if child not in graph or child in done:
                continue
            if child in on_path:
                cycle = path[path.index(child):]
                first = min(range(len(cycle)), key=lambda i: order[cycle[i]])
                cycle = cycle[first:] + cycle[:first]
                return cycle + [cycle[0]]
            path.append(child)
            on_path.add(child)
            stack.append(iter(graph[child]))
    return None


def check_graph(claims: Sequence[Claim]) -> None:
    """Raise InputError (file, claim, field 'depends_on') for an unknown id or a cycle."""
    ids = {c.id for c in claims}
    for c in claims:
        for dep in c.depends_on:
            if dep not in ids:
                raise InputError(c.where("depends_on"), f"unknown claim {dep!r}")
    cycle = find_cycle({c.id: c.depends_on for c in claims})
    if cycle is not None:
        first = next(c for c in claims if c.id == cycle[0])
        raise InputError(first.where("depends_on"), "dependency cycle " + " -> ".join(cycle)
                         + " (a proof cannot rest on itself: remove one of these dependencies)")


def rests_on(graph: Mapping[str, Sequence[str]], verdicts: Mapping[str, Verdict],
             unsettled: Iterable[Verdict] = UNSETTLED) -> dict[str, tuple[Dependency, ...]]:
    """Per id of ``graph`` (id -> the ids its proof uses): the unsettled claims it rests on.

    A breadth-first search through ``depends_on`` from each claim: every claim reached whose
    verdict is in ``unsettled`` is listed once, with a shortest chain of intermediate claims
    (ties: the earlier entry of depends_on first), nearest first, then in the order found.
    The search goes on through unsettled claims (a claim resting on a gap claim also rests on
    what that gap claim rests on).  The claim itself is never listed, even on a cycle.
    """
    bad = {Verdict(v) for v in unsettled}
    out = {}
    for start in graph:
        parent: dict[str, str | None] = {start: None}
        queue, found = deque([start]), []
        while queue:
            node = queue.popleft()
            for dep in graph.get(node, ()):
                if dep in parent or dep not in graph:
                    continue
                parent[dep] = node
                queue.append(dep)
                verdict = Verdict(verdicts[dep])
                if verdict in bad:
                    via, step = [], node
                    while step != start:
                        via.append(step)
                        step = parent[step]  # type: ignore[assignment]  # only start has parent None
                    found.append(Dependency(dep, verdict, tuple(reversed(via))))
        out[start] = tuple(found)
    return out


def claim_rests_on(claims: Sequence[Claim], verdicts: Mapping[str, Verdict]
                   ) -> dict[str, tuple[Dependency, ...]]:
    """:func:`rests_on` for a paper's claims and the verdicts the engine gave them."""
    return rests_on({c.id: c.depends_on for c in claims}, verdicts)
