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


# --- the facade computes each piece once and hands it to the Hoelder enclosure -----------
def test_holder_from_the_cache_equals_the_bare_mask_enclosure(ko_mask, dd4):
    from verify.analysis.holder import holder_exponent
    for a, m in ((ko_mask, 3), (dd4, 2), (bspline(2, 3), 2), (bspline(3, 2), 3)):
        an = StationaryAnalysis(a, m)
        an.smoothness                              # fills the cache first, as a claim would
        cached = an.holder
        bare = holder_exponent(a, m, an.budget.max_word_length, max_products=an.budget.max_products)
        assert repr(cached) == repr(bare) and cached.exact_form == bare.exact_form
        assert str(cached.lower) == str(bare.lower) and str(cached.upper) == str(bare.upper)


def test_transition_matrices_and_norms_are_computed_once(monkeypatch, ko_mask):
    # Ko's scheme: the test of (1/3) S_4 (not contractive) and the enclosure both need the
    # transition matrices and the norms of (1/3) S_4
    from verify.analysis import holder, stationary
    seen: list = []
    real_matrices, real_norm = stationary.transition_matrices, stationary.iterated_norm
    monkeypatch.setattr(stationary, "transition_matrices",
                        lambda b, m: seen.append(("T", b)) or real_matrices(b, m))
    monkeypatch.setattr(stationary, "iterated_norm",
                        lambda b, m, L: seen.append(("N", b, L)) or real_norm(b, m, L))
    monkeypatch.setattr(holder, "transition_matrices", lambda *args: 1 / 0)     # never re-derived
    monkeypatch.setattr(holder, "iterated_norm", lambda *args: 1 / 0)
    an = StationaryAnalysis(ko_mask, 3)
    assert an.smoothness.next_test.order == 4 and an.holder.order == 4
    an.regularity.exact_class, an.regularity.exponent
    assert ("T", an.normalized_difference(4)) in seen
    assert len(seen) == len(set(seen))


def test_readable_reprs(dd4):
    an = StationaryAnalysis(dd4, 2)
    assert repr(an) == "StationaryAnalysis(Laurent([-1/16, 0, 9/16, 1, 9/16, 0, -1/16], lowest=-3), arity=2)"
    assert repr(an.smoothness) == "Smoothness(C^1 by contractivity; S_3: not-contractive)"
    assert repr(an.test(1)) == "OrderTest(n=1, contractive at L = 1)"
    assert repr(an.test(9)) == "OrderTest(n=9, no-difference-scheme)"
    assert repr(Budget()) == "Budget()" and repr(Budget(max_word_length=3)) == "Budget(max_word_length=3)"
    assert "0x" not in repr(StationaryAnalysis(dd4, 2, Budget(max_steps=2)).holder)
