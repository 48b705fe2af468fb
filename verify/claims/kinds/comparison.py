"""Claims that compare a scheme with peer schemes (support size, smoothness class)."""
from __future__ import annotations

from dataclasses import dataclass

import sympy

from ...core.reader import ValueReader, exact_value
from ..base import Kind, Stated, bad, discrepancy, fmt, inconclusive, matches, refuted, register, verified

Peer = tuple[str, tuple]         # (scheme key, ((parameter, value), ...)), from _peer_list


@dataclass(frozen=True)
class ComparisonStated(Stated):
    peers: tuple[Peer, ...]
    support: str | None          # 'smaller' | 'larger'
    smoothness: str | None       # 'higher'


@dataclass(frozen=True)
class SupportComparisonStated(Stated):
    peer: Peer
    relation: str                # 'smaller' | 'larger'
    peer_support: tuple[sympy.Expr | None, sympy.Expr | None]    # the peer's support as stated


def _peer_list(reader, claim, paper_schemes):
    raw = reader.raw("peers")
    if not isinstance(raw, list) or not raw:
        bad(claim, "stated.peers", "expected a non-empty array of {scheme = ..., at = {...}} tables")
    peers = []
    for n, spec in enumerate(raw):
        sub = ValueReader(spec, reader.where.at(f"peers[{n}]"))
        key = sub.string("scheme")
        if key not in paper_schemes:
            bad(claim, f"stated.peers[{n}].scheme", f"unknown scheme {key!r}")
        at = {}
        for pname, value in (sub.table_of("at") or {}).items():
            if pname not in paper_schemes[key].parameters:
                bad(claim, f"stated.peers[{n}].at.{pname}", f"unknown parameter of scheme {key}")
            at[pname] = exact_value(value, claim.where(f"stated.peers[{n}].at.{pname}"))
            pdom = paper_schemes[key].parameters[pname].domain
            if not at[pname].is_Rational or (pdom is not None and not pdom.contains(at[pname])):
                bad(claim, f"stated.peers[{n}].at.{pname}",
                    f"{at[pname]} is not a rational number in the parameter's domain {pdom}")
        missing = set(paper_schemes[key].parameters) - set(at)
        if missing:
            bad(claim, f"stated.peers[{n}].at", f"no value for parameter(s) {', '.join(sorted(missing))}")
        sub.finish()
        if any((key, at) == (k, dict(a)) for k, a in peers):
            bad(claim, f"stated.peers[{n}]", f"peer {key}" + (f" at {at}" if at else "") + " is given twice")
        peers.append((key, tuple(at.items())))
    return peers


@register
class ComparisonKind(Kind):
    """'Smaller support' and/or 'higher smoothness' than each peer.

    Support sizes are compared exactly.  Smoothness classes come from the regularity decision
    (verify.analysis.regularity): 'higher' holds when the scheme's certified class exceeds the
    peer's exact class, and fails when its exact class is at most the peer's certified one.
    """
    name = "comparison"
    summary = "smaller support / higher smoothness than each of a list of peer schemes"

    def parse(self, reader, claim, scheme, paper):
        support = reader.string("support", required=False, choices={"smaller", "larger"})
        smoothness = reader.string("smoothness", required=False, choices={"higher"})
        if support is None and smoothness is None:
            bad(claim, "stated", "give 'support' and/or 'smoothness'")
        return ComparisonStated(tuple(_peer_list(reader, claim, paper.schemes)), support, smoothness)

    def check(self, ctx, stated: ComparisonStated):
        own = ctx.analysis()
        evidence, info, failures = [], {}, []
        own_size = own.support_size
        own_low, own_exact = own.regularity.certified_class, own.regularity.exact_class
        info[ctx.claim.scheme] = {"support_size": str(own_size), "certified_class": own_low,
                                  "class": own_exact}
        evidence.append(f"{ctx.claim.scheme}: support size {own_size}, " + _class(own_low, own_exact))
        undecided = []
        for key, values in stated.peers:
            at = dict(values)
            peer = ctx.analysis(key, at)
            size = peer.support_size
            p_low, p_exact = peer.regularity.certified_class, peer.regularity.exact_class
            label = key + (" (" + ", ".join(f"{k} = {v}" for k, v in at.items()) + ")" if at else "")
            info[label] = {"support_size": str(size), "certified_class": p_low, "class": p_exact}
            evidence.append(f"{label}: support size {size}, " + _class(p_low, p_exact))
            if stated.support == "smaller" and not own_size < size:
                failures.append(f"support size {own_size} is not smaller than {size} ({label})")
            if stated.support == "larger" and not own_size > size:
                failures.append(f"support size {own_size} is not larger than {size} ({label})")
            if stated.smoothness == "higher":
                # classes decided both ways by verify.analysis.regularity (stable shifts decided)
                if p_exact is not None and own_low > p_exact:
                    continue
                if own_exact is not None and own_exact <= p_low:
                    failures.append(f"{ctx.claim.scheme} ({_class(own_low, own_exact)}) is not smoother "
                                    f"than {label} ({_class(p_low, p_exact)})")
                else:
                    undecided.append(label)
        if failures:
            return refuted(info, evidence + failures, "; ".join(failures))
        if undecided:
            return inconclusive(info, evidence + [
                "the smoothness classes of " + ", ".join(undecided) + " and this scheme are not "
                "decided both ways within the budget"])
        return verified(info, evidence)


def _class(low: int, exact) -> str:
    if exact is not None:
        return f"exactly C^{exact}" if exact >= 0 else "not convergent"
    return f"certified C^{low}" if low >= 0 else "convergence not certified"


@register
class SupportComparisonKind(Kind):
    name = "support-comparison"
    summary = "the support is smaller (or larger) than a peer's, whose support may be stated"

    def parse(self, reader, claim, scheme, paper):
        peers = _peer_list(reader, claim, paper.schemes)
        if len(peers) != 1:
            bad(claim, "stated.peers", "give exactly one peer")
        relation = reader.string("relation", choices={"smaller", "larger"})
        lo = reader.number("peer_lower", required=False, rational=True)
        hi = reader.number("peer_upper", required=False, rational=True)
        return SupportComparisonStated(peers[0], relation, (lo, hi))

    def check(self, ctx, stated: SupportComparisonStated):
        own = ctx.analysis()
        key, values = stated.peer
        at = dict(values)
        peer = ctx.analysis(key, at)
        plo, phi = peer.shifted_limit_support
        evidence = [f"{ctx.claim.scheme}: support {fmt(list(own.shifted_limit_support))}, size {own.support_size}",
                    f"{key}: support {fmt([plo, phi])}, size {peer.support_size}"]
        info = {"own_size": str(own.support_size), "peer_size": str(peer.support_size),
                "peer_support": f"[{plo}, {phi}]"}
        wrong = []
        lo, hi = stated.peer_support
        if lo is not None and not matches(lo, plo):
            wrong.append(f"the support of {key} starts at {plo}")
        if hi is not None and not matches(hi, phi):
            wrong.append(f"the support of {key} ends at {phi}")
        holds = (own.support_size < peer.support_size if stated.relation == "smaller"
                 else own.support_size > peer.support_size)
        if not holds:
            failed = f"size {own.support_size} is not {stated.relation} than {peer.support_size}"
            return refuted(info, evidence + wrong + [failed], "; ".join(wrong + [failed]))
        if wrong:       # the comparison holds; only the peer's stated support is off
            return discrepancy(info, evidence + wrong, "; ".join(wrong))
        return verified(info, evidence)
