import flint
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from verify.analysis.families import (
    certify_smoothness_range,
    positive_on,
    sign_on,
    sturm_count,
)
from verify.analysis.norms import iterated_norm
from verify.analysis.symbol import difference_mask, difference_scheme
from verify.core.laurent import QQ_T, Laurent

X = flint.fmpq_poly([0, 1])
q = flint.fmpq


def weissman_family():
    # f_{2i+1} = (9/16 + 2t)(f_i + f_{i+1}) - (1/16 + 3t)(f_{i-1} + f_{i+2}) + t (f_{i-2} + f_{i+3})
    c = lambda *cs: flint.fmpq_poly([q(*v) if isinstance(v, tuple) else v for v in cs])
    return Laurent.from_dict({0: c(1), 1: c((9, 16), 2), -1: c((9, 16), 2), 3: c((-1, 16), -3),
                        -3: c((-1, 16), -3), 5: c(0, 1), -5: c(0, 1)})


def weissman_at(t):
    t = sympy.Rational(t)
    w = {0: 1, 1: sympy.Rational(9, 16) + 2 * t, -1: sympy.Rational(9, 16) + 2 * t,
         3: -(sympy.Rational(1, 16) + 3 * t), -3: -(sympy.Rational(1, 16) + 3 * t), 5: t, -5: t}
    return Laurent.from_dict(w)


def test_sturm_counts_roots():
    assert sturm_count(X * X - 2, q(0), q(2)) == 1
    assert sturm_count((X - 1) * (X - 2) * (X - 3), q(0), q(10)) == 3
    assert sturm_count((X - 1) ** 2 * (X + 5), q(0), q(2)) == 1        # distinct roots


def test_sign_and_positivity():
    assert sign_on(X * (1 - X), q(0), q(1)) == 1            # zeros only at the ends
    assert sign_on(X - q(1, 2), q(0), q(1)) is None
    assert positive_on(X, q(0), q(1), True, False)
    assert not positive_on(X, q(0), q(1), False, False)


def test_family_difference_scheme_matches_each_member():
    b = difference_scheme(weissman_family(), 2, 3)
    assert b.ring is QQ_T
    for t in ("0", "1/100", "3/256"):
        member = difference_mask(weissman_at(t), 2, 3) / 2
        assert b.at(flint.fmpq(sympy.Rational(t).p, sympy.Rational(t).q)) == member


def test_weissman_c2_on_the_claimed_range():
    r = certify_smoothness_range(weissman_family(), 2, 2, q(0), q(1, 50), True, True)
    assert r.complete and r.merged() == [(q(0), q(1, 50))]


def test_weissman_not_certified_for_large_theta():
    # at theta = 1/20 the norms of ((1/2) S_3)^L exceed 1 (computed exactly below)
    assert iterated_norm(difference_mask(weissman_at("1/20"), 2, 3) / 2, 2, 2).value > 1
    r = certify_smoothness_range(weissman_family(), 2, 2, q(1, 20), q(1, 10), True, True,
                                 max_intervals=20)
    assert not r.complete


@settings(max_examples=20, deadline=None)
@given(st.integers(1, 199))
def test_certified_range_agrees_with_exact_norms_at_points(t):
    r = certify_smoothness_range(weissman_family(), 2, 2, q(0), q(1, 50), True, True)
    (_, _, L), = r.certified
    b = difference_mask(weissman_at(f"{t}/10000"), 2, 3) / 2        # t/10000 in (0, 1/50)
    assert iterated_norm(b, 2, L).value < 1


def test_spread_keeps_both_ends_and_the_count():
    from verify.analysis.families import spread
    assert spread(list(range(3)), 6) == [0, 1, 2]
    picked = spread(list(range(100)), 6)
    assert len(picked) == 6 and picked[0] == 0 and picked[-1] == 99 and picked == sorted(set(picked))


def test_a_family_drops_zero_terms_and_evaluates_to_a_q_laurent():
    fam = Laurent.from_dict({-1: X, 0: 1 - 2 * X, 1: X, 2: flint.fmpq_poly([])}, QQ_T)
    assert fam.ring is QQ_T and fam.terms() == {-1: X, 0: 1 - 2 * X, 1: X}
    assert Laurent.from_dict({0: flint.fmpq_poly([])}, QQ_T).is_zero()
    assert fam.at(q(1, 4)) == Laurent.from_coeffs([q(1, 4), q(1, 2), q(1, 4)], -1)


def test_family_from_a_scheme_file():
    from pathlib import Path

    from verify.core.loader import load_paper
    scheme = load_paper(Path(__file__).resolve().parents[2] / "schemes" / "ko2007.toml").schemes["weissman6"]
    fam = Laurent.from_scheme(scheme, "theta")
    assert fam == weissman_family()
    assert fam.at(q(3, 256)) == scheme.laurent({"theta": sympy.Rational(3, 256)})
