import flint
import pytest
import sympy
from hypothesis import given, settings, strategies as st

from helpers import bspline
from verify.analysis.holder import holder_exponent, jsr_enclosure
from verify.analysis.jsr import transition_matrices
from verify.analysis.norms import iterated_norm
from verify.analysis.symbol import difference_mask
from verify.core.laurent import Laurent


@pytest.mark.parametrize("m, degree", [(2, 2), (2, 3), (3, 3), (3, 2)])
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
