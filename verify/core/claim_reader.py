"""Claims of a scheme file: [[claims]] tables -> Claim records (stated fields unchecked).

A claim names its kind, scheme, location and verbatim quote; ``at`` fixes parameter values
and ``domain`` parameter ranges, both checked against the scheme's declared domains; other
readings of the same sentence (``readings``) are claims of their own, judged beside it.
The ``stated`` table is validated later, by the claim's kind.
"""
from __future__ import annotations

from typing import Any, Mapping

import sympy

from .errors import InputError, Where
from .reader import ValueReader, exact_value, parse_domain
from .scheme import Claim, Domain, Reading, Scheme

__all__ = ["read_claim"]


def _parameter_value(raw: object, where: Where, scheme: Scheme, pname: str) -> sympy.Expr:
    """A value of ``at``: a real number inside the parameter's declared domain."""
    value = exact_value(raw, where)
    if not value.is_number or not value.is_real:
        raise InputError(where, f"a parameter value must be a real number, got {value}")
    pdom = scheme.parameters[pname].domain
    try:
        inside = pdom is None or pdom.contains(value)
    except TypeError:
        raise InputError(where, f"cannot decide whether {value} lies in the parameter's "
                         f"domain {pdom}: give a simpler value") from None
    if not inside:
        raise InputError(where, f"value {value} lies outside the parameter's domain {pdom}")
    return value


def _parameter_range(raw: object, where: Where, scheme: Scheme, pname: str) -> Domain:
    """A range of ``domain``: an interval inside the parameter's declared domain."""
    claimed = parse_domain(raw, where)
    pdom = scheme.parameters[pname].domain
    if pdom is not None and not _within(claimed, pdom):
        raise InputError(where, f"the claimed range {claimed} is not inside the "
                         f"parameter's domain {pdom}")
    return claimed


def _claim_target(reader: ValueReader, where: Where, schemes: Mapping[str, Scheme],
                  kind: str | None = None, scheme_key: str | None = None):
    """(kind, scheme key, stated, at, domain) of a claim or of one of its readings; a reading
    inherits kind and scheme from its claim unless it names its own."""
    kind = reader.string("kind") if kind is None else reader.string("kind", required=False, default=kind)
    scheme_key = reader.string("scheme", required=False, default=scheme_key)
    scheme = None
    if scheme_key is not None:
        if scheme_key not in schemes:
            raise InputError(where.at("scheme"), f"unknown scheme {scheme_key!r}; "
                             f"known: {', '.join(sorted(schemes)) or 'none'}")
        scheme = schemes[scheme_key]
    stated = reader.table_of("stated", required=True)
    at: dict[str, sympy.Expr] = {}
    domain: dict[str, Domain] = {}
    for field_name in ("at", "domain"):
        values = reader.table_of(field_name) or {}
        for pname, raw in values.items():
            fwhere = where.at(f"{field_name}.{pname}")
            if scheme is None or pname not in scheme.parameters:
                raise InputError(fwhere, f"unknown parameter {pname!r}"
                                 + (f" of scheme {scheme.key}" if scheme else " (the claim names no scheme)"))
            if field_name == "at":
                at[pname] = _parameter_value(raw, fwhere, scheme, pname)
            else:
                domain[pname] = _parameter_range(raw, fwhere, scheme, pname)
    for pname in sorted(set(at) & set(domain)):
        raise InputError(where.at(f"at.{pname}"), f"parameter {pname!r} has both a value in 'at' and a "
                         "range in 'domain': give one of them")
    return kind, scheme_key, stated, at, domain


def _interpretation(reader: ValueReader, where: Where) -> str:
    text = reader.string("interpretation", required=False, default="")
    if reader.has("interpretation") and not text.strip():
        raise InputError(where.at("interpretation"), "an interpretation must say what departs from the "
                         "printed text (it is empty)")
    return text


def read_claim(n: int, table: Any, file: str, schemes: Mapping[str, Scheme]) -> Claim:
    """The n-th [[claims]] table of ``file`` as a Claim (its readings included)."""
    if not isinstance(table, dict):
        raise InputError(Where(file, field=f"claims[{n}]"), "expected a table")
    cid = table.get("id")
    if not isinstance(cid, str) or not cid.strip():
        raise InputError(Where(file, field=f"claims[{n}].id"), "missing or empty claim id")
    where = Where(file, claim=cid)
    reader = ValueReader(table, where)
    reader.used.add("id")
    kind, scheme_key, stated, at, domain = _claim_target(reader, where, schemes)
    location = reader.string("location")
    quote = reader.string("quote")
    if not quote.strip():
        raise InputError(where.at("quote"), "the verbatim quote must not be empty")
    depends = reader.string_list("depends_on", required=False) or []
    note = reader.string("note", required=False, default="")
    interpretation = _interpretation(reader, where)
    reading = reader.string("reading", required=False, default="")
    own = Claim(cid, kind, scheme_key, location, quote, stated, at, domain, tuple(depends),
                note, file, interpretation, reading)
    readings = _readings(reader, own, schemes)
    reader.finish()
    return Claim(cid, kind, scheme_key, location, quote, stated, at, domain, tuple(depends),
                 note, file, interpretation, reading, readings)


def _readings(reader: ValueReader, claim: Claim, schemes: Mapping[str, Scheme]) -> tuple[Reading, ...]:
    """The claim's ``readings``: each a claim with the claim's location and quote; kind,
    scheme, at and domain are the claim's unless the reading gives its own."""
    raw = reader.raw("readings")
    if raw is None:
        return ()
    where = claim.where()
    if not isinstance(raw, list) or not raw:
        raise InputError(where.at("readings"), "expected a non-empty array of reading tables "
                         "{ name = ..., stated = { ... } }")
    readings: list[Reading] = []
    names: set[str] = set()
    for i, spec in enumerate(raw):
        rwhere = where.at(f"readings[{i}]")
        sub = ValueReader(spec, rwhere)
        name = sub.string("name")
        if not name.strip() or name in names:
            raise InputError(rwhere.at("name"), f"reading names must be non-empty and distinct, got {name!r}")
        names.add(name)
        if name == claim.reading:
            raise InputError(rwhere.at("name"), "a reading of 'readings' must differ from the "
                             "claim's own 'reading'")
        r_kind, r_scheme, r_stated, r_at, r_domain = _claim_target(
            sub, rwhere, schemes, claim.kind, claim.scheme)
        if r_scheme == claim.scheme and not sub.has("at") and not sub.has("domain"):
            r_at, r_domain = claim.at, claim.domain      # the same object: the claim's parameters
        r_interpretation = _interpretation(sub, rwhere)
        sub.finish()
        readings.append(Reading(name, Claim(f"{claim.id} (reading '{name}')", r_kind, r_scheme,
                                            claim.location, claim.quote, r_stated, r_at, r_domain,
                                            (), "", claim.file, r_interpretation)))
    if not claim.reading.strip():
        raise InputError(where.at("reading"), "a claim with 'readings' names the reading its own "
                         "'stated' encodes (the one the paper's definitions give) in 'reading'")
    return tuple(readings)


def _within(inner: Domain, outer: Domain) -> bool:
    """Is the interval ``inner`` inside ``outer`` (False when undecidable)?"""
    try:
        lower_ok = bool(inner.lower > outer.lower) or (
            bool(inner.lower == outer.lower) and (outer.lower_closed or not inner.lower_closed))
        upper_ok = bool(inner.upper < outer.upper) or (
            bool(inner.upper == outer.upper) and (outer.upper_closed or not inner.upper_closed))
    except TypeError:
        return False
    return lower_ok and upper_ok
