from fractions import Fraction

import flint
import pytest
import sympy
from helpers import bspline
from hypothesis import given, settings
from hypothesis import strategies as st

from verify.analysis import holder
from verify.analysis.holder import (
    _certified,
    _eigen_closed_form,
    _leading_vector,
    holder_exponent,
    invariant_polytope,
    jsr_enclosure,
)
from verify.analysis.jsr import transition_matrices
from verify.analysis.norms import iterated_norm
from verify.analysis.symbol import difference_mask
from verify.core.laurent import Laurent
from verify.core.precision import working_precision


@pytest.mark.parametrize("m, degree", [(2, 1), (2, 2), (2, 3), (2, 4), (2, 5), (3, 1), (3, 2),
                                       (3, 3), (3, 4), (4, 2), (4, 3), (5, 2)])
def test_bsplines_have_holder_exponent_equal_to_their_degree(m, degree):
    # the B-spline of degree d is C^(d-1) with Lipschitz derivative: exponent d
    h = holder_exponent(bspline(m, degree), m)
    assert h.exact_form == degree


def test_dubuc_deslauriers_four_point_is_two(dd4):
    # Daubechies-Lagarias: the 4-point scheme has critical Hoelder exponent 2
    assert holder_exponent(dd4, 2).exact_form == 2


def test_dubuc_deslauriers_six_point():
    t = sympy.Rational(3, 256)
    w = {0: 1, 1: sympy.Rational(9, 16) + 2 * t, -1: sympy.Rational(9, 16) + 2 * t,
         3: -(sympy.Rational(1, 16) + 3 * t), -3: -(sympy.Rational(1, 16) + 3 * t), 5: t, -5: t}
    h = holder_exponent(Laurent.from_dict(w), 2)
    # the textbook value 2.830 (Rioul 1992): 5 - log2(9/2)
    assert h.exact_form is not None and abs(float(h.exact_form) - 2.830075) < 1e-6


def test_ko_enclosure_is_tight_and_consistent_with_norm_bounds(ko_mask):
    h = holder_exponent(ko_mask, 3)
    assert h.width < 1e-10
    # general lower bound from norms: alpha >= 2 - log_3 ||((1/3) S_3)^L||^(1/L)
    b = difference_mask(ko_mask, 3, 3) / 3
    L = 8
    bound = 2 - flint.arb(iterated_norm(b, 3, L).value).log() / (L * flint.arb(3).log())
    assert h.upper > bound


masks = st.builds(lambda cs, low: Laurent.from_coeffs(cs, low),
                  st.lists(st.fractions(min_value=-2, max_value=2, max_denominator=6),
                           min_size=2, max_size=5).filter(lambda cs: any(cs)),
                  st.integers(-3, 3))


@settings(max_examples=25, deadline=None)
@given(masks, st.integers(2, 3))
def test_enclosure_is_ordered_and_below_norms(b, m):
    enc = jsr_enclosure(transition_matrices(b, m), max_word_length=3, max_products=2000,
                        max_programs=20)
    assert not enc.lower > enc.upper
    for L in (1, 2, 3):      # rho <= ||S^L||^(1/L)
        assert not enc.lower > flint.arb(iterated_norm(b, m, L).value) ** (flint.arb(1) / L)


# --- the invariant-polytope certificate does not rest on the LP solver's word ----------

Q = flint.fmpq
# (1/3) S of a ternary scheme: T_0 has the invariant block [[1/2, -1/4], [-1/4, 1/2]] with
# eigenvalues 1/4 and 3/4 (by hand), so JSR >= 3/4; the polytope proves JSR <= 3/4.  In the
# audit, sympy's linprog accepted one of this polytope's programs at a wrong point.
TERNARY = [flint.fmpq_mat(3, 3, [Q(1, 2), Q(-1, 4), 0, Q(-1, 4), Q(1, 2), 0, 0, Q(1, 2), 0]),
           flint.fmpq_mat(3, 3, [Q(-1, 4), Q(1, 2), 0, 0, Q(1, 2), 0, 0, Q(1, 2), Q(-1, 4)]),
           flint.fmpq_mat(3, 3, [0, Q(1, 2), 0, 0, Q(1, 2), Q(-1, 4), 0, Q(-1, 4), Q(1, 2)])]


def test_ternary_polytope_proves_jsr_three_quarters():
    assert invariant_polytope(TERNARY, [(0,), (2,)], Q(3, 4), Q(3, 4))
    enc = jsr_enclosure(TERNARY)
    assert enc.exact == sympy.Rational(3, 4) and enc.lower.contains(Q(3, 4))


def _wrong_solver(vertices, y):
    """A solver in the manner of sympy issue 28089: a small value at a point that does
    not satisfy the equations."""
    return Q(16, 27), [Q(0)] * len(vertices)


def test_a_wrong_solver_never_yields_a_certificate(monkeypatch):
    monkeypatch.setattr(holder, "_polytope_norm", _wrong_solver)
    assert not invariant_polytope(TERNARY, [(0,), (2,)], Q(3, 4), Q(3, 4))
    enc = jsr_enclosure(TERNARY)       # other methods may still bound it, never wrongly
    assert not enc.lower > Q(3, 4) and not enc.upper < Q(3, 4)


def test_a_solver_that_lies_inside_changes_nothing(monkeypatch):
    # every time the honest answer is "outside" (no representation, or sum |c| > 1) the
    # fake solver says "inside, value 1/2" at a point violating the equations, the way
    # sympy's linprog did: each lie must be rejected, so the run is the honest one
    real = holder._polytope_norm
    lies = []

    def liar(vertices, y):
        answer = real(vertices, y)
        if answer is None or answer[0] > 1:
            lies.append(y)
            return Q(1, 2), [Q(1, 2)] + [Q(0)] * (len(vertices) - 1)
        return answer
    seen = []
    monkeypatch.setattr(holder, "_certified",
                        lambda A, V, cert: seen.append((A, V, cert)) or _certified(A, V, cert))
    assert invariant_polytope(TERNARY, [(0,), (2,)], Q(3, 4), Q(3, 4))
    honest_vertices = seen[-1][1]
    monkeypatch.setattr(holder, "_polytope_norm", liar)
    seen.clear()
    assert invariant_polytope(TERNARY, [(0,), (2,)], Q(3, 4), Q(3, 4))
    assert len(lies) >= 2 and seen[-1][1] == honest_vertices
    # re-check the certificate here, in plain Fractions and sympy, apart from holder.py
    (A, V, cert), = seen
    F = lambda q: Fraction(int(q.p), int(q.q))
    Vf = [[F(c) for c in v] for v in V]
    assert sympy.Matrix(Vf).rank() == 3
    for i, v in enumerate(Vf):
        for k, Ak in enumerate(A):
            image = [sum(F(Ak[r, s]) * v[s] for s in range(3)) for r in range(3)]
            c = [F(x) for x in cert[(i, k)]]
            assert sum(abs(x) for x in c) <= 1
            assert [sum(c[j] * Vf[j][r] for j in range(len(c))) for r in range(3)] == image


def test_certificate_check_rejects_tampering():
    A = [t / Q(3, 4) for t in TERNARY]
    v = [Q(1), Q(-1), Q(0)]        # eigenvector of T_0 for 3/4
    assert not _certified(A, [v], {(0, k): [Q(1)] for k in range(3)})     # does not span R^3
    e = [[Q(int(i == j)) for j in range(3)] for i in range(3)]
    # the unit vectors span R^3, but A_0 e_0 = (2/3, -1/3, 0) is no multiple of e_0
    assert not _certified(A, e, {(i, k): [Q(1), Q(0), Q(0)] for i in range(3) for k in range(3)})


def test_polytope_with_irrational_leading_eigenvalue():
    # F = [[1, 1], [1, 0]] has rho = golden ratio = 1.6180339887...
    F = flint.fmpq_mat(2, 2, [1, 1, 1, 0])
    assert invariant_polytope([F], [(0,)], Q(16181, 10000), None)
    assert not invariant_polytope([F], [(0,)], Q(8, 5), None)       # 8/5 < rho


def test_leading_vector_phase_is_normalised():
    # a real dominant eigenvalue whose eigenvector acb_mat.eig returns with a complex phase
    t = flint.fmpq_mat(3, 3, [1, 1, Q(2, 3), 1, 0, Q(-3, 2), Q(-1, 3), Q(2, 3), Q(-2, 3)])
    v = _leading_vector(t, None)
    assert v is not None and max(abs(c) for c in v) == 1
    lam = max(flint.acb_mat(t).eig(), key=lambda z: float(abs(z).mid()))
    residual = [float((flint.acb(sum((t[i, j] * v[j] for j in range(3)), Q(0))) - lam * v[i]).abs_upper())
                for i in range(3)]
    assert max(residual) < 1e-9


# --- closed forms of the spectral radius are enclosed rigorously ----------------------

def _companion(*coeffs):
    """Companion matrix of x^n + c_{n-1} x^(n-1) + ... + c_0 (coeffs = c_0, ..., c_{n-1})."""
    n = len(coeffs)
    return [[Q(1) if i == j + 1 else Q(0) for j in range(n - 1)] + [Q(-coeffs[i])] for i in range(n)]


def _block(*blocks):
    n = sum(len(b) for b in blocks)
    rows, k = [[Q(0)] * n for _ in range(n)], 0
    for b in blocks:
        for i, row in enumerate(b):
            rows[k + i][k:k + len(b)] = row
        k += len(b)
    return flint.fmpq_mat(n, n, [c for row in rows for c in row])


@pytest.mark.parametrize("t, expected", [
    (flint.fmpq_mat(2, 2, [1, 1, 1, 0]), (1 + sympy.sqrt(5)) / 2),             # golden ratio
    (flint.fmpq_mat(2, 2, [1, -1, 1, 1]), sympy.sqrt(2)),                      # 1 +- i
    (flint.fmpq_mat(2, 2, [Q(1, 2), 0, 0, Q(-1, 2)]), sympy.Rational(1, 2)),   # +-1/2
    (_block(_companion(-1, -2), _companion(-1, 2)), 1 + sympy.sqrt(2)),       # 1+-sqrt2, -1+-sqrt2
    (_block(_companion(-2, 0, 0), [[Q(1, 2)]]), None),                         # 2^(1/3): cubic
])
def test_eigen_closed_form(t, expected):
    from verify.analysis.jsr import spectral_radius
    ball = spectral_radius(t).ball
    form = _eigen_closed_form(t, ball)
    assert (form is None) if expected is None else sympy.simplify(form - expected) == 0


def test_precision_is_restored_and_never_lowered(monkeypatch):
    before = flint.ctx.prec
    jsr_enclosure(TERNARY)
    holder_exponent(bspline(2, 3), 2)
    assert flint.ctx.prec == before
    monkeypatch.setattr(holder, "_basis", lambda t: 1 / 0)
    with pytest.raises(ZeroDivisionError):
        jsr_enclosure([flint.fmpq_mat(2, 2, [1, 1, 1, 0])])
    assert flint.ctx.prec == before
    monkeypatch.undo()
    F = [flint.fmpq_mat(2, 2, [1, 1, 1, 0])]
    plain = jsr_enclosure(F, prec=128).lower
    with working_precision(400):       # an enclosing precision is kept, not lowered to 128
        finer = jsr_enclosure(F, prec=128).lower
        assert flint.ctx.prec == max(400, before)
    assert finer.rad() <= plain.rad() and finer.overlaps(plain)


def test_norm_equal_to_a_spectral_radius_proves_the_jsr_exactly():
    # Siddiqi-Younis (3.2): (1/3) S_4 has the mask [1, 23, 23, 1]/48 from index 2; its ternary
    # residue sums are 23/48, 23/48, 2/48 (by hand), so rho <= 23/48; T_0 has the eigenvalue 23/48
    # (its diagonal entry with zeros beside it), so rho >= 23/48: rho = 23/48 exactly
    e = Laurent.from_coeffs([1, 23, 23, 1], 2) / 48
    sigma = Laurent.from_coeffs([1, 1, 1])
    a = e * sigma ** 4 * Laurent.monomial(-8) / 27    # a_4 = 81 z^8 a / sigma^4 = 3 e
    h = holder_exponent(a, 3)
    assert h.jsr.exact == sympy.Rational(23, 48)
    assert sympy.simplify(h.exact_form - (3 - sympy.log(sympy.Rational(23, 48)) / sympy.log(3))) == 0
