"""The scheme-file loader: TOML (stdlib tomllib) -> Paper, with errors that name the field.

The file format is documented in docs/scheme-files.md.  Every string that stands for a
number or formula goes through the whitelist parser of :mod:`verify.core.expr` (by way of
the value reader, :mod:`verify.core.reader`); nothing in a file is evaluated as code.
Schemes may come from included catalogue files.  :func:`scheme_from_text` reads a mask
typed on the command line through the same steps as a scheme table.
"""
from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any, Callable

import sympy

from .claim_reader import read_claim
from .errors import InputError, Where
from .limits import TimeLimitExceeded, time_limit
from .reader import Symbols, ValueReader, exact_value
from .scheme import Claim, Paper, Parameter, Rule, Scheme
from .symbolic import IDENT, MAX_INDEX, MAX_SPAN, Z, allowed_name, laurent_terms, read_functions, read_parameters

__all__ = ["load_paper", "load_catalogue", "scheme_from_text"]

MAX_FILE_BYTES = 2_000_000     # a paper with every claim is about 50 kB
MAX_ARITY = 1000
MAX_WEIGHTS = 200
MAX_NESTING = 32             # arrays and tables inside each other; real files need about 7
MAX_LOAD_SECONDS = 60        # loading one file (with its includes); normal files take < 1 s

Mask = dict[int, sympy.Expr]


# --------------------------------------------------------------------------- masks
def _check_arity(arity: int, where: Where) -> None:
    if arity < 2:
        raise InputError(where, f"arity must be >= 2, got {arity}")
    if arity > MAX_ARITY:
        raise InputError(where, f"arity above {MAX_ARITY} is not supported")


def _check_lowest(lowest: int, where: Where) -> None:
    if abs(lowest) > MAX_INDEX:
        raise InputError(where, f"beyond the limit {MAX_INDEX}")


def _list_mask(coeffs: list[sympy.Expr], lowest: int, scale: sympy.Expr = sympy.Integer(1)) -> Mask:
    """Coefficients a_lowest, a_lowest+1, ... (times ``scale``) as {index: coefficient}."""
    return {lowest + i: sympy.expand(c * scale) for i, c in enumerate(coeffs)}


def _checked_mask(mask: Mask, where: Where) -> Mask:
    """The mask without zero coefficients; it must be non-empty and of bounded span."""
    mask = {i: c for i, c in mask.items() if c != 0}
    if not mask:
        raise InputError(where, "the mask is empty or all zero")
    if max(mask) - min(mask) > MAX_SPAN:
        raise InputError(where, f"the mask spans {max(mask) - min(mask) + 1} indices; "
                         f"at most {MAX_SPAN + 1} are supported")
    return mask


def _first_irrational(mask: Mask) -> tuple[int, sympy.Expr] | None:
    """The lowest (index, coefficient) that is not an exact rational, even after simplifying."""
    for i, c in sorted(mask.items()):
        if not c.is_Rational and not sympy.simplify(c).is_Rational:
            return i, c
    return None


# --------------------------------------------------------------------------- schemes
def _read_scheme(key: str, table: Any, file: str) -> Scheme:
    where = Where(file, scheme=key)
    if not IDENT.match(key.replace("-", "_")):
        raise InputError(where, f"scheme key {key!r} must be an identifier (letters, digits, - and _)")
    reader = ValueReader(table, where)
    name = reader.string("name", required=False, default=key)
    arity = reader.integer("arity")
    _check_arity(arity, where.at("arity"))
    params = read_parameters(reader)
    symbols: dict[str, sympy.Basic] = {p.name: p.symbol for p in params.values()}
    level = _read_level(reader, symbols)
    if level is not None:
        symbols[level.name] = level
    functions = read_functions(reader, symbols)
    weights = _read_weights(reader, symbols, functions, level)
    reader.symbols, reader.functions = dict(symbols, **weights), functions
    form, mask, rules = _read_definition(reader, arity)
    if not params and level is None:
        bad = _first_irrational(mask)
        if bad is not None:
            raise InputError(where.at(form), f"coefficient a_{bad[0]} = {bad[1]} is not an exact "
                             "rational number (masks without parameters must be rational)")
    note = reader.string("note", required=False, default="")
    citation = reader.string("citation", required=False, default="")
    reader.finish()
    return Scheme(key, name, arity, mask, params, form, file, rules, note, citation,
                  level=level, weights=weights, functions=functions)


def _read_definition(reader: ValueReader, arity: int) -> tuple[str, Mask, tuple[Rule, ...] | None]:
    """(form, checked mask, rules) from exactly one of 'mask', 'symbol' or 'rules'."""
    where = reader.where
    forms = [f for f in ("mask", "symbol", "rules") if reader.has(f)]
    if len(forms) != 1:
        raise InputError(where, "give exactly one of 'mask', 'symbol' or 'rules'"
                         + (f" (found {', '.join(forms)})" if forms else ""))
    rules = None
    if forms[0] == "mask":
        sub = reader.sub("mask")
        lowest = sub.integer("lowest")
        _check_lowest(lowest, sub.where.at("lowest"))
        coeffs = sub.exact_list("coefficients", min_length=1)
        scale = sub.exact("scale", required=False, default=sympy.Integer(1))
        sub.finish()
        mask = _list_mask(coeffs, lowest, scale)
    elif forms[0] == "symbol":
        mask = laurent_terms(reader.exact("symbol", symbols={"z": Z}), where.at("symbol"))
    else:
        rules, mask = _read_rules(reader, arity)
    return forms[0], _checked_mask(mask, where.at(forms[0])), rules


def _read_level(reader: ValueReader, symbols: Symbols) -> sympy.Symbol | None:
    """The level variable of a non-stationary scheme: masks depend on k = 0, 1, 2, ..."""
    name = reader.string("level", required=False)
    if name is None:
        return None
    if not allowed_name(name) or name in symbols:
        raise InputError(reader.where.at("level"), f"level name {name!r} is not allowed "
                         "(reserved, a parameter, or not an identifier)")
    return sympy.Symbol(name, integer=True, nonnegative=True)


def _read_weights(reader: ValueReader, symbols: Symbols, functions: dict[str, Callable],
                  level: sympy.Symbol | None) -> dict[str, sympy.Expr]:
    """Named weights (eta0 = "T(...)"): their names may be used in the rules and claims."""
    table = reader.table_of("weights") or {}
    if table and level is None and not symbols:
        raise InputError(reader.where.at("weights"), "named weights need parameters or a level")
    if len(table) > MAX_WEIGHTS:
        raise InputError(reader.where.at("weights"), f"more than {MAX_WEIGHTS} weights")
    weights: dict[str, sympy.Expr] = {}
    for name, text in table.items():
        where = reader.where.at(f"weights.{name}")
        if not allowed_name(name) or name in symbols or name in functions:
            raise InputError(where, f"weight name {name!r} is not allowed (reserved, taken or "
                             "not an identifier)")
        weights[name] = exact_value(text, where, dict(symbols, **weights), functions)
    return weights


def _read_rules(reader: ValueReader, arity: int) -> tuple[tuple[Rule, ...], Mask]:
    where = reader.where.at("rules")
    raw = reader.raw("rules")
    if not isinstance(raw, list) or not raw:
        raise InputError(where, "expected a non-empty array of rule tables")
    rules: list[Rule] = []
    mask: Mask = {}
    seen: set[int] = set()
    for n, spec in enumerate(raw):
        sub = ValueReader(spec, where.at(f"[{n}]"), reader.symbols, reader.functions)
        residue = sub.integer("residue", minimum=0)
        if residue >= arity:
            raise InputError(sub.where.at("residue"), f"residue must be in 0..{arity - 1}")
        if residue in seen:
            raise InputError(sub.where.at("residue"), f"residue {residue} is given twice")
        seen.add(residue)
        offsets = sub.integer_list("offsets", min_length=1)
        if any(abs(t) > MAX_INDEX // arity for t in offsets):
            raise InputError(sub.where.at("offsets"), f"an offset beyond the limit {MAX_INDEX // arity}")
        weights = sub.exact_list("weights", min_length=1)
        if len(offsets) != len(weights):
            raise InputError(sub.where.at("weights"),
                             f"{len(weights)} weights for {len(offsets)} offsets")
        if len(set(offsets)) != len(offsets):
            raise InputError(sub.where.at("offsets"), "offsets must be distinct")
        sub.finish()
        rules.append(Rule(residue, tuple(offsets), tuple(sympy.expand(w) for w in weights)))
        for t, w in zip(offsets, weights):
            mask[residue - arity * t] = sympy.expand(w)
    if seen != set(range(arity)):
        missing = sorted(set(range(arity)) - seen)
        raise InputError(where, f"no rule for residue(s) {missing}: give one rule per residue 0..{arity - 1}")
    return tuple(sorted(rules, key=lambda r: r.residue)), mask


# --------------------------------------------------------------------------- command line
COMMAND_LINE = Where("command line")


def scheme_from_text(arity: int, mask: str, lowest: int | None = None,
                     parameter: str | None = None) -> Scheme:
    """The scheme of ``analyze --arity --mask [--lowest] [--parameter]``, read like a scheme table.

    ``mask`` is a coefficient list (from index ``lowest``, centred when None) or a Laurent
    polynomial in z; with ``parameter`` its coefficients must lie in Q[parameter], without it
    in Q.  Errors name the option: ``command line: field '--mask': ...``.

    >>> scheme_from_text(2, "[1, 2, 1]/2").laurent()
    Laurent([1/2, 1, 1/2], lowest=-1)
    >>> scheme_from_text(2, "(1 + z)^2/(2*z)").mask == scheme_from_text(2, "[1, 2, 1]/2").mask
    True
    >>> dict(scheme_from_text(2, "[w, 1, w]", parameter="w").mask)
    {-1: w, 0: 1, 1: w}
    """
    _check_arity(arity, COMMAND_LINE.at("--arity"))
    params: dict[str, Parameter] = {}
    if parameter is not None:
        if not allowed_name(parameter):
            raise InputError(COMMAND_LINE.at("--parameter"), f"{parameter!r} cannot be a parameter name")
        params[parameter] = Parameter(parameter, sympy.Symbol(parameter, real=True), None)
    where = COMMAND_LINE.at("--mask")
    if not isinstance(mask, str):
        raise InputError(where, "expected a coefficient list or a polynomial in z as text")
    reader = ValueReader({"--mask": mask}, COMMAND_LINE, {p.name: p.symbol for p in params.values()})
    if mask.strip().startswith("["):
        if lowest is not None:
            _check_lowest(lowest, COMMAND_LINE.at("--lowest"))
        coeffs = reader.exact_list("--mask")
        low = -(len(coeffs) // 2) if lowest is None else lowest
        terms, form = _list_mask(coeffs, low), "mask"
    else:
        if lowest is not None:
            raise InputError(COMMAND_LINE.at("--lowest"),
                             "--lowest applies to a coefficient list, not to a polynomial in z")
        terms, form = laurent_terms(reader.exact("--mask", symbols={"z": Z}), where), "symbol"
    terms = _checked_mask(terms, where)
    if parameter is None:
        bad = _first_irrational(terms)
        if bad is not None:
            raise InputError(where, f"coefficient of z^{bad[0]} is not an exact rational: {bad[1]}")
    else:
        _check_polynomial_coefficients(terms, params[parameter].symbol, where)
    return Scheme("command-line", "command line", arity, terms, params, form, COMMAND_LINE.file)


def _check_polynomial_coefficients(mask: Mask, t: sympy.Symbol, where: Where) -> None:
    """Every coefficient must be a polynomial in t over Q (a family the analysis can certify)."""
    for i, c in sorted(mask.items()):
        try:
            poly = sympy.Poly(sympy.expand(c), t)
        except sympy.PolynomialError:
            raise InputError(where, f"coefficient of z^{i} is not a polynomial in {t}") from None
        if not all(v.is_Rational for v in poly.all_coeffs()):
            raise InputError(where, f"coefficient of z^{i} is not a polynomial in {t} over Q")


# --------------------------------------------------------------------------- files
def _read_toml(path: Path, display: str) -> dict[str, Any]:
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise InputError(Where(display), "no such file") from None
    except IsADirectoryError:
        raise InputError(Where(display), "is a directory, not a scheme file") from None
    except OSError as err:
        raise InputError(Where(display), f"cannot read: {err.strerror}") from None
    if len(data) > MAX_FILE_BYTES:
        raise InputError(Where(display), f"file larger than {MAX_FILE_BYTES} bytes")
    try:
        doc = tomllib.loads(data.decode("utf-8"))
    except UnicodeDecodeError:
        raise InputError(Where(display), "not UTF-8 text") from None
    except tomllib.TOMLDecodeError as err:
        raise InputError(Where(display), f"malformed TOML: {err}") from None
    except RecursionError:           # tomllib recurses once per level of [[[...]]] or {a = {...}}
        raise InputError(Where(display), f"arrays or tables nested too deeply (more than "
                         f"{MAX_NESTING} levels)") from None
    if _nesting(doc) > MAX_NESTING:  # later stages (and the JSON writer) recurse too
        raise InputError(Where(display), f"arrays or tables nested more than {MAX_NESTING} levels deep")
    return doc


def _nesting(value: Any) -> int:
    """Depth of nested arrays and tables, without recursion."""
    deepest, stack = 0, [(value, 1)]
    while stack:
        item, depth = stack.pop()
        deepest = max(deepest, depth)
        if isinstance(item, dict):
            stack.extend((v, depth + 1) for v in item.values())
        elif isinstance(item, list):
            stack.extend((v, depth + 1) for v in item)
    return deepest


def _read_schemes(data: dict[str, Any], display: str) -> dict[str, Scheme]:
    table = data.get("schemes", {})
    if not isinstance(table, dict):
        raise InputError(Where(display, field="schemes"), "expected a table of schemes")
    return {key: _read_scheme(key, spec, display) for key, spec in table.items()}


def load_catalogue(path: Path, display: str, _stack: tuple[Path, ...] = ()) -> dict[str, Scheme]:
    """The schemes of a catalogue file (and of the files it includes); ``_stack``: the including files."""
    data = _read_toml(path, display)
    unknown = sorted(set(data) - {"catalogue", "schemes", "include"})
    if unknown:
        raise InputError(Where(display, field=unknown[0]), "unknown top-level field in a catalogue file")
    if "catalogue" in data:
        meta = ValueReader(data["catalogue"], Where(display, field="catalogue"))
        meta.string("title", required=False)
        meta.string("note", required=False)
        meta.finish()
    schemes = _included(data, path, display, _stack)
    for key, s in _read_schemes(data, display).items():
        if key in schemes:
            raise InputError(Where(display, scheme=key), "scheme defined twice")
        schemes[key] = s
    return schemes


def _included(data: dict[str, Any], path: Path, display: str, stack: tuple[Path, ...]) -> dict[str, Scheme]:
    includes = data.get("include", [])
    if not isinstance(includes, list) or not all(isinstance(i, str) for i in includes):
        raise InputError(Where(display, field="include"), "expected an array of relative file paths")
    schemes: dict[str, Scheme] = {}
    for inc in includes:
        target = (path.parent / inc).resolve()
        if target in stack or target == path.resolve():
            raise InputError(Where(display, field="include"), f"circular include of {inc!r}")
        if not target.exists():
            raise InputError(Where(display, field="include"), f"included file {inc!r} not found")
        for key, s in load_catalogue(target, inc, stack + (path.resolve(),)).items():
            if key in schemes:
                raise InputError(Where(display, field="include"), f"scheme {key!r} defined twice")
            schemes[key] = s
    return schemes


def load_paper(path: str | Path) -> Paper:
    """Load and validate one paper's scheme file (claims' stated fields are validated by kind later).

    A file whose expressions take longer than MAX_LOAD_SECONDS to expand is bad input
    (POSIX only, see :mod:`verify.core.limits`).
    """
    path = Path(path)
    try:
        with time_limit(MAX_LOAD_SECONDS):
            return _load_paper(path, path.name)
    except TimeLimitExceeded:
        raise InputError(Where(path.name), f"loading took longer than {MAX_LOAD_SECONDS} s: an "
                         "expression is too expensive to expand (simplify it)") from None


def _load_paper(path: Path, display: str) -> Paper:
    data = _read_toml(path, display)
    unknown = sorted(set(data) - {"paper", "include", "schemes", "claims"})
    if unknown:
        raise InputError(Where(display, field=unknown[0]), "unknown top-level field")
    if "paper" not in data:
        raise InputError(Where(display, field="paper"), "missing [paper] table")
    meta = ValueReader(data["paper"], Where(display, field="paper"))
    pid = meta.string("id")
    title = meta.string("title")
    source = meta.string("source")
    authors = meta.string_list("authors", required=False) or []
    year = meta.integer("year", required=False)
    venue = meta.string("venue", required=False, default="")
    note = meta.string("note", required=False, default="")
    meta.finish()
    schemes = _included(data, path, display, ())
    for key, s in _read_schemes(data, display).items():
        if key in schemes:
            raise InputError(Where(display, scheme=key), "scheme defined both here and in an included file")
        schemes[key] = s
    raw_claims = data.get("claims", [])
    if not isinstance(raw_claims, list):
        raise InputError(Where(display, field="claims"), "expected an array of claim tables ([[claims]])")
    claims: list[Claim] = []
    ids: set[str] = set()
    for n, table in enumerate(raw_claims):
        claim = read_claim(n, table, display, schemes)
        if claim.id in ids:
            raise InputError(claim.where("id"), "duplicate claim id")
        ids.add(claim.id)
        claims.append(claim)
    for claim in claims:
        for dep in claim.depends_on:
            if dep not in ids:
                raise InputError(claim.where("depends_on"), f"unknown claim {dep!r}")
            if dep == claim.id:
                raise InputError(claim.where("depends_on"), "a claim cannot depend on itself")
    return Paper(pid, title, tuple(authors), year, venue, source, display, schemes, claims, note)
