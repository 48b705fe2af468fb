"""Non-stationary schemes whose level-k weights are functions of h = alpha/m^k (arity m).

A statement "for all alpha in D and all k >= kmin" about an expression that depends on
alpha and k only through h is a statement about h on the exact set

    S = { alpha/m^k : alpha in D, k >= kmin }

(:class:`HSet`): for D = (a, b) (ends open or closed) the union of the level intervals
(a/m^k, b/m^k), which overlap into one interval (0, b/m^kmin] when a m <= b and leave gaps
when a m > b; for one value alpha (a claim's ``at``) the points alpha/m^k.  The decision
(:meth:`LevelScheme.decide`) runs over S itself: levels k = kmin..K-1 one by one, each level
interval with its exact ends placed on the :class:`~verify.analysis.halfangle.SignChart`
of lhs - rhs, and one interval (0, b/m^K] that contains every higher level and lies below
the first zero or pole (so one exact sign decides all of it).  A closed
end is decided exactly (an endpoint that is a zero is recognised exactly), a point where
lhs or rhs is undefined (a pole) is a point where the relation fails, and a failure is
reported with the (alpha, k) at which it occurs.  When 0 is a closed end of D, h = 0 is in S
(alpha = 0 at every level) and is decided like any other point.

A counterexample is an exact point of S, never a rounded decimal: a closed end or point of
the set, a rational multiple of pi, a zero or pole as h = 2N atan(t0) with t0 rational, a
quadratic surd, or the root of a named irreducible factor in an isolating rational interval,
or, inside a failing open cell, the shortest decimal strictly inside it (placed on the chart
exactly: tan of a nonzero rational is transcendental, so it is never a root).  A closed form
carries a decimal approximation labelled as such (``Decision.approx``).

Where an expression is defined (one rule for every kind): an expression is the function of h
given by its reduced rational function of t, so a removable singularity is its continuous
extension (sin(h)^2/sin(h) = sin h, cot(h) tan(h) = 1, sin(2h)/sin(h) = 2 cos h, also at h = 0)
and the expression is undefined exactly at its poles (:mod:`verify.analysis.halfangle`).

Statements in which alpha or k survive separately (cos(alpha) next to cos(alpha/m^k)) are
checked level by level with certified arb boxes for k <= K, built inside the domain from
certified balls of its exact ends (closed ends as exact points); that can refute them, with a
point that certainly lies in the domain, never verify them for every k.

Asymptotic equivalence (Dyn and Levin 1995): S_{a^k} is compared with the stationary
scheme S_a of the limit mask a = lim a^k; ||S_{a^k} - S_a|| = Theta(h^v) with v the least
order of vanishing of a_i^k - a_i, so sum_k m^{nk} ||S_{a^k} - S_a|| converges iff n < v.
The theorem needs every level's mask a^k to exist: :meth:`LevelScheme.masks_defined`
certifies that every weight is finite on S, or names the (alpha, k) of a pole.  The order v
is taken on S: when S is the single point h = 0 (alpha = 0 only) every a^k is the limit a and
v is None (:meth:`LevelScheme.difference_order`).  The support of the masks on S is that of
the outermost weights that are not identically zero there (:meth:`LevelScheme.support`).  For C^n the
divided-difference masks a_n^k = m^n a^k / sigma^n (sigma = 1 + z + ... + z^(m-1)) must exist
at every level: :meth:`LevelScheme.difference_masks` divides exactly over Q(t).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction

import flint
import sympy

from ..core.expr import as_sympy
from ..core.laurent import Laurent
from ..core.precision import exact_ball, working_precision
from ..core.scheme import Domain, Scheme
from .arbeval import NotEvaluable, arb_value
from .halfangle import MAX_PREC, HalfAngle, NotReducible, RatFun, SignChart, Undecided, arb_from_sympy, rational_inside

__all__ = ["LevelScheme", "Decision", "Rate", "HSet", "RELATIONS", "NoLimit", "DifferenceMasks",
           "MaskSupport", "FactorDecision",
           "exact_text", "domain_text"]

H = sympy.Symbol("h", positive=True)
RELATIONS = ("<=", "<", ">=", ">", "=", "!=")
MAX_BISECTIONS = 6           # an undecided alpha-box is halved at most this often
MAX_LEVELS = 200             # explicit levels before the tail interval (0, b/m^K]
MAX_REGIONS = 8              # failing regions listed in the evidence


@dataclass(frozen=True)
class Rate:
    """f(h) = limit + coefficient h^order + O(h^(order+1)) as h -> 0 (exact); or, when f has
    a pole at h = 0 (limit None), f = coefficient h^order (1 + O(h)) with order < 0, so that
    |f| -> oo as h -> 0."""
    limit: flint.fmpq | None     # None: a pole at h = 0, |f| -> oo
    order: int | None            # None: f equals its limit identically
    coefficient: flint.fmpq | None

    @property
    def diverges(self) -> bool:
        return self.limit is None

    def describe(self, name="f") -> str:
        if self.limit is None:
            return (f"{name} = ({self.coefficient}) h^{self.order} (1 + O(h)): a pole at h = 0, "
                    f"|{name}| -> oo as h -> 0")
        if self.order is None:
            return f"{name} = {self.limit} identically"
        return f"{name} = {self.limit} + ({self.coefficient}) h^{self.order} + O(h^{self.order + 1})"


class NoLimit(ArithmeticError):
    """A weight has a pole at h = 0: a_i^k has no finite limit as k -> oo."""

    def __init__(self, index: int, rate: Rate):
        super().__init__(f"a_{index}^k has no finite limit as k -> oo: "
                         + rate.describe(f"a_{index}^k"))
        self.index = index
        self.rate = rate


@dataclass(frozen=True)
class DifferenceMasks:
    """sigma(z)^n | a^k(z) identically in h (sigma = 1 + z + ... + z^(m-1)), and then the n-th
    divided-difference masks a_n^k = m^n a^k / sigma^n with their limit a_n and order v_n
    (||S_{a_n^k} - S_{a_n}|| = Theta(h^v_n); None: a_n^k = a_n identically)."""
    n: int
    divides: bool
    failed_at: int | None          # the first power of sigma that does not divide
    limit: Laurent | None = None
    order: int | None = None


@dataclass(frozen=True)
class MaskSupport:
    """The end indices of the level masks on the set of h: lower and upper are the outermost
    indices whose weight is not identically zero there (None: every weight vanishes);
    zero the indices whose weight vanishes identically; undecided the (index, Decision) of a
    weight whose vanishing could not be decided (then lower/upper is only an outer bound)."""
    lower: int | None
    upper: int | None
    zero: tuple[int, ...]
    undecided: tuple = ()

    @property
    def certified(self) -> bool:
        return not self.undecided and self.lower is not None


@dataclass(frozen=True)
class FactorDecision:
    """Whether sigma(z) divides a^k(z) at every (alpha, k) of the set: status 'holds',
    'fails' or 'undecided'; identical: the sub-mask sums are the same function of h;
    failure: (residue r, the Decision with the point where sums 0 and r differ)."""
    status: str
    identical: bool
    sums: list
    failure: tuple | None = None
    undecided: tuple = ()


@dataclass
class Decision:
    status: str                  # 'holds' | 'fails' | 'undecided'
    method: str                  # 'exact' | 'certified-interval' | 'none'
    evidence: list[str] = field(default_factory=list)
    region: list[str] = field(default_factory=list)     # where it fails, in (alpha, k)
    counterexample: str | None = None
    witness: tuple[str, int] | None = None              # (alpha, k) of the counterexample, exact
    approx: str | None = None        # alpha as a decimal, for reading, when alpha is a closed form


_TRIG_FUNCS = (sympy.sin, sympy.cos, sympy.tan, sympy.cot, sympy.sec, sympy.csc)


def _split_shifts(e: sympy.Expr) -> sympy.Expr:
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


def _rel_ok(sign: int, rel: str) -> bool:
    return {"<=": sign <= 0, "<": sign < 0, ">=": sign >= 0, ">": sign > 0,
            "=": sign == 0, "!=": sign != 0}[rel]


# ---------------------------------------------------------------------- the set of h
def _cmp(x: sympy.Expr, y: sympy.Expr) -> int:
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


def _over(x, m: int) -> str:
    """x/m^k with x parenthesised unless it is a single number or symbol."""
    x = as_sympy(x)
    text = exact_text(x)
    atomic = x.is_Integer or x.is_Symbol or isinstance(x, sympy.NumberSymbol)
    return f"{text}/{m}^k" if atomic else f"({text})/{m}^k"


def _interval(lo, hi, lo_closed, hi_closed) -> str:
    if lo == hi and lo_closed and hi_closed:
        return "{" + exact_text(lo) + "}"
    return ("[" if lo_closed else "(") + f"{exact_text(lo)}, {exact_text(hi)}" + ("]" if hi_closed else ")")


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
        if _cmp(self.domain.lower, 0) < 0:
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
        return _interval(*self.level(k))

    @property
    def gaps(self) -> bool:
        """Whether consecutive level sets are disjoint (so S is not one interval)."""
        a, b = self.domain.lower, self.domain.upper
        if a == 0:
            return False
        if self.is_point:
            return True
        c = _cmp(a * self.m, b)
        return c > 0 or (c == 0 and not (self.domain.lower_closed or self.domain.upper_closed))

    def describe(self) -> str:
        m, k0, name = self.m, self.kmin, self.name
        d = self.domain
        if self.is_point:
            a = d.lower
            if a == 0:
                return "the single point h = 0"
            pts = ", ".join(exact_text(self.level(k)[0]) for k in range(k0, k0 + 3))
            return f"the points h = {_over(a, m)}, k >= {k0}: {{{pts}, ...}}"
        if not self.gaps:
            return (f"the interval {_interval(0, self.sup, self.contains_zero, self.sup_closed)} "
                    f"(the level intervals {name}/{m}^k, {name} in {domain_text(d)}, overlap)")
        lv = ", ".join(self.level_text(k) for k in range(k0, k0 + 3))
        return (f"the disjoint level intervals "
                f"{_interval(_over(d.lower, m), _over(d.upper, m), d.lower_closed, d.upper_closed)}, "
                f"k >= {k0}: {lv}, ... (gaps between them, since {exact_text(d.lower * m)} "
                f"{'>' if _cmp(d.lower * m, d.upper) > 0 else '='} {exact_text(d.upper)})")


@dataclass
class _Failure:
    k: int
    position: int
    reason: str                 # 'undefined' | 'sign'
    sign: int | None
    labels: list[str]
    level: tuple
    tail: bool = False


class LevelScheme:
    """The level-k masks of a non-stationary scheme as exact functions of h."""

    def __init__(self, scheme: Scheme, parameter: str | None = None):
        if scheme.level is None:
            raise ValueError(f"scheme {scheme.key} is stationary")
        names = list(scheme.parameters)
        if parameter is None and len(names) != 1:
            raise ValueError(f"scheme {scheme.key} needs exactly one parameter, has {names}")
        self.scheme = scheme
        self.m = scheme.arity
        self.k = scheme.level
        self.parameter = scheme.parameters[parameter or names[0]]
        self.alpha = self.parameter.symbol
        self.mask_h = {i: self.to_h(c) for i, c in scheme.mask.items()}

    # ------------------------------------------------------------ expressions
    def to_h(self, expr: sympy.Expr) -> sympy.Expr:
        """Substitute alpha = m^k h; alpha and k disappear when expr depends on alpha/m^k.
        A trigonometric function of q h + c (c a constant) is expanded by the addition
        theorem, so that sqrt(2) sin(h + pi/4) becomes sin h + cos h exactly."""
        e = expr.subs(self.alpha, H * sympy.Integer(self.m) ** self.k)
        e = sympy.powsimp(sympy.expand_power_exp(e), force=True)
        return _split_shifts(e)

    def is_h_only(self, e: sympy.Expr) -> bool:
        return not (e.free_symbols - {H})

    def h_set(self, domain: Domain, kmin: int = 0) -> HSet:
        if domain is None:
            raise Undecided(f"parameter {self.parameter.name} has no domain")
        return HSet(self.m, domain, kmin, self.parameter.name)

    def half_angle(self, exprs, domain: Domain, kmin: int = 0) -> HalfAngle:
        hs = self.h_set(domain, kmin)
        return HalfAngle(H, hs.sup, hs.sup_closed, list(exprs))

    # ------------------------------------------------------------ limits and rates
    def rate(self, expr_h: sympy.Expr, domain: Domain) -> Rate:
        ha = self.half_angle([expr_h], domain)
        f = ha.ratfun(expr_h)
        scale = flint.fmpq(2 * ha.N)          # t = h/(2N) + O(h^3)
        if f.pole_at_zero:
            order = f.order_at_zero()
            return Rate(None, order, f.leading_at_zero() / scale ** order)
        limit = f.at_zero()
        rest = f - RatFun.const(limit)
        if rest.is_zero:
            return Rate(limit, None, None)
        order = rest.order_at_zero()
        coefficient = rest.leading_at_zero() / scale ** order
        return Rate(limit, order, coefficient)

    def limit_mask(self, domain: Domain, coefficients: dict | None = None) -> Laurent:
        """a = lim a^k (NoLimit when a weight has a pole at h = 0); of the given coefficients
        (index -> expression in h) instead of the weights when given."""
        limits = {}
        items = self.mask_h if coefficients is None else coefficients
        for i, c in items.items():
            r = self.rate(c, domain)
            if r.diverges:
                raise NoLimit(i, r)
            limits[i] = r.limit
        return Laurent.from_dict(limits)

    def only_zero(self, domain: Domain) -> bool:
        """Whether the set of h is the single point h = 0 (alpha = 0 only): there every level
        mask is the value at h = 0, the limit itself."""
        return domain is not None and domain.lower == domain.upper == 0

    def difference_order(self, domain: Domain, target: Laurent | None = None,
                         coefficients: dict | None = None):
        """(v, lead, rate) for ||S_{c^k} - S_a|| on the set of h: c^k the weights a^k (or the
        given coefficients, index -> expression in h), a = target (default lim c^k).  v is
        the least order of c_i^k - a_i as h -> 0 with the exact leading coefficient lead of
        max_r sum_i |c_{mi+r}^k - a_{mi+r}| ~ lead h^v; v = 0 (lead = that maximum of the
        limits, rate the first such coefficient's) when some c_i^k does not tend to a_i;
        v = None when c^k = a on the whole set: identically in h, or because the set is the
        single point h = 0 (alpha = 0 only, where c^k = c(0) = lim c^k at every level)."""
        coeffs = self.mask_h if coefficients is None else coefficients
        target = target if target is not None else self.limit_mask(domain, coeffs)
        point = self.only_zero(domain)
        lows, offsets, first = {}, {}, None
        for i in sorted(set(coeffs) | set(target.terms())):
            q = flint.fmpq(target[i])
            r = self.rate(coeffs.get(i, sympy.Integer(0)) - sympy.Rational(int(q.p), int(q.q)), domain)
            if r.diverges:
                raise NoLimit(i, r)
            if r.limit != 0:
                offsets[i] = abs(r.limit)
                first = first or r
            elif r.order is not None and not point:
                lows[i] = r
        if offsets:
            return 0, self._per_residue(offsets), first
        if not lows:
            return None, flint.fmpq(0), None
        v = min(r.order for r in lows.values())
        return v, self._per_residue({i: abs(r.coefficient) for i, r in lows.items() if r.order == v}), None

    def _per_residue(self, values: dict) -> flint.fmpq:
        sums = {}
        for i, x in values.items():
            sums[i % self.m] = sums.get(i % self.m, flint.fmpq(0)) + x
        return max(sums.values())

    def divisible_by_smoothing_factor(self, domain: Domain):
        """Whether (1 + z + ... + z^(m-1)) divides a^k(z) for every level as functions of h:
        the m sub-mask sums coincide identically in h.  Returns (bool, the sums)."""
        sums = [sympy.Add(*[c for i, c in self.mask_h.items() if i % self.m == r])
                for r in range(self.m)]
        ha = self.half_angle(sums, domain)
        first = ha.ratfun(sums[0])
        same = all((ha.ratfun(s) - first).is_zero for s in sums[1:])
        return same, sums

    def smoothing_factor(self, domain: Domain) -> "FactorDecision":
        """sigma(z) = 1 + ... + z^(m-1) divides a^k(z) at every (alpha, k) of the set iff the
        m sub-mask sums agree at every h of the set.  Identical functions of h: holds.  Else
        each sum is compared with the first over the set itself (which can still hold: the
        set may be the single point h = 0); a certified point where two differ: fails."""
        same, sums = self.divisible_by_smoothing_factor(domain)
        if same:
            return FactorDecision("holds", True, sums)
        undecided = []
        for r in range(1, len(sums)):
            d = self.decide(sums[0], "=", sums[r], domain)
            if d.status == "fails":
                return FactorDecision("fails", False, sums, (r, d))
            if d.status != "holds":
                undecided.append((r, d))
        if undecided:
            return FactorDecision("undecided", False, sums, None, tuple(undecided))
        return FactorDecision("holds", False, sums)

    def support(self, domain: Domain) -> "MaskSupport":
        """The end indices of a^k on the set: the outermost weights that are not identically
        zero there (an identically zero weight, such as sin(2h) - 2 sin(h) cos(h), is no end).
        A weight whose vanishing cannot be decided stops the scan and is recorded."""
        mask = self.scheme.mask
        ends, zero, undecided = [], set(), []
        for order in (sorted(mask), sorted(mask, reverse=True)):
            end = None
            for i in order:
                d = self.identity(mask[i], domain)
                if d.status == "holds":
                    zero.add(i)
                    continue
                if d.status != "fails":
                    undecided.append((i, d))
                end = i
                break
            ends.append(end)
        return MaskSupport(ends[0], ends[1], tuple(sorted(zero)), tuple(undecided))

    def difference_masks(self, domain: Domain, n: int) -> DifferenceMasks:
        """Divide a^k(z) by sigma(z) = 1 + z + ... + z^(m-1) n times, exactly over Q(t)
        (coefficients as reduced rational functions of t): sigma^n | a^k(z) identically in h
        iff every remainder is the zero function.  Then a_n^k = m^n a^k / sigma^n, its limit
        a_n (t = 0) and the least order v_n of a_n^k - a_n."""
        ha = self.half_angle(self.mask_h.values(), domain)
        lo, hi = min(self.mask_h), max(self.mask_h)
        coeffs = [ha.ratfun(self.mask_h[i]) if i in self.mask_h else RatFun.const(0)
                  for i in range(lo, hi + 1)]
        m = self.m
        for step in range(1, n + 1):
            if len(coeffs) < m:
                return DifferenceMasks(n, False, step)
            c = list(coeffs)
            q = [RatFun.const(0)] * (len(c) - m + 1)
            for top in range(len(c) - 1, m - 2, -1):
                lead = c[top]
                q[top - m + 1] = lead
                if not lead.is_zero:
                    for j in range(m):
                        c[top - m + 1 + j] = c[top - m + 1 + j] - lead
            if any(not r.is_zero for r in c[:m - 1]):
                return DifferenceMasks(n, False, step)
            coeffs = [RatFun.const(m) * x for x in q]
        limits, orders = {}, []
        for j, g in enumerate(coeffs):
            v = g.at_zero()          # a fixed combination of weights, each with a limit
            limits[lo + j] = v
            rest = g - RatFun.const(v)
            if not rest.is_zero:
                orders.append(rest.order_at_zero())
        return DifferenceMasks(n, True, None, Laurent.from_dict(limits), min(orders) if orders else None)

    # ------------------------------------------------------------ definedness
    def defined(self, exprs: dict[str, sympy.Expr], domain: Domain, kmin: int = 0) -> Decision:
        """Whether every expression (label -> expression) is finite (not at a pole) at
        every h of the set S; 'fails' names the (alpha, k) of a pole."""
        try:
            hs = self.h_set(domain, kmin)
        except Undecided as err:
            return Decision("undecided", "none", [str(err)])
        exprs_h = {label: self.to_h(e) for label, e in exprs.items()}
        mixed = [label for label, e in exprs_h.items() if not self.is_h_only(e)]
        if mixed:
            return Decision("undecided", "none", [
                f"{', '.join(mixed)} depend(s) on {self.alpha} and k separately: finiteness at "
                "every level cannot be certified by the half-angle chart"])
        try:
            ha = HalfAngle(H, hs.sup, hs.sup_closed, list(exprs_h.values()))
            conditions = {label: ha.convert(e)[1] for label, e in exprs_h.items()}
            chart = SignChart(ha, None, conditions)
            return self._judge(chart, hs, None, ha)
        except (NotReducible, Undecided, ZeroDivisionError) as err:
            return Decision("undecided", "none", [f"finiteness could not be certified: {err}"])

    def identity(self, expr: sympy.Expr, domain: Domain, kmin: int = 0) -> Decision:
        """expr = 0 at every (alpha, k) of the set: 'holds' only when certified (the zero
        rational function), 'fails' with a point of the set where expr is certified nonzero
        or undefined, 'undecided' otherwise (never read as 'not identical')."""
        return self.decide(expr, "=", sympy.Integer(0), domain, kmin)

    def masks_defined(self, domain: Domain) -> Decision:
        """Every weight a_i^k finite for every alpha in the domain and every k >= 0."""
        return self.defined({f"a_{i}^k": c for i, c in sorted(self.scheme.mask.items())}, domain)

    # ------------------------------------------------------------ relations
    def decide(self, lhs: sympy.Expr, rel: str, rhs: sympy.Expr, domain: Domain,
               kmin: int = 0, max_level: int = 3, boxes: int = 64) -> Decision:
        """Decide lhs REL rhs for every alpha in domain and every level k >= kmin."""
        try:
            hs = self.h_set(domain, kmin)
        except Undecided as err:
            return Decision("undecided", "none", [str(err)])
        lhs_h, rhs_h = self.to_h(lhs), self.to_h(rhs)
        # expanding an equation lets sympy cancel identical terms before the reduction
        diff = sympy.expand(lhs_h - rhs_h) if rel in ("=", "!=") else lhs_h - rhs_h
        if self.is_h_only(lhs_h) and self.is_h_only(rhs_h):
            try:
                return self._decide_exact(lhs_h, rhs_h, diff, rel, hs)
            except (NotReducible, ZeroDivisionError) as err:
                fallback = f"exact reduction not possible ({err}); "
            except Undecided as err:
                fallback = f"the exact decision was not reached ({err}); "
        else:
            fallback = f"{self.alpha} and k do not enter only through {self.alpha}/{self.m}^k; "
        decision = self._decide_boxes(lhs, rel, rhs, hs, max_level, boxes)
        decision.evidence.insert(0, fallback + "checked level by level with certified boxes")
        return decision

    def _decide_exact(self, lhs_h, rhs_h, diff, rel, hs: HSet) -> Decision:
        ha = HalfAngle(H, hs.sup, hs.sup_closed, [diff, lhs_h, rhs_h])
        f = ha.ratfun(diff)
        conditions = {"lhs": ha.convert(lhs_h)[1], "rhs": ha.convert(rhs_h)[1]}
        chart = SignChart(ha, f, conditions)
        d = self._judge(chart, hs, rel, ha)
        d.evidence.insert(1, f"lhs - rhs is an exact rational function of t (numerator degree "
                             f"{max(f.num.degree(), 0)}, denominator degree {f.den.degree()})"
                          if not f.is_zero else "lhs - rhs is identically zero")
        return d

    # ------------------------------------------------------------ the decision over S
    def _levels(self, chart: SignChart, hs: HSet) -> int:
        """K: the first level whose whole upper range (0, b/m^K] lies below the first root
        of the chart (so that one cell holds every level >= K)."""
        k = hs.kmin
        while chart.roots and chart.locate(hs.level(k)[1]).position > 0:
            k += 1
            if k - hs.kmin > MAX_LEVELS:
                raise Undecided(f"the first zero or pole lies below {hs.sup}/{self.m}^{MAX_LEVELS}")
        return k

    def _judge(self, chart: SignChart, hs: HSet, rel: str | None, ha: HalfAngle) -> Decision:
        """rel None: only definedness (no pole) is decided."""
        K = self._levels(chart, hs)
        failures: list[_Failure] = []
        met: set[int] = set()
        for k in range(hs.kmin, K):
            lo, hi, lc, hc = hs.level(k)
            start, end = chart.locate(lo), chart.locate(hi)
            for p in chart.positions(lo, hi, lc, hc, start, end):
                met.add(p)
                fail = self._fails_at(chart, p, rel)
                if fail:
                    failures.append(_Failure(k, p, *fail, level=(lo, hi, lc, hc, start, end)))
        tail = ([0] if hs.domain.upper != 0 else []) + ([-1] if hs.contains_zero else [])
        for p in tail:
            met.add(p)
            fail = self._fails_at(chart, p, rel)
            if fail and not (p == -1 and any(f.position == -1 for f in failures)):
                lo, hi, lc, hc = hs.level(K)
                failures.append(_Failure(K, p, *fail, level=(lo, hi, lc, hc, None, None), tail=True))
        what = "lhs - rhs" if rel is not None else "the expressions"
        ev = [f"h = {hs.name}/{self.m}^k for {hs.name} "
              + (f"= {exact_text(hs.domain.lower)}" if hs.is_point else f"in {domain_text(hs.domain)}")
              + f" and k >= {hs.kmin} runs over {hs.describe()}; t = tan(h/{2 * ha.N}) is "
              f"finite and increasing there (h/{2 * ha.N} < pi/2)"]
        explicit = (f"level k = {hs.kmin}" if K == hs.kmin + 1 else f"levels k = {hs.kmin}..{K - 1}")
        scope = (f"{explicit} one by one (the ends of each level's set placed exactly among the "
                 f"{len(chart.roots)} positive zero(s) and pole(s) in t), and "
                 if K > hs.kmin else "")
        scope += (f"{_interval(0, hs.level(K)[1], hs.contains_zero, hs.sup_closed)}, which "
                  f"contains every level k >= {K} and lies below the first zero or pole")
        ev.append("decided over " + scope)
        if not failures:
            if rel is None:
                ev.append("no pole at any point of the set: every expression is finite "
                          "there (certified)")
            else:
                signs = sorted({self._sign_at(chart, p) for p in met})
                ev.append(f"certified: {what} {rel} 0 on every cell and at every closed end or "
                          f"point of the set met (signs {signs}); lhs and rhs are defined "
                          "(no pole) on the whole set")
            return Decision("holds", "exact", ev)
        failures.sort(key=lambda f: (f.k, f.position))
        region, first = [], None
        for fail in failures[:MAX_REGIONS]:
            text, counter, witness = self._describe(chart, hs, ha, fail, rel)
            region.append(text)
            if first is None:
                first = (counter, witness)
        if len(failures) > MAX_REGIONS:
            region.append(f"... and {len(failures) - MAX_REGIONS} more")
        ev.append(("fails" if rel is not None else "undefined") + " for: " + "; ".join(region))
        ev.append(first[0])
        witness = first[1]
        approx = witness[2] if len(witness) > 2 else None
        return Decision("fails", "exact", ev, region, first[0], tuple(witness[:2]), approx)

    def _fails_at(self, chart: SignChart, p: int, rel: str | None):
        """None, or (reason, sign, labels) where the statement fails at chart position p."""
        if p == -1:
            if chart.undefined_at_origin:
                return "undefined", None, list(chart.undefined_at_origin)
        elif p % 2 == 1 and chart.root_undefined(p // 2):
            return "undefined", None, chart.root_undefined(p // 2)
        if rel is None:
            return None
        sign = self._sign_at(chart, p)
        return None if _rel_ok(sign, rel) else ("sign", sign, [])

    @staticmethod
    def _sign_at(chart: SignChart, p: int) -> int:
        if chart.f is None:
            return 0
        if p == -1:
            return 0 if chart.zero_at_origin else (1 if chart.f.at_zero() > 0 else -1)
        if p % 2 == 1:
            return 0 if chart.root_zero(p // 2) else chart.cell_sign(p // 2)
        return chart.cell_sign(p // 2)

    # ------------------------------------------------------------ reporting a failure
    def _root_h(self, chart: SignChart, ha: HalfAngle, i: int) -> "_Angle":
        """The h of root i, exactly: a rational multiple of pi where it is one (certified by
        :meth:`SignChart._is_root`), else h = 2N atan(t0) with t0 the root itself: a rational
        or a quadratic surd (identified among the exact roots of its factor by disjoint balls),
        or named by its irreducible factor and an isolating interval with rational ends."""
        with working_precision(chart.prec):
            t = chart.roots[i].t
            x = t.atan() / flint.arb.pi()
            guess = Fraction(float(x.mid())).limit_denominator(720)
            g = chart.factors[chart.roots[i].factor].poly
            if guess.numerator > 0:
                ratio = sympy.Rational(guess.numerator, guess.denominator)
                tc = (flint.arb.pi() * guess.numerator / guess.denominator).tan()
                others = [r for j, r in enumerate(chart.roots) if j != i and r.t.overlaps(tc)]
                if tc.overlaps(t) and not others and chart._is_root(tc, g, ratio, "pi"):
                    return _Angle(2 * ha.N * sympy.pi * ratio)
            scale = 2 * ha.N
            approx = scale * t.atan()
            t0 = _surd_root(g, t)
            if t0 is not None:
                return _Angle(scale * sympy.atan(t0), approx=approx)
            lo, hi = _isolating_interval(g, t)
            fa = chart.factors[chart.roots[i].factor]
            origin = ("the numerator of lhs - rhs" if fa.zero else
                      "the denominator of lhs - rhs" if fa.pole else
                      "the denominator of " + ", ".join(fa.undefined))
            return _Angle(None, scale, g, lo, hi, approx, origin)

    def _cell_point(self, chart: SignChart, ha: HalfAngle, p: int, scale: int, low, high):
        """A point of level k (alpha = scale h) inside chart cell p, exactly: the shortest
        decimal alpha strictly between the cell's ends (low, high: ('h', exact h) for an end of
        the level, ('root', i) for a root of the chart), placed on the chart exactly (a rational
        h is never a root: tan of a nonzero rational is transcendental).  Else a rational
        t = tan(h/(2N)) strictly inside, with the exact h = 2N atan(t).  Precision is raised up
        to MAX_PREC until the ends separate.  Returns (alpha text, h, a certified ball of
        lhs - rhs there, a ball for alpha when alpha is a closed form (else None), a note) or
        None."""
        prec = chart.prec
        while prec <= MAX_PREC:
            with working_precision(prec):
                def ball(end, in_t):
                    kind, x = end
                    if kind == "h":
                        v = arb_from_sympy(x)
                        return (v / (2 * ha.N)).tan() if in_t else v * scale
                    if kind == "zero":
                        return flint.arb(0)
                    t = chart.roots[x].t
                    return t if in_t else 2 * ha.N * scale * t.atan()
                a, b = ball(low, False), ball(high, False)
                lo_q, hi_q = _exact_binary(a.upper()), _exact_binary(b.lower())
                if lo_q < hi_q:
                    text = _short_decimal_inside(lo_q, hi_q)
                    alpha = sympy.Rational(text)
                    h = alpha / scale
                    try:
                        loc = chart.locate(h)
                    except Undecided:
                        loc = None
                    if loc is not None and loc.position == p:
                        return text, h, chart.value_at(loc), None, None
                ta, tb = ball(low, True), ball(high, True)
                w = rational_inside(ta, tb)
                if w is not None:
                    h = 2 * ha.N * sympy.atan(sympy.Rational(int(w.p), int(w.q)))
                    v = None if chart.f is None else exact_ball(chart.f.num(w) / chart.f.den(w))
                    approx = 2 * ha.N * scale * flint.arb(w).atan()
                    return (exact_text(h * scale), h, v, approx,
                            f"t = tan(h/{2 * ha.N}) = {w} exactly")
            if prec >= MAX_PREC:
                return None
            prec *= 2
            if low[0] == "root" or high[0] == "root":
                try:
                    chart._refine("the ends of a failing cell could not be separated")
                except Undecided:
                    return None
        return None

    def _describe(self, chart, hs, ha, fail: _Failure, rel):
        """(region text, counterexample text, witness): the witness (alpha, k, approximation)
        is exact: a closed end or point of the set, a rational multiple of pi, an exact
        closed form 2N atan(t0), or a decimal that is the point itself (never a rounding)."""
        m, k = self.m, fail.k
        scale = sympy.Integer(m) ** k
        lo, hi, lc, hc, start, end = fail.level
        lv = f"k = {k}" if not fail.tail else f"k >= {k}"
        what = "lhs - rhs" if rel is not None else "the expression"
        p = fail.position
        if fail.reason == "undefined":
            why = f"{', '.join(fail.labels)} undefined (a pole)"
        else:
            why = f"{what} {'= 0' if fail.sign == 0 else ('> 0' if fail.sign > 0 else '< 0')}"
        if p == -1:
            return (f"{lv}: {hs.name} = 0 (h = 0): {why}",
                    f"counterexample: k = {hs.kmin}, {hs.name} = 0 (h = 0): {why}", ("0", hs.kmin))
        if p % 2 == 1:
            i = p // 2
            if start is not None and start.position == p:
                angle = _Angle(lo)
            elif end is not None and end.position == p:
                angle = _Angle(hi)
            else:
                angle = self._root_h(chart, ha, i)
            alpha = angle.times(int(scale))
            value = ("" if fail.reason == "undefined" else
                     " exactly (a zero of the numerator, located exactly)")
            approx = angle.approx_alpha(int(scale))
            note = f"; {hs.name} ~ {approx} (approximate, for reading only)" if approx else ""
            return (f"{lv}: {hs.name} = {alpha} (h = {angle.times(1)}): {why}",
                    f"counterexample: k = {k}, {hs.name} = {alpha} (h = {angle.times(1)}, exact): "
                    f"{why}{value}{note}",
                    (alpha, k, approx))
        # an open cell (or part of one) of the level set
        if fail.tail:
            alpha = hs.domain.lower if hs.is_point else (hs.domain.lower + hs.domain.upper) / 2
            h = alpha / scale
            loc = chart.locate(h)
            v = chart.value_at(loc)
            return (f"{lv}: every {hs.name} " + (f"= {exact_text(alpha)}" if hs.is_point else
                                                 f"in {domain_text(hs.domain)}") + f": {why}",
                    f"counterexample: k = {k}, {hs.name} = {exact_text(alpha)} (h = {exact_text(h)}, "
                    f"exact): {why}"
                    + (f", lhs - rhs in {_ball(v)} (exact sign of the cell below the first root)"
                       if v is not None and rel is not None else ""), (exact_text(alpha), k))
        i = p // 2
        if lo == hi:                       # a point of an 'at' claim
            loc = start
            v = chart.value_at(loc)
            alpha = exact_text(lo * scale)
            return (f"{lv}: {hs.name} = {alpha} (h = {exact_text(lo)}): {why}",
                    f"counterexample: k = {k}, {hs.name} = {alpha} (h = {exact_text(lo)}, exact): {why}"
                    + (f", lhs - rhs in {_ball(v)} (exact sign of its cell)" if v is not None else ""),
                    (alpha, k))
        inside_lo = start.position == p
        inside_hi = end.position == p
        low = ("h", lo) if inside_lo else (("root", i - 1) if i > 0 else ("zero", None))
        high = ("h", hi) if inside_hi else ("root", i)
        low_text = (f"{'[' if lc else '('}{exact_text(lo * scale)}" if inside_lo else
                    "(" + (self._root_h(chart, ha, i - 1).times(int(scale), True) if i > 0 else "0"))
        high_text = (f"{exact_text(hi * scale)}{']' if hc else ')'}" if inside_hi else
                     self._root_h(chart, ha, i).times(int(scale), True) + ")")
        region = f"{lv}: {hs.name} in {low_text}, {high_text}: {why}"
        # a witness: a closed end of the level inside this cell, else an exact point inside
        approx = None
        if inside_hi and hc:
            alpha, v = exact_text(hi * scale), chart.value_at(end)
            point = f"{hs.name} = {alpha} (h = {exact_text(hi)}, exact)"
        elif inside_lo and lc:
            alpha, v = exact_text(lo * scale), chart.value_at(start)
            point = f"{hs.name} = {alpha} (h = {exact_text(lo)}, exact)"
        else:
            found = self._cell_point(chart, ha, p, int(scale), low, high)
            if found is None:
                return region, (f"counterexample: k = {k}, every {hs.name} in {low_text}, "
                                f"{high_text} (no single point could be separated from the ends "
                                f"at {MAX_PREC} bits): {why}"), (f"{low_text}, {high_text}", k)
            alpha, h, v, ball, note = found
            if ball is None:
                point = (f"{hs.name} = {alpha} (exact, certified inside the level set and inside "
                         f"the failing cell, h = {exact_text(h)})")
            else:
                approx = _fmt(ball)
                point = (f"{hs.name} = {alpha} (exact, {note}; certified inside the level set and "
                         f"inside the failing cell; {hs.name} ~ {approx}, approximate, for reading "
                         "only)")
        value = (f", lhs - rhs in {_ball(v)} (certified; exact sign of the cell)"
                 if v is not None and rel is not None else "")
        return region, f"counterexample: k = {k}, {point}: {why}{value}", (alpha, k, approx)

    # ------------------------------------------------------------ mixed statements
    def _decide_boxes(self, lhs, rel, rhs, hs: HSet, max_level, boxes) -> Decision:
        """Level by level, k = kmin..max_level, with certified arb evaluation: on exact points
        (a closed end, an 'at' value) and on boxes [x_j, x_(j+1)] with rational ends inside
        [a, b], a >= inf D and b <= sup D certified from balls of the exact ends.  A box where
        the statement certainly fails holds points that certainly lie in D (its interior), and
        the counterexample is such a point.  It can refute, never verify."""
        d = hs.domain
        points = [d.lower] if hs.is_point else [e for e, closed in ((d.lower, d.lower_closed),
                                                                    (d.upper, d.upper_closed)) if closed]
        span = None if hs.is_point else _inner_span(d)
        failed, unknown, held = None, 0, 0
        last = max(max_level, hs.kmin)
        for k in range(hs.kmin, last + 1):
            f = sympy.expand_power_exp((lhs - rhs).subs(self.k, k))
            todo = [("point", p, None, MAX_BISECTIONS) for p in points]
            if span is not None:
                a, b = span
                todo += [("box", a + (b - a) * j / boxes, a + (b - a) * (j + 1) / boxes, 0)
                         for j in range(boxes)]
            while todo:
                what, x0, x1, depth = todo.pop()
                with working_precision(128):
                    ball = arb_from_sympy(x0) if what == "point" else flint.arb(x0).union(flint.arb(x1))
                    try:
                        v = arb_value(f, {self.alpha: ball})
                    except (NotEvaluable, ZeroDivisionError):
                        v = None
                if v is not None and _certainly(v, rel, True):
                    held += 1
                elif v is not None and _certainly(v, rel, False):
                    if failed is None:
                        failed = (k, what, x0, x1, v)
                elif what == "box" and depth < MAX_BISECTIONS:
                    mid = (x0 + x1) / 2
                    todo += [("box", x0, mid, depth + 1), ("box", mid, x1, depth + 1)]
                else:
                    unknown += 1
            if failed:
                break
        if hs.is_point:
            ev = [f"levels k = {hs.kmin}..{last} at {hs.name} = {d.lower} (an exact ball): "
                  f"{held} level(s) certified, {unknown} undecided"]
        elif span is None:
            ev = [f"the domain {domain_text(d)} is too narrow to place rational boxes inside it at "
                  f"{MAX_PREC} bits; closed ends checked: {held} certified, {unknown} undecided"]
        else:
            ev = [f"levels k = {hs.kmin}..{last}, {boxes} {hs.name}-boxes each, covering a rational "
                  f"interval certified inside the domain {domain_text(d)} ({_fmt_span(*span)} rounded inward), "
                  f"bisected up to "
                  f"{MAX_BISECTIONS} times, and the closed ends as exact points: {held} certified, "
                  f"{unknown} undecided"]
        if failed:
            k, what, x0, x1, v = failed
            if what == "point":
                alpha, where = str(x0), f"{hs.name} = {x0}"
                counter = (f"counterexample: k = {k}, {hs.name} = {x0} (exact), where lhs - rhs lies "
                           f"in {_interval_ball(v)} (certified)")
            else:
                alpha = _short_decimal_inside(x0, x1)
                where = f"{hs.name} in {_fmt_span(x0, x1)}"
                counter = (f"counterexample: k = {k}, {hs.name} = {alpha} (an exact decimal inside "
                           f"the domain; the statement fails at every {hs.name} of a rational box "
                           f"around it, {_fmt_span(x0, x1)} rounded inward), where lhs - rhs lies in "
                           f"{_interval_ball(v)} (certified)")
            return Decision("fails", "certified-interval", ev + [counter], [f"k = {k}, {where}"],
                            counter, (alpha, k))
        ev.append(f"no asymptotic argument for k > {last}: undecided beyond")
        return Decision("undecided", "none", ev)


@dataclass(frozen=True)
class _Angle:
    """An exact value of h: a sympy constant, or 2N atan(t0) with t0 the root of the
    irreducible polynomial poly in the rational interval [lo, hi] (which holds no other root)."""
    expr: sympy.Expr | None
    scale: int = 0
    poly: flint.fmpq_poly | None = None
    lo: str | None = None                      # exact rational ends (decimal text)
    hi: str | None = None
    approx: flint.arb | None = None            # a ball for h, for reading only
    origin: str = ""                           # whose irreducible factor poly is

    def times(self, s: int, approx: bool = False) -> str:
        """alpha = s h as exact text (approx: followed by '~ decimal' for reading).  A long
        factor is named by its degree and origin, which determine it."""
        if self.expr is not None:
            text = exact_text(self.expr * s)
        else:
            poly = _poly_text(self.poly)
            text = (f"{self.scale * s}*atan(t0) with t0 the root of {poly} in [{self.lo}, {self.hi}]"
                    if len(poly) <= 80 else
                    f"{self.scale * s}*atan(t0) with t0 the root in [{self.lo}, {self.hi}] of the "
                    f"irreducible factor of degree {self.poly.degree()} of {self.origin}")
        if approx and self.approx is not None:
            text += f" ~ {self.approx_alpha(s)}"
        return text

    def approx_alpha(self, s: int) -> str | None:
        return None if self.approx is None else _fmt(self.approx * s)


def _poly_text(g: flint.fmpq_poly) -> str:
    t = sympy.Symbol("t")
    c = [sympy.Rational(int(x.p), int(x.q)) for x in g.coeffs()]
    return str(sum(ci * t ** j for j, ci in enumerate(c))).replace("**", "^")


def _surd_root(g: flint.fmpq_poly, t: flint.arb):
    """The root of g (degree 1 or 2) in the ball t as an exact rational or quadratic surd,
    or None (higher degree, or the exact roots' balls do not single it out)."""
    c = [sympy.Rational(int(x.p), int(x.q)) for x in g.coeffs()]
    if len(c) == 2:
        return -c[0] / c[1]
    if len(c) != 3:
        return None
    a2, b, c0 = c[2], c[1], c[0]
    disc = b * b - 4 * a2 * c0
    if disc <= 0:
        return None
    cands = [sympy.radsimp((-b + sgn * sympy.sqrt(disc)) / (2 * a2)) for sgn in (1, -1)]
    hits = [x for x in cands if arb_from_sympy(x).overlaps(t)]
    return hits[0] if len(hits) == 1 else None


def _isolating_interval(g: flint.fmpq_poly, t: flint.arb):
    """Rational [lo, hi] (exact text) that contains the root of g in the ball t and no other
    root of g: the ball's ends rounded outward to 12 digits where that still isolates it
    (every other root's ball is certified outside), else the ball's exact ends."""
    lo, hi = _exact_binary(t.lower()), _exact_binary(t.upper())
    z = flint.fmpz_poly((g * g.denom()).numer().coeffs())
    others = [r for r, _ in z.complex_roots() if not (r.imag.is_zero() and r.real.overlaps(t))]
    x, y = Fraction(int(lo.p), int(lo.q)), Fraction(int(hi.p), int(hi.q))
    a_text, b_text = _round_decimal(x, 12, -1), _round_decimal(y, 12, 1)
    a, b = Fraction(a_text), Fraction(b_text)
    box = flint.arb(flint.fmpq(a.numerator, a.denominator)).union(
        flint.arb(flint.fmpq(b.numerator, b.denominator)))
    if not any(r.imag.contains(0) and r.real.overlaps(box) for r in others):
        return a_text, b_text                       # exact decimals
    return str(lo), str(hi)


def _inner_span(d: Domain):
    """Rationals a < b with inf D <= a and b <= sup D, certified from balls of the exact ends
    at rising precision (None when D is too narrow to separate them)."""
    prec = 128
    while prec <= MAX_PREC:
        with working_precision(prec):
            lo, hi = arb_from_sympy(d.lower), arb_from_sympy(d.upper)
            a = _exact_binary(lo.upper())
            b = _exact_binary(hi.lower())
        if a < b:
            return a, b
        prec *= 2
    return None


def _exact_binary(x) -> flint.fmpq:
    man, exp = flint.arb(x).mid().man_exp()
    man, exp = int(man), int(exp)
    return flint.fmpq(man * 2 ** exp) if exp >= 0 else flint.fmpq(man, 2 ** -exp)


def _fmt_span(a: flint.fmpq, b: flint.fmpq) -> str:
    """[a, b] for rationals a < b, rounded inward to the fewest digits (>= 6) that keep the
    two ends apart, so the printed interval lies inside [a, b]; '~' marks a rounded end."""
    x, y = Fraction(int(a.p), int(a.q)), Fraction(int(b.p), int(b.q))
    for digits in range(6, 400):
        lo, hi = _round_decimal(x, digits, 1), _round_decimal(y, digits, -1)
        if Fraction(lo) < Fraction(hi):
            break
    return (f"[{lo}{'' if Fraction(lo) == x else '~'}, {hi}{'' if Fraction(hi) == y else '~'}]")


def _round_decimal(x: Fraction, digits: int, direction: int) -> str:
    """x rounded to `digits` significant decimals, down (-1) or up (+1), as exact text."""
    if x == 0:
        return "0"
    e = math.floor(math.log10(abs(x.numerator)) - math.log10(x.denominator)) - digits + 1
    scaled = x / Fraction(10) ** e
    n = math.floor(scaled) if direction < 0 else math.ceil(scaled)
    if e >= 0:
        return str(n * 10 ** e)
    return _decimal_text(n, -e)


def _short_decimal_inside(x0: flint.fmpq, x1: flint.fmpq) -> str:
    """The decimal with fewest digits strictly between x0 < x1 (exact: a value in the box)."""
    lo, hi = Fraction(int(x0.p), int(x0.q)), Fraction(int(x1.p), int(x1.q))
    for digits in range(0, 1300):          # MAX_PREC bits are about 1233 decimal digits
        scale = Fraction(10) ** digits
        n = math.floor(lo * scale) + 1
        if Fraction(n) / scale < hi:
            text = str(Fraction(n) / scale) if digits == 0 else _decimal_text(n, digits)
            return text
    mid = (lo + hi) / 2
    return f"{mid.numerator}/{mid.denominator}"


def _decimal_text(n: int, digits: int) -> str:
    sign = "-" if n < 0 else ""
    s = str(abs(n)).rjust(digits + 1, "0")
    return f"{sign}{s[:-digits]}.{s[-digits:]}".rstrip("0").rstrip(".")


def _certainly(v: flint.arb, rel: str, holds: bool) -> bool:
    nonzero = not v.contains(0)
    if holds:
        return {"<=": v <= 0, "<": v < 0, ">=": v >= 0, ">": v > 0, "=": False, "!=": nonzero}[rel]
    return {"<=": v > 0, "<": v >= 0, ">=": v < 0, ">": v <= 0, "=": nonzero, "!=": False}[rel]


def _interval_ball(v: flint.arb) -> str:
    """A closed decimal interval that contains the ball (six digits, rounded outward)."""
    return f"[{_decimal(v.lower(), -1)}, {_decimal(v.upper(), 1)}]"


def _decimal(x: flint.arb, direction: int, digits: int = 6) -> str:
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
        return sign + (_decimal_text(abs(n), -e) if e < 0 else str(abs(n) * 10 ** e))
    mant = (body[0] + "." + body[1:]).rstrip("0").rstrip(".")
    return f"{sign}{mant}e{point}"


def _ball(v: flint.arb) -> str:
    """A certified ball as a closed decimal interval that contains it (rounded outward)."""
    return _interval_ball(v)


def _fmt(x) -> str:
    return x.str(10, radius=False) if hasattr(x, "str") else str(x)
