"""LevelAnalysis: every decision about a level-dependent scheme whose level-k weights are
functions of h = alpha/m^k (arity m), lazy and cached.

The facade holds the masks as exact functions of h and answers, over the exact set of h that a
claim's domain and levels give (:class:`~verify.analysis.hset.HSet`): whether a relation holds
(:meth:`LevelAnalysis.decide`, :mod:`verify.analysis.level_decide`), whether the masks or given
expressions exist (no pole), identities, limits and rates as h -> 0, the support and the
smoothing factor of the masks, the divided-difference masks, and the Dyn-Levin smoothness
argument (:mod:`verify.analysis.level_smoothness`).  Claim kinds only ask it and turn the
records (:mod:`verify.analysis.level_results`) into verdicts and evidence text.

Where an expression is defined (one rule for every kind): an expression is the function of h
given by its reduced rational function of t, so a removable singularity is its continuous
extension (sin(h)^2/sin(h) = sin h, cot(h) tan(h) = 1, sin(2h)/sin(h) = 2 cos h, also at h = 0)
and the expression is undefined exactly at its poles (:mod:`verify.analysis.halfangle`).

Asymptotic equivalence (Dyn and Levin 1995): S_{a^k} is compared with the stationary
scheme S_a of the limit mask a = lim a^k; ||S_{a^k} - S_a|| = Theta(h^v) with v the least
order of vanishing of a_i^k - a_i, so sum_k m^{nk} ||S_{a^k} - S_a|| converges iff n < v.
The theorem needs every level's mask a^k to exist: :meth:`LevelAnalysis.masks_defined`
certifies that every weight is finite on S, or names the (alpha, k) of a pole.  The order v
is taken on S: when S is the single point h = 0 (alpha = 0 only) every a^k is the limit a and
v is None (:meth:`LevelAnalysis.difference_order`).  The support of the masks on S is that of
the outermost weights that are not identically zero there (:meth:`LevelAnalysis.support`).  For C^n the
divided-difference masks a_n^k = m^n a^k / sigma^n (sigma = 1 + z + ... + z^(m-1)) must exist
at every level: :meth:`LevelAnalysis.difference_masks` divides exactly over Q(t).
"""
from __future__ import annotations

from typing import Any, Callable

import flint
import mpmath
import sympy

from ..core.laurent import Laurent
from ..core.precision import working_precision
from ..core.scheme import Domain, Scheme
from .arbeval import arb_value
from .exacttext import domain_text, exact_text
from .halfangle import HalfAngle
from .hset import H, HSet, split_shifts
from .level_decide import decide_boxes, decide_exact, judge
from .level_results import RELATIONS, Decision, DifferenceMasks, FactorDecision, MaskSupport, NoLimit, Rate
from .level_smoothness import SmoothnessArgument, smoothness_argument
from .ratfun import NotReducible, RatFun, Undecided
from .signchart import SignChart
from .subdivide import max_difference, subdivide

__all__ = ["LevelAnalysis", "Decision", "Rate", "HSet", "RELATIONS", "NoLimit", "DifferenceMasks",
           "MaskSupport", "FactorDecision", "H", "exact_text", "domain_text"]


class LevelAnalysis:
    """The level-k masks of a non-stationary scheme as exact functions of h, and every
    decision about them (cached per domain: a Domain is a frozen, hashable record)."""

    def __init__(self, scheme: Scheme, parameter: str | None = None):
        if scheme.level is None:
            raise ValueError(f"scheme {scheme.key} is stationary")
        names = list(scheme.parameters)
        if parameter is None and len(names) != 1:
            raise ValueError(f"scheme {scheme.key} needs exactly one parameter, has {names}")
        self.scheme = scheme
        self.m = scheme.arity
        self.k: sympy.Symbol = scheme.level
        self.parameter = scheme.parameters[parameter or names[0]]
        self.alpha = self.parameter.symbol
        self.mask = dict(scheme.mask)
        self._cache: dict[tuple, Any] = {}
        self.mask_h = {i: self.to_h(c) for i, c in scheme.mask.items()}

    def __repr__(self) -> str:
        return (f"LevelAnalysis({self.scheme.key!r}, m={self.m}, {len(self.mask)} weights in "
                f"h = {self.alpha}/{self.m}^{self.k})")

    def _cached(self, key: tuple, compute: Callable[[], Any]) -> Any:
        if key not in self._cache:
            self._cache[key] = compute()
        return self._cache[key]

    # ------------------------------------------------------------ expressions
    def to_h(self, expr: sympy.Expr) -> sympy.Expr:
        """Substitute alpha = m^k h; alpha and k disappear when expr depends on alpha/m^k.
        A trigonometric function of q h + c (c a constant) is expanded by the addition
        theorem, so that sqrt(2) sin(h + pi/4) becomes sin h + cos h exactly."""
        return self._cached(("to_h", expr), lambda: self._to_h(expr))

    def _to_h(self, expr: sympy.Expr) -> sympy.Expr:
        e = expr.subs(self.alpha, H * sympy.Integer(self.m) ** self.k)
        e = sympy.powsimp(sympy.expand_power_exp(e), force=True)
        return split_shifts(e)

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
        """f = expr_h as h -> 0: its limit, order and exact leading coefficient (cached)."""
        return self._cached(("rate", expr_h, domain), lambda: self._rate(expr_h, domain))

    def _rate(self, expr_h: sympy.Expr, domain: Domain) -> Rate:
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
        if coefficients is None:
            return self._cached(("limit", domain), lambda: self._limit(domain, self.mask_h))
        return self._limit(domain, coefficients)

    def _limit(self, domain: Domain, items: dict) -> Laurent:
        limits = {}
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

    @staticmethod
    def contains_zero(domain: Domain | None) -> bool:
        """Whether alpha = 0 (so h = 0 at every level) is in the domain."""
        return domain is not None and domain.lower == 0 and domain.lower_closed

    @staticmethod
    def has_positive(domain: Domain | None) -> bool:
        """Whether the domain has a value alpha > 0 (it is not the single point 0)."""
        return domain is not None and domain.upper != 0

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
        lows: dict[int, tuple[int, flint.fmpq]] = {}         # index -> (order, |coefficient|)
        offsets: dict[int, flint.fmpq] = {}
        first: Rate | None = None
        for i in sorted(set(coeffs) | set(target.terms())):
            q = flint.fmpq(target[i])
            r = self.rate(coeffs.get(i, sympy.Integer(0)) - sympy.Rational(int(q.p), int(q.q)), domain)
            if r.limit is None:
                raise NoLimit(i, r)
            if r.limit != 0:
                offsets[i] = abs(r.limit)
                first = first or r
            elif r.order is not None and r.coefficient is not None and not point:
                lows[i] = (r.order, abs(r.coefficient))
        if offsets:
            return 0, self._per_residue(offsets), first
        if not lows:
            return None, flint.fmpq(0), None
        v = min(order for order, _ in lows.values())
        return v, self._per_residue({i: c for i, (order, c) in lows.items() if order == v}), None

    def _per_residue(self, values: dict[int, flint.fmpq]) -> flint.fmpq:
        sums: dict[int, flint.fmpq] = {}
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
        return self._cached(("factor", domain), lambda: self._smoothing_factor(domain))

    def _smoothing_factor(self, domain: Domain) -> FactorDecision:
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
        return self._cached(("support", domain), lambda: self._support(domain))

    def _support(self, domain: Domain) -> MaskSupport:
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
        return self._cached(("differences", domain, n), lambda: self._difference_masks(domain, n))

    def _difference_masks(self, domain: Domain, n: int) -> DifferenceMasks:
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
            return judge(chart, hs, None, ha)
        except (NotReducible, Undecided, ZeroDivisionError) as err:
            return Decision("undecided", "none", [f"finiteness could not be certified: {err}"])

    def identity(self, expr: sympy.Expr, domain: Domain, kmin: int = 0) -> Decision:
        """expr = 0 at every (alpha, k) of the set: 'holds' only when certified (the zero
        rational function), 'fails' with a point of the set where expr is certified nonzero
        or undefined, 'undecided' otherwise (never read as 'not identical')."""
        return self.decide(expr, "=", sympy.Integer(0), domain, kmin)

    def masks_defined(self, domain: Domain) -> Decision:
        """Every weight a_i^k finite for every alpha in the domain and every k >= 0 (cached:
        every kind about the masks asks it first)."""
        weights = {f"a_{i}^k": c for i, c in sorted(self.mask.items())}
        return self._cached(("masks-defined", domain), lambda: self.defined(weights, domain))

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
                return decide_exact(lhs_h, rhs_h, diff, rel, hs)
            except (NotReducible, ZeroDivisionError) as err:
                fallback = f"exact reduction not possible ({err}); "
            except Undecided as err:
                fallback = f"the exact decision was not reached ({err}); "
        else:
            fallback = f"{self.alpha} and k do not enter only through {self.alpha}/{self.m}^k; "
        decision = decide_boxes(lhs, rel, rhs, hs, self.alpha, self.k, max_level, boxes)
        decision.evidence.insert(0, fallback + "checked level by level with certified boxes")
        return decision

    # ------------------------------------------------------------ smoothness and evidence
    def smoothness(self, domain: Domain, n: int, budget) -> SmoothnessArgument:
        """The Dyn-Levin argument for C^n on the set of h (cached per domain, class and budget;
        see :func:`~verify.analysis.level_smoothness.smoothness_argument` for what it raises)."""
        return self._cached(("smoothness", domain, n, id(budget)),
                            lambda: smoothness_argument(self, domain, n, budget))

    def level_mask(self, alpha, k: int, prec: int = 160) -> dict[int, flint.arb]:
        """Certified balls of the level-k weights at the exact value alpha (NotEvaluable or
        ZeroDivisionError where a weight cannot be enclosed)."""
        with working_precision(prec):
            h = arb_value(alpha, {}) / self.m ** k
            return {i: arb_value(c, {H: h}) for i, c in self.mask_h.items()}

    def regularity_estimate(self, alpha, levels: int, order: int = 5) -> list[float]:
        """Numerical Hoelder estimates log_m(max|D^order p^k| / max|D^order p^(k+1)|) from
        `levels` steps of subdivision of the delta sequence at alpha (mpmath at 40 digits,
        the level masks from the midpoints of certified balls): evidence only, never a
        verdict."""
        masks = (self.level_mask(alpha, k) for k in range(levels))
        with mpmath.workdps(40):
            maxima = [max_difference(s, order, 40) for s in subdivide(masks, self.m, dps=40)]
            return [float(mpmath.log(maxima[i] / maxima[i + 1], self.m)) for i in range(len(maxima) - 1)]
