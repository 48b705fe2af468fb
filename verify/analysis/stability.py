"""Stability and linear independence of the integer shifts of the basic limit function.

Setting.  a(z) = sum_i a_i z^i is a mask symbol over Q of arity m >= 2 with a(1) = m.
Then the refinement equation phi = sum_i a_i phi(m . - i) has exactly one compactly
supported distribution solution with phi^(0) = 1 (the basic limit function of the
scheme), phi^(xi) = prod_{j >= 1} A(exp(-i xi / m^j)), A = a / m.

Theorems used (the symbols below are ours: Gamma = {z : |z| = 1}).

[JM]  Jia and Micchelli, "Using the refinement equation for the construction of
      pre-wavelets II: powers of two", in Curves and Surfaces (Laurent, Le Mehaute,
      Schumaker eds.), Academic Press 1991, 209-246; also Jia and Micchelli, "On linear
      independence for integer translates of a finite number of functions", Proc.
      Edinburgh Math. Soc. 36 (1993) 69-85.  For a compactly supported phi in L_p the
      integer shifts are l_p-stable iff for every xi in R the sequence
      (phi^(xi + 2 pi k))_{k in Z} is not identically zero.  For a distribution phi we
      use this Fourier condition as the definition of "stable shifts" (it is the
      condition the subdivision literature, e.g. Cavaretta, Dahmen and Micchelli,
      "Stationary subdivision", Mem. AMS 93 (1991), no. 453, attaches to phi).
[Ron] A. Ron, "A necessary and sufficient condition for the linear independence of the
      integer translates of a compactly supported distribution", Constr. Approx. 5
      (1989) 297-308: the shifts of a compactly supported distribution phi are linearly
      independent iff for every xi in C the sequence (phi^(xi + 2 pi k))_k is not
      identically zero.
[JW]  Jia and Wang, "Stability and linear independence associated with wavelet
      decompositions", Proc. AMS 117 (1993) 1115-1124 (dilation 2).  A Laurent
      polynomial has a symmetric zero at z if a(z) = a(-z) = 0; a cycle is a set
      {z_1, ..., z_n} of points z != 1 with z_{j+1} = z_j^2 (indices mod n), and a(z)
      has the cycle if a(-z_j) = 0 for all j.  Then: the shifts of phi are stable iff
      a has no symmetric zeros on Gamma and no cycles; they are linearly independent
      iff a has no symmetric zeros in C \\ {0} and no cycles.  Moreover a refinable phi
      is a finite linear combination of the shifts of a refinable psi whose shifts are
      stable (resp. linearly independent); in one variable this is also in Jia,
      "Shift-invariant spaces and linear operator equations", Israel J. Math. 103
      (1998) 259-288, and A. Ron, "Introduction to shift-invariant spaces I: linear
      independence", in Multivariate Approximation and Applications, Cambridge UP 2001.
      See also D.-X. Zhou, "Stability of refinable functions, multiresolution analysis,
      and Haar bases", SIAM J. Math. Anal. 27 (1996) 891-904.  (The statements above are
      paraphrased without theorem numbers; the reduction to the symbol is proved below.)

Only [JM] and [Ron] are taken on trust; the reduction to the symbol is proved here for
every m (it is Jia and Wang's argument with the m - 1 other preimages in place of -z),
so the m >= 3 case does not rest on a citation:

1.  z = exp(-i xi) is *bad* if phi^ vanishes on xi + 2 pi Z.  From phi^(xi) =
    A(exp(-i xi/m)) phi^(xi/m): z is bad iff every y with y^m = z has a(y) = 0 or y bad.
    z = 1 is never bad (phi^(0) = 1).  Stable iff no bad z on Gamma; linearly
    independent iff no bad z in C \\ {0}.
2.  A finite nonempty set S of points != 1 with "y^m in S  =>  a(y) = 0 or y in S" consists
    of bad points: along the chain y_j = exp(-i (xi + 2 pi k) / m^j) -> 1 the points leave
    S, and the step where they do is a zero of a.
3.  If some z in S has no m-th root in S, all m-th roots of z are zeros of a: a
    *symmetric zero*.  Writing a(y) = sum_r y^r a_r(y^m) with the polyphase components
    a_r(x) = sum_j a_{r + m j} x^j, the values at the m roots y w^l (w = exp(2 pi i/m))
    are the discrete Fourier transform of (y^r a_r(z))_r, so this happens iff z is a root
    of g = gcd(a_0, ..., a_{m-1}) (exact over Q; g(1) != 0 because a(1) = m).
    Otherwise z -> z^m maps S onto S, hence bijectively: S is a union of cycles, whose
    points are roots of unity of order n > 1 with gcd(n, m) = 1, and for every cycle point
    the other m - 1 preimages z w^l of z^m (of order n e, e = m / gcd(l, m)) are zeros of
    a.  Over Q this is: Phi_{n e} divides a for every divisor e > 1 of m (and then all
    primitive n-th roots form cycles).
4.  Conversely a symmetric zero z gives S = {z} and such an n gives S = the primitive n-th
    roots.  For the linear independence (z in C \\ {0}) a bad point that is not a root of
    unity has a backward chain of bad points that cannot go on forever (bad points lie in
    the forward orbits z = y^(m^t) of the finitely many zeros y of a), so it ends in a
    symmetric zero; if no symmetric zero exists the bad set is a finite set of roots of
    unity and 3. applies.

Hence, exactly: **stable iff g has no root on Gamma and no cycle n exists; linearly
independent iff g is a monomial (no root in C \\ {0}) and no cycle n exists.**  Roots of g
on Gamma need not be roots of unity (g = x^2 - 6/5 x + 1 has the roots (3 +- 4i)/5): an
irreducible factor f of g with a root on Gamma is x + 1 or self-reciprocal of even degree
2d, f(z) = z^d h(z + 1/z), and its roots on Gamma are counted exactly as twice the real
roots of h in (-2, 2) (Sturm sequence over Q; h(+-2) != 0 is checked exactly).

Stable generator.  If p | g then p(z^m) | a; if n is a cycle then Phi_n(z^m)/Phi_n(z) =
prod_{e | m, e > 1} Phi_{n e}(z) divides a.  In both cases a(z) = b(z) c(z^m)/c(z) with
c = p resp. Phi_n, c(1) != 0 and b(1) = m, and the Fourier product telescopes:
phi_a^(xi) = c(exp(-i xi))/c(1) psi_b^(xi), i.e. phi_a = (1/c(1)) sum_k c_k psi_b(. - k).
Repeating on b (the degree drops by (m-1) deg c each time) ends with a mask whose shifts
are stable; only the factors that break stability are removed.

>>> from verify.core.laurent import Laurent
>>> chaikin = Laurent.from_coeffs([1, 3, 3, 1], lowest=-2) / 4
>>> s = shift_stability(chaikin, 2)
>>> s.stable, s.linearly_independent
(True, True)
>>> a = Laurent.from_coeffs([1, 2, 1]) * Laurent.from_coeffs([1, 0, 0, 1]) / 4
>>> s = shift_stability(a, 2)
>>> s.stable, [c.order for c in s.cycles], s.cycles[0].cyclotomic_indices
(False, [3], (6,))
>>> stable_generator(a, 2)
StableGenerator(b=Laurent([1/4, 3/4, 3/4, 1/4], lowest=0), c=Laurent([1, 1, 1], lowest=0), 1 factor(s) removed)
"""
from __future__ import annotations

from dataclasses import dataclass
from math import gcd

import flint

from ..core.laurent import Laurent, cyclotomic_poly
from .symbol import check_arity
from .unitcircle import cyclotomic_factors, poly_text, primitive_part, unit_circle_root_count

__all__ = ["SymmetricZero", "Cycle", "ShiftStability", "StableGenerator", "shift_stability",
           "stable_generator", "polyphase", "polyphase_gcd"]

_CRITERION = ("criterion: the shifts of phi are stable iff phi^(xi + 2 pi k), k in Z, have no "
              "common zero xi in R (Jia-Micchelli 1991), linearly independent iff none in C "
              "(Ron 1989); for a refinable phi this holds iff the symbol has no symmetric zero "
              "(on |z| = 1, resp. in C \\ {0}) and no cycle (Jia-Wang, Proc. AMS 117 (1993), "
              "m = 2; the same argument for every m, see verify.analysis.stability)")


# ----------------------------------------------------------------------------------- records
@dataclass(frozen=True)
class SymmetricZero:
    """An irreducible factor p of g = gcd(a_0, ..., a_{m-1}): at every root z of p all m
    m-th roots of z are zeros of a.

    ``coefficients`` are those of the primitive integer polynomial p (constant term first),
    ``unit_circle_roots`` counts the roots of p on |z| = 1 (exactly)."""
    text: str
    coefficients: tuple[int, ...]
    multiplicity: int
    on_unit_circle: bool
    unit_circle_roots: int
    cyclotomic_index: int = 0          # n when p = Phi_n, else 0

    @property
    def factor(self) -> flint.fmpq_poly:
        return flint.fmpq_poly(list(self.coefficients))

    @property
    def degree(self) -> int:
        return len(self.coefficients) - 1


@dataclass(frozen=True)
class Cycle:
    """The primitive n-th roots of unity (gcd(n, m) = 1, n > 1), permuted by z -> z^m in
    cycles of length ``cycle_length``; Phi_{n e} | a for every divisor e > 1 of m."""
    order: int
    cyclotomic_indices: tuple[int, ...]
    cycle_length: int


@dataclass(frozen=True)
class ShiftStability:
    stable: bool
    linearly_independent: bool
    symmetric_zeros: tuple[SymmetricZero, ...]
    cycles: tuple[Cycle, ...]
    evidence: tuple[str, ...]
    method: str = "exact"

    def __repr__(self) -> str:
        """The decision and what breaks it (the evidence lines are in ``evidence``)."""
        parts = ["stable" if self.stable else "not stable",
                 "linearly independent" if self.linearly_independent else "not linearly independent"]
        parts += [f"symmetric zero {z.text}" + (" on |z| = 1" if z.on_unit_circle else "")
                  for z in self.symmetric_zeros]
        parts += [f"cycle n = {c.order}" for c in self.cycles]
        return f"ShiftStability({', '.join(parts)})"


@dataclass(frozen=True)
class StableGenerator:
    b: Laurent          # mask of psi (stable shifts)
    c: Laurent          # a(z) = b(z) c(z^m) / c(z), phi_a = (c * psi_b) / c(1)
    removed: tuple[str, ...]
    evidence: tuple[str, ...]

    def __repr__(self) -> str:
        return f"StableGenerator(b={self.b!r}, c={self.c!r}, {len(self.removed)} factor(s) removed)"


# ----------------------------------------------------------------------------------- helpers
def _check_mask(a: Laurent, m: int) -> None:
    check_arity(m)
    if not isinstance(a, Laurent):
        raise TypeError(f"mask symbol must be a Laurent polynomial, got {type(a).__name__}")
    if a.is_zero():
        raise ValueError("the zero mask has no normalised refinable distribution")
    value = a.value_at_one()
    if value != m:
        raise ValueError(f"mask symbol must satisfy a(1) = m = {m} for the normalised "
                         f"refinable distribution (phi^(0) = 1) to exist; got a(1) = {value}")


def polyphase(a: Laurent, m: int) -> list[Laurent]:
    """[a_0, ..., a_{m-1}], a_r(x) = sum_j a_{r + m j} x^j, so a(z) = sum_r z^r a_r(z^m).

    >>> polyphase(Laurent.from_coeffs([1, 3, 3, 1], lowest=-2) / 4, 2)
    [Laurent([1/4, 3/4], lowest=-1), Laurent([3/4, 1/4], lowest=-1)]
    """
    check_arity(m)
    parts: list[dict] = [{} for _ in range(m)]
    for i, c in a.terms().items():
        r = i % m
        parts[r][(i - r) // m] = c
    return [Laurent.from_dict(p) for p in parts]


def polyphase_gcd(a: Laurent, m: int) -> flint.fmpz_poly:
    """g = gcd of the polynomial parts of a_0, ..., a_{m-1} (primitive, over Z).

    Its roots in C \\ {0} are exactly the z all of whose m-th roots are zeros of a.

    >>> polyphase_gcd(Laurent.from_coeffs([1, 1, 1, 1]), 2)   # (1 + z)(1 + z^2)
    x + 1
    """
    check_arity(m)
    g = flint.fmpq_poly([])
    for part in polyphase(a, m):
        if not part.is_zero():
            g = part.poly if g.is_zero() else g.gcd(part.poly)
    if g.is_zero():
        return flint.fmpz_poly([1])
    return primitive_part(g)


def _divisors_above_one(m: int) -> list[int]:
    return [e for e in range(2, m + 1) if m % e == 0]


def _multiplicative_order(m: int, n: int) -> int:
    k, x = 1, m % n
    while x != 1:
        x = (x * m) % n
        k += 1
    return k


def _symmetric_zeros(a: Laurent, m: int) -> tuple[flint.fmpz_poly, list[SymmetricZero], list[str]]:
    g = polyphase_gcd(a, m)
    zeros: list[SymmetricZero] = []
    notes: list[str] = []
    if g.degree() >= 1:
        _content, factors = g.factor()
        for f, e in sorted(factors, key=lambda fe: (fe[0].degree(), str(fe[0]))):
            coeffs = tuple(int(c) for c in f.coeffs())
            count, why = unit_circle_root_count(f)
            text = poly_text(coeffs)
            zeros.append(SymmetricZero(text, coeffs, int(e), count > 0, count,
                                       int(f.is_cyclotomic())))
            mult = f" (multiplicity {e})" if e > 1 else ""
            effect = ("breaks stability and linear independence" if count
                      else "breaks linear independence only (no root on |z| = 1)")
            notes.append(f"symmetric zero: p(x) = {text}{mult} divides g, so p(z^{m}) divides "
                         f"a(z): for every root z0 of p all y with y^{m} = z0 are zeros of "
                         f"a; {count} root(s) of p on |z| = 1 ({why}) -> {effect}")
    return g, zeros, notes


def _cycles(a: Laurent, m: int) -> tuple[list[Cycle], list[str]]:
    cyc = cyclotomic_factors(a)
    divisors = _divisors_above_one(m)
    candidates = sorted({d // m for d in cyc if d % m == 0 and d // m > 1 and gcd(d // m, m) == 1})
    cycles: list[Cycle] = []
    notes: list[str] = []
    listed = ", ".join(f"Phi_{d}" + (f"^{k}" if k > 1 else "") for d, k in sorted(cyc.items()))
    notes.append(f"cyclotomic factors of a: {listed or 'none'}")
    for n in candidates:
        indices = tuple(n * e for e in divisors)
        missing = [d for d in indices if d not in cyc]
        if missing:
            notes.append(f"no cycle at n = {n}: Phi_{missing[0]} does not divide a (needed: "
                         + ", ".join(f"Phi_{d}" for d in indices) + ")")
            continue
        length = _multiplicative_order(m, n)
        cycles.append(Cycle(n, indices, length))
        notes.append(f"cycle: the primitive roots of unity of order {n} (gcd({n}, {m}) = 1) are "
                     f"permuted by z -> z^{m} in cycles of length {length}, and "
                     + ", ".join(f"Phi_{d}" for d in indices)
                     + (" divides" if len(indices) == 1 else " divide")
                     + (" a, so the other preimage of each cycle point is a zero of a"
                        if m == 2 else f" a, so the other {m - 1} preimages of each cycle point are "
                        "zeros of a") + " -> breaks stability and linear independence")
    if not cycles:
        notes.append(f"no cycle: no n > 1 with gcd(n, {m}) = 1 and Phi_(n e) | a for every "
                     f"divisor e > 1 of {m}" + (f" (candidates n = d/{m} tested: "
                                                 + ", ".join(map(str, candidates)) + ")"
                                                 if candidates else ""))
    return cycles, notes


# ------------------------------------------------------------------------------ public API
def shift_stability(a: Laurent, m: int) -> ShiftStability:
    """Decide exactly whether the shifts of the basic limit function are stable and
    linearly independent (see the module docstring for the theorem and its proof).

    >>> dd4 = Laurent.from_coeffs([-1, 0, 9, 16, 9, 0, -1], lowest=-3) / 16
    >>> r = shift_stability(dd4, 2)
    >>> r.stable, r.linearly_independent, r.symmetric_zeros, r.cycles
    (True, True, (), ())
    >>> r = shift_stability(Laurent.from_coeffs([1, 1, 1, 1]) / 2, 2)   # (1+z)(1+z^2)/2
    >>> r.stable, r.symmetric_zeros[0].text, r.symmetric_zeros[0].unit_circle_roots
    (False, 'x + 1', 1)
    >>> r
    ShiftStability(not stable, not linearly independent, symmetric zero x + 1 on |z| = 1)
    """
    _check_mask(a, m)
    g, zeros, zero_notes = _symmetric_zeros(a, m)
    cycles, cycle_notes = _cycles(a, m)
    on_circle = [z for z in zeros if z.on_unit_circle]
    stable = not on_circle and not cycles
    independent = not zeros and not cycles
    components = "a_0, a_1" if m == 2 else f"a_0, ..., a_{m - 1}"
    evidence = [_CRITERION,
                f"polyphase components a_r(x) = sum_j a_(r + {m} j) x^j, "
                f"g = gcd({components}) = {poly_text([int(c) for c in g.coeffs()])}"]
    if not zeros:
        evidence.append("no symmetric zero in C \\ {0}: g is constant")
    evidence += zero_notes + cycle_notes
    if stable:
        evidence.append("stable: no symmetric zero on |z| = 1 and no cycle")
    else:
        why = ([f"symmetric zero on |z| = 1 from p(x) = {z.text}" for z in on_circle]
               + [f"cycle n = {c.order}" for c in cycles])
        evidence.append("not stable: " + "; ".join(why))
    if independent:
        evidence.append("linearly independent: no symmetric zero in C \\ {0} and no cycle")
    else:
        why = ([f"symmetric zero from p(x) = {z.text}" for z in zeros]
               + [f"cycle n = {c.order}" for c in cycles])
        evidence.append("not linearly independent: " + "; ".join(why))
    return ShiftStability(stable, independent, tuple(zeros), tuple(cycles), tuple(evidence))


def _exact_quotient(a: Laurent, divisor: flint.fmpq_poly) -> Laurent:
    q, r = a.divmod_poly(divisor)
    if not r.is_zero():
        raise ArithmeticError(f"internal error: {poly_text(list(divisor.coeffs()), 'z')} "
                              f"does not divide {a}")
    return q


def stable_generator(a: Laurent, m: int) -> StableGenerator:
    """b, c with a(z) = b(z) c(z^m) / c(z), b(1) = m and stable shifts of psi_b, so that
    phi_a = (1/c(1)) sum_k c_k psi_b(. - k).  Returns b == a, c == 1 when a is stable.

    >>> a = Laurent.from_coeffs([1, 3, 3, 1]) * Laurent.from_coeffs([1, 0, 1]) / 8
    >>> g = stable_generator(a, 2)
    >>> g.b == Laurent.from_coeffs([1, 4, 6, 4, 1]) / 8, g.c
    (True, Laurent([1, 1], lowest=0))
    """
    _check_mask(a, m)
    b, c = a, Laurent.one()
    removed: list[str] = []
    while True:
        s = shift_stability(b, m)
        if s.stable:
            break
        bad = [z for z in s.symmetric_zeros if z.on_unit_circle]
        if bad:
            p = bad[0].factor
            b = _exact_quotient(b, Laurent(p).substitute_power(m).poly) * Laurent(p)
            c = c * Laurent(p)
            removed.append(f"symmetric zero: p(z) = {poly_text(bad[0].coefficients, 'z')} "
                           f"({bad[0].unit_circle_roots} root(s) on |z| = 1); "
                           f"b <- b(z) p(z) / p(z^{m})")
        else:
            cycle = s.cycles[0]
            divisor = flint.fmpq_poly([1])
            for d in cycle.cyclotomic_indices:
                divisor *= cyclotomic_poly(d)
            b = _exact_quotient(b, divisor)
            c = c * Laurent(cyclotomic_poly(cycle.order))
            removed.append(f"cycle n = {cycle.order}: b <- b(z) Phi_{cycle.order}(z) / "
                           f"Phi_{cycle.order}(z^{m}) = b(z) / ("
                           + " ".join(f"Phi_{d}(z)" for d in cycle.cyclotomic_indices) + ")")
    if a * c != b * c.substitute_power(m):
        raise ArithmeticError("internal error: a(z) c(z) != b(z) c(z^m)")
    c1 = c.value_at_one()
    evidence = ["stable generator (Jia-Wang 1993; Jia, Israel J. Math. 103 (1998)): a refinable "
                "phi is a finite combination of the shifts of a refinable psi with stable shifts"]
    if not removed:
        evidence.append("the shifts of phi_a are already stable: b = a, c = 1")
    else:
        evidence += [f"removed {r}" for r in removed]
        evidence.append(f"exact identity a(z) c(z) = b(z) c(z^{m}) with "
                        f"c(z) = {poly_text(c.coeffs(), 'z')}, c(1) = {c1}; "
                        f"b(1) = {b.value_at_one()}")
        evidence.append("phi_a^(xi) = c(exp(-i xi))/c(1) psi_b^(xi) (the infinite product "
                        "telescopes), i.e. phi_a = (1/c(1)) sum_k c_k psi_b(. - k)")
    evidence.append("shifts of psi_b: stable; " + ("linearly independent" if s.linearly_independent
                    else "not linearly independent (" + "; ".join(
                        [f"symmetric zero from p(x) = {z.text}, no root on |z| = 1"
                         for z in s.symmetric_zeros]) + ")"))
    return StableGenerator(b, c, tuple(removed), tuple(evidence))
