"""Readable derivations: the lines that evidence quotes for a contractivity test of (1/m) S_n
and for a certified Hoelder enclosure.  Text only; the decisions are in
:mod:`verify.analysis.regularity`.

>>> from verify.analysis.stationary import StationaryAnalysis
>>> from verify.core.laurent import Laurent
>>> an = StationaryAnalysis(Laurent.from_coeffs([1, 3, 3, 1], -2) / 4, 2)   # Chaikin
>>> describe_test(an.test(2), 2)
['||((1/2) S_2)^L||_inf: L=1: 1/2; < 1 at L = 1, so (1/2) S_2 is contractive (exact)']
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from ..core.precision import decimal_bounds, interval_text

if TYPE_CHECKING:
    from .holder import HolderExponent
    from .stationary import OrderTest

__all__ = ["describe_test", "holder_lines"]


def holder_lines(h: HolderExponent, name: str) -> list[str]:
    """The lower bound's product and the proof of the upper bound, for the mask called ``name``."""
    enc = h.jsr
    word = "".join(str(e) for e in enc.word)
    out = [f"{name}: n = {h.order} smoothing factors; rho >= rho(T_{word})^(1/{len(enc.word)}) = "
           f"{enc.lower}" + (f" = {enc.lower_form}" if enc.lower_form is not None else "")]
    if enc.exact is not None:
        out.append(f"{name}: an invariant polytope (exact rational simplex) proves rho = {enc.exact} "
                   f"exactly; Rioul's alpha = {h.exact_form} = {h.lower}")
    else:
        how = ("an invariant polytope found in floats, its vertices rounded to rationals and its "
               "invariance proved exactly over Q" if enc.found_in_floats
               else "an invariant polytope (exact rational simplex)" if enc.complete and enc.products_examined == 0
               else f"branch and bound over {enc.products_examined} products"
               + ("" if enc.complete else " (stopped by the budget)"))
        out.append(f"{name}: rho <= {decimal_bounds(enc.upper)[1]} by {how}; Rioul's alpha in "
                   f"{interval_text(h.lower, h.upper)} (width {h.width:.3g})"
                   + (f"; upper end = {h.upper_form}" if h.upper_form is not None else ""))
    return out


def describe_test(t: OrderTest, m: int) -> list[str]:
    """Readable derivation of one contractivity test of (1/m) S_n."""
    n = t.order
    if not t.exists:
        return [f"a_{n} does not exist (too few smoothing factors): the test of (1/{m}) S_{n} "
                "does not apply"]
    lines = []
    c = t.contractivity
    if c is None:
        raise ValueError(f"the test of (1/{m}) S_{n} exists but was not run")
    norms = ", ".join(f"L={L}: {v}" for L, v in enumerate(c.norms, start=1))
    if c.is_contractive:
        lines.append(f"||((1/{m}) S_{n})^L||_inf: {norms}; < 1 at L = {c.contractive_at}, "
                     f"so (1/{m}) S_{n} is contractive (exact)")
    else:
        lines.append(f"||((1/{m}) S_{n})^L||_inf >= 1 for L = 1..{c.max_steps}: {norms}")
    if t.lower_bound is not None:
        lb = t.lower_bound
        word = "".join(str(e) for e in lb.word)
        lines.append(f"joint spectral radius of the transition matrices of (1/{m}) S_{n} >= "
                     f"rho(T_{word})^(1/{len(lb.word)}) = {lb.ball}"
                     + (" (rho = 1 exactly: unimodular eigenvalue from a cyclotomic factor)"
                        if lb.radius.exactly_one else "")
                     + f"; {lb.words_tried} product(s) of length <= {lb.max_length} tried")
        if lb.at_least_one:
            lines.append(f"hence ||((1/{m}) S_{n})^L||_inf >= 1 for every L: no L exists (certified)")
    return lines
