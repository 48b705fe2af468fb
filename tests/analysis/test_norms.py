import itertools
from contextlib import contextmanager
from fractions import Fraction
from functools import reduce

import flint
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from verify.analysis import norms
from verify.analysis.jsr import transition_matrices
from verify.analysis.norms import contractivity_search, iterated_norm, iterated_symbol
from verify.analysis.symbol import difference_mask
from verify.core.laurent import Laurent


def brute_force_norm(b, m, L):
    """max_r sum_j |b^[L]_{r + m^L j}| straight from the definition."""
    sums = {}
    for i, c in iterated_symbol(b, m, L).terms().items():
        sums[i % m ** L] = sums.get(i % m ** L, 0) + abs(c)
    return max(sums.values())


def reference_sums(coeffs, low, m, L):
    """{r: sum_j |b^[L]_{r + m^L j}|} in Fractions, from b^[L](z) = b^[L-1](z) b(z^(m^(L-1)))."""
    product = {0: Fraction(1)}
    for j in range(L):
        step = m ** j
        term = {}
        for i, c in product.items():
            for k, d in enumerate(coeffs, start=low):
                term[i + step * k] = term.get(i + step * k, 0) + c * d
        product = term
    sums = dict.fromkeys(range(m ** L), Fraction(0))
    for i, c in product.items():
        sums[i % m ** L] += abs(c)
    return sums


@contextmanager
def route(name):
    """Force the column route (numpy limbs) or the whole-product route of iterated_norm."""
    saved = norms._SMALL, norms._MAX_NUMPY_WIDTH
    norms._SMALL = {"columns": -1, "product": 10 ** 12}[name]
    norms._MAX_NUMPY_WIDTH = {"columns": 1 << 14, "product": 0}[name]   # wide blocks too, when forced
    try:
        yield
    finally:
        norms._SMALL, norms._MAX_NUMPY_WIDTH = saved


def assert_matches_reference(b, m, L, via="columns"):
    """Value, every residue sum and the distinct sums equal the Fraction computation."""
    with route(via):
        result = iterated_norm(b, m, L)
    coeffs = [Fraction(int(c.p), int(c.q)) for c in b.coeffs()] if not b.is_zero() else [Fraction(0)]
    ref = reference_sums(coeffs, b.low if not b.is_zero() else 0, m, L)
    as_fraction = {r: Fraction(int(s.p), int(s.q)) for r, s in result.residue_sums.items()}
    assert as_fraction == ref
    assert [Fraction(int(s.p), int(s.q)) for s in result.distinct_sums()] == sorted(set(ref.values()))
    assert result.value == flint.fmpq(max(ref.values()).numerator, max(ref.values()).denominator)
    assert len(result.column_sums) == m ** L


def test_chaikin_first_difference_norm(chaikin):
    # (1/2) S_1 has symbol (1+z)^2/(4z): class sums 1/4 + 1/4 and 2/4
    assert iterated_norm(Laurent.from_coeffs([1, 2, 1], -1) / 4, 2, 1).value == flint.fmpq(1, 2)


def test_norm_of_identity_like_scheme_is_one():
    assert iterated_norm(Laurent.from_coeffs([1, 1]), 2, 5).value == 1


masks = st.builds(lambda cs, low: Laurent.from_coeffs(cs, low),
                  st.lists(st.fractions(min_value=-3, max_value=3, max_denominator=8),
                           min_size=1, max_size=6).filter(lambda cs: any(cs)),
                  st.integers(-4, 4))


@settings(max_examples=60, deadline=None)
@given(masks, st.integers(2, 3), st.integers(1, 3))
def test_fast_norm_equals_definition(b, m, L):
    result = iterated_norm(b, m, L)
    assert result.value == brute_force_norm(b, m, L)
    assert len(result.residue_sums) == m ** L


@settings(max_examples=40, deadline=None)
@given(masks, st.integers(2, 3), st.integers(1, 3))
def test_norm_equals_max_over_transition_products(b, m, L):
    mats = transition_matrices(b, m)
    best = 0
    for word in itertools.product(range(m), repeat=L):
        prod = reduce(lambda acc, e: mats[e] * acc, word[1:], mats[word[0]])
        rows = [sum(abs(prod[i, j]) for j in range(prod.ncols())) for i in range(prod.nrows())]
        best = max(best, max(rows))
    assert best == iterated_norm(b, m, L).value


def test_contractivity_search_stops_at_first_success(dd4):
    from verify.analysis.symbol import difference_mask
    b = difference_mask(dd4, 2, 2) / 2
    result = contractivity_search(b, 2, 10)
    assert result.contractive_at == 2 and len(result.norms) == 2   # ||.|| = 1 at L = 1


def test_reprs_show_the_exact_norms(dd4):
    b = Laurent.from_coeffs([1, 2, 1], -1) / 4
    assert repr(iterated_norm(b, 2, 3)) == "IteratedNorm(m=2, L=3, value=1/8)"
    assert repr(contractivity_search(Laurent.from_coeffs([1, 1]), 2, 3)) == (
        "ContractivityResult(m=2, not contractive for L = 1..3; least norm 1 at L = 1)")


def test_steps_below_one_are_refused():
    with pytest.raises(ValueError, match="L must be >= 1"):
        iterated_norm(Laurent.from_coeffs([1, 1]), 2, 0)


def test_zero_mask_has_zero_sums():
    result = iterated_norm(Laurent.from_coeffs([0]), 3, 2)
    assert result.value == 0 and result.distinct_sums() == [0] and len(result.residue_sums) == 9


def test_single_coefficient_mask():
    # b = 3/2 z^2: one coefficient per L-step symbol, (3/2)^L in one class, 0 in the others
    result = iterated_norm(Laurent.from_coeffs([Fraction(3, 2)], 2), 2, 4)
    assert result.value == flint.fmpq(81, 16) and result.distinct_sums() == [0, flint.fmpq(81, 16)]


wide_masks = st.builds(lambda cs, low: Laurent.from_coeffs(cs, low),
                       st.lists(st.fractions(min_value=-3, max_value=3, max_denominator=8),
                                min_size=1, max_size=9).filter(lambda cs: any(cs)),
                       st.integers(-6, 6))


@settings(max_examples=80, deadline=None)
@given(wide_masks, st.integers(2, 5), st.integers(1, 6))
def test_class_sums_equal_fraction_reference(b, m, L):
    if m ** L * len(b.coeffs()) > 150_000:            # keep the Fraction reference quick
        L = max(1, L - 2)
    assert_matches_reference(b, m, L)


# coefficients of many limbs: numerators beyond 2^100 at L = 1, up to ~2^500 over the steps
huge_masks = st.builds(lambda cs, low: Laurent.from_coeffs(cs, low),
                       st.lists(st.integers(-10 ** 40, 10 ** 40).map(lambda n: Fraction(n, 7 ** 30 + 1)),
                                min_size=1, max_size=7).filter(lambda cs: any(cs)),
                       st.integers(-3, 3))


@settings(max_examples=30, deadline=None)
@given(huge_masks, st.integers(2, 4), st.integers(1, 4))
def test_many_limb_coefficients_are_exact(b, m, L):
    assert_matches_reference(b, m, L)


@pytest.mark.parametrize("mask, m, orders", [("dd4", 2, (1, 2, 3, 4)), ("ko_mask", 3, (1, 2, 3))])
def test_textbook_difference_schemes_up_to_eight_steps(request, mask, m, orders):
    a = request.getfixturevalue(mask)
    for n in orders:
        b = difference_mask(a, m, n) / m
        for L in (1, 2, 5, 8):
            assert_matches_reference(b, m, L)


def test_chunked_columns_equal_one_block(monkeypatch):
    # L = 7 ternary in blocks of 3^3 columns (81 suffix products) against one block
    b = difference_mask(Laurent.from_coeffs([-1, 0, 9, 16, 9, 0, -1], -3) / 16, 2, 2) / 2
    whole = iterated_norm(b, 3, 7)
    monkeypatch.setattr(norms, "_CHUNK", 3 ** 4)
    blocks = iterated_norm(b, 3, 7)
    assert blocks.packed_sums == whole.packed_sums and blocks.value == whole.value
    assert_matches_reference(b, 3, 7)


@settings(max_examples=30, deadline=None)
@given(wide_masks, st.integers(2, 5), st.integers(1, 5))
def test_product_route_equals_reference(b, m, L):
    # the whole-product route: small L, and masks whose int64 limb sums could overflow
    assert_matches_reference(b, m, L, via="product")


def test_both_routes_agree_on_ko_at_nine_steps(ko_mask):
    b = difference_mask(ko_mask, 3, 3) / 3
    with route("product"):
        product = iterated_norm(b, 3, 9)
    with route("columns"):
        columns = iterated_norm(b, 3, 9)
    assert product.value == columns.value and product.column_sums == columns.column_sums


def test_wide_blocks_of_huge_coefficients_take_the_product_route():
    """30 coefficients of about 2^100 (52 limbs, J = 29): the same exact sums on both routes
    (the default picks the flint product, 200x faster here than the int64 blocks)."""
    import random
    rng = random.Random(11)
    b = Laurent.from_coeffs([flint.fmpq(rng.randint(-2 ** 100, 2 ** 100), 3) for _ in range(30)], -7)
    default = iterated_norm(b, 2, 6)
    with route("columns"):
        columns = iterated_norm(b, 2, 6)
    assert default.value == columns.value == brute_force_norm(b, 2, 6)
    assert default.residue_sums == columns.residue_sums
