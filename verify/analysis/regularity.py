"""The one regularity decision of a stationary scheme: C^k, Hoelder exponent, approximation order.

Every smoothness, Hoelder and approximation-order claim, the range and optimality claims at a
parameter value, ``analyze`` and the reports' facts ask this module; none of them decides again.
Each answer carries its reasons, with the theorem applied and the status of its hypotheses:

* convergence: S_a converges uniformly iff (1/m) S_1 is contractive (Dyn, Gregory and Levin,
  Constr. Approx. 7 (1991)); sub-mask sums 1 are necessary.  No stability is needed.
* C^k, sufficient: (1/m) S_{k+1} contractive => C^k (Dyn and Levin, Acta Numerica 11 (2002),
  Thm 4.16), for any shifts.
* C^k, necessary, only for stable shifts of the basic limit function phi (decided exactly in
  :mod:`verify.analysis.stability`): C^k implies (1 + ... + z^(m-1))^(k+1) | a(z) and
  rho((1/m) S_{k+1}) < 1, so JSR = 1 exactly means "not C^k" (Jia, "Subdivision schemes in L_p
  spaces", Adv. Comput. Math. 3 (1995); Dyn-Levin 2002 section 4).
* Hoelder exponent: Rioul's alpha = (n - 1) - log_m rho((1/m) S_n) (Rioul, SIAM J. Math. Anal.
  23 (1992); any m: Dyn-Levin 2002) is a lower bound for every mask and the exponent of phi for
  stable shifts.
* Unstable shifts: a(z) = b(z) c(z^m)/c(z) with b's shifts stable (the stable generator,
  verify.analysis.stability), and phi_a = (c * psi_b)/c(1).  phi_a and psi_b have the same
  regularity: on every unit window [s, s + 1] the vectors (phi_a(x + k))_k and
  (psi_b(x + i))_i are finite sequences related by convolution with c, and deconvolution by
  the nonzero polynomial c is a fixed linear map, so each function is, on the window, a finite
  combination of shifts of the other (elementary; cf. Ron and Shen, J. Approx. Theory 106
  (2000) on regularity without stability).  So every regularity question about phi_a is
  decided on psi_b, whose shifts are stable.  (Whether S_a converges is decided on a itself.)
* Approximation order of a convergent scheme = 1 + the degree its limit reproduces, decided
  through the Strang-Fix order (verify.analysis.reproduction.limit_reproduction); it equals
  Conti-Hormann's step-by-step degree + 1 when the shifts are linearly independent.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from typing import TYPE_CHECKING

import flint
import sympy

from ..core.precision import decimal_bounds, interval_text
from .derivations import describe_test, holder_lines
from .holder import HolderExponent
from .reproduction import LimitReproduction, limit_reproduction
from .stability import ShiftStability, StableGenerator, shift_stability, stable_generator

if TYPE_CHECKING:
    from .stationary import StationaryAnalysis

__all__ = ["Regularity", "ClassDecision", "Exponent", "Approximation", "family_stability",
           "DGL", "DYN_LEVIN", "STABLE_NECESSARY", "RIOUL"]

DGL = ("S_a converges iff (1/m) S_1 is contractive (Dyn, Gregory and Levin, Constr. Approx. 7 "
       "(1991); no stability assumption)")
DYN_LEVIN = "(1/m) S_{k+1} contractive => C^k (Dyn and Levin, Acta Numerica 11 (2002), Thm 4.16)"
STABLE_NECESSARY = ("with stable shifts, C^k implies (1 + ... + z^(m-1))^(k+1) | a(z) and "
                    "rho((1/m) S_{k+1}) < 1 (Jia, Adv. Comput. Math. 3 (1995); Dyn and Levin 2002 "
                    "section 4)")
RIOUL = ("Rioul's exponent alpha = (n - 1) - log_m rho((1/m) S_n) (Rioul, SIAM J. Math. Anal. 23 "
         "(1992); Dyn and Levin 2002): a lower bound of the Hoelder exponent of phi for every mask, "
         "its value when the shifts of phi are stable")
GENERATOR = ("phi_a = (c * psi_b)/c(1) with a(z) = b(z) c(z^m)/c(z) (uniqueness of the normalised "
             "refinable distribution); on every unit window each of phi_a, psi_b is a finite "
             "combination of shifts of the other (deconvolution by c), so they have the same C^k "
             "class and Hoelder exponent, and psi_b's shifts are stable")
BUDGET_HINT = ("raise the budget (--max-steps for ||((1/m) S_n)^L||, --max-word-length for "
               "products of transition matrices)")


@dataclass(frozen=True)
class ClassDecision:
    """Is the scheme C^k?  holds: True / False (certified) / None (undecided).

    An undecided answer says why: ``missing`` names a theorem or hypothesis that is not
    available (a gap), ``hint`` what budget to raise (inconclusive).
    """
    k: int
    holds: bool | None
    method: str                       # 'exact' | 'certified-interval' | 'none'
    lines: tuple[str, ...]
    missing: str | None = None
    hint: str | None = None
    maximal: bool = False             # the question was "C^k and not C^(k+1)"

    def __repr__(self) -> str:
        """The question, the answer, the method; the derivation is in ``lines``."""
        question = f"exactly C^{self.k}" if self.maximal else f"C^{self.k}"
        answer = {True: "holds", False: "fails", None: "undecided"}[self.holds]
        extra = "".join(f", {name}: {value}" for name, value in (("missing", self.missing), ("hint", self.hint))
                        if value)
        return f"ClassDecision({question} {answer}, {self.method}{extra})"


@dataclass(frozen=True)
class Exponent:
    """Certified bounds of the Hoelder exponent of the basic limit function phi."""
    lower: flint.arb
    upper: flint.arb | None           # None: no upper bound is established (unstable shifts)
    exact_form: sympy.Expr | None     # proven closed form (only when upper is established)
    rioul: HolderExponent             # Rioul's exponent of a itself (always a lower bound)
    generator: HolderExponent | None  # Rioul's exponent of the stable generator's mask b
    lines: tuple[str, ...]

    @property
    def bounded_above(self) -> bool:
        return self.upper is not None

    @property
    def width(self) -> float | None:
        return None if self.upper is None else float((self.upper - self.lower).upper())

    def __repr__(self) -> str:
        if self.exact_form is not None:
            value = f"alpha = {self.exact_form} exactly"
        else:
            value = f"alpha in {interval_text(self.lower, self.upper)}"
        return f"Exponent({value}{', of the stable generator' if self.generator is not None else ''})"


@dataclass(frozen=True)
class Approximation:
    """Approximation order of the scheme: 1 + the degree its limit reproduces."""
    order: int | None                 # None: convergence not decided (or fails: converges False)
    converges: bool | None
    limit: LimitReproduction | None   # None: a(1) != m, no normalised limit function
    step_reproduction: int            # Conti-Hormann's step-by-step degree
    lines: tuple[str, ...]

    def __repr__(self) -> str:
        converges = {True: "converges", False: "does not converge", None: "convergence undecided"}
        return (f"Approximation(order={self.order}, {converges[self.converges]}, "
                f"step reproduction degree {self.step_reproduction})")


class Regularity:
    """The regularity facade of one mask (reached as ``StationaryAnalysis.regularity``).

    >>> from verify.analysis.stationary import StationaryAnalysis
    >>> from verify.core.laurent import Laurent
    >>> cubic = StationaryAnalysis(Laurent.from_coeffs([1, 4, 6, 4, 1], -2) / 8, 2).regularity
    >>> cubic.maximal(2), cubic.exponent
    (ClassDecision(exactly C^2 holds, exact), Exponent(alpha = 3 exactly))
    >>> four = StationaryAnalysis(Laurent.from_coeffs([-1, 0, 9, 16, 9, 0, -1], -3) / 16, 2).regularity
    >>> four.maximal(1), four.exponent, four.decide(2)
    (ClassDecision(exactly C^1 holds, exact), Exponent(alpha = 2 exactly), ClassDecision(C^2 fails, exact))
    >>> four.approximation
    Approximation(order=4, converges, step reproduction degree 3)
    """

    def __init__(self, analysis: "StationaryAnalysis"):
        self.an = analysis

    def __repr__(self) -> str:
        return f"Regularity({self.an!r})"

    # ------------------------------------------------------------------ shifts
    @cached_property
    def stability(self) -> ShiftStability:
        return shift_stability(self.an.a, self.an.m)

    @cached_property
    def generator(self) -> StableGenerator | None:
        """The stable generator when the shifts are unstable, else None."""
        if self.stability.stable:
            return None
        return stable_generator(self.an.a, self.an.m)

    @cached_property
    def generator_analysis(self) -> "StationaryAnalysis | None":
        if self.generator is None:
            return None
        from .stationary import StationaryAnalysis
        return StationaryAnalysis(self.generator.b, self.an.m, self.an.budget)

    def stability_lines(self) -> list[str]:
        lines = list(self.stability.evidence)
        if self.generator is not None:
            g = self.generator
            lines += list(g.evidence)
            lines.append(f"stable generator: b(z) = {g.b}, c(z) = {g.c}; " + GENERATOR)
        return lines

    # ------------------------------------------------------------------ C^k
    @cached_property
    def convergence(self) -> ClassDecision:
        an = self.an
        if not an.sum_rules:
            sums = ", ".join(str(v) for v in an.submask_sums)
            return ClassDecision(0, False, "exact", (
                f"the sub-mask sums are {sums}, not all 1: constant data are not kept, so the "
                "scheme has no (nonzero) continuous limit; this necessary condition needs no "
                "stability assumption",))
        t = an.test(1)
        lines = tuple(describe_test(t, an.m))
        if t.status == "contractive":
            return ClassDecision(0, True, "exact", lines + (DGL + ": the scheme converges",))
        if t.status == "not-contractive":
            return ClassDecision(0, False, "certified-interval",
                                 lines + (DGL + ": the scheme does not converge",))
        return ClassDecision(0, None, "none", lines, hint=BUDGET_HINT)

    @cached_property
    def lower_class(self) -> tuple[int, str]:
        """(k, how): the highest certified C^k (-1: convergence not certified)."""
        if self.convergence.holds is not True:
            return -1, "none"
        own = self.an.smoothness.certified_class
        gen = self.generator_analysis
        if gen is not None and gen.sum_rules and gen.smoothness.certified_class > own:
            return gen.smoothness.certified_class, "generator"
        return own, "contractivity"

    @property
    def core(self) -> "StationaryAnalysis":
        """The analysis whose regularity is phi's and whose shifts are stable: a itself, or the
        stable generator's mask b."""
        gen = self.generator_analysis
        return gen if gen is not None else self.an

    def decide(self, k: int) -> ClassDecision:
        """C^k for the limit functions of the scheme: S_a converges and phi_a is C^k."""
        conv = self.convergence
        if conv.holds is not True:
            return ClassDecision(k, conv.holds, conv.method, conv.lines, conv.missing, conv.hint)
        an = self.an
        lines = list(conv.lines)
        sm = an.smoothness
        for t in sm.tests[1:]:
            lines.extend(describe_test(t, an.m))
        if sm.certified_class >= k:
            lines.append(f"{DYN_LEVIN}: C^{sm.certified_class}")
            return ClassDecision(k, True, "exact", tuple(lines))
        if sm.capped:
            # the difference test stops at the budget; the exponent of phi may still decide
            ex = self.exponent if an.factors else None
            if ex is not None and ex.lower > k:
                return ClassDecision(k, True, "certified-interval", tuple(lines + list(ex.lines) + [
                    f"the Hoelder exponent is at least {decimal_bounds(ex.lower)[0]} > {k}: C^{k}"]))
            if ex is not None and ex.upper is not None and (
                    ex.upper < k or (ex.exact_form is not None and ex.exact_form.is_Rational
                                     and ex.exact_form <= k)):
                return ClassDecision(k, False, "certified-interval", tuple(lines + list(ex.lines) + [
                    f"the Hoelder exponent is at most {decimal_bounds(ex.upper)[1]}, not above {k}: "
                    f"not C^{k}"]))
            return ClassDecision(k, None, "none", tuple(lines + [
                f"the search stops at C^{sm.certified_class}"]), hint="raise --max-class")
        lines += self.stability_lines()
        core, name = self.core, ("b" if self.generator is not None else "a")
        if core is not an:
            csm = core.smoothness
            for t in csm.tests:
                lines.extend(f"b: {line}" for line in describe_test(t, an.m))
            if csm.certified_class >= k:
                lines.append(f"{DYN_LEVIN} for b: psi_b is C^{csm.certified_class}; " + GENERATOR
                             + f"; so phi_a is C^{k}, and so is every limit of the convergent scheme")
                return ClassDecision(k, True, "exact", tuple(lines))
            if csm.capped:
                return ClassDecision(k, None, "none", tuple(lines), hint="raise --max-class")
        # stable shifts (of phi, or of psi_b with the same regularity): necessary conditions
        if core.factors < k + 1:
            lines.append(f"{name}(z) has {core.factors} smoothing factor(s), fewer than the {k + 1} that "
                         f"C^{k} needs: {STABLE_NECESSARY}: not C^{k}")
            return ClassDecision(k, False, "exact", tuple(lines))
        t = core.test(k + 1)
        if t not in core.smoothness.tests:
            lines.extend((f"{name}: " if core is not an else "") + line for line in describe_test(t, an.m))
        if t.status == "not-contractive":
            exactly_one = t.lower_bound is not None and t.lower_bound.radius.exactly_one
            lines.append(f"rho((1/{an.m}) S_{k + 1}) >= 1 for {name}" + (" (= 1 exactly at this product)"
                                                                         if exactly_one else "")
                         + f": not C^{k}, since {STABLE_NECESSARY}")
            return ClassDecision(k, False, "exact" if exactly_one else "certified-interval",
                                 tuple(lines))
        ex = self.exponent
        if ex.upper is not None and ex.upper < k:
            lines.append(f"the Hoelder exponent is at most {decimal_bounds(ex.upper)[1]} < {k}: not C^{k}")
            return ClassDecision(k, False, "certified-interval", tuple(lines))
        return ClassDecision(k, None, "none", tuple(lines), hint=BUDGET_HINT)

    def maximal(self, k: int) -> ClassDecision:
        """C^k and not C^(k+1)."""
        low = self.decide(k)
        if low.holds is not True:
            return low
        high = self.decide(k + 1)
        if high.holds is None:
            return ClassDecision(k, None, "none", high.lines, high.missing, high.hint, maximal=True)
        return ClassDecision(k, not high.holds, _weaker(low.method, high.method), high.lines, maximal=True)

    @cached_property
    def certified_class(self) -> int:
        """The highest k with C^k certain (-1: convergence not certified); beyond the difference
        test's budget the exponent may certify more (see decide)."""
        k, _ = self.lower_class
        if k < 0:
            return -1
        while k + 1 < self.core.factors and self.decide(k + 1).holds is True:
            k += 1
        return k

    @cached_property
    def exact_class(self) -> int | None:
        """The largest k with C^k, when it is decided both ways (-1: does not converge)."""
        if self.convergence.holds is False:
            return -1
        k = self.certified_class
        if k < 0:
            return None
        nxt = self.decide(k + 1)
        return k if nxt.holds is False else None

    # ------------------------------------------------------------------ Hoelder
    @cached_property
    def exponent(self) -> Exponent:
        an = self.an
        if not an.sum_rules:
            raise ValueError("the sub-mask sums are not all 1: the scheme does not converge")
        r = an.holder
        lines = [RIOUL] + holder_lines(r, "a")
        if self.stability.stable:
            lines += list(self.stability.evidence)
            lines.append("the shifts are stable: Rioul's exponent is the Hoelder exponent of phi")
            return Exponent(r.lower, r.upper, r.exact_form, r, None, tuple(lines))
        lines += self.stability_lines()
        gen = self.generator_analysis
        assert gen is not None               # unstable shifts always have a stable generator
        if not (gen.sum_rules and gen.factors):
            lines.append("the generator b has no smoothing factor: its exponent is not given by "
                         "Rioul's formula")
            return Exponent(r.lower, None, None, r, None, tuple(lines))
        g = gen.holder
        lines += holder_lines(g, "b")
        lines.append("the exponent of phi_a is psi_b's: " + GENERATOR + "; Rioul's exponent of a "
                     "itself is a lower bound only")
        lower = g.lower if g.lower.lower() >= r.lower.lower() else flint.arb(r.lower.lower())
        if lower > g.upper:
            raise ArithmeticError("Rioul's exponent of a exceeds the exponent of its stable generator")
        return Exponent(lower, g.upper, g.exact_form, r, g, tuple(lines))

    # ------------------------------------------------------------------ approximation
    @cached_property
    def approximation(self) -> Approximation:
        an = self.an
        rep = an.reproduction
        conv = self.convergence
        lines = []
        if an.symbol_values[0] != an.m:
            return Approximation(None, False, None, rep.reproduction, conv.lines + (
                f"a(1) = {an.symbol_values[0]}, not {an.m}",))
        lim = limit_reproduction(an.a, an.m)
        lines.append(f"Conti-Hormann step-by-step reproduction: degree {rep.reproduction} "
                     f"(generation {rep.generation}, conditions at z = 1 hold to degree "
                     f"{lim.at_one_degree})")
        mult = ", ".join(f"Phi_{d}^{e}" for d, e in sorted(lim.multiplicities.items())) or "none"
        lines.append(f"limit reproduction (Strang-Fix): cyclotomic factors of a(z) of orders built "
                     f"from the primes of {an.m}: {mult}; the zero of phi^ at 2 pi k has order "
                     f"sum_j mult(a, e^(2 pi i k/{an.m}^j)), least {lim.strang_fix_order} "
                     f"(k = {lim.worst_k}); so the limit generates degree {lim.generation} and, with "
                     f"the conditions at 1, reproduces degree {lim.reproduction}")
        if lim.reproduction != rep.reproduction:
            lines.append("the limit reproduces more than one step does: the step test equals the "
                         "limit's only when the shifts of phi are linearly independent")
        if conv.holds is not True:
            return Approximation(None, conv.holds, lim, rep.reproduction, conv.lines + tuple(lines))
        order = lim.reproduction + 1
        lines.append(f"the scheme converges; approximation order = 1 + the degree its limit "
                     f"reproduces = {order} (not higher: by scaling, x^{lim.reproduction + 1} is "
                     "approximated only to that order)")
        return Approximation(order, True, lim, rep.reproduction, conv.lines + tuple(lines))


def _weaker(a: str, b: str) -> str:
    order = ["exact", "certified-interval", "none"]
    return max(a, b, key=order.index)


def family_stability(family, m: int, domain, name: str = "t") -> tuple[bool, list[str]]:
    """(True, reasons) when every member of a one-parameter family over ``domain`` has stable
    shifts; (False, reasons) when that is not established.

    Certified for interpolatory families: one rule copies the old points for every parameter
    value, and when the scheme converges for every value (certified by contractivity of
    (1/m) S_1 over the range, exactly) its basic limit function satisfies phi(j) = delta_j, so
    its shifts are linearly independent.  (Interpolatory alone is not enough: a(z^3) of an
    interpolatory a is interpolatory and does not converge.)
    """
    from ..core.laurent import to_fmpq
    from .families import certify_smoothness_range
    from .optimality import interpolatory_family
    if not interpolatory_family(family, m):
        return False, [f"stable shifts for every {name} in {domain}: decided here only for "
                       "interpolatory families, and this one is not"]
    if not (domain.lower.is_Rational and domain.upper.is_Rational):
        return False, ["stable shifts over a range with irrational ends are not decided"]
    res = certify_smoothness_range(family, m, 0, to_fmpq(domain.lower), to_fmpq(domain.upper),
                                   not domain.lower_closed, not domain.upper_closed, parameter=name)
    if not res.complete:
        return False, [f"the family is interpolatory, but convergence for every {name} in {domain} "
                       "is not certified, so stable shifts are not established (interpolatory "
                       "implies stable shifts only for a convergent scheme)"]
    return True, [f"the family is interpolatory and converges for every {name} in {domain} "
                  f"({DGL}), so phi(j) = delta_j: the shifts of every member are linearly "
                  "independent, and Rioul's exponent is its Hoelder exponent"]
