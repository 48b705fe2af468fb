"""Non-stationary schemes whose level-k weights are functions of h = alpha/3^k (arity m).

Every statement "for all k >= 0 and alpha in (a, b)" about an expression that depends on
alpha and k only through h is a statement about h in (0, b/m^kmin), decided exactly by
:mod:`verify.analysis.halfangle`.  Statements in which alpha or k survive separately
(e.g. cos(alpha) next to cos(alpha/3^k)) are checked level by level with certified arb
boxes for k <= K; that can refute them, never verify them for every k.

Asymptotic equivalence (Dyn and Levin 1995): S_{a^k} is compared with the stationary
scheme S_a of the limit mask a = lim a^k; ||S_{a^k} - S_a|| = Theta(h^v) with v the least
order of vanishing of a_i^k - a_i, so sum_k m^{nk} ||S_{a^k} - S_a|| converges iff n < v.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import flint
import sympy

from ..core.laurent import Laurent
from ..core.scheme import Domain, Scheme
from .arbeval import NotEvaluable, arb_value
from .halfangle import HalfAngle, NotReducible, RatFun, Undecided, _precision

__all__ = ["LevelScheme", "Decision", "Rate", "RELATIONS"]

H = sympy.Symbol("h", positive=True)
RELATIONS = ("<=", "<", ">=", ">", "=", "!=")
MAX_BISECTIONS = 6           # an undecided alpha-box is halved at most this often


@dataclass(frozen=True)
class Rate:
    """f(h) = limit + coefficient h^order + O(h^(order+1)) as h -> 0 (exact)."""
    limit: flint.fmpq
    order: int | None            # None: f equals its limit identically
    coefficient: flint.fmpq | None

    def describe(self, name="f") -> str:
        if self.order is None:
            return f"{name} = {self.limit} identically"
        return f"{name} = {self.limit} + ({self.coefficient}) h^{self.order} + O(h^{self.order + 1})"


@dataclass
class Decision:
    status: str                  # 'holds' | 'fails' | 'undecided'
    method: str                  # 'exact' | 'certified-interval' | 'none'
    evidence: list[str] = field(default_factory=list)
    region: list[str] = field(default_factory=list)     # where it fails, in (alpha, k)
    counterexample: str | None = None


def _rel_ok(sign: int, rel: str) -> bool:
    return {"<=": sign <= 0, "<": sign < 0, ">=": sign >= 0, ">": sign > 0,
            "=": sign == 0, "!=": sign != 0}[rel]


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
        """Substitute alpha = m^k h; alpha and k disappear when expr depends on alpha/m^k."""
        e = expr.subs(self.alpha, H * sympy.Integer(self.m) ** self.k)
        e = sympy.powsimp(sympy.expand_power_exp(e), force=True)
        return e

    def is_h_only(self, e: sympy.Expr) -> bool:
        return not (e.free_symbols - {H})

    def h_range(self, domain: Domain, kmin: int = 0) -> tuple[sympy.Expr, bool]:
        """sup of alpha/m^k over the domain and k >= kmin, and whether it is attained."""
        return domain.upper / sympy.Integer(self.m) ** kmin, domain.upper_closed

    def half_angle(self, exprs, domain: Domain, kmin: int = 0) -> HalfAngle:
        upper, closed = self.h_range(domain, kmin)
        return HalfAngle(H, upper, closed, list(exprs))

    # ------------------------------------------------------------ limits and rates
    def rate(self, expr_h: sympy.Expr, domain: Domain) -> Rate:
        ha = self.half_angle([expr_h], domain)
        f = ha.ratfun(expr_h)
        limit = f.at_zero()
        rest = f - RatFun.const(limit)
        if rest.is_zero:
            return Rate(limit, None, None)
        order = rest.order_at_zero()
        coefficient = rest.leading_at_zero() / flint.fmpq(2 * ha.N) ** order
        return Rate(limit, order, coefficient)

    def limit_mask(self, domain: Domain) -> Laurent:
        return Laurent.from_dict({i: self.rate(c, domain).limit for i, c in self.mask_h.items()})

    def difference_order(self, domain: Domain, target: Laurent | None = None):
        """Least order v of a_i^k - a_i (a = target or the limit mask), with the exact
        leading coefficient of max_r sum_i |a_{mi+r}^k - a_{mi+r}| ~ c h^v."""
        target = target or self.limit_mask(domain)
        lows = {}
        for i, c in self.mask_h.items():
            r = self.rate(c - sympy.Rational(str(target[i])), domain)
            if r.limit != 0:
                return 0, None, r
            if r.order is not None:
                lows[i] = r
        if not lows:
            return None, flint.fmpq(0), None
        v = min(r.order for r in lows.values())
        per_residue = {}
        for i, r in lows.items():
            if r.order == v:
                per_residue[i % self.m] = per_residue.get(i % self.m, flint.fmpq(0)) + abs(r.coefficient)
        return v, max(per_residue.values()), None

    def divisible_by_smoothing_factor(self, domain: Domain):
        """Whether (1 + z + ... + z^(m-1)) divides a^k(z) for every level: the m sub-mask
        sums coincide identically in h.  Returns (bool, the sums as h-expressions)."""
        sums = [sympy.Add(*[c for i, c in self.mask_h.items() if i % self.m == r])
                for r in range(self.m)]
        ha = self.half_angle(sums, domain)
        first = ha.ratfun(sums[0])
        same = all((ha.ratfun(s) - first).is_zero for s in sums[1:])
        return same, sums

    # ------------------------------------------------------------ relations
    def decide(self, lhs: sympy.Expr, rel: str, rhs: sympy.Expr, domain: Domain,
               kmin: int = 0, max_level: int = 3, boxes: int = 64) -> Decision:
        """Decide lhs REL rhs for every alpha in domain and every level k >= kmin."""
        lhs_h, rhs_h = self.to_h(lhs), self.to_h(rhs)
        # expanding an equation lets sympy cancel identical terms before the reduction
        diff = sympy.expand(lhs_h - rhs_h) if rel in ("=", "!=") else lhs_h - rhs_h
        if self.is_h_only(lhs_h) and self.is_h_only(rhs_h):
            try:
                return self._decide_exact(diff, rel, domain, kmin)
            except (NotReducible, Undecided) as err:
                fallback = f"exact reduction not possible ({err}); "
        else:
            fallback = "alpha and k do not enter only through alpha/3^k; "
        decision = self._decide_boxes(lhs, rel, rhs, domain, kmin, max_level, boxes)
        decision.evidence.insert(0, fallback + "checked level by level with certified boxes")
        return decision

    def _decide_exact(self, diff, rel, domain, kmin) -> Decision:
        ha = self.half_angle([diff], domain, kmin)
        f = ha.ratfun(diff)
        upper, _ = self.h_range(domain, kmin)
        ev = [f"with h = alpha/{self.m}^k in (0, {upper}) and t = tan(h/{2 * ha.N}), "
              f"lhs - rhs is an exact rational function of t (numerator degree "
              f"{max(f.num.degree(), 0)}, denominator degree {f.den.degree()})"]
        profile = ha.sign_profile(f)
        if profile.zero:
            ok = rel in ("=", "<=", ">=")
            ev.append("lhs - rhs is identically zero")
            return Decision("holds" if ok else "fails", "exact", ev,
                            [] if ok else ["everywhere"])
        pole_roots = (ha.sign_profile(RatFun(f.den, flint.fmpq_poly([1]))).roots
                      if f.den.degree() > 0 else ())
        poles = [_fmt(ha.h_of_t(r)) for r in pole_roots]
        if poles:
            ev.append("lhs - rhs has poles inside the domain at h = " + ", ".join(poles))
        bad = [c for c in profile.cells if not _rel_ok(c.sign, rel)]
        with _precision(ha.prec):
            zero_inside = [r for r in profile.roots if not any(r.overlaps(p) for p in pole_roots)]
        if rel in ("<", ">", "!=") and zero_inside:
            bad_points = [f"h = {_fmt(ha.h_of_t(r))}" for r in zero_inside]
        else:
            bad_points = []
        if not bad and not bad_points and not poles:
            signs = sorted(profile.signs)
            ev.append(f"certified sign of lhs - rhs on every cell between its "
                      f"{len(profile.roots)} root(s) in the domain: {signs}")
            return Decision("holds", "exact", ev)
        region, counter = [], None
        for c in bad:
            lo, hi = ha.cell_h(c)
            region.append(f"h in ({_fmt(lo)}, {_fmt(hi)})")
            if counter is None:
                counter = self._counterexample(ha, c.witness, f, kmin)
        region += bad_points + [f"pole at h = {p}" for p in poles]
        ev.append("fails for " + "; ".join(region) + " (h = alpha/" + f"{self.m}^k)")
        if domain.lower == domain.upper:
            return self._decide_point(ha, f, rel, domain, kmin, ev)
        levels = self._levels_of(region_cells=[ha.cell_h(c) for c in bad], domain=domain,
                                 kmin=kmin)
        if bad and not levels:
            ev.append("the failing values of h are not of the form alpha/3^k with alpha in the "
                      "domain: undecided")
            return Decision("undecided", "none", ev)
        if levels:
            ev.append("in terms of (alpha, k): " + "; ".join(levels))
        if counter:
            ev.append(counter)
        return Decision("fails", "exact", ev, region, counter)

    def _decide_point(self, ha, f, rel, domain, kmin, ev, levels=6) -> Decision:
        """A single parameter value: test the points h = alpha/m^k, k = kmin..kmin+levels-1."""
        with _precision(ha.prec):
            for k in range(kmin, kmin + levels):
                t = ha.t_of_h(domain.lower / sympy.Integer(self.m) ** k)
                den = flint.arb_poly(f.den)(t)
                if den.contains(0):
                    continue
                v = flint.arb_poly(f.num)(t) / den
                if _certainly(v, rel, False):
                    counter = (f"counterexample: k = {k}, alpha = {domain.lower}: lhs - rhs = "
                               f"{v.str(8, radius=False)} (certified ball {_interval(v)})")
                    ev.append(counter)
                    return Decision("fails", "certified-interval", ev, [f"k = {k}"], counter)
        ev.append(f"the relation fails for some h in (0, {domain.lower}] but not certifiably at "
                  f"h = alpha/{self.m}^k for k < {kmin + levels}")
        return Decision("undecided", "none", ev)

    def _counterexample(self, ha, t_witness, f, kmin) -> str:
        h = ha.h_of_t(t_witness)
        with _precision(ha.prec):
            v = f.num(t_witness) / f.den(t_witness)
            k = kmin
            alpha = h * self.m ** k
        sign = "> 0" if v > 0 else "< 0"
        approx = flint.arb(v.p) / flint.arb(v.q)
        return (f"counterexample: k = {k}, alpha = {_fmt(alpha)} (t = tan(h/{2 * ha.N}) = "
                f"{_short(t_witness)} exactly), where lhs - rhs = {approx.str(6, radius=False)} "
                f"{sign} (exact sign)")

    def _levels_of(self, region_cells, domain, kmin, limit=3):
        out = []
        lo_a = float(sympy.N(domain.lower))
        hi_a = float(sympy.N(domain.upper))
        for lo, hi in region_cells:
            lo_h, hi_h = float(lo.mid()), float(hi.mid())
            for k in range(kmin, kmin + limit):
                a, b = max(lo_h * self.m ** k, lo_a), min(hi_h * self.m ** k, hi_a)
                if a < b:
                    out.append(f"k = {k}: alpha in ({a:.6g}, {b:.6g})")
        return out

    def _decide_boxes(self, lhs, rel, rhs, domain, kmin, max_level, boxes) -> Decision:
        lo = float(sympy.N(domain.lower))
        hi = float(sympy.N(domain.upper))
        failed, unknown, held = None, 0, 0
        for k in range(kmin, max_level + 1):
            f = sympy.expand_power_exp((lhs - rhs).subs(self.k, k))
            todo = [(lo + (hi - lo) * j / boxes, lo + (hi - lo) * (j + 1) / boxes, 0)
                    for j in range(boxes)]
            while todo:
                a_lo, a_hi, depth = todo.pop()
                a = flint.arb((a_lo + a_hi) / 2, (a_hi - a_lo) / 2)
                try:
                    v = arb_value(f, {self.alpha: a})
                except (NotEvaluable, ZeroDivisionError):
                    v = None
                if v is not None and _certainly(v, rel, True):
                    held += 1
                elif v is not None and _certainly(v, rel, False):
                    if failed is None:
                        failed = (k, a, v)
                elif depth < MAX_BISECTIONS:
                    mid = (a_lo + a_hi) / 2
                    todo += [(a_lo, mid, depth + 1), (mid, a_hi, depth + 1)]
                else:
                    unknown += 1
            if failed:
                break
        ev = [f"levels k = {kmin}..{max_level}, {boxes} alpha-boxes each, bisected up to "
              f"{MAX_BISECTIONS} times: {held} boxes certified, {unknown} undecided"]
        if failed:
            k, a, v = failed
            counter = (f"counterexample: k = {k}, every alpha in {_interval(a)}, where lhs - rhs "
                       f"lies in {_interval(v)} (certified)")
            return Decision("fails", "certified-interval", ev + [counter], [f"k = {k}, alpha in {a}"],
                            counter)
        ev.append(f"no asymptotic argument for k > {max_level}: undecided beyond")
        return Decision("undecided", "none", ev)


def _certainly(v: flint.arb, rel: str, holds: bool) -> bool:
    nonzero = not v.contains(0)
    if holds:
        return {"<=": v <= 0, "<": v < 0, ">=": v >= 0, ">": v > 0, "=": False, "!=": nonzero}[rel]
    return {"<=": v > 0, "<": v >= 0, ">=": v < 0, ">": v <= 0, "=": nonzero, "!=": False}[rel]


def _interval(v: flint.arb) -> str:
    return f"[{float(v.lower()):.6g}, {float(v.upper()):.6g}]"


def _short(q: flint.fmpq) -> str:
    text = str(q)
    return text if len(text) < 40 else f"{text[:18]}...{text[-18:]}"


def _fmt(x: flint.arb) -> str:
    return x.str(10, radius=False) if hasattr(x, "str") else str(x)
