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


# --------------------------------------------------------------- the cached root structures
def fresh_sturm(p, lo, hi):
    """V(lo) - V(hi) from a Sturm sequence built here, afresh (the roots in (lo, hi])."""
    g = p.gcd(p.derivative())
    p = p if g.degree() <= 0 else p // g
    if p.degree() <= 0:
        return 0
    seq = [p, p.derivative()]
    while not (r := -(seq[-2] % seq[-1])).is_zero():
        seq.append(r)

    def changes(x):
        signs = [v > 0 for v in (s(x) for s in seq) if v != 0]
        return sum(a != b for a, b in zip(signs, signs[1:]))
    return changes(lo) - changes(hi)


def distinct_roots_open(p, lo, hi):
    """Distinct real roots in (lo, hi) by sympy's count_roots (closed interval), another route."""
    t = sympy.symbols("t")
    poly = sympy.Poly([sympy.Rational(int(c.p), int(c.q)) for c in reversed(p.coeffs())], t)
    to_q = lambda x: sympy.Rational(int(x.p), int(x.q))
    return poly.count_roots(to_q(lo), to_q(hi)) - (p(lo) == 0) - (p(hi) == 0)


GRID = st.builds(lambda k: q(k, 4), st.integers(-8, 8))          # roots and ends on one grid
POINT = st.one_of(GRID, st.builds(q, st.integers(-40, 40), st.integers(1, 12)))


@st.composite
def polynomials(draw):
    """c * prod (t - r)^e * extra: roots on the grid (simple and double), plus a random factor."""
    p = flint.fmpq_poly([draw(st.integers(1, 5)) * draw(st.sampled_from([-1, 1]))])
    for _ in range(draw(st.integers(0, 4))):
        p *= (X - draw(GRID)) ** draw(st.integers(1, 3))
    coeffs = draw(st.lists(st.integers(-6, 6), min_size=1, max_size=5))
    extra = flint.fmpq_poly(coeffs)
    return p * extra if not extra.is_zero() else p


@settings(max_examples=150, deadline=None)
@given(polynomials(), st.lists(st.tuples(POINT, POINT).filter(lambda e: e[0] != e[1]), min_size=1, max_size=8))
def test_cached_answers_equal_fresh_sturm_counts(p, intervals):
    # several intervals on one cached structure: the later ones answered from refined breakpoints
    from verify.analysis import families
    families._ROOTS.clear()
    for a, b in intervals:
        lo, hi = min(a, b), max(a, b)
        assert sturm_count(p, lo, hi) == fresh_sturm(p, lo, hi)
        inside = distinct_roots_open(p, lo, hi)
        expected = None if inside else (1 if p((lo + hi) / 2) > 0 else -1)
        assert sign_on(p, lo, hi) == expected
        for ok_lo, ok_hi in ((False, False), (True, False), (False, True), (True, True)):
            # g > 0 on [lo, hi] up to the allowed end zeros, checked directly from the roots
            g = 1 - p
            holds = (not inside_roots(g, lo, hi) and g((lo + hi) / 2) > 0
                     and (g(lo) > 0 or (ok_lo and g(lo) == 0)) and (g(hi) > 0 or (ok_hi and g(hi) == 0)))
            assert positive_on(g, lo, hi, ok_lo, ok_hi) == holds


def inside_roots(g, lo, hi):
    return False if g.is_zero() else distinct_roots_open(g, lo, hi) > 0


def test_roots_at_the_ends_and_double_roots():
    p = (X - q(1, 4)) ** 2 * (X - 1) * (X * X + 1)
    assert sign_on(p, q(0), q(1, 2)) is None                 # a double root: no change, but a root
    assert sign_on(p, q(1, 4), q(1)) == -1                   # roots only at the ends
    assert sturm_count(p, q(1, 4), q(1)) == fresh_sturm(p, q(1, 4), q(1)) == 1     # (lo, hi]
    assert sturm_count(p, q(0), q(1, 4)) == 1 and sturm_count(p, q(1, 4), q(1, 2)) == 0
    assert positive_on(X * (1 - X), q(0), q(1), True, True)
    assert not positive_on(X * (1 - X), q(0), q(1), True, False)


def four_point_family():
    # [-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w], C^1 for 0 < w < (sqrt 5 - 1)/8 (Dyn-Gregory-Levin 1987)
    return Laurent.from_dict({-3: -X, -1: q(1, 2) + X, 0: flint.fmpq_poly([1]), 1: q(1, 2) + X,
                              3: -X}, QQ_T)


def test_four_point_c1_range_certificate_unchanged():
    r = certify_smoothness_range(four_point_family(), 2, 1, q(0), q(19, 100), True, True)
    # the pieces of the previous implementation (a Sturm sequence built for every question)
    assert r.certified == [(q(0), q(19, 200), 2), (q(19, 200), q(57, 400), 2), (q(57, 400), q(133, 800), 4),
                           (q(133, 800), q(57, 320), 7), (q(57, 320), q(2299, 12800), 8),
                           (q(2299, 12800), q(4617, 25600), 8), (q(4617, 25600), q(9253, 51200), 8),
                           (q(9253, 51200), q(741, 4096), 8)]
    assert r.intervals_examined == 121 and len(r.failed) == 53
    ends = [(a, b) for a, b, _ in r.failed]
    assert ends[0][0] == q(741, 4096) and ends[-1][1] == q(19, 100)
    assert all(x[1] == y[0] for x, y in zip(ends, ends[1:]))                   # they tile the rest
    # textbook facts: it covers Dyn-Gregory-Levin's C^1 range and stays below the true
    # C^1 limit w* ~ 0.19273 (Hechler-Moessner-Reif 2009)
    (_, top), = r.merged()
    assert top ** 2 * 64 + top * 16 > 4 and float(top) < 0.1927        # top > (sqrt 5 - 1)/8
    for lo, hi, L in r.certified:                  # exact norms of the member at each piece's middle
        mid = (lo + hi) / 2
        member = difference_mask(four_point_family().at(mid), 2, 2) / 2
        assert iterated_norm(member, 2, L).value < 1
