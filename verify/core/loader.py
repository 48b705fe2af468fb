"""The scheme-file loader: TOML (stdlib tomllib) -> Paper, with errors that name the field.

The file format is documented in docs/scheme-files.md.  Every string that stands for a
number or formula goes through the whitelist parser of :mod:`verify.core.expr`; nothing
in a file is evaluated as code.  Schemes may come from included catalogue files.
"""
from __future__ import annotations

import re
import tomllib
from pathlib import Path
from typing import Callable, Mapping

import sympy

from .errors import InputError, Where
from .expr import (
    BUILTIN_CONSTANTS,
    BUILTIN_FUNCTIONS,
    ExprError,
    parse_expr_safe,
    parse_list_safe,
    parse_printed_decimal,
)
from .laurent import Laurent, to_fmpq
from .limits import TimeLimitExceeded, time_limit
from .scheme import (
    Claim,
    Domain,
    Paper,
    Parameter,
    Reading,
    Rule,
    Scheme,
    bspline_function,
    expression_function,
    lagrange_function,
    trig_bspline_function,
)

__all__ = ["load_paper", "exact_value", "parse_domain", "ValueReader", "Z"]

Z = sympy.Symbol("z")
_IDENT = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
RESERVED = {"z"} | set(BUILTIN_CONSTANTS) | set(BUILTIN_FUNCTIONS)
MAX_FILE_BYTES = 2_000_000     # a paper with every claim is about 50 kB
MAX_ARITY = 1000
MAX_INDEX = 100_000          # |mask index|, |rule offset|, |power of z|: keeps masks small
MAX_SPAN = 1000              # last - first index of a mask
MAX_TRIG_ORDER = 12          # the recurrence doubles its terms with every order
MAX_WEIGHTS = 200
MAX_NESTING = 32             # arrays and tables inside each other; real files need about 7
MAX_LOAD_SECONDS = 60        # loading one file (with its includes); normal files take < 1 s

FLOAT_HINT = ("a float where an exact value is needed: write it as a fraction in a string "
              "(\"1/50\")")
FLOAT_HINT_APPROX = FLOAT_HINT + " or, for a printed decimal, as {approx = \"0.02\"}"


def _type_name(value) -> str:
    return {bool: "boolean", int: "integer", float: "float", str: "string", list: "array",
            dict: "table"}.get(type(value), type(value).__name__)


def exact_value(value, where: Where, symbols=None, functions=None) -> sympy.Expr:
    """An exact number or formula from a TOML value (integer or expression string)."""
    if isinstance(value, bool):
        raise InputError(where, "expected a number, got a boolean")
    if isinstance(value, int):
        return sympy.Integer(value)
    if isinstance(value, float):
        raise InputError(where, FLOAT_HINT)
    if isinstance(value, str):
        try:
            return parse_expr_safe(value, symbols, functions)
        except ExprError as err:
            raise InputError(where, str(err)) from None
    raise InputError(where, f"expected a number or an expression string, got {_type_name(value)}")


def _require_rational(value, where: Where):
    if not getattr(value, "is_Rational", False):
        raise InputError(where, f"expected an exact rational number, got {value}")


def parse_domain(value, where: Where, symbols=None) -> Domain:
    """'(0, 1/50)', '[0, 1]', '(0, pi/3]' -> Domain."""
    if not isinstance(value, str):
        raise InputError(where, f"expected an interval string such as \"(0, 1/50)\", got {_type_name(value)}")
    text = value.strip()
    commas, depth = [], 0
    for i, ch in enumerate(text[1:-1]):
        depth += (ch == "(") - (ch == ")")
        if ch == "," and depth == 0:
            commas.append(i)
    if len(text) < 5 or text[0] not in "([" or text[-1] not in ")]" or len(commas) != 1:
        raise InputError(where, f"expected an interval such as \"(0, 1/50)\" or \"[0, pi/3)\", got {value!r}")
    lo_text, hi_text = text[1:1 + commas[0]], text[2 + commas[0]:-1]
    lo = exact_value(lo_text, where, symbols)
    hi = exact_value(hi_text, where, symbols)
    if not (lo.is_number and hi.is_number and lo.is_real and hi.is_real):
        raise InputError(where, "interval bounds must be real numbers")
    try:
        empty = bool(lo > hi)
    except TypeError:
        raise InputError(where, f"cannot decide whether {lo} <= {hi}: give simpler bounds") from None
    if empty:
        raise InputError(where, f"empty interval: lower bound {lo} exceeds upper bound {hi}")
    lower_closed, upper_closed = text[0] == "[", text[-1] == "]"
    if bool(sympy.simplify(lo - hi) == 0) and not (lower_closed and upper_closed):
        # a statement over an empty set is vacuous: never a verdict about a scheme
        raise InputError(where, f"empty interval {value!r}: a single value is written [{lo_text.strip()}, "
                                f"{hi_text.strip()}]")
    return Domain(lo, hi, lower_closed, upper_closed)


class ValueReader:
    """Typed access to a TOML table; every error names the field; unknown keys are errors."""

    def __init__(self, table, where: Where, symbols=None, functions=None):
        if not isinstance(table, dict):
            raise InputError(where, f"expected a table, got {_type_name(table)}")
        self.table = table
        self.where = where
        self.symbols = symbols or {}
        self.functions = functions or {}
        self.used: set[str] = set()

    def has(self, key) -> bool:
        return key in self.table

    def raw(self, key, default=None):
        self.used.add(key)
        return self.table.get(key, default)

    def _get(self, key, required):
        self.used.add(key)
        if key not in self.table:
            if required:
                raise InputError(self.where.at(key), "missing required field")
            return None
        return self.table[key]

    def string(self, key, required=True, default=None, choices=None) -> str | None:
        value = self._get(key, required)
        if value is None:
            return default
        if not isinstance(value, str):
            raise InputError(self.where.at(key), f"expected a string, got {_type_name(value)}")
        if choices is not None and value not in choices:
            raise InputError(self.where.at(key),
                             f"unknown value {value!r}; expected one of: {', '.join(sorted(choices))}")
        return value

    def integer(self, key, required=True, default=None, minimum=None, maximum=None) -> int | None:
        value = self._get(key, required)
        if value is None:
            return default
        if isinstance(value, float):
            raise InputError(self.where.at(key), "expected an integer, got a float")
        if isinstance(value, bool) or not isinstance(value, int):
            raise InputError(self.where.at(key), f"expected an integer, got {_type_name(value)}")
        if minimum is not None and value < minimum:
            raise InputError(self.where.at(key), f"must be >= {minimum}, got {value}")
        if maximum is not None and value > maximum:
            raise InputError(self.where.at(key), f"must be <= {maximum}, got {value}")
        return value

    def boolean(self, key, required=True, default=None) -> bool | None:
        value = self._get(key, required)
        if value is None:
            return default
        if not isinstance(value, bool):
            raise InputError(self.where.at(key), f"expected true or false, got {_type_name(value)}")
        return value

    def exact(self, key, required=True, default=None, symbols=None,
              rational=False) -> sympy.Expr | None:
        value = self._get(key, required)
        if value is None:
            return default
        result = exact_value(value, self.where.at(key), {**self.symbols, **(symbols or {})},
                             self.functions)
        if rational:
            _require_rational(result, self.where.at(key))
        return result

    def number(self, key, required=True, default=None, rational=False):
        """An exact value, or a printed decimal written as {approx = "5.75"}.

        ``rational``: the quantity it is compared with is rational, so the value must be.
        """
        value = self._get(key, required)
        if value is None:
            return default
        if isinstance(value, float):
            raise InputError(self.where.at(key), FLOAT_HINT_APPROX)
        if isinstance(value, dict):
            sub = ValueReader(value, self.where.at(key))
            text = sub.string("approx")
            sub.finish()
            try:
                return parse_printed_decimal(text)
            except ExprError as err:
                raise InputError(self.where.at(key).at("approx"), str(err)) from None
        result = exact_value(value, self.where.at(key), self.symbols, self.functions)
        if rational:
            _require_rational(result, self.where.at(key))
        elif not (result.is_number and result.is_real):
            raise InputError(self.where.at(key), f"expected a real number, got {result}")
        return result

    def exact_list(self, key, required=True, symbols=None, min_length=0,
                   rational=False) -> list | None:
        """An array of exact values, or one string list expression such as "[1, 2, 1]/4"."""
        value = self._get(key, required)
        if value is None:
            return None
        where = self.where.at(key)
        syms = {**self.symbols, **(symbols or {})}
        if isinstance(value, str):
            try:
                items = parse_list_safe(value, syms, self.functions)
            except ExprError as err:
                raise InputError(where, str(err)) from None
        elif isinstance(value, list):
            items = [exact_value(v, where.at(f"[{i}]"), syms, self.functions)
                     for i, v in enumerate(value)]
        else:
            raise InputError(where, f"expected an array or a list expression, got {_type_name(value)}")
        if len(items) < min_length:
            raise InputError(where, f"expected at least {min_length} value(s), got {len(items)}")
        if rational:
            for i, item in enumerate(items):
                _require_rational(item, where.at(f"[{i}]"))
        return items

    def integer_list(self, key, required=True, min_length=0) -> list[int] | None:
        value = self._get(key, required)
        if value is None:
            return None
        where = self.where.at(key)
        if not isinstance(value, list):
            raise InputError(where, f"expected an array of integers, got {_type_name(value)}")
        for i, v in enumerate(value):
            if isinstance(v, bool) or not isinstance(v, int):
                raise InputError(where.at(f"[{i}]"), f"expected an integer, got {_type_name(v)}")
        if len(value) < min_length:
            raise InputError(where, f"expected at least {min_length} value(s), got {len(value)}")
        return list(value)

    def string_list(self, key, required=True) -> list[str] | None:
        value = self._get(key, required)
        if value is None:
            return None
        where = self.where.at(key)
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise InputError(where, "expected an array of strings")
        return list(value)

    def table_of(self, key, required=False) -> dict | None:
        value = self._get(key, required)
        if value is None:
            return None
        if not isinstance(value, dict):
            raise InputError(self.where.at(key), f"expected a table, got {_type_name(value)}")
        return value

    def sub(self, key, required=True) -> "ValueReader | None":
        value = self.table_of(key, required)
        if value is None:
            return None
        return ValueReader(value, self.where.at(key), self.symbols, self.functions)

    def finish(self):
        unknown = sorted(set(self.table) - self.used)
        if unknown:
            raise InputError(self.where.at(unknown[0]), "unknown field")


# --------------------------------------------------------------------------- schemes
def _read_parameters(reader: ValueReader) -> dict[str, Parameter]:
    table = reader.table_of("parameters") or {}
    params = {}
    for name, spec in table.items():
        where = reader.where.at(f"parameters.{name}")
        if not _IDENT.match(name) or name in RESERVED:
            raise InputError(where, f"parameter name {name!r} is not allowed (reserved or not an identifier)")
        sub = ValueReader(spec, where)
        domain_text = sub.raw("domain")
        domain = parse_domain(domain_text, where.at("domain")) if domain_text is not None else None
        note = sub.string("note", required=False, default="")
        sub.finish()
        params[name] = Parameter(name, sympy.Symbol(name, real=True), domain, note)
    return params


def _read_functions(reader: ValueReader, symbols) -> dict[str, Callable]:
    table = reader.table_of("functions") or {}
    functions = {}
    for name, spec in table.items():
        where = reader.where.at(f"functions.{name}")
        if not _IDENT.match(name) or name in RESERVED or name in symbols:
            raise InputError(where, f"function name {name!r} is not allowed (reserved, taken or not an identifier)")
        sub = ValueReader(spec, where, symbols, functions)
        kind = sub.string("kind", choices={"lagrange", "expression", "bspline", "trig-bspline"})
        if kind == "trig-bspline":
            order = sub.integer("order", minimum=1)
            if order > MAX_TRIG_ORDER:
                raise InputError(where.at("order"), f"order above {MAX_TRIG_ORDER} is not supported")
            functions[name] = trig_bspline_function(order)
        elif kind == "bspline":
            degree = sub.integer("degree", minimum=0)
            if degree > 15:
                raise InputError(where.at("degree"), "degree above 15 is not supported")
            functions[name] = bspline_function(degree)
        elif kind == "lagrange":
            nodes = sub.integer_list("nodes", min_length=2)
            if len(set(nodes)) != len(nodes):
                raise InputError(where.at("nodes"), "nodes must be distinct")
            functions[name] = lagrange_function(nodes)
        else:
            args = sub.string_list("arguments")
            for a in args:
                if not _IDENT.match(a) or a in RESERVED:
                    raise InputError(where.at("arguments"), f"argument name {a!r} is not allowed")
            arg_symbols = {a: sympy.Symbol(a) for a in args}
            body = sub.exact("expression", symbols=arg_symbols)
            functions[name] = expression_function(name, list(arg_symbols.values()), body)
        sub.finish()
    return functions


def _z_degrees(expr) -> tuple[int, int] | None:
    """Bounds (lowest, highest) on the powers of z in expr, before expanding; None if unknown."""
    if not expr.has(Z):
        return 0, 0
    if expr == Z:
        return 1, 1
    if expr.is_Add or expr.is_Mul:
        parts = [_z_degrees(a) for a in expr.args]
        if any(p is None for p in parts):
            return None
        if expr.is_Add:
            return min(p[0] for p in parts), max(p[1] for p in parts)
        return sum(p[0] for p in parts), sum(p[1] for p in parts)
    if expr.is_Pow and expr.exp.is_Integer:
        base, n = _z_degrees(expr.base), int(expr.exp)
        if base is None or (n < 0 and base[0] != base[1]):
            return None
        return (n * base[0], n * base[1]) if n >= 0 else (n * base[1], n * base[0])
    return None


class _NotRational(Exception):
    pass


def _flint_laurent(expr):
    """expr as an exact flint Laurent polynomial when it has rational coefficients only.

    sympy.expand of a product of large powers is slow (about 20 s for (1+z)^500 (1-z)^500);
    flint multiplies the same in microseconds.
    """
    if expr.is_Rational:
        return Laurent.monomial(0, to_fmpq(expr))
    if expr == Z:
        return Laurent.monomial(1)
    if expr.is_Add or expr.is_Mul:
        parts = [_flint_laurent(a) for a in expr.args]
        out = parts[0]
        for p in parts[1:]:
            out = out + p if expr.is_Add else out * p
        return out
    if expr.is_Pow and expr.exp.is_Integer:
        base, n = _flint_laurent(expr.base), int(expr.exp)
        if n >= 0:
            return base ** n
        if len(base.terms()) == 1:                  # a monomial c z^k: inverse c^-1 z^-k
            (k, c), = base.terms().items()
            return Laurent.monomial(k * n, (1 / c) ** -n)
    raise _NotRational


def laurent_terms(expr: sympy.Expr, where: Where) -> dict[int, sympy.Expr]:
    """Split an expression into {power of z: coefficient}; it must be a Laurent polynomial."""
    bounds = _z_degrees(expr)
    if bounds is not None:
        if max(abs(bounds[0]), abs(bounds[1])) > MAX_INDEX:
            raise InputError(where, f"a power of z beyond the limit {MAX_INDEX}")
        if bounds[1] - bounds[0] > MAX_SPAN:
            raise InputError(where, f"the symbol spans up to {bounds[1] - bounds[0] + 1} powers "
                             f"of z; at most {MAX_SPAN + 1} are supported")
        try:
            fast = _flint_laurent(expr)
        except _NotRational:
            pass
        else:
            return {i: sympy.Rational(int(c.p), int(c.q)) for i, c in fast.terms().items()}
    terms: dict[int, sympy.Expr] = {}
    for term in sympy.Add.make_args(sympy.expand(expr)):
        coeff, power = term.as_coeff_exponent(Z)
        if coeff.has(Z) or not power.is_Integer:
            raise InputError(where, f"not a Laurent polynomial in z (term {term})")
        if abs(power) > MAX_INDEX:
            raise InputError(where, f"power z^{power} beyond the limit {MAX_INDEX}")
        terms[int(power)] = terms.get(int(power), sympy.Integer(0)) + coeff
    return {i: c for i, c in terms.items() if c != 0}


def _read_scheme(key: str, table, file: str) -> Scheme:
    where = Where(file, scheme=key)
    if not _IDENT.match(key.replace("-", "_")):
        raise InputError(where, f"scheme key {key!r} must be an identifier (letters, digits, - and _)")
    reader = ValueReader(table, where)
    name = reader.string("name", required=False, default=key)
    arity = reader.integer("arity")
    if arity < 2:
        raise InputError(where.at("arity"), f"arity must be >= 2, got {arity}")
    if arity > MAX_ARITY:
        raise InputError(where.at("arity"), f"arity above {MAX_ARITY} is not supported")
    params = _read_parameters(reader)
    symbols = {p.name: p.symbol for p in params.values()}
    level = _read_level(reader, symbols)
    if level is not None:
        symbols[level.name] = level
    functions = _read_functions(reader, symbols)
    weights = _read_weights(reader, symbols, functions, level)
    reader.symbols, reader.functions = dict(symbols, **weights), functions
    forms = [f for f in ("mask", "symbol", "rules") if reader.has(f)]
    if len(forms) != 1:
        raise InputError(where, "give exactly one of 'mask', 'symbol' or 'rules'"
                         + (f" (found {', '.join(forms)})" if forms else ""))
    rules = None
    if forms[0] == "mask":
        sub = reader.sub("mask")
        lowest = sub.integer("lowest")
        if abs(lowest) > MAX_INDEX:
            raise InputError(sub.where.at("lowest"), f"beyond the limit {MAX_INDEX}")
        coeffs = sub.exact_list("coefficients", min_length=1)
        scale = sub.exact("scale", required=False, default=sympy.Integer(1))
        sub.finish()
        mask = {lowest + i: sympy.expand(c * scale) for i, c in enumerate(coeffs)}
    elif forms[0] == "symbol":
        expr = reader.exact("symbol", symbols={"z": Z})
        mask = laurent_terms(expr, where.at("symbol"))
    else:
        rules, mask = _read_rules(reader, arity)
    mask = {i: c for i, c in mask.items() if c != 0}
    if not mask:
        raise InputError(where.at(forms[0]), "the mask is empty or all zero")
    if max(mask) - min(mask) > MAX_SPAN:
        raise InputError(where.at(forms[0]), f"the mask spans {max(mask) - min(mask) + 1} indices; "
                         f"at most {MAX_SPAN + 1} are supported")
    if not params and level is None:
        for i, c in sorted(mask.items()):
            if not c.is_Rational and not sympy.simplify(c).is_Rational:
                raise InputError(where.at(forms[0]), f"coefficient a_{i} = {c} is not an exact "
                                 "rational number (masks without parameters must be rational)")
    note = reader.string("note", required=False, default="")
    citation = reader.string("citation", required=False, default="")
    reader.finish()
    return Scheme(key, name, arity, mask, params, forms[0], file, rules, note, citation,
                  level=level, weights=weights, functions=functions)


def _read_level(reader: ValueReader, symbols) -> sympy.Symbol | None:
    """The level variable of a non-stationary scheme: masks depend on k = 0, 1, 2, ..."""
    name = reader.string("level", required=False)
    if name is None:
        return None
    if not _IDENT.match(name) or name in RESERVED or name in symbols:
        raise InputError(reader.where.at("level"), f"level name {name!r} is not allowed "
                         "(reserved, a parameter, or not an identifier)")
    return sympy.Symbol(name, integer=True, nonnegative=True)


def _read_weights(reader: ValueReader, symbols, functions, level) -> dict[str, sympy.Expr]:
    """Named weights (eta0 = "T(...)"): their names may be used in the rules and claims."""
    table = reader.table_of("weights") or {}
    if table and level is None and not symbols:
        raise InputError(reader.where.at("weights"), "named weights need parameters or a level")
    if len(table) > MAX_WEIGHTS:
        raise InputError(reader.where.at("weights"), f"more than {MAX_WEIGHTS} weights")
    weights = {}
    for name, text in table.items():
        where = reader.where.at(f"weights.{name}")
        if not _IDENT.match(name) or name in RESERVED or name in symbols or name in functions:
            raise InputError(where, f"weight name {name!r} is not allowed (reserved, taken or "
                             "not an identifier)")
        weights[name] = exact_value(text, where, dict(symbols, **weights), functions)
    return weights


def _read_rules(reader: ValueReader, arity: int):
    where = reader.where.at("rules")
    raw = reader.raw("rules")
    if not isinstance(raw, list) or not raw:
        raise InputError(where, "expected a non-empty array of rule tables")
    rules, mask, seen = [], {}, set()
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


# --------------------------------------------------------------------------- claims
_CLAIM_FIELDS = {"id", "kind", "scheme", "location", "quote", "stated", "at", "domain",
                 "depends_on", "note", "interpretation", "reading", "readings"}


def _claim_target(reader: ValueReader, where: Where, schemes: Mapping[str, Scheme],
                  kind: str | None = None, scheme_key: str | None = None):
    """(kind, scheme key, stated, at, domain) of a claim or of one of its readings; a reading
    inherits kind and scheme from its claim unless it names its own."""
    kind = reader.string("kind", required=kind is None, default=kind)
    scheme_key = reader.string("scheme", required=False, default=scheme_key)
    scheme = None
    if scheme_key is not None:
        if scheme_key not in schemes:
            raise InputError(where.at("scheme"), f"unknown scheme {scheme_key!r}; "
                             f"known: {', '.join(sorted(schemes)) or 'none'}")
        scheme = schemes[scheme_key]
    stated = reader.table_of("stated", required=True)
    at, domain = {}, {}
    for field_name, target in (("at", at), ("domain", domain)):
        values = reader.table_of(field_name) or {}
        for pname, raw in values.items():
            fwhere = where.at(f"{field_name}.{pname}")
            if scheme is None or pname not in scheme.parameters:
                raise InputError(fwhere, f"unknown parameter {pname!r}"
                                 + (f" of scheme {scheme.key}" if scheme else " (the claim names no scheme)"))
            if field_name == "at":
                value = exact_value(raw, fwhere)
                if not value.is_number or not value.is_real:
                    raise InputError(fwhere, f"a parameter value must be a real number, got {value}")
                pdom = scheme.parameters[pname].domain
                try:
                    inside = pdom is None or pdom.contains(value)
                except TypeError:
                    raise InputError(fwhere, f"cannot decide whether {value} lies in the parameter's "
                                     f"domain {pdom}: give a simpler value") from None
                if not inside:
                    raise InputError(fwhere, f"value {value} lies outside the parameter's domain {pdom}")
                target[pname] = value
            else:
                target[pname] = parse_domain(raw, fwhere)
                pdom = scheme.parameters[pname].domain
                if pdom is not None and not _within(target[pname], pdom):
                    raise InputError(fwhere, f"the claimed range {target[pname]} is not inside the "
                                     f"parameter's domain {pdom}")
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


def _read_claim(n: int, table, file: str, schemes: Mapping[str, Scheme]) -> Claim:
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
    readings = []
    raw = reader.raw("readings")
    if raw is not None:
        if not isinstance(raw, list) or not raw:
            raise InputError(where.at("readings"), "expected a non-empty array of reading tables "
                             "{ name = ..., stated = { ... } }")
        names = set()
        for i, spec in enumerate(raw):
            rwhere = where.at(f"readings[{i}]")
            sub = ValueReader(spec, rwhere)
            name = sub.string("name")
            if not name.strip() or name in names:
                raise InputError(rwhere.at("name"), f"reading names must be non-empty and distinct, got {name!r}")
            names.add(name)
            if name == reading:
                raise InputError(rwhere.at("name"), "a reading of 'readings' must differ from the "
                                 "claim's own 'reading'")
            r_kind, r_scheme, r_stated, r_at, r_domain = _claim_target(
                sub, rwhere, schemes, kind, scheme_key)
            if r_scheme == scheme_key and not sub.has("at") and not sub.has("domain"):
                r_at, r_domain = at, domain          # the same object: the claim's parameters
            r_interpretation = _interpretation(sub, rwhere)
            sub.finish()
            readings.append(Reading(name, Claim(f"{cid} (reading '{name}')", r_kind, r_scheme, location,
                                                quote, r_stated, r_at, r_domain, (), "", file,
                                                r_interpretation)))
        if not reading.strip():
            raise InputError(where.at("reading"), "a claim with 'readings' names the reading its own "
                             "'stated' encodes (the one the paper's definitions give) in 'reading'")
    reader.finish()
    return Claim(cid, kind, scheme_key, location, quote, stated, at, domain, tuple(depends),
                 note, file, interpretation, reading, tuple(readings))


def _within(inner: Domain, outer: Domain) -> bool:
    try:
        lower_ok = bool(inner.lower > outer.lower) or (
            bool(inner.lower == outer.lower) and (outer.lower_closed or not inner.lower_closed))
        upper_ok = bool(inner.upper < outer.upper) or (
            bool(inner.upper == outer.upper) and (outer.upper_closed or not inner.upper_closed))
    except TypeError:
        return False
    return lower_ok and upper_ok


# --------------------------------------------------------------------------- files
def _read_toml(path: Path, display: str) -> dict:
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


def _nesting(value) -> int:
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


def _read_schemes(data: dict, display: str) -> dict[str, Scheme]:
    table = data.get("schemes", {})
    if not isinstance(table, dict):
        raise InputError(Where(display, field="schemes"), "expected a table of schemes")
    return {key: _read_scheme(key, spec, display) for key, spec in table.items()}


def load_catalogue(path: Path, display: str, _stack=()) -> dict[str, Scheme]:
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


def _included(data, path: Path, display: str, stack) -> dict[str, Scheme]:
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
    claims, ids = [], set()
    for n, table in enumerate(raw_claims):
        claim = _read_claim(n, table, display, schemes)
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
