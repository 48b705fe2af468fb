"""Parameters, helper functions and the symbol -> Laurent algebra of a scheme table.

A scheme's parameters become real sympy symbols, its helper functions (Lagrange, B-spline,
trigonometric B-spline, named expressions) callables for the expression parser; a symbol
a(z) written as an expression in z is split into its Laurent coefficients, through exact
flint arithmetic when the coefficients are rational (:func:`laurent_terms`).

>>> from verify.core.expr import parse_expr_safe
>>> laurent_terms(parse_expr_safe("(1 + z)^2/(2*z)", {"z": Z}), Where("x.toml"))
{-1: 1/2, 0: 1, 1: 1/2}
"""
from __future__ import annotations

import re
from typing import Callable

import sympy

from .errors import InputError, Where
from .expr import BUILTIN_CONSTANTS, BUILTIN_FUNCTIONS
from .laurent import Laurent, to_fmpq
from .reader import Symbols, ValueReader, parse_domain
from .scheme import (
    Parameter,
    bspline_function,
    expression_function,
    lagrange_function,
    trig_bspline_function,
)

__all__ = ["Z", "IDENT", "RESERVED", "MAX_INDEX", "MAX_SPAN", "allowed_name", "read_parameters",
           "read_functions", "laurent_terms"]

Z = sympy.Symbol("z")
IDENT = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
RESERVED = {"z"} | set(BUILTIN_CONSTANTS) | set(BUILTIN_FUNCTIONS)
MAX_INDEX = 100_000          # |mask index|, |rule offset|, |power of z|: keeps masks small
MAX_SPAN = 1000              # last - first index of a mask
MAX_TRIG_ORDER = 12          # the recurrence doubles its terms with every order
MAX_BSPLINE_DEGREE = 15


def allowed_name(name: str) -> bool:
    """May ``name`` name a parameter, level, function or weight (before checking clashes)?

    >>> allowed_name("w"), allowed_name("pi"), allowed_name("z"), allowed_name("2w")
    (True, False, False, False)
    """
    return bool(IDENT.match(name)) and name not in RESERVED


def read_parameters(reader: ValueReader) -> dict[str, Parameter]:
    """The [parameters] table: name -> Parameter with a real symbol and an optional domain."""
    table = reader.table_of("parameters") or {}
    params = {}
    for name, spec in table.items():
        where = reader.where.at(f"parameters.{name}")
        if not allowed_name(name):
            raise InputError(where, f"parameter name {name!r} is not allowed (reserved or not an identifier)")
        sub = ValueReader(spec, where)
        domain_text = sub.raw("domain")
        domain = parse_domain(domain_text, where.at("domain")) if domain_text is not None else None
        note = sub.string("note", required=False, default="")
        sub.finish()
        params[name] = Parameter(name, sympy.Symbol(name, real=True), domain, note)
    return params


def read_functions(reader: ValueReader, symbols: Symbols) -> dict[str, Callable]:
    """The [functions] table: name -> callable the expression parser may call."""
    table = reader.table_of("functions") or {}
    functions: dict[str, Callable] = {}
    for name, spec in table.items():
        where = reader.where.at(f"functions.{name}")
        if not allowed_name(name) or name in symbols:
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
            if degree > MAX_BSPLINE_DEGREE:
                raise InputError(where.at("degree"), f"degree above {MAX_BSPLINE_DEGREE} is not supported")
            functions[name] = bspline_function(degree)
        elif kind == "lagrange":
            nodes = sub.integer_list("nodes", min_length=2)
            if len(set(nodes)) != len(nodes):
                raise InputError(where.at("nodes"), "nodes must be distinct")
            functions[name] = lagrange_function(nodes)
        else:
            args = sub.string_list("arguments")
            for a in args:
                if not allowed_name(a):
                    raise InputError(where.at("arguments"), f"argument name {a!r} is not allowed")
            arg_symbols = {a: sympy.Symbol(a) for a in args}
            body = sub.exact("expression", symbols=arg_symbols)
            functions[name] = expression_function(name, list(arg_symbols.values()), body)
        sub.finish()
    return functions


def _z_degrees(expr: sympy.Expr) -> tuple[int, int] | None:
    """Bounds (lowest, highest) on the powers of z in expr, before expanding; None if unknown."""
    if not expr.has(Z):
        return 0, 0
    if expr == Z:
        return 1, 1
    if expr.is_Add or expr.is_Mul:
        parts = []
        for arg in expr.args:
            part = _z_degrees(arg)
            if part is None:
                return None
            parts.append(part)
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


def _flint_laurent(expr: sympy.Expr) -> Laurent:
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
