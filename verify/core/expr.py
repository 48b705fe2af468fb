"""The whitelist expression parser: strings from scheme files -> sympy objects.

Nothing is evaluated as Python.  The string is parsed with :func:`ast.parse` and each
node is translated by hand; any node, name or function outside the whitelist is an
error.  Numbers are exact (``1/1296`` is a Rational); a float literal is rejected (write
it as a fraction, or as a printed decimal through :func:`parse_printed_decimal`).

``^`` is read as a power, as mathematicians write it.

>>> parse_expr_safe("-55/1296 + x^2", symbols={"x": sympy.Symbol("x")})
x**2 - 55/1296
>>> parse_expr_safe("__import__('os')")
Traceback (most recent call last):
...
verify.core.expr.ExprError: unknown function '__import__'
"""
from __future__ import annotations

import ast
import warnings
from dataclasses import dataclass
from decimal import Decimal, InvalidOperation
from typing import Callable, Mapping

import sympy

__all__ = ["ExprError", "parse_expr_safe", "parse_list_safe", "PrintedDecimal", "as_sympy",
           "parse_printed_decimal", "BUILTIN_FUNCTIONS", "Limits"]


class ExprError(ValueError):
    """A string that is not a well-formed, whitelisted exact expression."""


@dataclass(frozen=True)
class Limits:
    """Size limits that keep a hostile string from exhausting time or memory."""
    max_length: int = 20_000
    max_nodes: int = 5_000
    max_depth: int = 60
    max_int_digits: int = 300
    max_exponent: int = 1024
    max_size: int = 200_000      # estimated bits / terms of a power before it is built
    max_result_bits: int = 12_000  # numerator/denominator of any value: str() of ints stops at 4300 digits


DEFAULT_LIMITS = Limits()

BUILTIN_FUNCTIONS: dict[str, Callable] = {
    "sin": sympy.sin, "cos": sympy.cos, "tan": sympy.tan, "cot": sympy.cot,
    "sec": sympy.sec, "csc": sympy.csc, "sinh": sympy.sinh, "cosh": sympy.cosh,
    "tanh": sympy.tanh, "atan": sympy.atan, "sqrt": sympy.sqrt, "exp": sympy.exp, "log": sympy.log,
    "binomial": lambda n, k: _safe_binomial(n, k), "abs": sympy.Abs,
}
BUILTIN_CONSTANTS = {"pi": sympy.pi, "E": sympy.E}


@dataclass(frozen=True)
class PrintedDecimal:
    """A number as printed in a paper: it stands for every value that rounds to it."""
    text: str
    value: sympy.Rational
    radius: sympy.Rational

    def contains(self, exact) -> bool:
        """Does the exact rational ``exact`` round to the printed digits?"""
        exact = sympy.Rational(exact)
        return self.value - self.radius <= exact <= self.value + self.radius

    def __str__(self):
        return self.text


def as_sympy(value) -> sympy.Basic:
    """A number that is already exact (sympy object, int, Fraction, fmpz, fmpq) as a sympy object.
    Never a string: sympify would evaluate it as code (text goes through parse_expr_safe).

    >>> as_sympy(3), as_sympy(sympy.pi / 2)
    (3, pi/2)
    """
    if isinstance(value, sympy.Basic):
        return value
    if isinstance(value, bool) or isinstance(value, (str, bytes)):
        raise TypeError(f"not an exact number: {value!r} (parse text with parse_expr_safe)")
    if isinstance(value, int):
        return sympy.Integer(value)
    p, q = getattr(value, "numerator", None), getattr(value, "denominator", None)
    if p is None:                                  # python-flint fmpq / fmpz
        p, q = getattr(value, "p", None), getattr(value, "q", 1)
    if p is None or q is None:
        raise TypeError(f"not an exact number: {value!r}")
    return sympy.Rational(int(p), int(q))


def parse_printed_decimal(text: str) -> PrintedDecimal:
    """'5.75' -> value 23/4, radius 1/200 (half a unit in the last printed digit).

    >>> d = parse_printed_decimal("5.75")
    >>> d.value, d.radius
    (23/4, 1/200)
    """
    if not isinstance(text, str):
        raise ExprError("a printed decimal must be a string such as \"5.75\"")
    stripped = text.strip()
    try:
        dec = Decimal(stripped)
    except InvalidOperation:
        raise ExprError(f"not a decimal number: {text!r}") from None
    sign, digits, exponent = dec.as_tuple()
    if not dec.is_finite() or not isinstance(exponent, int):    # the exponent of inf/nan is a letter
        raise ExprError(f"not a finite decimal number: {text!r}")
    if len(digits) > 60 or abs(exponent) > 60:
        raise ExprError(f"printed decimal with too many digits or too large an exponent: {text!r}")
    value = sympy.Rational(str(dec))
    radius = sympy.Rational(1, 2) * sympy.Rational(10) ** exponent
    return PrintedDecimal(stripped, value, radius)


class _Translator:
    def __init__(self, symbols, functions, limits: Limits, allow_lists: bool):
        self.symbols = dict(BUILTIN_CONSTANTS)
        self.symbols.update(symbols or {})
        self.functions = dict(BUILTIN_FUNCTIONS)
        self.functions.update(functions or {})
        self.limits = limits
        self.allow_lists = allow_lists
        self.nodes = 0

    def visit(self, node, depth=0):
        self.nodes += 1
        if self.nodes > self.limits.max_nodes:
            raise ExprError(f"expression too large (more than {self.limits.max_nodes} nodes)")
        if depth > self.limits.max_depth:
            raise ExprError(f"expression nested too deeply (more than {self.limits.max_depth} levels)")
        method = getattr(self, "visit_" + type(node).__name__, None)
        if method is None:
            raise ExprError(f"construct not allowed in an expression: {type(node).__name__}")
        result = method(node, depth + 1)
        for v in (result if isinstance(result, list) else (result,)):
            self._check_numbers(v)
        return result

    def _check_numbers(self, value):
        # Products of allowed powers (or a binomial) can still build numbers too big to print
        # (str() of an int stops at 4300 digits) or to compute with; they may sit inside a term.
        if not isinstance(value, sympy.Basic):
            return
        numbers = (value,) if value.is_Rational else value.atoms(sympy.Rational)
        limit = self.limits.max_result_bits
        if any(max(int(v.p).bit_length(), int(v.q).bit_length()) > limit for v in numbers):
            raise ExprError(f"number too large (more than {limit} bits)")

    def visit_Expression(self, node, depth):
        return self.visit(node.body, depth)

    def visit_Constant(self, node, depth):
        value = node.value
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ExprError(f"literal not allowed: {value!r}")
        if isinstance(value, float):
            raise ExprError(f"float literal {value!r}: exact values are needed "
                            "(write a fraction such as 1/50, or mark a printed decimal as approximate)")
        if len(str(abs(value))) > self.limits.max_int_digits:
            raise ExprError(f"integer literal with more than {self.limits.max_int_digits} digits")
        return sympy.Integer(value)

    def visit_Name(self, node, depth):
        if node.id.startswith("_"):
            raise ExprError(f"name not allowed: {node.id!r}")
        if node.id not in self.symbols:
            raise ExprError(f"unknown name '{node.id}'")
        return self.symbols[node.id]

    def visit_UnaryOp(self, node, depth):
        operand = self.visit(node.operand, depth)
        if isinstance(node.op, ast.USub):
            return _map(operand, lambda v: -v)
        if isinstance(node.op, ast.UAdd):
            return operand
        raise ExprError(f"operator not allowed: {type(node.op).__name__}")

    def visit_BinOp(self, node, depth):
        left = self.visit(node.left, depth)
        right = self.visit(node.right, depth)
        op = node.op
        if isinstance(left, list) or isinstance(right, list):
            return self._list_op(left, op, right)
        if isinstance(op, ast.Add):
            return left + right
        if isinstance(op, ast.Sub):
            return left - right
        if isinstance(op, ast.Mult):
            return left * right
        if isinstance(op, ast.Div):
            if right.is_zero:
                raise ExprError("division by zero")
            return left / right
        if isinstance(op, ast.Pow):
            return self._power(left, right)
        raise ExprError(f"operator not allowed: {type(op).__name__}")

    def _power(self, base, exponent):
        if exponent.is_Integer and abs(exponent) > 1:
            size = _size(base) * abs(int(exponent))
            if size > self.limits.max_size:
                raise ExprError(f"power too large (about {size} bits or terms; the limit is "
                                f"{self.limits.max_size})")
        if exponent.is_number:
            if not exponent.is_real:
                raise ExprError("complex exponents are not allowed")
            if exponent.is_Integer or exponent.is_Rational:
                if abs(exponent) > self.limits.max_exponent:
                    raise ExprError(f"exponent {exponent} exceeds the limit {self.limits.max_exponent}")
            if base.is_zero and exponent.is_negative:
                raise ExprError("division by zero (zero to a negative power)")
        elif base.is_number and base.is_Integer and abs(base) > 10 ** 6:
            raise ExprError("symbolic power of a huge integer base")
        return sympy.Pow(base, exponent)

    def _list_op(self, left, op, right):
        if isinstance(left, list) and isinstance(right, list):
            raise ExprError("arithmetic between two lists is not allowed")
        if isinstance(op, ast.Mult):
            return _map(left if isinstance(left, list) else right,
                        lambda v: v * (right if isinstance(left, list) else left))
        if isinstance(op, ast.Div) and isinstance(left, list):
            if right.is_zero:
                raise ExprError("division by zero")
            return [v / right for v in left]
        raise ExprError("a coefficient list may only be multiplied or divided by a number")

    def visit_List(self, node, depth):
        if not self.allow_lists:
            raise ExprError("a list is not allowed here")
        items = [self.visit(e, depth) for e in node.elts]
        if any(isinstance(i, list) for i in items):
            raise ExprError("nested lists are not allowed")
        return items

    def visit_Call(self, node, depth):
        if not isinstance(node.func, ast.Name):
            raise ExprError("only calls of named functions are allowed")
        name = node.func.id
        if name.startswith("_") or name not in self.functions:
            raise ExprError(f"unknown function '{name}'")
        if node.keywords:
            raise ExprError(f"keyword arguments are not allowed in a call of '{name}'")
        args = []
        for a in node.args:
            if isinstance(a, ast.Starred):
                raise ExprError("starred arguments are not allowed")
            value = self.visit(a, depth)
            if isinstance(value, list):
                raise ExprError(f"a list cannot be an argument of '{name}'")
            args.append(value)
        try:
            return self.functions[name](*args)
        except ExprError:
            raise
        except (TypeError, ValueError) as err:
            raise ExprError(f"bad call of '{name}': {err}") from None


def _size(expr) -> int:
    """A cheap upper estimate of the bits (numbers) or terms (polynomials) of an expression."""
    if expr.is_Integer:
        return max(int(expr).bit_length(), 1)
    if expr.is_Rational:
        return int(expr.p).bit_length() + int(expr.q).bit_length()
    if expr.is_Pow and expr.exp.is_Integer:
        return _size(expr.base) * max(abs(int(expr.exp)), 1)
    if expr.args:
        return sum(_size(a) for a in expr.args) + 1
    return 1


def _safe_binomial(n, k):
    for v in (n, k):
        if v.is_Integer and abs(v) > 10_000:
            raise ExprError("binomial arguments above 10000 are not allowed")
    return sympy.binomial(n, k)


def _map(value, fn):
    return [fn(v) for v in value] if isinstance(value, list) else fn(value)


def _parse(text, symbols, functions, limits, allow_lists):
    if not isinstance(text, str):
        raise ExprError(f"expected an expression string, got {type(text).__name__}")
    if len(text) > limits.max_length:
        raise ExprError(f"expression longer than {limits.max_length} characters")
    if not text.strip():
        raise ExprError("empty expression")
    try:
        # '^' is a power here; Python would read it as xor with the wrong precedence.
        # Warnings off: ast.parse warns on stderr about e.g. "1z" or "\>", which would add
        # lines to the one-line error of the CLI.
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            tree = ast.parse(text.strip().replace("^", "**"), mode="eval")
    except SyntaxError as err:
        raise ExprError(f"syntax error: {err.msg}") from None
    except (RecursionError, MemoryError, ValueError):
        raise ExprError("expression nested too deeply or malformed") from None
    translator = _Translator(symbols, functions, limits, allow_lists)
    try:
        return translator.visit(tree)
    except RecursionError:
        raise ExprError("expression nested too deeply") from None


def parse_expr_safe(text: str, symbols: Mapping[str, sympy.Basic] | None = None,
                    functions: Mapping[str, Callable] | None = None,
                    limits: Limits = DEFAULT_LIMITS) -> sympy.Basic:
    """Parse one exact expression.  Only whitelisted names and functions are allowed."""
    return _parse(text, symbols, functions, limits, allow_lists=False)


def parse_list_safe(text: str, symbols=None, functions=None,
                    limits: Limits = DEFAULT_LIMITS) -> list[sympy.Basic]:
    """Parse a coefficient list such as ``[-1, 0, 9, 16, 9, 0, -1]/16``."""
    value = _parse(text, symbols, functions, limits, allow_lists=True)
    if not isinstance(value, list):
        raise ExprError("expected a coefficient list such as [1, 2, 1]/4")
    return value
