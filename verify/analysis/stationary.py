"""The full analysis of one stationary m-ary mask, computed lazily and cached.

Combines the symbol conditions, the difference-scheme chain, contractivity with a
budget, certified non-contractivity (JSR lower bounds), support and reproduction.  What
follows from them about regularity (C^k both ways, the Hoelder exponent, the approximation
order, with the stability of the shifts) is decided in :mod:`verify.analysis.regularity`,
reached as ``regularity``.  Claims and the ``analyze`` command read from it, so nothing is
derived twice.
"""
from __future__ import annotations

from dataclasses import dataclass, fields
from functools import cached_property
from typing import TYPE_CHECKING

import flint

from ..core.laurent import Laurent
from .jsr import JSRLowerBound, jsr_lower_bound, transition_matrices
from .norms import ContractivityResult, IteratedNorm, contractivity_search, iterated_norm
from .reproduction import ReproductionReport, reproduction_report
from .support import (
    attached_ends_in_k,
    level_offset,
    level_offset_in_k,
    level_support_in_k,
    limit_support,
    mask_support,
    parameter_shift,
    rules_off_the_parametrisation,
    shifted_limit_support,
    support_size,
    tau,
)
from .symbol import factor_chain, interpolating_residue, submask_sums, symbol_values

if TYPE_CHECKING:
    from .holder import HolderExponent


@dataclass(frozen=True)
class Budget:
    """How far the engine searches before it answers 'inconclusive'."""
    max_steps: int = 10          # L in ||((1/m) S_n)^L||
    max_word_length: int = 6     # products of transition matrices for JSR lower bounds
    max_classes: int = 2 ** 22   # m^L residue classes of an L-step norm
    max_class: int = 16          # highest C^k the smoothness search certifies
    max_products: int = 20000    # branch and bound for JSR upper bounds

    def __repr__(self) -> str:
        """Only the settings that differ from the defaults.

        >>> Budget(), Budget(max_steps=12, max_class=4)
        (Budget(), Budget(max_steps=12, max_class=4))
        """
        changed = [f"{f.name}={getattr(self, f.name)!r}" for f in fields(self)
                   if getattr(self, f.name) != f.default]
        return f"Budget({', '.join(changed)})"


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

    def __repr__(self) -> str:
        c = self.contractivity
        at = f" at L = {c.contractive_at}" if c is not None and c.is_contractive else ""
        return f"OrderTest(n={self.order}, {self.status}{at})"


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

    def __repr__(self) -> str:
        if not self.sum_rules:
            return "Smoothness(sub-mask sums not all 1: no limit)"
        t = self.next_test
        stop = f"; S_{t.order}: {t.status}" if t is not None else ""
        cap = "; capped by the budget" if self.capped else ""
        return f"Smoothness(C^{self.certified_class} by contractivity{stop}{cap})"


class StationaryAnalysis:
    def __init__(self, a: Laurent, arity: int, budget: Budget | None = None):
        if a.is_zero():
            raise ValueError("the mask is all zero")
        self.a = a
        self.m = arity
        self.budget = budget or Budget()
        self._tests: dict[int, OrderTest] = {}
        # shared by the contractivity tests and the Hoelder enclosure, so each is computed once
        self._differences: dict[int, Laurent] = {}
        self._matrices: dict[int, list[flint.fmpq_mat]] = {}
        self._norm_values: dict[tuple[int, int], flint.fmpq] = {}

    def __repr__(self) -> str:
        budget = "" if self.budget == Budget() else f", {self.budget!r}"
        return f"StationaryAnalysis({self.a!r}, arity={self.m}{budget})"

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
        if n not in self._differences:
            self._differences[n] = self.a if n == 0 else self.difference(n) / self.m
        return self._differences[n]

    def transition_matrices(self, n: int) -> list[flint.fmpq_mat]:
        """[T_0, ..., T_{m-1}] of (1/m) S_n (see :mod:`verify.analysis.jsr`)."""
        if n not in self._matrices:
            self._matrices[n] = transition_matrices(self.normalized_difference(n), self.m)
        return self._matrices[n]

    @cached_property
    def interpolating(self):
        return interpolating_residue(self.a, self.m)

    # norms and contractivity ------------------------------------------------------
    def norm(self, n: int, steps: int = 1) -> IteratedNorm:
        """||((1/m) S_n)^L||_inf with its residue sums (L = steps); only the value is kept."""
        result = iterated_norm(self.normalized_difference(n), self.m, steps)
        self._norm_values[(n, steps)] = result.value
        return result

    def norm_value(self, n: int, steps: int) -> flint.fmpq:
        """||((1/m) S_n)^L||_inf, cached (the residue sums of large L are not kept)."""
        if (n, steps) not in self._norm_values:
            self.norm(n, steps)
        return self._norm_values[(n, steps)]

    def test(self, n: int) -> OrderTest:
        if n not in self._tests:
            if n > self.factors:
                self._tests[n] = OrderTest(n, False, None, None)
            else:
                b = self.normalized_difference(n)
                steps = self.budget.max_steps
                while steps > 1 and self.m ** steps > self.budget.max_classes:
                    steps -= 1
                search = contractivity_search(b, self.m, steps, lambda L: self.norm_value(n, L))
                bound = None
                if not search.is_contractive:
                    bound = jsr_lower_bound(self.transition_matrices(n), self.budget.max_word_length)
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

    # the same as formulas in the level k (sympy, in analysis.identities.LEVEL)
    @cached_property
    def level_support_in_k(self):
        return level_support_in_k(self.a, self.m)

    @cached_property
    def level_offset_in_k(self):
        return level_offset_in_k(self.a, self.m)

    @cached_property
    def attached_ends_in_k(self):
        return attached_ends_in_k(self.a, self.m)

    def rules_off_the_parametrisation(self, offset) -> list[int]:
        return rules_off_the_parametrisation(self.a, self.m, offset)

    # Hoelder regularity -----------------------------------------------------------
    @cached_property
    def holder(self) -> HolderExponent:
        """Certified enclosure of alpha = (n-1) - log_m rho((1/m) S_n), n = smoothing factors,
        from the cached difference symbol, transition matrices and norms."""
        from .holder import rioul_exponent
        if not self.sum_rules:
            raise ValueError("the sub-mask sums are not all 1: the scheme does not converge")
        n = self.factors            # >= 1: sub-mask sums 1 mean one smoothing factor
        return rioul_exponent(self.m, n, self.transition_matrices(n), lambda L: self.norm_value(n, L),
                              self.budget.max_word_length, max_products=self.budget.max_products)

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

    # derived masks that mask claims compare with --------------------------------------
    def difference_submask_sums(self, n: int) -> list[flint.fmpq]:
        """sum_j (a_n)_(r + m j) for r = 0 .. m-1 (n = 0: the mask's own sub-mask sums)."""
        return self.submask_sums if n == 0 else submask_sums(self.difference(n), self.m)

    def iterated_difference(self, n: int, steps: int) -> Laurent:
        """a_n^[L](z) = prod_(j < L) a_n(z^(m^j)) with L = steps (n = 0: a^[L]), not divided by m^L."""
        from .norms import iterated_symbol
        return iterated_symbol(self.a if n == 0 else self.difference(n), self.m, steps)
