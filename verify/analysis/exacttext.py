"""Exact and decimal text for the level-dependent analysis: what a reader parses at sight.

Exact constants print with the rational term last and large powers of ten as 10^e
(:func:`exact_text`); domains and level sets with their exact ends; certified balls as closed
decimal intervals rounded outward (:func:`interval_ball`); rational boxes rounded inward
(:func:`span_text`).  No float is involved anywhere: every decimal is computed from the exact
binary value of a ball end or from a rational.
"""
from __future__ import annotations

import math
from fractions import Fraction

import flint
import sympy

from ..core.expr import as_sympy
from ..core.scheme import Domain

__all__ = ["exact_text", "domain_text", "over_text", "interval_text", "span_text",
           "round_decimal", "short_decimal_inside", "decimal_text", "interval_ball", "outward_decimal",
           "fmt_ball"]


def exact_text(e) -> str:
    """An exact constant as text a reader parses at sight: in a sum the rational term comes
    last (pi/2 - 1/10^20, not -1/100000000000000000000 + pi/2), and a rational whose
    numerator or denominator is a large power of ten is written with 10^e.

    >>> exact_text(sympy.pi / 2 - sympy.Rational(1, 10 ** 20))
    'pi/2 - 1/10^20'
    >>> exact_text(sympy.Rational(3, 7)), exact_text(sympy.Integer(10) ** 9)
    ('3/7', '10^9')
    >>> exact_text(sympy.pi / 4 + sympy.Rational(1, 2 * 10 ** 400))
    'pi/4 + 1/(2*10^400)'

    """
    if isinstance(e, str):
        return e
    e = as_sympy(e)
    if e.is_Rational:
        return _rational_text(e)
    if e.is_Add:
        terms = sorted(e.args, key=lambda a: bool(a.is_Rational))      # stable: rationals last
        out = ""
        for j, a in enumerate(terms):
            neg = bool(a.could_extract_minus_sign())
            body = exact_text(-a if neg else a)
            out += (("-" if neg else "") + body) if j == 0 else ((" - " if neg else " + ") + body)
        return out
    return str(e)


def _rational_text(q: sympy.Rational) -> str:
    def part(n: int, denominator: bool) -> str:
        digits = str(abs(n))
        e = len(digits) - len(digits.rstrip("0"))
        if e < 6:
            return str(n)
        c = abs(n) // 10 ** e
        body = f"10^{e}" if c == 1 else f"{c}*10^{e}"
        if c != 1 and denominator:
            body = f"({body})"
        return ("-" if n < 0 else "") + body
    p, d = int(q.p), int(q.q)
    return part(p, False) if d == 1 else f"{part(p, False)}/{part(d, True)}"


def domain_text(d: Domain) -> str:
    """A domain with exact ends, printed by :func:`exact_text`."""
    if d.lower == d.upper and d.lower_closed and d.upper_closed:
        return "{" + exact_text(d.lower) + "}"
    return (("[" if d.lower_closed else "(") + f"{exact_text(d.lower)}, {exact_text(d.upper)}"
            + ("]" if d.upper_closed else ")"))


def over_text(x, m: int) -> str:
    """x/m^k with x parenthesised unless it is a single number or symbol."""
    x = as_sympy(x)
    text = exact_text(x)
    atomic = x.is_Integer or x.is_Symbol or isinstance(x, sympy.NumberSymbol)
    return f"{text}/{m}^k" if atomic else f"({text})/{m}^k"


def interval_text(lo, hi, lo_closed, hi_closed) -> str:
    if lo == hi and lo_closed and hi_closed:
        return "{" + exact_text(lo) + "}"
    return ("[" if lo_closed else "(") + f"{exact_text(lo)}, {exact_text(hi)}" + ("]" if hi_closed else ")")


def span_text(a: flint.fmpq, b: flint.fmpq) -> str:
    """[a, b] for rationals a < b, rounded inward to the fewest digits (>= 6) that keep the
    two ends apart, so the printed interval lies inside [a, b]; '~' marks a rounded end."""
    x, y = Fraction(int(a.p), int(a.q)), Fraction(int(b.p), int(b.q))
    for digits in range(6, 400):
        lo, hi = round_decimal(x, digits, 1), round_decimal(y, digits, -1)
        if Fraction(lo) < Fraction(hi):
            break
    return (f"[{lo}{'' if Fraction(lo) == x else '~'}, {hi}{'' if Fraction(hi) == y else '~'}]")


def round_decimal(x: Fraction, digits: int, direction: int) -> str:
    """x rounded to `digits` significant decimals, down (-1) or up (+1), as exact text."""
    if x == 0:
        return "0"
    e = math.floor(math.log10(abs(x.numerator)) - math.log10(x.denominator)) - digits + 1
    scaled = x / Fraction(10) ** e
    n = math.floor(scaled) if direction < 0 else math.ceil(scaled)
    if e >= 0:
        return str(n * 10 ** e)
    return decimal_text(n, -e)


def short_decimal_inside(x0: flint.fmpq, x1: flint.fmpq) -> str:
    """The decimal with fewest digits strictly between x0 < x1 (exact: a value in the box)."""
    lo, hi = Fraction(int(x0.p), int(x0.q)), Fraction(int(x1.p), int(x1.q))
    for digits in range(0, 1300):          # MAX_PREC bits are about 1233 decimal digits
        scale = Fraction(10) ** digits
        n = math.floor(lo * scale) + 1
        if Fraction(n) / scale < hi:
            text = str(Fraction(n) / scale) if digits == 0 else decimal_text(n, digits)
            return text
    mid = (lo + hi) / 2
    return f"{mid.numerator}/{mid.denominator}"


def decimal_text(n: int, digits: int) -> str:
    sign = "-" if n < 0 else ""
    s = str(abs(n)).rjust(digits + 1, "0")
    return f"{sign}{s[:-digits]}.{s[-digits:]}".rstrip("0").rstrip(".")


def interval_ball(v: flint.arb) -> str:
    """A closed decimal interval that contains the ball (six digits, rounded outward)."""
    return f"[{outward_decimal(v.lower(), -1)}, {outward_decimal(v.upper(), 1)}]"


def outward_decimal(x: flint.arb, direction: int, digits: int = 6) -> str:
    """The exact binary number x rounded to `digits` significant decimals down (-1) or up,
    printed exactly (scientific notation outside 1e-5 .. 1e6; no float is involved)."""
    man, exp = x.mid().man_exp()
    q = Fraction(int(man)) * Fraction(2) ** int(exp)
    if q == 0:
        return "0"
    a = abs(q)
    e = len(str(a.numerator)) - len(str(a.denominator)) - digits
    while a / Fraction(10) ** e >= 10 ** digits:
        e += 1
    while a / Fraction(10) ** e < 10 ** (digits - 1):
        e -= 1
    scaled = q / Fraction(10) ** e
    n = math.floor(scaled) if direction < 0 else math.ceil(scaled)
    if abs(n) == 10 ** digits:          # rounding carried into a new digit
        n, e = n // 10, e + 1
    sign, body = ("-" if n < 0 else ""), str(abs(n))
    point = e + digits - 1               # the exponent of the leading digit
    if -5 <= point < 6:
        return sign + (decimal_text(abs(n), -e) if e < 0 else str(abs(n) * 10 ** e))
    mant = (body[0] + "." + body[1:]).rstrip("0").rstrip(".")
    return f"{sign}{mant}e{point}"


def fmt_ball(x) -> str:
    return x.str(10, radius=False) if hasattr(x, "str") else str(x)
