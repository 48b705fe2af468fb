"""The Dyn-Levin smoothness argument for a level-dependent scheme, hypothesis by hypothesis.

Dyn and Levin (1995, Theorem 8): if the masks a^k and a have finite support in one common
index set, S_a is C^n and sum_k m^(n k) ||S_{a^k} - S_a||_inf < oo, then {S_{a^k}} is C^n.
For n >= 1 the argument runs through the divided-difference schemes a_n^k = m^n a^k / sigma^n,
which must exist at every level (i), be asymptotically equivalent to S_{a_n} (ii), and S_{a_n}
itself must converge: the limit scheme C^n by contractivity of its own (1/m) S_{n+1} (iii).
:func:`smoothness_argument` certifies each hypothesis or names the one that fails or stays
open; the claim kind maps the record to a verdict.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from ..core.laurent import Laurent
from ..core.scheme import Domain
from .ratfun import NotReducible, Undecided
from .stationary import Budget, StationaryAnalysis

if TYPE_CHECKING:
    from .nonstationary import LevelAnalysis

__all__ = ["DYN_LEVIN_1995", "DIVIDED_DIFFERENCES", "SmoothnessArgument", "smoothness_argument"]

DYN_LEVIN_1995 = (
    "Dyn and Levin, 'Analysis of asymptotically equivalent binary subdivision schemes', J. Math. "
    "Anal. Appl. 193 (1995) 594-621, Theorem 8 (p. 607; the m-ary form as quoted in "
    "Siddiqi-Younis, Theorem 2.1): if the masks a^k and a have finite support in one common "
    "index set, S_a is C^n and sum_k m^(n k) ||S_{a^k} - S_a||_inf < oo, then {S_{a^k}} is C^n")
DIVIDED_DIFFERENCES = (
    "for n >= 1 the argument runs through the n-th divided-difference schemes a_n^k = m^n a^k / "
    "sigma^n, sigma = 1 + z + ... + z^(m-1), which exist only when sigma(z)^n | a^k(z) at every "
    "level, and which must be asymptotically equivalent to S_{a_n} (sum_k ||S_{a_n^k} - S_{a_n}|| "
    "< oo); with an exact factor at every level this follows from the weighted condition, since "
    "a_n^k - a_n = m^n (a^k - a)/sigma^n; and S_{a_n} itself must converge: the limit scheme C^n "
    "by contractivity of its own (1/m) S_{n+1}, not merely phi_a in C^n (through a stable "
    "generator, say)")


@dataclass
class SmoothnessArgument:
    """The argument for C^n of {S_{a^k}} through the limit scheme S_a = lim S_{a^k}.

    stationary: a^k = a on the whole set of h (the scheme is S_a; then only the limit's
    decision counts); else failed / open: the hypotheses not satisfied / not decided
    (both empty: every hypothesis is certified).  lines: the evidence, in order; derived:
    limit_class, difference_order, factor_every_level, limit_own_class."""
    n: int
    limit: Laurent
    analysis: StationaryAnalysis
    decision: Any                       # the limit's regularity decision (holds, lines, hint, method)
    order: int | None
    lead: Any
    stationary: bool
    lines: list[str] = field(default_factory=list)
    failed: list[str] = field(default_factory=list)
    open: list[str] = field(default_factory=list)
    derived: dict = field(default_factory=dict)

    @property
    def certified(self) -> bool:
        return not self.stationary and not self.failed and not self.open


def smoothness_argument(la: "LevelAnalysis", dom: Domain, n: int, budget: Budget) -> SmoothnessArgument:
    """Check the hypotheses of Dyn-Levin for C^n on the set of h of the domain (the masks are
    assumed to exist there: LevelAnalysis.masks_defined).  Raises NoLimit when a weight has no
    finite limit, NotReducible / Undecided / ZeroDivisionError when the limit is not exact."""
    m = la.m
    limit = la.limit_mask(dom)
    an = StationaryAnalysis(limit, m, budget)
    dec = an.regularity.decide(n)                 # the regularity facade of the limit scheme
    v, lead, _ = la.difference_order(dom, limit)
    derived: dict[str, Any] = {"limit_class": an.regularity.lower_class[0], "difference_order": v}
    ev = [f"limit scheme a = lim a^k = {limit}: C^{n} "
          + {True: "certified", False: "certified false", None: "undecided"}[dec.holds]
          + (f" ({dec.lines[-1]})" if dec.lines else "")]
    if la.contains_zero(dom):
        ev.append(f"{la.parameter.name} = 0 is in the domain: there h = 0 and a^k = a at every level")
    arg = SmoothnessArgument(n, limit, an, dec, v, lead, v is None, ev, [], [], derived)
    if v is None:
        # the level masks are the limit mask on the set of h: the stationary scheme S_a
        ev.append(("the set of h is the single point h = 0 (alpha = 0 only): a^k is the value "
                   "of the weights at h = 0, a^k = a" if la.only_zero(dom) else
                   "a^k - a vanishes identically in h")
                  + ": S_{a^k} = S_a at every level, so the scheme is the stationary scheme S_a")
        derived["factor_every_level"] = None
        return arg
    ev.append(f"||S_{{a^k}} - S_a|| = Theta(h^{v}) = Theta({m}^(-{v} k)) for fixed alpha > 0 "
              f"(exact leading coefficient {lead})")
    ev.append(_support_line(la, dom))
    dm = _factor(la, dom, arg)
    _series(la, arg, dm)
    _limit_own(la, arg)
    return arg


def _support_line(la: "LevelAnalysis", dom: Domain) -> str:
    """The common finite support of a^k and a (a hypothesis of the theorem)."""
    try:
        sup = la.support(dom)
    except (NotReducible, Undecided, ZeroDivisionError):
        sup = None
    if sup is not None and sup.certified:
        zero = (f"; a_i^k vanishes identically for i in {list(sup.zero)}" if sup.zero else "")
        return (f"the masks a^k and a are supported in [{sup.lower}, {sup.upper}] (the outermost "
                f"weights that are not identically zero{zero}): one common finite support")
    return (f"the masks a^k and a are supported within the index range [{min(la.mask_h)}, "
            f"{max(la.mask_h)}] of the rules (one common finite support, by construction)")


def _factor(la: "LevelAnalysis", dom: Domain, arg: SmoothnessArgument):
    """(i) sigma^n | a^k(z) identically in h; returns the DifferenceMasks (None: n = 0 or
    undecided)."""
    n, m, ev = arg.n, la.m, arg.lines
    if n < 1:
        arg.derived["factor_every_level"] = True
        return None
    try:
        dm = la.difference_masks(dom, n)
    except (NotReducible, Undecided, ZeroDivisionError) as err:
        arg.derived["factor_every_level"] = None
        arg.open.append(f"(i) sigma(z)^{n} | a^k(z) at every level could not be decided: {err}")
        return None
    arg.derived["factor_every_level"] = dm.divides
    if dm.divides:
        ev.append(f"(i) sigma(z)^{n} | a^k(z) identically in h (exact division over Q(t), "
                  f"remainders 0): a_{n}^k = {m}^{n} a^k / sigma^{n} exists at every level, "
                  f"with limit a_{n} = {dm.limit} and ||S_{{a_{n}^k}} - S_{{a_{n}}}|| = "
                  + ("0" if dm.order is None else f"Theta(h^{dm.order})"))
    else:
        j = dm.failed_at or 1
        arg.failed.append(f"(i) sigma(z)^{n} does not divide a^k(z) identically in h: "
                          + (f"sigma^{j - 1} does, " if j > 1 else "")
                          + f"sigma^{j} does not (exact division over Q(t) leaves a nonzero "
                          f"remainder), so the divided-difference masks a_{n}^k do not exist "
                          "at every level")
    return dm


def _series(la: "LevelAnalysis", arg: SmoothnessArgument, dm) -> None:
    """(ii) sum_k m^(nk) ||S_{a^k} - S_a|| < oo (and for the divided differences)."""
    n, m, v = arg.n, la.m, arg.order
    assert v is not None
    if v > n:
        arg.lines.append(f"(ii) sum_k {m}^({n} k) ||S_{{a^k}} - S_a|| < oo: the terms are "
                         f"Theta({m}^(-{v - n} k)) (order {v} > {n})")
        if dm is not None and dm.divides and dm.order is not None and dm.order < 1:
            arg.failed.append("(ii) the divided-difference schemes are not asymptotically equivalent")
    else:
        arg.failed.append(f"(ii) sum_k {m}^({n} k) ||S_{{a^k}} - S_a|| diverges (order {v} <= {n})")


def _limit_own(la: "LevelAnalysis", arg: SmoothnessArgument) -> None:
    """(iii) the limit scheme is C^n through its own difference schemes: the argument uses
    that S_a and its divided-difference schemes S_{a_1}, ..., S_{a_n} converge, i.e. that
    (1/m) S_{n+1} of a itself is contractive; phi_a in C^n (e.g. through a stable
    generator) does not give that."""
    n, m, an, dec = arg.n, la.m, arg.analysis, arg.decision
    sm = an.smoothness
    own = sm.certified_class
    arg.derived["limit_own_class"] = own
    if dec.holds is True and own >= n:
        arg.lines.append(f"(iii) the limit scheme S_a is C^{n} by contractivity of its own (1/{m}) "
                         f"S_{n + 1} (certified C^{own} that way), so S_a and its divided-difference "
                         f"schemes up to S_{{a_{n}}} converge, as the argument needs")
    elif dec.holds is False:
        arg.failed.append(f"(iii) the limit scheme S_a is certified not C^{n}")
    elif dec.holds is True:
        t = sm.next_test
        status = None if t is None else t.status
        own_text = (f"S_a is C^{own} by its own contractivity only" if own >= 0 else
                    "the convergence of S_a is not certified by its own (1/m) S_1")
        if status in ("not-contractive", "no-difference-scheme"):
            why = ("is certified not contractive (a product of transition matrices with "
                   "spectral radius >= 1)" if status == "not-contractive" else
                   f"does not exist (a(z) has only {an.factors} smoothing factor(s))")
            arg.failed.append(
                f"(iii) the limit's divided-difference scheme S_{{a_{n}}} does not converge: "
                f"(1/{m}) S_{own + 2} of a {why}, so {own_text}; phi_a is C^{n} (by the "
                f"limit's regularity facade, see above), but the divided-difference argument "
                f"needs S_{{a_{n}}} itself to converge, i.e. (1/{m}) S_{n + 1} of a contractive")
        else:
            arg.open.append(
                f"(iii) phi_a is C^{n}, but whether the limit's own (1/{m}) S_{n + 1} is "
                f"contractive (so that S_{{a_{n}}} converges, as the argument needs) was not "
                f"decided: {own_text} (raise: "
                + ("--max-class" if sm.capped else "--max-steps or --max-word-length") + ")")
    else:
        arg.open.append(f"(iii) C^{n} of the limit scheme S_a was not decided"
                        + (f" (raise: {dec.hint})" if dec.hint else ""))
