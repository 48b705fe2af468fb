import flint

from verify.analysis.jsr import jsr_lower_bound, spectral_radius, transition_matrices, window_size
from verify.analysis.symbol import difference_mask


def test_spectral_radius_of_diagonal_matrix():
    r = spectral_radius(flint.fmpq_mat(2, 2, [2, 0, 0, flint.fmpq(1, 2)]))
    assert r.compare_one() == 1 and r.ball.contains(2)


def test_rotation_has_spectral_radius_exactly_one():
    r = spectral_radius(flint.fmpq_mat(2, 2, [0, 1, -1, 0]))       # eigenvalues +- i
    assert r.exactly_one and r.compare_one() == 0


def test_jordan_block_has_spectral_radius_exactly_one():
    assert spectral_radius(flint.fmpq_mat(2, 2, [1, 1, 0, 1])).exactly_one


def test_contraction_is_below_one():
    assert spectral_radius(flint.fmpq_mat(1, 1, [flint.fmpq(3, 4)])).compare_one() == -1


import pytest


@pytest.mark.parametrize("lo, hi, m", [(0, 3, 3), (2, 5, 3), (-3, 3, 2), (-6, 5, 3), (0, 1, 2)])
def test_window_closes_under_refinement(lo, hi, m):
    n, t0 = window_size(lo, hi, m)
    for e in range(m):
        for s in range(n):       # every value of the new window needs only old window values
            needed = [t for t in range(t0 - 5, t0 + n + 5) if lo <= e + s - m * t <= hi]
            assert all(t0 <= t < t0 + n for t in needed)


def test_dd4_third_difference_has_jsr_at_least_one(dd4):
    # DD4 is C^1 and not C^2: (1/2) S_3 cannot be contractive
    b = difference_mask(dd4, 2, 3) / 2
    assert jsr_lower_bound(transition_matrices(b, 2), 4).at_least_one


def test_ko_fourth_difference_bound_exceeds_one(ko_mask):
    # hand check: T_0 of (1/3) S_4 is triangular with diagonal 59/48
    b = difference_mask(ko_mask, 3, 4) / 3
    bound = jsr_lower_bound(transition_matrices(b, 3), 3)
    assert bound.exceeds_one and bound.ball.overlaps(flint.arb(flint.fmpq(59, 48)))


def test_precision_is_scoped_and_roots_are_tight():
    # rho(A B) = 3 for A = [[0, 3], [0, 0]], B = [[0, 0], [1, 0]]: the bound is 3^(1/2),
    # and its root is taken at the requested precision, not at the ambient 53 bits
    before = flint.ctx.prec
    mats = [flint.fmpq_mat(2, 2, [0, 3, 0, 0]), flint.fmpq_mat(2, 2, [0, 0, 1, 0])]
    bound = jsr_lower_bound(mats, 2, prec=128, stop_above_one=False)
    assert flint.ctx.prec == before
    assert len(bound.word) == 2 and (bound.ball ** 2).overlaps(flint.arb(3))
    assert bound.ball.rad() < flint.arb(2) ** -100
    spectral_radius(mats[0], prec=300)
    assert flint.ctx.prec == before


def test_transition_matrices_over_q_t_evaluate_to_those_of_the_member():
    from verify.analysis.jsr import word_product
    from verify.core.laurent import Laurent
    t = flint.fmpq_poly([0, 1])
    fam = Laurent.from_dict({-3: -t, -1: t + flint.fmpq(1, 2), 0: 1, 1: t + flint.fmpq(1, 2), 3: -t})
    b = difference_mask(fam, 2, 2) / 2
    for value in (flint.fmpq(1, 16), flint.fmpq(-1, 3)):
        member = transition_matrices(b.at(value), 2)
        family = transition_matrices(b, 2)
        assert [mat.at(value) for mat in family] == member
        word = (0, 1, 1)
        assert word_product(family, word).at(value) == word_product(member, word)
