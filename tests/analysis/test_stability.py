"""Tests of verify.analysis.stability.

The truth of every example is established here independently of the module:
* by a classical theorem quoted in the comment (B-splines; continuous interpolating phi);
* by exact evaluation of a at the roots that make up a symmetric zero or a cycle
  (Laurent.at_root_of_unity, exact division), i.e. by exhibiting the bad set of the
  definition  "z bad iff every y with y^m = z has a(y) = 0 or y bad";
* by a floating-point oracle (`bad_set` below) that builds the largest set with that
  closure property from numerically computed zeros of a (mpmath, 50 digits), without the
  polyphase gcd or the cyclotomic reduction used by the module.
"""
from fractions import Fraction

import flint
import mpmath
import pytest
from helpers import bspline
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from verify.analysis.stability import (
    Cycle,
    ShiftStability,
    StableGenerator,
    SymmetricZero,
    polyphase,
    polyphase_gcd,
    shift_stability,
    stable_generator,
)
from verify.core.laurent import Laurent, cyclotomic_poly


# ------------------------------------------------------------------ independent oracle
def _squarefree_roots(a: Laurent, dps: int = 50):
    p = a.poly
    sf = p
    if p.degree() >= 1:
        sf = p / p.gcd(p.derivative())          # same zero set, simple roots
    if sf.degree() < 1:
        return []
    coeffs = [mpmath.mpf(int(c.p)) / int(c.q) for c in reversed(list(sf.coeffs()))]
    with mpmath.workdps(dps):
        return [r for r in mpmath.polyroots(coeffs, maxsteps=400, extraprec=400) if abs(r) > 0]


def bad_set(a: Laurent, m: int, on_circle: bool, steps: int = 12):
    """The largest set S of candidate points z != 1 such that every y with y^m = z has
    a(y) = 0 or y in S (numerically).  Candidates: forward orbits of y^m, y a zero of a
    (every bad point lies in such an orbit: follow xi/m^j until a zero of a is met)."""
    with mpmath.workdps(50):
        tol = mpmath.mpf(10) ** -25
        zeros = _squarefree_roots(a)

        def close(u, v):
            return abs(u - v) < tol * (1 + abs(u))

        def is_zero(y):
            return any(close(y, r) for r in zeros)

        cands = []
        for r in zeros:
            z = r ** m
            for _ in range(steps):
                if on_circle and abs(abs(z) - 1) > tol:
                    break
                if abs(z) > 1e30 or abs(z) < 1e-30 or close(z, 1):
                    break
                if any(close(z, c) for c in cands):
                    break
                cands.append(z)
                z = z ** m
        w = mpmath.exp(2j * mpmath.pi / m)
        s = list(cands)
        changed = True
        while changed:
            changed = False
            for z in list(s):
                root = z ** (mpmath.mpf(1) / m)
                pre = [root * w ** l for l in range(m)]
                if not all(is_zero(y) or any(close(y, t) for t in s) for y in pre):
                    s.remove(z)
                    changed = True
        return s


def oracle(a: Laurent, m: int) -> tuple[bool, bool]:
    """(stable, linearly independent) from the bad-set definition, numerically."""
    return not bad_set(a, m, True), not bad_set(a, m, False)


def normalise(a: Laurent, m: int) -> Laurent:
    return a * (Fraction(m) / Fraction(str(a.value_at_one())))


def L(coeffs, low=0):
    return Laurent.from_coeffs(coeffs, low)


def phi(n: int) -> Laurent:
    return Laurent(cyclotomic_poly(n))


def check_generator(a: Laurent, m: int) -> StableGenerator:
    gen = stable_generator(a, m)
    # the identity a(z) c(z) = b(z) c(z^m), exactly; b(1) = m; psi_b has stable shifts
    assert a * gen.c == gen.b * gen.c.substitute_power(m)
    assert gen.b.value_at_one() == m
    assert gen.c.value_at_one() != 0
    assert shift_stability(gen.b, m).stable
    assert oracle(gen.b, m)[0]
    return gen


# ------------------------------------------------------------------------ stable masks
@pytest.mark.parametrize("m", [2, 3, 4, 5])
@pytest.mark.parametrize("degree", [0, 1, 2, 3])
def test_bsplines_are_stable_and_independent(m, degree):
    # Curry-Schoenberg / de Boor: the shifts of a B-spline are linearly independent (and
    # stable); degree 0 is the box function on [0, 1].
    a = bspline(m, degree)
    r = shift_stability(a, m)
    assert isinstance(r, ShiftStability)
    assert r.stable and r.linearly_independent
    assert r.symmetric_zeros == () and r.cycles == ()
    assert oracle(a, m) == (True, True)
    gen = stable_generator(a, m)
    assert gen.b == a and gen.c == Laurent.one() and gen.removed == ()


DD4 = L([-1, 0, 9, 16, 9, 0, -1], -3) / 16
DD6 = L([3, 0, -25, 0, 150, 256, 150, 0, -25, 0, 3], -5) / 256


def ternary_four_point(mu):
    """Hassan-Ivrissimtzis-Dodgson-Sabin (CAGD 19, 2002) ternary interpolatory 4-point
    scheme, from its rules f_{3i} = f_i, f_{3i+1} = a0 f_{i-1} + a1 f_i + a2 f_{i+1} +
    a3 f_{i+2} and the mirror rule; mu = 1/27 is the cubic-Lagrange (Dubuc) ternary scheme."""
    a0, a1 = Fraction(-1, 18) - mu / 6, Fraction(13, 18) + mu / 2
    a2, a3 = Fraction(7, 18) - mu / 2, Fraction(-1, 18) + mu / 6
    return Laurent.from_dict({-5: a3, -4: a0, -2: a2, -1: a1, 0: 1, 1: a1, 2: a2, 4: a0, 5: a3})


def test_ternary_four_point_mask_is_the_lagrange_one_at_mu_1_27():
    # cubic Lagrange weights at t = 1/3 on the nodes -1, 0, 1, 2: (-5, 60, 30, -4)/81
    a = ternary_four_point(Fraction(1, 27))
    assert [a[i] for i in (4, 1, -2, -5)] == [flint.fmpq(c, 81) for c in (-5, 60, 30, -4)]


@pytest.mark.parametrize("a, m", [(DD4, 2), (DD6, 2), (ternary_four_point(Fraction(1, 27)), 3),
                                  (ternary_four_point(Fraction(1, 11)), 3)],
                         ids=["dd4", "dd6", "ternary-lagrange", "ternary-hids-1/11"])
def test_convergent_interpolatory_schemes_are_stable_and_independent(a, m):
    # These schemes converge (C^1, C^2), so phi is continuous with phi(k) = delta_k;
    # sum_k c_k phi(. - k) = 0 evaluated at j gives c_j = 0: linearly independent, and
    # stable.  Their polyphase component a_0 is 1, so g = 1.
    assert polyphase(a, m)[0] == Laurent.one()
    r = shift_stability(a, m)
    assert r.stable and r.linearly_independent
    assert polyphase_gcd(a, m) == flint.fmpz_poly([1])
    assert oracle(a, m) == (True, True)


# ---------------------------------------------------------------------- cycles (m = 2)
def test_cycle_of_cube_roots_binary():
    # a = (1+z)^2 (1+z^3)/4: w = exp(2 pi i/3) -> w^2 -> w is a cycle of z -> z^2, and the
    # other square roots -w, -w^2 of w^2, w are primitive 6th roots, zeros of 1 + z^3:
    # {w, w^2} is a bad set.  No symmetric zero: the zeros are -1 and exp(+-i pi/3), and
    # -(-1) = 1, -exp(i pi/3) = exp(4 i pi/3) are not zeros.
    a = L([1, 2, 1]) * L([1, 0, 0, 1]) / 4
    assert a.at_root_of_unity(6, 1).is_zero() and a.at_root_of_unity(6, 5).is_zero()
    assert not a.at_root_of_unity(3, 1).is_zero()
    r = shift_stability(a, 2)
    assert not r.stable and not r.linearly_independent
    assert r.symmetric_zeros == ()
    assert r.cycles == (Cycle(3, (6,), 2),)
    assert oracle(a, 2) == (False, False)
    assert any("cycle" in line and "Phi_6" in line for line in r.evidence)
    gen = check_generator(a, 2)
    # Phi_3(z^2)/Phi_3(z) = Phi_6(z): b = (1+z)^3/4 (Chaikin), c = 1 + z + z^2
    assert gen.b == L([1, 3, 3, 1]) / 4 and gen.c == L([1, 1, 1])
    assert len(gen.removed) == 1 and "n = 3" in gen.removed[0]


def test_cycle_of_fifth_roots_binary():
    # primitive 5th roots: z -> z^2 is one cycle of length 4 (2 has order 4 mod 5); the other
    # square roots are the primitive 10th roots, zeros of Phi_10.
    a = bspline(2, 1) * phi(10)
    assert a.value_at_one() == 2
    assert all(a.at_root_of_unity(10, j).is_zero() for j in (1, 3, 7, 9))
    r = shift_stability(a, 2)
    assert not r.stable and r.cycles == (Cycle(5, (10,), 4),)
    assert oracle(a, 2) == (False, False)
    check_generator(a, 2)


def test_four_point_times_cycle_factor_is_unstable():
    # the 4-point scheme w = 1/32 times (1+z^3)^2/4: Phi_6^2 divides a, so the cycle {w, w^2}
    # of the cube roots of unity is bad (as in the test above).
    w = Fraction(1, 32)
    four = Laurent.from_dict({-3: -w, -1: Fraction(1, 2) + w, 0: 1, 1: Fraction(1, 2) + w, 3: -w})
    assert shift_stability(four, 2).stable and oracle(four, 2)[0]
    a = four * L([1, 0, 0, 1]) ** 2 / 4
    assert a.value_at_one() == 2 and a.at_root_of_unity(6, 1).is_zero()
    r = shift_stability(a, 2)
    assert not r.stable and 3 in [c.order for c in r.cycles]
    assert oracle(a, 2)[0] is False
    gen = check_generator(a, 2)
    assert gen.c.value_at_one() != 0 and len(gen.removed) >= 2     # Phi_6 twice


# ------------------------------------------------------------ symmetric zeros (m = 2)
def test_symmetric_zero_at_minus_one():
    # a = (1+z)^3 (1+z^2)/8: +-i are zeros and (+-i)^2 = -1, so S = {-1} is bad.
    a = L([1, 3, 3, 1]) * L([1, 0, 1]) / 8
    assert a.at_root_of_unity(4, 1).is_zero() and a.at_root_of_unity(4, 3).is_zero()
    r = shift_stability(a, 2)
    assert not r.stable and not r.linearly_independent
    assert r.cycles == ()
    assert [z.text for z in r.symmetric_zeros] == ["x + 1"]
    z = r.symmetric_zeros[0]
    assert isinstance(z, SymmetricZero)
    assert z.on_unit_circle and z.unit_circle_roots == 1 and z.cyclotomic_index == 2
    assert z.factor == flint.fmpq_poly([1, 1])
    assert oracle(a, 2) == (False, False)
    gen = check_generator(a, 2)
    assert gen.b == L([1, 4, 6, 4, 1]) / 8 and gen.c == L([1, 1])       # cubic B-spline


def test_mask_with_factor_one_plus_z_squared():
    # [-7, 1, 31, 39, 39, 31, 1, -7]/64, lowest -1: a(i) = 0 (hence a(-i) = 0 by real
    # coefficients), i.e. 1 + z^2 | a and -1 is a symmetric zero.
    a = L([-7, 1, 31, 39, 39, 31, 1, -7], -1) / 64
    assert a.value_at_one() == 2 and a.at_root_of_unity(4, 1).is_zero()
    assert a.divmod_poly(flint.fmpq_poly([1, 0, 1]))[1].is_zero()
    r = shift_stability(a, 2)
    assert not r.stable
    assert any(z.text == "x + 1" and z.on_unit_circle for z in r.symmetric_zeros)
    assert oracle(a, 2) == (False, False)
    check_generator(a, 2)


def test_symmetric_zero_on_the_circle_that_is_not_a_root_of_unity():
    # p(x) = x^2 - 6/5 x + 1 has the roots (3 +- 4i)/5, |.|^2 = (9 + 16)/25 = 1, which are not
    # roots of unity (p is not in Z[x]).  a = (1+z)^2 p(z^2) normalised: both square roots of
    # (3 + 4i)/5 are zeros, a symmetric zero on |z| = 1.
    x0 = (Fraction(3), Fraction(4))                        # (3 + 4i)/5 as 5 * (re, im)
    assert x0[0] ** 2 + x0[1] ** 2 == 25
    p = L([1, Fraction(-6, 5), 1])
    a = normalise(L([1, 2, 1]) * p.substitute_power(2), 2)
    assert a.divmod_poly(p.substitute_power(2).poly)[1].is_zero()
    r = shift_stability(a, 2)
    assert not r.stable and not r.linearly_independent and r.cycles == ()
    (z,) = r.symmetric_zeros
    assert z.coefficients == (5, -6, 5) and z.on_unit_circle and z.unit_circle_roots == 2
    assert z.cyclotomic_index == 0
    assert any("Sturm" in line for line in r.evidence)
    assert oracle(a, 2) == (False, False)
    gen = check_generator(a, 2)
    assert gen.c == L([5, -6, 5])


def test_symmetric_zero_off_the_circle_breaks_only_independence():
    # a = b(z) p(z^2)/p(z) with p = z - 2 and b = -(1+z)^2 (z-2)/2, i.e.
    # a = -(1+z)^2 (z^2 - 2)/2.  Zeros: -1 (double), +-sqrt(2).  {sqrt 2, -sqrt 2} are the
    # square roots of 2: a symmetric zero at z = 2, off |z| = 1 -> not linearly independent.
    # On |z| = 1 the only zero is -1, whose partner 1 is not a zero, and the only cyclotomic
    # factor is Phi_2 (a cycle would need Phi_2n, n odd > 1) -> stable.
    a = -(L([1, 2, 1]) * L([-2, 0, 1])) / 2
    assert a.value_at_one() == 2
    r = shift_stability(a, 2)
    assert r.stable and not r.linearly_independent and r.cycles == ()
    (z,) = r.symmetric_zeros
    assert z.text == "x - 2" and not z.on_unit_circle and z.unit_circle_roots == 0
    assert oracle(a, 2) == (True, False)
    gen = stable_generator(a, 2)                           # already stable: nothing removed
    assert gen.b == a and gen.c == Laurent.one() and gen.removed == ()
    assert any("not linearly independent" in line for line in gen.evidence)


# -------------------------------------------------------------- ternary and quaternary
def test_ternary_cycle_at_minus_one():
    # m = 3, n = 2: (-1)^3 = -1 is a fixed point of z -> z^3; the other cube roots of -1 are
    # -w, -w^2 (w = exp(2 pi i/3)), the primitive 6th roots: Phi_6 | a makes {-1} bad.
    a = bspline(3, 1) * phi(6)
    assert a.value_at_one() == 3 and a.at_root_of_unity(6, 1).is_zero()
    r = shift_stability(a, 3)
    assert not r.stable and r.cycles == (Cycle(2, (6,), 1),) and r.symmetric_zeros == ()
    assert oracle(a, 3) == (False, False)
    gen = check_generator(a, 3)
    # Phi_2(z^3)/Phi_2(z) = Phi_6(z): b = a / Phi_6 is the ternary B-spline, c = 1 + z
    assert gen.b == bspline(3, 1) and gen.c == L([1, 1])


def test_ternary_cycle_of_fourth_roots():
    # m = 3, n = 4: i -> i^3 = -i -> i; the other cube roots of +-i have order 12: Phi_12 | a.
    a = bspline(3, 1) * phi(12)
    r = shift_stability(a, 3)
    assert not r.stable and r.cycles == (Cycle(4, (12,), 2),)
    assert oracle(a, 3) == (False, False)
    check_generator(a, 3)


def test_ternary_factor_one_plus_z_squared_is_harmless():
    # For m = 2, 1 + z^2 breaks stability; for m = 3 it does not: the cube roots of any z are
    # y, y w, y w^2, and no such triple lies in the zero set {w, w^2, i, -i}; Phi_4 gives no
    # cycle (a cycle needs Phi_3n).
    a = normalise(bspline(3, 1) * L([1, 0, 1]), 3)
    r = shift_stability(a, 3)
    assert r.stable and r.linearly_independent
    assert oracle(a, 3) == (True, True)


def test_quaternary_cycle_needs_both_indices():
    # m = 4, n = 3: w -> w^4 = w is fixed; the other 4th roots of w are w i, -w, -w i, of
    # orders 12, 6, 12: a cycle needs Phi_6 and Phi_12 (e = 2 and e = 4).
    base = bspline(4, 1)
    both = base * phi(6) * phi(12)
    r = shift_stability(both, 4)
    assert not r.stable and r.cycles == (Cycle(3, (6, 12), 1),)
    assert oracle(both, 4) == (False, False)
    check_generator(both, 4)
    for only in (base * phi(12), base * phi(6)):
        r = shift_stability(only, 4)
        assert r.stable and r.cycles == ()
        assert oracle(only, 4)[0] is True


def test_senary_cycle_needs_every_divisor():
    # m = 6, n = 5: divisors e = 2, 3, 6 of 6 give Phi_10, Phi_15, Phi_30.
    base = bspline(6, 0)
    a = base * phi(10) * phi(15) * phi(30)
    r = shift_stability(a, 6)
    assert not r.stable and [c.order for c in r.cycles] == [5]
    assert r.cycles[0].cyclotomic_indices == (10, 15, 30)
    assert oracle(a, 6)[0] is False
    check_generator(a, 6)
    partial = base * phi(10) * phi(30)
    assert shift_stability(partial, 6).stable and oracle(partial, 6)[0]


# --------------------------------------------------------------------- bad inputs
def test_rejects_unnormalised_mask():
    with pytest.raises(ValueError, match=r"a\(1\) = m = 2.*got a\(1\) = 4"):
        shift_stability(L([1, 2, 1]), 2)
    with pytest.raises(ValueError, match=r"a\(1\)"):
        stable_generator(L([1, 2, 1]) / 4, 2)


def test_rejects_bad_arity_zero_mask_and_wrong_type():
    with pytest.raises(ValueError, match="arity"):
        shift_stability(L([1]), 1)
    with pytest.raises(ValueError, match="zero mask"):
        shift_stability(Laurent.zero(), 2)
    with pytest.raises(TypeError, match="Laurent"):
        shift_stability([1, 2, 1], 2)


def test_evidence_cites_the_theorems():
    r = shift_stability(DD4, 2)
    assert "Jia-Wang" in r.evidence[0] and "Ron" in r.evidence[0]
    assert r.method == "exact"
    assert r.evidence[-2].startswith("stable") and r.evidence[-1].startswith("linearly")


# ---------------------------------------------------------------------- properties
small_int = st.integers(-4, 4)


@st.composite
def masks_with_a_symmetric_factor(draw):
    m = draw(st.integers(2, 4))
    q = draw(st.lists(small_int, min_size=1, max_size=5).filter(lambda c: any(c)))
    p = draw(st.lists(small_int, min_size=2, max_size=3))
    if p[-1] == 0 or p[0] == 0 or sum(p) == 0 or sum(q) == 0:
        assume(False)
    low = draw(st.integers(-3, 1))
    return m, L(q, low), L(p)


@settings(max_examples=60)
@given(masks_with_a_symmetric_factor())
def test_symmetric_factor_is_never_independent_and_generator_identity_holds(case):
    m, q, p = case
    # a = q(z) p(z^m) = b(z) p(z^m)/p(z) with b = q p: for a root z0 != 0 of p every y with
    # y^m = z0 is a zero of a, a symmetric zero in C \ {0}: never linearly independent.
    a = normalise(q * p.substitute_power(m), m)
    r = shift_stability(a, m)
    assert not r.linearly_independent
    assert r.symmetric_zeros
    check_generator(a, m)


FACTORS = {
    2: [L([1, 0, 1]), phi(6), phi(10), L([-2, 0, 1]), L([1, 0, -1, 0, 1]), L([5, 0, -6, 0, 5])],
    3: [phi(6), phi(12), L([1, 0, 0, 1]), L([1, 0, 0, -2]), phi(4)],
    4: [phi(6) * phi(12), phi(12), L([1, 0, 0, 0, 1]), phi(10) * phi(20), L([-3, 0, 0, 0, 1])],
}


@st.composite
def random_masks(draw):
    m = draw(st.sampled_from([2, 3, 4]))
    q = draw(st.lists(st.integers(-3, 3), min_size=1, max_size=4).filter(lambda c: sum(c) != 0))
    smooth = draw(st.integers(0, 2))
    chosen = draw(st.lists(st.sampled_from(range(len(FACTORS[m]))), max_size=2))
    a = L(q) * Laurent.cyclic(m) ** smooth
    for i in chosen:
        a = a * FACTORS[m][i]
    assume(a.value_at_one() != 0)
    return m, normalise(a, m)


@settings(max_examples=80)
@given(random_masks())
def test_decision_agrees_with_the_numerical_bad_set(case):
    m, a = case
    r = shift_stability(a, m)
    assert (r.stable, r.linearly_independent) == oracle(a, m)
    if not r.stable:
        check_generator(a, m)


def test_reprs_name_the_decision_and_its_causes():
    a = L([1, 2, 1]) * L([1, 0, 0, 1]) / 4                   # hat * box3: the cycle {w, w^2}
    assert repr(shift_stability(a, 2)) == "ShiftStability(not stable, not linearly independent, cycle n = 3)"
    assert repr(shift_stability(DD4, 2)) == "ShiftStability(stable, linearly independent)"
    g = stable_generator(a, 2)
    assert repr(g) == f"StableGenerator(b={g.b!r}, c={g.c!r}, 1 factor(s) removed)"
