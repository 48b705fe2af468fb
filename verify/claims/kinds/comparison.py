"""Claims that compare a scheme with peer schemes (support size, smoothness class)."""
from __future__ import annotations

from ...core.loader import ValueReader, exact_value
from ..base import Kind, bad, fmt, inconclusive, matches, refuted, register, verified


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
        peers.append((key, at))
    return peers


@register
class ComparisonKind(Kind):
    """'Smaller support' and/or 'higher smoothness' than each peer.

    Support sizes are compared exactly and can refute the claim.  Certified C^k classes
    are lower bounds only, so the smoothness part is reported as evidence and leaves a
    claim whose support part holds inconclusive.
    """
    name = "comparison"
    summary = "smaller support / higher smoothness than each of a list of peer schemes"

    def parse(self, reader, claim, scheme, paper):
        support = reader.string("support", required=False, choices={"smaller", "larger"})
        smoothness = reader.string("smoothness", required=False, choices={"higher"})
        if support is None and smoothness is None:
            bad(claim, "stated", "give 'support' and/or 'smoothness'")
        return {"peers": _peer_list(reader, claim, paper.schemes), "support": support,
                "smoothness": smoothness}

    def check(self, ctx, stated):
        own = ctx.analysis()
        evidence, info, failures = [], {}, []
        own_size = own.support_size
        own_class = own.smoothness.certified_class
        info[ctx.claim.scheme] = {"support_size": str(own_size), "certified_class": own_class}
        evidence.append(f"{ctx.claim.scheme}: support size {own_size}, certified C^{own_class}")
        not_higher = []
        for key, at in stated["peers"]:
            peer = ctx.analysis(key, at)
            size = peer.support_size
            pclass = peer.smoothness.certified_class
            label = key + (" (" + ", ".join(f"{k} = {v}" for k, v in at.items()) + ")" if at else "")
            info[label] = {"support_size": str(size), "certified_class": pclass}
            evidence.append(f"{label}: support size {size}, certified C^{pclass}")
            if stated["support"] == "smaller" and not own_size < size:
                failures.append(f"support size {own_size} is not smaller than {size} ({label})")
            if stated["support"] == "larger" and not own_size > size:
                failures.append(f"support size {own_size} is not larger than {size} ({label})")
            if pclass >= own_class:
                not_higher.append(label)
        if stated["smoothness"] == "higher":
            evidence.append(
                "smoothness is compared through the classes the contractivity test certifies; "
                "these are lower bounds, so this part alone cannot decide the verdict"
                + (f"; certified at least as smooth as {ctx.claim.scheme}: {', '.join(not_higher)}"
                   if not_higher else ""))
        if failures:
            return refuted(info, evidence + failures, "; ".join(failures))
        if stated["smoothness"] == "higher":
            return inconclusive(info, evidence + [
                "a certified comparison of smoothness needs Hoelder exponents of all schemes"])
        return verified(info, evidence)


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
        return {"peer": peers[0], "relation": relation, "peer_support": (lo, hi)}

    def check(self, ctx, stated):
        own = ctx.analysis()
        key, at = stated["peer"]
        peer = ctx.analysis(key, at)
        plo, phi = peer.shifted_limit_support
        evidence = [f"{ctx.claim.scheme}: support {fmt(list(own.shifted_limit_support))}, size {own.support_size}",
                    f"{key}: support {fmt([plo, phi])}, size {peer.support_size}"]
        info = {"own_size": str(own.support_size), "peer_size": str(peer.support_size),
                "peer_support": f"[{plo}, {phi}]"}
        wrong = []
        lo, hi = stated["peer_support"]
        if lo is not None and not matches(lo, plo):
            wrong.append(f"the support of {key} starts at {plo}")
        if hi is not None and not matches(hi, phi):
            wrong.append(f"the support of {key} ends at {phi}")
        holds = (own.support_size < peer.support_size if stated["relation"] == "smaller"
                 else own.support_size > peer.support_size)
        if not holds:
            wrong.append(f"size {own.support_size} is not {stated['relation']} than {peer.support_size}")
        if wrong:
            return refuted(info, evidence + wrong, "; ".join(wrong))
        return verified(info, evidence)
