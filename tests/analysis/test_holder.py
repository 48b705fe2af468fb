import flint
import pytest
import sympy
from helpers import bspline
from hypothesis import given, settings
from hypothesis import strategies as st
from test_polytope import TERNARY

from verify.analysis import holder
from verify.analysis.holder import _eigen_closed_form, holder_exponent, jsr_enclosure
from verify.analysis.jsr import transition_matrices
from verify.analysis.norms import iterated_norm
from verify.analysis.symbol import difference_mask
from verify.core.laurent import Laurent
from verify.core.precision import working_precision

Q = flint.fmpq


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


# --- Dubuc-Deslauriers 6- and 8-point: certified enclosures against independent values --

def _float_lower(mats, max_length=8):
    """The float brute force a user would write: max rho(T_w)^(1/|w|), |w| <= 8 (no proof)."""
    import itertools

    import numpy as np
    M = [np.array([[float(t[i, j]) for j in range(t.ncols())] for i in range(t.nrows())]) for t in mats]
    best = 0.0
    for length in range(1, max_length + 1):
        for w in itertools.product(range(len(M)), repeat=length):
            P = M[w[0]]
            for e in w[1:]:
                P = M[e] @ P
            best = max(best, float(np.max(np.abs(np.linalg.eigvals(P)))) ** (1 / length))
    return best


def _mp_spectral_radius(t, digits=40):
    """rho(T_0) by mpmath at high precision, from the matrix entries: another route than
    flint's charpoly root isolation."""
    import mpmath
    with mpmath.workdps(digits):
        A = mpmath.matrix([[mpmath.mpf(int(t[i, j].p)) / int(t[i, j].q) for j in range(t.ncols())]
                           for i in range(t.nrows())])
        return max(abs(v) for v in mpmath.eig(A)[0])


@pytest.mark.parametrize("n, known", [(3, 2.830), (4, 3.551)])     # Rioul (1992), Table 1
def test_dubuc_deslauriers_enclosures_contain_independent_values(n, known):
    import math

    import mpmath
    from test_polytope import _dd_matrices
    mats = _dd_matrices(n)
    enc = jsr_enclosure(mats)
    assert enc.width <= 1e-9 * float(enc.lower.mid())
    h = holder.rioul_exponent(2, 2 * n, mats, lambda L: Q(10 ** 6), max_word_length=6)
    assert h.width <= 1e-9
    # the float brute-force lower bound of the JSR lies at or below the certified upper end
    assert _float_lower(mats) <= float(enc.upper.upper()) * (1 + 1e-15)
    # rho(T_0) (the single product Rioul and Daubechies-Lagarias name), by mpmath: inside
    rho = _mp_spectral_radius(mats[0])
    with working_precision(256):
        exact = flint.arb(mpmath.nstr(rho, 45))
        slack = flint.arb(10) ** -30          # mpmath's own error at 40 digits is far below
        assert enc.lower.lower() - slack <= exact <= enc.upper.upper() + slack
    alpha = (2 * n - 1) - math.log2(float(rho))
    assert abs(alpha - known) < 1e-3 and h.lower.lower() <= alpha + 1e-12 and alpha - 1e-12 <= h.upper.upper()


def test_the_evidence_says_a_polytope_was_found_in_floats():
    """DD8 (rho irrational): the bound's proof is named for what it is."""
    from test_polytope import _dd_matrices

    from verify.analysis.derivations import holder_lines
    mats = _dd_matrices(4)
    h = holder.rioul_exponent(2, 8, mats, lambda L: Q(10 ** 6), max_word_length=6)
    assert h.jsr.found_in_floats
    assert any("found in floats" in line and "proved exactly over Q" in line for line in holder_lines(h, "a"))
    # a rational rho closes without the float search: not so named
    dd4 = holder.holder_exponent(Laurent.from_coeffs([-1, 0, 9, 16, 9, 0, -1], -3) / 16, 2)
    assert not dd4.jsr.found_in_floats
