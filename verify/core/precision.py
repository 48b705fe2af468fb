"""One scoped working precision for python-flint's arb/acb balls, and exact entry into balls.

flint keeps its precision in a process-wide ``flint.ctx.prec``; code that sets it by hand
and forgets to restore it (an exception, an early return) changes every later enclosure's
width.  :func:`working_precision` is the only place that sets it: it never lowers the
precision an enclosing computation asked for, and it always restores it.

Exact values enter a ball exactly (:func:`exact_ball`): a rational as the ratio of two
integers, never through a decimal string, so the ball contains the value by construction.

>>> import flint
>>> with working_precision(200):
...     flint.ctx.prec >= 200
True
>>> exact_ball(flint.fmpq(1, 3)).contains(flint.fmpq(1, 3))
True
"""
from __future__ import annotations

from contextlib import contextmanager
from fractions import Fraction
from typing import cast

import flint

__all__ = ["working_precision", "exact_ball", "decimal_bounds", "interval_text", "max_enclosure", "complex_roots"]


@contextmanager
def working_precision(bits: int):
    """Run the block with at least ``bits`` bits of arb precision, then restore the old one."""
    saved = flint.ctx.prec
    flint.ctx.prec = max(int(bits), saved)
    try:
        yield
    finally:
        flint.ctx.prec = saved


def exact_ball(value) -> flint.arb:
    """A ball that contains ``value`` exactly: int, Fraction, fmpz, fmpq or a sympy Rational.
    (Irrational sympy constants are enclosed by verify.analysis.arbeval.arb_value.)"""
    if isinstance(value, flint.arb):
        return value
    if isinstance(value, (int, flint.fmpz)):
        return flint.arb(int(value))
    if isinstance(value, flint.fmpq):
        return flint.arb(value)
    if isinstance(value, Fraction):
        return flint.arb(flint.fmpq(value.numerator, value.denominator))
    if getattr(value, "is_Rational", False):
        return flint.arb(flint.fmpq(int(value.p), int(value.q)))
    raise TypeError(f"no exact ball for {value!r}")


def _endpoint(ball: flint.arb, upper: bool) -> Fraction:
    end = ball.upper() if upper else ball.lower()
    if not end.is_finite():
        raise ValueError(f"the ball {ball} has an infinite end")
    flint_man, flint_exp = end.mid().man_exp()
    man, exp = int(flint_man), int(flint_exp)
    return Fraction(man * 2 ** exp) if exp >= 0 else Fraction(man, 2 ** -exp)


def decimal_bounds(ball: flint.arb, digits: int = 12) -> tuple[str, str]:
    """The ball's ends as decimals rounded outward (the printed interval contains the ball).

    >>> decimal_bounds(flint.arb(1) / 3, 4)
    ('0.3333', '0.3334')
    """
    scale = 10 ** digits
    lo = _endpoint(ball, False) * scale
    hi = _endpoint(ball, True) * scale
    lo_n = lo.numerator // lo.denominator                  # floor
    hi_n = -((-hi.numerator) // hi.denominator)            # ceil
    return _decimal(lo_n, digits), _decimal(hi_n, digits)


def _decimal(n: int, digits: int) -> str:
    sign = "-" if n < 0 else ""
    n = abs(n)
    whole, frac = divmod(n, 10 ** digits)
    text = f"{sign}{whole}.{frac:0{digits}d}".rstrip("0")
    return text[:-1] if text.endswith(".") else text


def interval_text(lower: flint.arb, upper: flint.arb | None, digits: int = 12) -> str:
    """[l, u] with l rounded down from lower's lower end and u up from upper's upper end."""
    lo = decimal_bounds(lower, digits)[0]
    if upper is None:
        return f"[{lo}, oo)"
    return f"[{lo}, {decimal_bounds(upper, digits)[1]}]"


def max_enclosure(balls: list[flint.arb]) -> flint.arb:
    """A ball containing max(x_i) for x_i in the given balls: [max lower, max upper].

    >>> max_enclosure([flint.arb(1), flint.arb("2 +/- 0.5"), flint.arb(-3)]).contains(2.5)
    True
    >>> max_enclosure([])
    0
    """
    if not balls:
        return flint.arb(0)
    lo, hi = balls[0].lower(), balls[0].upper()
    for b in balls[1:]:          # endpoints are exact points, so comparisons are decided
        lo = b.lower() if b.lower() > lo else lo
        hi = b.upper() if b.upper() > hi else hi
    return lo.union(hi)


def complex_roots(poly) -> list[tuple[flint.acb, int]]:
    """The certified complex roots of an integer or rational polynomial with their multiplicities.
    (python-flint's stub types the result as list[acb]; it is a list of (root, multiplicity).)

    >>> [(r.real.mid(), mult) for r, mult in complex_roots(flint.fmpz_poly([-1, 0, 1])) if r.real > 0]
    [(1.00000000000000, 1)]
    """
    return cast("list[tuple[flint.acb, int]]", poly.complex_roots())
