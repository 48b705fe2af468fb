import itertools
from functools import reduce

import flint
from hypothesis import given, settings
from hypothesis import strategies as st

from verify.analysis.jsr import transition_matrices
from verify.analysis.norms import contractivity_search, iterated_norm, iterated_symbol
from verify.core.laurent import Laurent


def brute_force_norm(b, m, L):
    """max_r sum_j |b^[L]_{r + m^L j}| straight from the definition."""
    sums = {}
    for i, c in iterated_symbol(b, m, L).terms().items():
        sums[i % m ** L] = sums.get(i % m ** L, 0) + abs(c)
    return max(sums.values())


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
