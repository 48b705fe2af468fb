"""Numerical subdivision of a finite sequence: stationary (one mask) or level by level.

One step of an m-ary scheme with mask a is f^{k+1}_i = sum_j a_{i - m j} f^k_j; k steps from
the delta sequence give values f^k_i close to the basic limit function phi(i / m^k) of a
convergent scheme.  A non-stationary scheme uses the level-k mask a^k at step k.  The
arithmetic is mpmath at a stated decimal precision (``dps``); nothing here is certified: the
results are numerical evidence or plot data, and every caller labels them so.

>>> s = subdivide_to([{-1: 1, 0: 2, 1: 1}], 2, dps=30)        # the hat function, times 2
>>> s.start, [float(v) for v in s.values], [float(x) for x in s.points()]
(-1, [1.0, 2.0, 1.0], [-0.5, 0.0, 0.5])
>>> [float(v) for v in refine(Sequence(0, (1, 1), 0, 2), {0: 1, 1: 1}, dps=30).values]
[1.0, 1.0, 1.0, 1.0]
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Any, Iterable, Iterator, Mapping

import flint
import mpmath

__all__ = ["Sequence", "to_mpf", "refine", "subdivide", "subdivide_to", "max_difference", "DEFAULT_DPS"]

DEFAULT_DPS = 40


def to_mpf(x: Any) -> mpmath.mpf:
    """An exact number (int, Fraction, fmpq, fmpz, float, mpf) or the midpoint of an arb ball
    as an mpmath number, rounded once at the working precision (a float or a ball's midpoint
    enters exactly)."""
    if isinstance(x, flint.arb):
        man, exp = x.mid().man_exp()
        return mpmath.mpf((int(man), int(exp)))
    if isinstance(x, (flint.fmpq, Fraction)):
        return mpmath.mpf(int(x.numerator if isinstance(x, Fraction) else x.p)) / \
            int(x.denominator if isinstance(x, Fraction) else x.q)
    if isinstance(x, flint.fmpz):
        return mpmath.mpf(int(x))
    return mpmath.mpf(x)


@dataclass(frozen=True)
class Sequence:
    """f_start, f_(start+1), ... after `level` steps of arity m (the points i/m^level)."""
    start: int
    values: tuple
    level: int
    m: int

    def points(self) -> list:
        """x_i = i / m^level for the stored indices, as mpmath numbers."""
        scale = mpmath.mpf(self.m) ** self.level
        return [mpmath.mpf(self.start + j) / scale for j in range(len(self.values))]


def refine(seq: Sequence, mask: Mapping[int, Any], dps: int = DEFAULT_DPS) -> Sequence:
    """One step f_i <- sum_j a_{i - m j} f_j of the sequence by the mask (index -> number)."""
    m = seq.m
    with mpmath.workdps(dps):
        weights = [(i, to_mpf(w)) for i, w in mask.items()]
        low, high = min(mask), max(mask)
        start = m * seq.start + low
        out = [mpmath.mpf(0)] * (m * (len(seq.values) - 1) + high - low + 1)
        for j, v in enumerate(seq.values):
            v = to_mpf(v)
            base = m * j - low
            for i, w in weights:
                out[base + i] += w * v
    return Sequence(start, tuple(out), seq.level + 1, m)


def subdivide(masks: Iterable[Mapping[int, Any]], m: int, data: Sequence | None = None,
              dps: int = DEFAULT_DPS) -> Iterator[Sequence]:
    """The sequence after each step: step k uses the k-th mask (the same mask at every step
    for a stationary scheme).  data: the starting sequence (default: the delta sequence)."""
    seq = data if data is not None else Sequence(0, (mpmath.mpf(1),), 0, m)
    for mask in masks:
        seq = refine(seq, mask, dps)
        yield seq


def subdivide_to(masks: Iterable[Mapping[int, Any]], m: int, data: Sequence | None = None,
                 dps: int = DEFAULT_DPS) -> Sequence:
    """The sequence after the last step of :func:`subdivide`."""
    seq = data if data is not None else Sequence(0, (mpmath.mpf(1),), 0, m)
    for seq in subdivide(masks, m, data, dps):
        pass
    return seq


def max_difference(seq: Sequence, order: int, dps: int = DEFAULT_DPS) -> mpmath.mpf:
    """max_i |(D^order f)_i| of the sequence padded by `order` zeros on each side.

    >>> float(max_difference(Sequence(0, (1, 2, 1), 1, 2), 2))
    2.0
    """
    with mpmath.workdps(dps):
        vals = [mpmath.mpf(0)] * order + [to_mpf(v) for v in seq.values] + [mpmath.mpf(0)] * order
        for _ in range(order):
            vals = [b - a for a, b in zip(vals, vals[1:])]
        return max(abs(x) for x in vals)
