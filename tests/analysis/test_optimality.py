"""The optimality covering against textbook facts: the 4-point scheme of Dyn, Gregory and
Levin is smoothest at w = 1/16, where it is the Dubuc-Deslauriers scheme with (1+z)^4 in
its symbol and Hoelder exponent 2 (Daubechies-Lagarias 1992, Rioul 1992)."""
import random

import flint

from verify.analysis.optimality import (
    _word_certifies,
    cover_optimality,
    exponent_at,
    generic_factors,
    interpolatory_family,
    smoother_point,
    special_points,
)
from verify.core.laurent import Laurent
from verify.core.polyt import QtMatrix

q = flint.fmpq
X = flint.fmpq_poly([0, 1])
C = lambda *cs: flint.fmpq_poly([q(*v) if isinstance(v, tuple) else v for v in cs])


def four_point():
    """-w z^-3 + (1/2 + w) z^-1 + 1 + (1/2 + w) z - w z^3."""
    return Laurent.from_dict({-3: C(0, -1), -1: C((1, 2), 1), 0: C(1), 1: C((1, 2), 1), 3: C(0, -1)})


def hassan3():
    """Rules f_{3i+1} = a f_{i-1} + (2/3 - 2a) f_i + (1/3 + a) f_{i+1} and its mirror image."""
    return Laurent.from_dict({-4: C(0, 1), -2: C((1, 3), 1), -1: C((2, 3), -2), 0: C(1),
                        1: C((2, 3), -2), 2: C((1, 3), 1), 4: C(0, 1)})


def test_the_four_point_family_gains_factors_only_at_one_sixteenth():
    n, stage = generic_factors(four_point(), 2)
    assert n == 2
    assert special_points(stage, 2, q(0), q(1)) == ([q(1, 16)], 0)
    assert interpolatory_family(four_point(), 2)


def test_one_sixteenth_is_certified_optimal_over_the_c1_range():
    fam = four_point()
    h = exponent_at(fam, 2, q(1, 16))
    assert h.exact_form == 2
    cover = cover_optimality(fam, 2, q(1, 16), h, q(0), q(1, 8), False, False)
    assert cover.complete
    assert cover.pieces[0][0] == 0 and cover.pieces[-1][1] == q(1, 8)
    assert all(a < b for a, b, *_ in cover.pieces)
    assert [s for s, *_ in cover.special] == [q(1, 16)]


def test_a_wrong_optimum_is_not_covered_and_a_smoother_value_is_found():
    fam = four_point()
    h = exponent_at(fam, 2, q(1, 20))
    cover = cover_optimality(fam, 2, q(1, 20), h, q(0), q(1, 8), False, False)
    assert not cover.complete
    t, better = smoother_point(fam, 2, h, cover)
    assert better.lower > h.upper
    assert t == q(1, 16)                       # the special value itself is the witness


def test_certified_optimum_agrees_with_independent_point_enclosures():
    """Branch-and-bound enclosures at random points never exceed the covered maximum."""
    fam = four_point()
    h = exponent_at(fam, 2, q(1, 16))
    rng = random.Random(6)
    for _ in range(12):
        t = q(rng.randrange(1, 1000), 8000)
        assert exponent_at(fam, 2, t, quick=True).lower <= h.upper


def test_ternary_three_point_optimum_and_its_exponent():
    fam = hassan3()
    assert generic_factors(fam, 3)[0] == 2
    h = exponent_at(fam, 3, q(-1, 15))
    # rho = 3/5 for the difference scheme: alpha = 1 + log_3(5/3)
    assert abs(float(h.lower.mid()) - (1 + __import__("math").log(5 / 3, 3))) < 1e-12
    cover = cover_optimality(fam, 3, q(-1, 15), h, q(-1, 9), q(0), False, False)
    assert cover.complete and cover.target == q(3, 5)


def test_determinant_over_q_t_matches_point_evaluation():
    rng = random.Random(1)
    for size in (1, 2, 3, 4):
        m = [[flint.fmpq_poly([rng.randint(-3, 3) for _ in range(3)]) for _ in range(size)]
             for _ in range(size)]
        m[0][0] = flint.fmpq_poly([])                     # forces a pivot swap
        d = QtMatrix(m).det()
        for t in (q(0), q(1, 3), q(-2)):
            assert d(t) == flint.fmpq_mat([[c(t) for c in row] for row in m]).det()


def test_word_certificate_needs_the_eigenvalue_on_the_whole_piece():
    mats = [QtMatrix([[X]])]                              # T(t) = [t]: rho = t
    assert _word_certifies(mats, (0,), q(1, 2), q(1, 2), q(1), True, True) == 1
    assert _word_certifies(mats, (0,), q(1, 2), q(1, 4), q(1), True, True) is None
    assert _word_certifies([QtMatrix([[-X]])], (0,), q(1, 2), q(1, 2), q(1), True, True) == -1


def test_two_eigenvalues_above_the_target_need_a_higher_threshold():
    two, three = flint.fmpq_poly([2]), flint.fmpq_poly([3])
    zero = flint.fmpq_poly([])
    mats = [QtMatrix([[two, zero], [zero, three]])]       # det(I - T) = (1 - 2)(1 - 3) > 0
    assert _word_certifies(mats, (0,), q(1), q(0), q(1), True, True) == 1


def test_families_without_factors_or_normalisation_are_not_covered():
    h = exponent_at(four_point(), 2, q(1, 16))
    unnormalised = Laurent.from_dict({0: C(1), 1: C(0, 1)})
    cover = cover_optimality(unnormalised, 2, q(1, 16), h, q(0), q(1, 8), False, False)
    assert not cover.complete and "z = 1" in cover.failed[0][2]
    no_factor = Laurent.from_dict({0: C(1), 1: C(1, -1), 2: C(0, 1)})       # a(-1) = 2t
    cover = cover_optimality(no_factor, 2, q(1, 16), h, q(0), q(1, 8), False, False)
    assert not cover.complete


def test_non_interpolatory_family_is_recognised():
    chaikin_like = Laurent.from_dict({-2: C(0, 1), -1: C(1, -1), 0: C(1, -1), 1: C(0, 1)})
    assert not interpolatory_family(chaikin_like, 2)


def test_large_transition_matrices_are_refused_with_the_reason(monkeypatch):
    import verify.analysis.optimality as optimality
    monkeypatch.setattr(optimality, "MAX_MATRIX", 2)
    fam = four_point()
    h = exponent_at(fam, 2, q(1, 16))
    cover = optimality.cover_optimality(fam, 2, q(1, 16), h, q(0), q(1, 8), False, False)
    assert not cover.complete and "transition matrices of size" in cover.failed[0][2]


def test_families_with_many_factors_are_not_capped():
    """(1+z)^13 (1-w) z + (1+z)^15 w/4, over 2^12: 13 factors for every w, 15 at w = 1, where
    the mask is the B-spline of degree 14 (exponent 14 > the exponent 12 at w = 0)."""
    from verify.core.laurent import Laurent
    from verify.core.loader import scheme_from_text
    fam = Laurent.from_scheme(scheme_from_text(2, "(1 + z)^13/2^12*((1 - w)*z + w*(1 + z)^2/4)",
                                               parameter="w"), "w")
    n, stage = generic_factors(fam, 2)
    assert n == 13 and special_points(stage, 2, q(0), q(1))[0] == [q(1)]
    h = exponent_at(fam, 2, q(0))
    cover = cover_optimality(fam, 2, q(0), h, q(0), q(1), True, True)
    assert not cover.complete
    assert smoother_point(fam, 2, h, cover)[0] == q(1)


def test_closed_range_with_the_optimum_at_an_end():
    fam = hassan3()
    h = exponent_at(fam, 3, q(-1, 15))
    cover = cover_optimality(fam, 3, q(-1, 15), h, q(-1, 15), q(0), True, True)
    assert cover.complete and cover.pieces[0][0] == q(-1, 15)
