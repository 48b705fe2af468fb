"""The value reader: typed fields of a TOML table, each error naming the field.

This is the one place that reads a table's fields (scheme tables in the loader, ``stated``
tables in the claim kinds).  A number or formula goes through the whitelist parser of
:mod:`verify.core.expr`; a float where an exact value is needed is an error; a field the
reader was not asked for is an error too (:meth:`ValueReader.finish`).

>>> r = ValueReader({"arity": 2, "w": "1/16"}, Where("x.toml", scheme="s"))
>>> r.integer("arity"), r.exact("w")
(2, 1/16)
>>> r.finish()
>>> ValueReader({"arity": 2.0}, Where("x.toml", scheme="s")).integer("arity")
Traceback (most recent call last):
...
verify.core.errors.InputError: x.toml: scheme s: field 'arity': expected an integer, got a float
"""
from __future__ import annotations

from typing import Any, Callable, Collection, Literal, Mapping, overload

import sympy

from .errors import InputError, Where
from .expr import ExprError, PrintedDecimal, parse_expr_safe, parse_list_safe, parse_printed_decimal
from .scheme import Domain

__all__ = ["ValueReader", "exact_value", "parse_domain", "require_rational", "type_name",
           "FLOAT_HINT", "FLOAT_HINT_APPROX"]

FLOAT_HINT = ("a float where an exact value is needed: write it as a fraction in a string "
              "(\"1/50\")")
FLOAT_HINT_APPROX = FLOAT_HINT + " or, for a printed decimal, as {approx = \"0.02\"}"

Symbols = Mapping[str, sympy.Basic]
Functions = Mapping[str, Callable]


def type_name(value: object) -> str:
    """The TOML name of a value's type, for error messages.

    >>> type_name(1.5), type_name([]), type_name({})
    ('float', 'array', 'table')
    """
    return {bool: "boolean", int: "integer", float: "float", str: "string", list: "array",
            dict: "table"}.get(type(value), type(value).__name__)


def exact_value(value: object, where: Where, symbols: Symbols | None = None,
                functions: Functions | None = None) -> sympy.Expr:
    """An exact number or formula from a TOML value (integer or expression string).

    >>> exact_value("pi/3", Where("x.toml"))
    pi/3
    """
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
    raise InputError(where, f"expected a number or an expression string, got {type_name(value)}")


def require_rational(value: object, where: Where) -> None:
    """Raise unless ``value`` is a sympy Rational."""
    if not getattr(value, "is_Rational", False):
        raise InputError(where, f"expected an exact rational number, got {value}")


def parse_domain(value: object, where: Where, symbols: Symbols | None = None) -> Domain:
    """'(0, 1/50)', '[0, 1]', '(0, pi/3]' -> Domain.

    >>> print(parse_domain("(0, pi/3]", Where("x.toml")))
    (0, pi/3]
    """
    if not isinstance(value, str):
        raise InputError(where, f"expected an interval string such as \"(0, 1/50)\", got {type_name(value)}")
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
    """Typed access to a TOML table; every error names the field; unknown keys are errors.

    A getter with ``required=True`` (the default) or a non-None ``default`` never returns
    None; the overloads tell the type checker so.
    """

    def __init__(self, table: object, where: Where, symbols: Symbols | None = None,
                 functions: Functions | None = None):
        if not isinstance(table, dict):
            raise InputError(where, f"expected a table, got {type_name(table)}")
        self.table: dict[str, Any] = table
        self.where = where
        self.symbols: Symbols = symbols or {}
        self.functions: Functions = functions or {}
        self.used: set[str] = set()

    def has(self, key: str) -> bool:
        return key in self.table

    def raw(self, key: str, default: Any = None) -> Any:
        self.used.add(key)
        return self.table.get(key, default)

    def _get(self, key: str, required: bool) -> Any:
        self.used.add(key)
        if key not in self.table:
            if required:
                raise InputError(self.where.at(key), "missing required field")
            return None
        return self.table[key]

    @overload
    def string(self, key: str, required: Literal[True] = ..., default: None = ...,
               choices: Collection[str] | None = ...) -> str: ...
    @overload
    def string(self, key: str, required: bool = ..., *, default: str,
               choices: Collection[str] | None = ...) -> str: ...
    @overload
    def string(self, key: str, required: bool = ..., default: str | None = ...,
               choices: Collection[str] | None = ...) -> str | None: ...

    def string(self, key: str, required: bool = True, default: str | None = None,
               choices: Collection[str] | None = None) -> str | None:
        value = self._get(key, required)
        if value is None:
            return default
        if not isinstance(value, str):
            raise InputError(self.where.at(key), f"expected a string, got {type_name(value)}")
        if choices is not None and value not in choices:
            raise InputError(self.where.at(key),
                             f"unknown value {value!r}; expected one of: {', '.join(sorted(choices))}")
        return value

    @overload
    def integer(self, key: str, required: Literal[True] = ..., default: None = ...,
                minimum: int | None = ..., maximum: int | None = ...) -> int: ...
    @overload
    def integer(self, key: str, required: bool = ..., *, default: int,
                minimum: int | None = ..., maximum: int | None = ...) -> int: ...
    @overload
    def integer(self, key: str, required: bool = ..., default: int | None = ...,
                minimum: int | None = ..., maximum: int | None = ...) -> int | None: ...

    def integer(self, key: str, required: bool = True, default: int | None = None,
                minimum: int | None = None, maximum: int | None = None) -> int | None:
        value = self._get(key, required)
        if value is None:
            return default
        if isinstance(value, float):
            raise InputError(self.where.at(key), "expected an integer, got a float")
        if isinstance(value, bool) or not isinstance(value, int):
            raise InputError(self.where.at(key), f"expected an integer, got {type_name(value)}")
        if minimum is not None and value < minimum:
            raise InputError(self.where.at(key), f"must be >= {minimum}, got {value}")
        if maximum is not None and value > maximum:
            raise InputError(self.where.at(key), f"must be <= {maximum}, got {value}")
        return value

    @overload
    def boolean(self, key: str, required: Literal[True] = ..., default: None = ...) -> bool: ...
    @overload
    def boolean(self, key: str, required: bool = ..., *, default: bool) -> bool: ...
    @overload
    def boolean(self, key: str, required: bool = ..., default: bool | None = ...) -> bool | None: ...

    def boolean(self, key: str, required: bool = True, default: bool | None = None) -> bool | None:
        value = self._get(key, required)
        if value is None:
            return default
        if not isinstance(value, bool):
            raise InputError(self.where.at(key), f"expected true or false, got {type_name(value)}")
        return value

    @overload
    def exact(self, key: str, required: Literal[True] = ..., default: None = ...,
              symbols: Symbols | None = ..., rational: bool = ...) -> sympy.Expr: ...
    @overload
    def exact(self, key: str, required: bool = ..., *, default: sympy.Expr,
              symbols: Symbols | None = ..., rational: bool = ...) -> sympy.Expr: ...
    @overload
    def exact(self, key: str, required: bool = ..., default: sympy.Expr | None = ...,
              symbols: Symbols | None = ..., rational: bool = ...) -> sympy.Expr | None: ...

    def exact(self, key: str, required: bool = True, default: sympy.Expr | None = None,
              symbols: Symbols | None = None, rational: bool = False) -> sympy.Expr | None:
        value = self._get(key, required)
        if value is None:
            return default
        result = exact_value(value, self.where.at(key), {**self.symbols, **(symbols or {})},
                             self.functions)
        if rational:
            require_rational(result, self.where.at(key))
        return result

    @overload
    def number(self, key: str, required: Literal[True] = ..., default: None = ...,
               rational: bool = ...) -> sympy.Expr | PrintedDecimal: ...
    @overload
    def number(self, key: str, required: bool = ..., default: Any = ...,
               rational: bool = ...) -> Any: ...

    def number(self, key: str, required: bool = True, default: Any = None, rational: bool = False) -> Any:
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
            require_rational(result, self.where.at(key))
        elif not (result.is_number and result.is_real):
            raise InputError(self.where.at(key), f"expected a real number, got {result}")
        return result

    @overload
    def exact_list(self, key: str, required: Literal[True] = ..., symbols: Symbols | None = ...,
                   min_length: int = ..., rational: bool = ...) -> list[sympy.Expr]: ...
    @overload
    def exact_list(self, key: str, required: bool = ..., symbols: Symbols | None = ...,
                   min_length: int = ..., rational: bool = ...) -> list[sympy.Expr] | None: ...

    def exact_list(self, key: str, required: bool = True, symbols: Symbols | None = None,
                   min_length: int = 0, rational: bool = False) -> list[sympy.Expr] | None:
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
            raise InputError(where, f"expected an array or a list expression, got {type_name(value)}")
        if len(items) < min_length:
            raise InputError(where, f"expected at least {min_length} value(s), got {len(items)}")
        if rational:
            for i, item in enumerate(items):
                require_rational(item, where.at(f"[{i}]"))
        return items

    @overload
    def integer_list(self, key: str, required: Literal[True] = ..., min_length: int = ...) -> list[int]: ...
    @overload
    def integer_list(self, key: str, required: bool = ..., min_length: int = ...) -> list[int] | None: ...

    def integer_list(self, key: str, required: bool = True, min_length: int = 0) -> list[int] | None:
        value = self._get(key, required)
        if value is None:
            return None
        where = self.where.at(key)
        if not isinstance(value, list):
            raise InputError(where, f"expected an array of integers, got {type_name(value)}")
        for i, v in enumerate(value):
            if isinstance(v, bool) or not isinstance(v, int):
                raise InputError(where.at(f"[{i}]"), f"expected an integer, got {type_name(v)}")
        if len(value) < min_length:
            raise InputError(where, f"expected at least {min_length} value(s), got {len(value)}")
        return list(value)

    @overload
    def string_list(self, key: str, required: Literal[True] = ...) -> list[str]: ...
    @overload
    def string_list(self, key: str, required: bool = ...) -> list[str] | None: ...

    def string_list(self, key: str, required: bool = True) -> list[str] | None:
        value = self._get(key, required)
        if value is None:
            return None
        where = self.where.at(key)
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            raise InputError(where, "expected an array of strings")
        return list(value)

    @overload
    def table_of(self, key: str, required: Literal[True]) -> dict[str, Any]: ...
    @overload
    def table_of(self, key: str, required: bool = ...) -> dict[str, Any] | None: ...

    def table_of(self, key: str, required: bool = False) -> dict[str, Any] | None:
        value = self._get(key, required)
        if value is None:
            return None
        if not isinstance(value, dict):
            raise InputError(self.where.at(key), f"expected a table, got {type_name(value)}")
        return value

    @overload
    def sub(self, key: str, required: Literal[True] = ...) -> ValueReader: ...
    @overload
    def sub(self, key: str, required: bool = ...) -> ValueReader | None: ...

    def sub(self, key: str, required: bool = True) -> ValueReader | None:
        value = self.table_of(key, required)
        if value is None:
            return None
        return ValueReader(value, self.where.at(key), self.symbols, self.functions)

    def finish(self) -> None:
        unknown = sorted(set(self.table) - self.used)
        if unknown:
            raise InputError(self.where.at(unknown[0]), "unknown field")
