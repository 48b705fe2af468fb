"""The analysis of Ko-Lee-Yoon's mask against the numbers checked by hand from eq. (3)."""
import flint
from helpers import bspline

from verify.analysis.stationary import Budget, StationaryAnalysis
from verify.core.laurent import Laurent


def test_ko_difference_masks_by_hand(ko_mask):
    an = StationaryAnalysis(ko_mask, 3)
    # synthetic division of 1296 a(z) by 1 + z + z^2, times 3 z^2, done by hand
    assert an.difference(1) == Laurent.from_coeffs([-35, -46, 26, 251, 452, 452, 251, 26, -46, -35], -4) * flint.fmpq(3, 1296)
    assert an.difference(4).coeffs() == [flint.fmpq(81 * c, 1296) for c in (-35, 59, 59, -35)]
    assert an.factors == 4


def test_ko_norms_by_hand(ko_mask):
    an = StationaryAnalysis(ko_mask, 3)
    expected = {1: (524, 572), 2: (432, 708), 3: (432, 1062), 4: (1593, 1890)}
    for n, sums in expected.items():
        assert an.norm(n).distinct_sums() == [flint.fmpq(s, 1296) for s in sums]


def test_ko_is_c2_and_the_test_stops_there(ko_mask):
    sm = StationaryAnalysis(ko_mask, 3).smoothness
    assert sm.certified_class == 2 and sm.next_class_refuted_by_test


def test_cubic_bspline_is_c2():
    sm = StationaryAnalysis(bspline(2, 3), 2).smoothness
    assert sm.certified_class == 2 and sm.next_class_refuted_by_test


def test_dd4_is_c1(dd4):
    assert StationaryAnalysis(dd4, 2).smoothness.certified_class == 1


def test_small_budget_leaves_the_question_open(dd4):
    # with L <= 1 the second difference of DD4 (norm 1 at L = 1) is undecided by norms
    an = StationaryAnalysis(dd4, 2, Budget(max_steps=1, max_word_length=1))
    assert an.test(2).status in ("undecided", "not-contractive")
    assert an.smoothness.certified_class == 0


def test_approximation_order(ko_mask, chaikin):
    assert StationaryAnalysis(ko_mask, 3).approximation_order == 4
    assert StationaryAnalysis(chaikin, 2).approximation_order == 2
