"""The full analysis of one stationary m-ary mask, computed lazily and cached.

Combines the symbol conditions, the difference-scheme chain, contractivity with a
budget, certified non-contractivity (JSR lower bounds), support and reproduction.  What
follows from them about regularity (C^k both ways, the Hoelder exponent, the approximation
order, with the stability of the shifts) is decided in :mod:`verify.analysis.regularity`,
reached as ``regularity``.  Claims and the ``analyze`` command read from it, so nothing is
derived twice.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import flint

from ..core.laurent import Laurent
from .jsr import JSRLowerBound, jsr_lower_bound, transition_matrices
from .norms import ContractivityResult, IteratedNorm, contractivity_search, iterated_norm
from .reproduction import ReproductionReport, reproduction_report
from .support import (
    level_offset,
    limit_support,
    mask_support,
    parameter_shift,
    shifted_limit_support,
    support_size,
    tau,
)
from .symbol import factor_chain, interpolating_residue, submask_sums, symbol_values


@dataclass(frozen=True)
class Budget:
    """How far the engine searches before it answers 'inconclusive'."""
    max_steps: int = 10          # L in ||((1/m) S_n)^L||
    max_word_length: int = 6     # products of transition matrices for JSR lower bounds
    max_classes: int = 2 ** 22   # m^L residue classes of an L-step norm
    max_class: int = 16          # highest C^k the smoothness search certifies
    max_products: int = 20000    # branch and bound for JSR upper bounds


@dataclass(frozen=True)
class OrderTest:
    """The contractivity test of (1/m) S_n, decided or not."""
    order: int
    exists: bool                              # S_n exists (enough smoothing factors)
    contractivity: ContractivityResult | None
    lower_bound: JSRLowerBound | None

    @property
    def status(self) -> str:
        """'contractive', 'not-contractive', 'no-difference-scheme' or 'undecided'."""
        if not self.exists:
            return "no-difference-scheme"
        if self.contractivity is not None and self.contractivity.is_contractive:
            return "contractive"
        if self.lower_bound is not None and self.lower_bound.at_least_one:
            return "not-contractive"
        return "undecided"


@dataclass(frozen=True)
class Smoothness:
    """C^k certified by contractivity, and what stops the test at k + 1."""
    certified_class: int                  # -1: convergence not certified
    tests: tuple[OrderTest, ...]          # orders 1 .. certified_class + 2 (as far as run)
    sum_rules: bool = True                # False: sub-mask sums not all 1, the scheme diverges
    capped: bool = False                  # the search stopped at the budget's max_class

    @property
    def next_test(self) -> OrderTest | None:
        wanted = self.certified_class + 2
        for t in self.tests:
            if t.order == wanted:
                return t
        return None

    @property
    def next_class_refuted_by_test(self) -> bool:
        """True when the difference test certainly cannot give C^(k+1)."""
        t = self.next_test
        return t is not None and t.status in ("not-contractive", "no-difference-scheme")


class StationaryAnalysis:
    def __init__(self, a: Laurent, arity: int, budget: Budget | None = None):
        if a.is_zero():
            raise ValueError("the mask is all zero")
        self.a = a
        self.m = arity
        self.budget = budget or Budget()
        self._tests: dict[int, OrderTest] = {}

    # symbol ---------------------------------------------------------------------
    @cached_property
    def submask_sums(self) -> list[flint.fmpq]:
        return submask_sums(self.a, self.m)

    @cached_property
    def symbol_values(self):
        return symbol_values(self.a, self.m)

    @cached_property
    def chain(self):
        return factor_chain(self.a, self.m)

    @cached_property
    def sum_rules(self) -> bool:
        """All sub-mask sums equal 1: necessary for convergence (no stability needed)."""
        return all(s == 1 for s in self.submask_sums)

    @property
    def factors(self) -> int:
        return self.chain.factors

    def difference(self, n: int) -> Laurent:
        """The divided-difference symbol a_n (raises IndexError if it does not exist)."""
        if n > self.factors:
            raise IndexError(f"a_{n} does not exist: only {self.factors} smoothing factor(s)")
        return self.chain.masks[n]

    def normalized_difference(self, n: int) -> Laurent:
        """Symbol of (1/m) S_n (n = 0: the scheme itself)."""
        return self.a if n == 0 else self.difference(n) / self.m

    @cached_property
    def interpolating(self):
        return interpolating_residue(self.a, self.m)

    # norms and contractivity ------------------------------------------------------
    def norm(self, n: int, steps: int = 1) -> IteratedNorm:
        return iterated_norm(self.normalized_difference(n), self.m, steps)

    def test(self, n: int) -> OrderTest:
        if n not in self._tests:
            if n > self.factors:
                self._tests[n] = OrderTest(n, False, None, None)
            else:
                b = self.normalized_difference(n)
                steps = self.budget.max_steps
                while steps > 1 and self.m ** steps > self.budget.max_classes:
                    steps -= 1
                search = contractivity_search(b, self.m, steps)
                bound = None
                if not search.is_contractive:
                    bound = jsr_lower_bound(transition_matrices(b, self.m),
                                            self.budget.max_word_length)
                self._tests[n] = OrderTest(n, True, search, bound)
        return self._tests[n]

    @cached_property
    def smoothness(self) -> Smoothness:
        k = -1
        tests = []
        n = 1
        if not self.sum_rules:                  # no limit function: nothing to certify
            return Smoothness(-1, (), False)
        while n <= self.budget.max_class + 1:
            t = self.test(n)
            tests.append(t)
            if t.status != "contractive":
                break
            k = n - 1
            n += 1
        return Smoothness(k, tuple(tests), True, capped=k == self.budget.max_class)

    # support and parametrisation ---------------------------------------------------
    @cached_property
    def mask_support(self):
        return mask_support(self.a)

    @cached_property
    def limit_support(self):
        return limit_support(self.a, self.m)

    @cached_property
    def shifted_limit_support(self):
        return shifted_limit_support(self.a, self.m)

    @cached_property
    def support_size(self):
        return support_size(self.a, self.m)

    @cached_property
    def tau(self):
        return tau(self.a, self.m)

    @cached_property
    def parameter_shift(self):
        return parameter_shift(self.a, self.m)

    def level_offset(self, k: int):
        return level_offset(self.a, self.m, k)

    # Hoelder regularity -----------------------------------------------------------
    @cached_property
    def holder(self):
        """Certified enclosure of alpha = (n-1) - log_m rho((1/m) S_n), n = smoothing factors."""
        from .holder import holder_exponent
        if not self.sum_rules:
            raise ValueError("the sub-mask sums are not all 1: the scheme does not converge")
        return holder_exponent(self.a, self.m, self.budget.max_word_length,
                               max_products=self.budget.max_products)

    # reproduction ----------------------------------------------------------------
    @cached_property
    def reproduction(self) -> ReproductionReport:
        return reproduction_report(self.a, self.m)

    @cached_property
    def approximation_order(self) -> int | None:
        """1 + the degree the limit reproduces, when convergence is certified (regularity.py)."""
        return self.regularity.approximation.order

    # the regularity decision ------------------------------------------------------
    @cached_property
    def regularity(self):
        """The one place that decides C^k, the Hoelder exponent and the approximation order."""
        from .regularity import Regularity
        return Regularity(self)
