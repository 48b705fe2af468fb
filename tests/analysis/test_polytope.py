"""Tests of verify.analysis.polytope: the invariant-polytope certificate (Guglielmi-Protasov)
is accepted only after an exact re-check, whatever the LP solver answers."""
from fractions import Fraction

import flint
import sympy

from verify.analysis import polytope
from verify.analysis.holder import jsr_enclosure
from verify.analysis.jsr import spectral_radius
from verify.analysis.polytope import (
    _certified,
    _leading_vector,
    all_words,
    invariant_polytope,
    polytope_bound,
    rational_near,
)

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
    monkeypatch.setattr(polytope, "_polytope_norm", _wrong_solver)
    assert not invariant_polytope(TERNARY, [(0,), (2,)], Q(3, 4), Q(3, 4))
    enc = jsr_enclosure(TERNARY)       # other methods may still bound it, never wrongly
    assert not enc.lower > Q(3, 4) and not enc.upper < Q(3, 4)


def test_a_solver_that_lies_inside_changes_nothing(monkeypatch):
    # every time the honest answer is "outside" (no representation, or sum |c| > 1) the
    # fake solver says "inside, value 1/2" at a point violating the equations, the way
    # sympy's linprog did: each lie must be rejected, so the run is the honest one
    real = polytope._polytope_norm
    lies = []

    def liar(vertices, y):
        answer = real(vertices, y)
        if answer is None or answer[0] > 1:
            lies.append(y)
            return Q(1, 2), [Q(1, 2)] + [Q(0)] * (len(vertices) - 1)
        return answer
    seen = []
    monkeypatch.setattr(polytope, "_certified",
                        lambda A, V, cert: seen.append((A, V, cert)) or _certified(A, V, cert))
    assert invariant_polytope(TERNARY, [(0,), (2,)], Q(3, 4), Q(3, 4))
    honest_vertices = seen[-1][1]
    monkeypatch.setattr(polytope, "_polytope_norm", liar)
    seen.clear()
    assert invariant_polytope(TERNARY, [(0,), (2,)], Q(3, 4), Q(3, 4))
    assert len(lies) >= 2 and seen[-1][1] == honest_vertices
    # re-check the certificate here, in plain Fractions and sympy, apart from polytope.py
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


def test_polytope_bound_is_exact_at_a_rational_spectral_radius():
    # rho(T_0) = 3/4 (the block's eigenvalues 1/4 and 3/4, by hand) and the polytope closes
    ball = spectral_radius(TERNARY[0]).ball
    assert polytope_bound(TERNARY, (0,), ball, sympy.Rational(3, 4)) == (sympy.Rational(3, 4), True)


def test_polytope_bound_without_a_closed_form_is_a_rational_upper_bound():
    F = flint.fmpq_mat(2, 2, [1, 1, 1, 0])               # rho = golden ratio, irrational
    r, exact = polytope_bound([F], (0,), spectral_radius(F).ball, None)
    golden = (1 + sympy.sqrt(5)) / 2
    assert not exact and r.is_Rational and golden <= r < golden + sympy.Rational(1, 10 ** 9)


def test_words_and_rational_choices():
    assert list(all_words(2, 2)) == [(0, 0), (0, 1), (1, 0), (1, 1)]
    assert rational_near(0.75) == Q(3, 4) and rational_near(1 / 3, 10) == Q(1, 3)


def test_polytope_refuses_a_nonpositive_radius_and_a_zero_vector():
    assert not invariant_polytope(TERNARY, [(0,)], 0)
    zero = flint.fmpq_mat(2, 2, [0, 0, 0, 0])
    assert not invariant_polytope([zero], [(0,)], Q(1, 2))


# --- find in floats, certify exactly ----------------------------------------------------

def _dd_matrices(n):
    """Transition matrices of (1/2) S_2n of the Dubuc-Deslauriers 2n-point scheme, with the
    mask built here from the Lagrange weights at 1/2 (nodes -n+1..n)."""
    from verify.analysis.holder import _pieces
    from verify.core.laurent import Laurent
    nodes = range(-n + 1, n + 1)
    coeffs = {0: Fraction(1)}
    for x in nodes:
        w = Fraction(1)
        for y in nodes:
            if y != x:
                w *= Fraction(1, 2) - y
                w /= x - y
        coeffs[1 - 2 * x] = w
    return _pieces(Laurent.from_dict(coeffs), 2)[1]


def test_float_polytope_is_certified_for_dd8_and_a_perturbed_one_is_rejected():
    import numpy as np

    from verify.analysis.polysearch import search_polytope
    mats = _dd_matrices(4)
    floats = [np.array([[float(t[i, j]) for j in range(t.ncols())] for i in range(t.nrows())]) for t in mats]
    found = search_polytope(floats, slack=5e-11)
    r = polytope.dyadic(found.rho * (1 + 1e-10), 48)
    assert polytope.certify_rounded(mats, found.vertices, r)
    # the leading eigenvector of T_0 is a vertex on the boundary: pushing it inward breaks
    # invariance (its image T_0 v / r = (rho / r) v is no longer inside), and so must the check
    moved = [list(v) for v in found.vertices]
    moved[0] = [0.9 * x for x in moved[0]]
    assert not polytope.certify_rounded(mats, moved, r)
    # and a radius below the spectral radius can never be certified
    assert not polytope.certify_rounded(mats, found.vertices, polytope.dyadic(found.rho * (1 - 1e-6), 48))


def test_represents_accepts_sparse_and_rejects_bad_indices():
    V = [[Q(1), Q(0)], [Q(0), Q(1)]]
    assert polytope._represents(V, {1: Q(1, 2)}, [Q(0), Q(1, 2)])
    assert not polytope._represents(V, {2: Q(1, 2)}, [Q(0), Q(1, 2)])
    assert not polytope._represents(V, {0: Q(1), 1: Q(1, 2)}, [Q(1), Q(1, 2)])    # sum |c| > 1
