"""The set of h = alpha/m^k that a level-dependent statement speaks about.

A statement "for all alpha in D and all k >= kmin" about an expression that depends on
alpha and k only through h is a statement about h on the exact set

    S = { alpha/m^k : alpha in D, k >= kmin }

(:class:`HSet`): for D = (a, b) (ends open or closed) the union of the level intervals
(a/m^k, b/m^k), which overlap into one interval (0, b/m^kmin] when a m <= b and leave gaps
when a m > b; for one value alpha (a claim's ``at``) the points alpha/m^k.  When 0 is a
closed end of D, h = 0 is in S (alpha = 0 at every level).
"""
from __future__ import annotations

from dataclasses import dataclass

import sympy

from ..core.precision import working_precision
from ..core.scheme import Domain
from .arbeval import arb_from_sympy, exact_binary
from .exacttext import domain_text, exact_text, interval_text, over_text
from .ratfun import MAX_PREC, Undecided

__all__ = ["H", "HSet", "compare_exact", "inner_span", "split_shifts"]

H = sympy.Symbol("h", positive=True)

_TRIG_FUNCS = (sympy.sin, sympy.cos, sympy.tan, sympy.cot, sympy.sec, sympy.csc)


def split_shifts(e: sympy.Expr) -> sympy.Expr:
    """Expand f(q h + c) for a trigonometric f, a rational q and a constant c != 0 by the
    addition theorem (an identity: the function, poles included, is unchanged)."""
    subs = {}
    for f in e.atoms(*_TRIG_FUNCS):
        arg = sympy.expand(f.args[0])
        if not arg.has(H):
            continue
        q = sympy.expand(arg.coeff(H))
        c = sympy.expand(arg - q * H)
        if c == 0 or c.has(H) or not q.is_Rational or not c.is_number:
            continue
        a = q * H
        sin = sympy.sin(a) * sympy.cos(c) + sympy.cos(a) * sympy.sin(c)
        cos = sympy.cos(a) * sympy.cos(c) - sympy.sin(a) * sympy.sin(c)
        subs[f] = {sympy.sin: sin, sympy.cos: cos, sympy.tan: sin / cos, sympy.cot: cos / sin,
                   sympy.sec: 1 / cos, sympy.csc: 1 / sin}[f.func]
    return sympy.expand(e.xreplace(subs)) if subs else e



def compare_exact(x: sympy.Expr, y: sympy.Expr) -> int:
    """The exact sign of x - y for real constants (Undecided if it cannot be certified)."""
    d = sympy.simplify(x - y)
    if d == 0:
        return 0
    prec = 128
    while prec <= MAX_PREC:
        with working_precision(prec):
            v = arb_from_sympy(d)
            if v > 0:
                return 1
            if v < 0:
                return -1
        prec *= 2
    raise Undecided(f"cannot decide the sign of {d}")


@dataclass(frozen=True)
class HSet:
    """{ alpha/m^k : alpha in domain, k >= kmin } for an interval or a single value.

    >>> pi = sympy.pi
    >>> s = HSet(3, Domain(3 * pi / 5, 4 * pi / 5, False, False))
    >>> s.gaps, s.level_text(1)
    (True, '(pi/5, 4*pi/15)')
    >>> HSet(2, Domain(sympy.Integer(0), 2 * pi / 3, False, True)).describe()[:26]
    'the interval (0, 2*pi/3] ('
    """
    m: int
    domain: Domain
    kmin: int = 0
    name: str = "alpha"

    def __post_init__(self):
        if compare_exact(self.domain.lower, 0) < 0:
            raise Undecided(f"the domain {domain_text(self.domain)} has negative values: the chart "
                            "t = tan(h/(2N)) is built for h >= 0 only")

    @property
    def is_point(self) -> bool:
        return self.domain.lower == self.domain.upper

    @property
    def contains_zero(self) -> bool:
        return self.domain.lower == 0 and self.domain.lower_closed

    @property
    def sup(self) -> sympy.Expr:
        return self.domain.upper / sympy.Integer(self.m) ** self.kmin

    @property
    def sup_closed(self) -> bool:
        return self.domain.upper_closed

    def level(self, k: int):
        """(lo, hi, lo_closed, hi_closed): the values of h at level k."""
        s = sympy.Integer(self.m) ** k
        d = self.domain
        return d.lower / s, d.upper / s, d.lower_closed, d.upper_closed

    def level_text(self, k: int) -> str:
        return interval_text(*self.level(k))

    @property
    def gaps(self) -> bool:
        """Whether consecutive level sets are disjoint (so S is not one interval)."""
        a, b = self.domain.lower, self.domain.upper
        if a == 0:
            return False
        if self.is_point:
            return True
        c = compare_exact(a * self.m, b)
        return c > 0 or (c == 0 and not (self.domain.lower_closed or self.domain.upper_closed))

    def describe(self) -> str:
        m, k0, name = self.m, self.kmin, self.name
        d = self.domain
        if self.is_point:
            a = d.lower
            if a == 0:
                return "the single point h = 0"
            pts = ", ".join(exact_text(self.level(k)[0]) for k in range(k0, k0 + 3))
            return f"the points h = {over_text(a, m)}, k >= {k0}: {{{pts}, ...}}"
        if not self.gaps:
            return (f"the interval {interval_text(0, self.sup, self.contains_zero, self.sup_closed)} "
                    f"(the level intervals {name}/{m}^k, {name} in {domain_text(d)}, overlap)")
        lv = ", ".join(self.level_text(k) for k in range(k0, k0 + 3))
        return (f"the disjoint level intervals "
                f"{interval_text(over_text(d.lower, m), over_text(d.upper, m), d.lower_closed, d.upper_closed)}, "
                f"k >= {k0}: {lv}, ... (gaps between them, since {exact_text(d.lower * m)} "
                f"{'>' if compare_exact(d.lower * m, d.upper) > 0 else '='} {exact_text(d.upper)})")



def inner_span(d: Domain):
    """Rationals a < b with inf D <= a and b <= sup D, certified from balls of the exact ends
    at rising precision (None when D is too narrow to separate them)."""
    prec = 128
    while prec <= MAX_PREC:
        with working_precision(prec):
            lo, hi = arb_from_sympy(d.lower), arb_from_sympy(d.upper)
            a = exact_binary(lo.upper())
            b = exact_binary(hi.lower())
        if a < b:
            return a, b
        prec *= 2
    return None
