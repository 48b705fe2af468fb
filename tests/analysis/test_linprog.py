import itertools

import flint
import pytest
from flint import fmpq
from hypothesis import given, settings
from hypothesis import strategies as st

from verify.analysis.linprog import IterationLimit, UnboundedProgram, min_l1_combination, simplex


def Q(*values):
    return [fmpq(v) if not isinstance(v, tuple) else fmpq(*v) for v in values]


def brute_force_l1(vectors, y):
    """min sum |c| by enumerating every basic solution (the optimum of an LP is attained
    at a vertex): for each set of linearly independent vectors that reaches y, the unique
    coordinates.  Independent of the simplex code."""
    n, N = len(y), len(vectors)
    best = None
    if all(v == 0 for v in y):
        return fmpq(0)
    for k in range(1, min(n, N) + 1):
        for S in itertools.combinations(range(N), k):
            M = flint.fmpq_mat(n, k, [vectors[j][i] for i in range(n) for j in S])
            if M.rank() < k:
                continue
            # least-squares-free exact solve: pick k independent rows
            for rows in itertools.combinations(range(n), k):
                sq = flint.fmpq_mat(k, k, [M[i, j] for i in rows for j in range(k)])
                if sq.det() != 0:
                    break
            c = sq.solve(flint.fmpq_mat(k, 1, [y[i] for i in rows])).entries()
            if (M * flint.fmpq_mat(k, 1, c)).entries() != list(y):
                continue
            value = sum((abs(v) for v in c), fmpq(0))
            best = value if best is None or value < best else best
    return best


def test_two_variable_program_by_hand():
    # min 2x + y on the segment x + y = 1, x, y >= 0: the end (0, 1), value 1
    value, x = simplex(flint.fmpq_mat(1, 2, [1, 1]), [1], [2, 1], [0])
    assert (value, x) == (1, [0, 1])


def test_l1_combination_by_hand():
    e1, e2, d = Q(1, 0), Q(0, 1), Q(1, 1)
    # (1/2, 1/2) = d/2: the diagonal is cheaper than e1/2 + e2/2
    assert min_l1_combination([e1, e2, d], Q((1, 2), (1, 2))) == (fmpq(1, 2), Q(0, 0, (1, 2)))
    # (1, -1): any t d costs |1 - t| + |1 + t| + |t| >= 2, least at t = 0
    assert min_l1_combination([e1, e2, d], Q(1, -1)) == (2, Q(1, -1, 0))
    # a negative coefficient is used when it is cheaper
    assert min_l1_combination([Q(2, 0)], Q(-1, 0)) == (fmpq(1, 2), Q((-1, 2)))


def test_sympy_issue_28089_program_has_exact_value_eleven_ninths():
    # the audit's program where sympy's linprog returned 16/27 at a point violating the
    # equations; the three vectors are independent (det != 0), so the representation is
    # unique: c = (-2/9, -1/3, -2/3), by hand V c = y, and sum |c| = 11/9 > 1
    V = [Q((-3, 2), (3, 2), 1), Q((-2, 3), -1, 1), Q((3, 2), 1, (2, 3))]
    y = Q((-4, 9), (-2, 3), -1)
    assert flint.fmpq_mat(3, 3, [c for v in V for c in v]).det() != 0
    c = Q((-2, 9), (-1, 3), (-2, 3))
    assert [sum(c[j] * V[j][i] for j in range(3)) for i in range(3)] == y
    assert min_l1_combination(V, y) == (fmpq(11, 9), c)


def test_point_outside_the_span_is_infeasible():
    assert min_l1_combination([Q(1, 0, 0), Q(1, 1, 0)], Q(0, 0, 1)) is None
    assert min_l1_combination([Q(0, 0)], Q(1, 0)) is None
    assert min_l1_combination([], Q(1)) is None
    assert min_l1_combination([], Q(0, 0)) == (0, [])


def test_redundant_equations_are_handled():
    # the vectors span a plane of R^3: the third equation is the sum of the first two
    V = [Q(1, 0, 1), Q(0, 1, 1), Q(1, 1, 2)]
    assert min_l1_combination(V, Q(2, 2, 4)) == (2, Q(0, 0, 2))
    assert min_l1_combination(V, Q(0, 0, 0)) == (0, Q(0, 0, 0))


# Chvatal, Linear Programming (1983), ch. 3: the largest-coefficient rule cycles on it
CYCLING_A = flint.fmpq_mat(3, 7, Q((1, 2), (-11, 2), (-5, 2), 9, 1, 0, 0,
                                  (1, 2), (-3, 2), (-1, 2), 1, 0, 1, 0,
                                  1, 0, 0, 0, 0, 0, 1))
CYCLING_c = [-10, 57, 9, 24, 0, 0, 0]


def test_degenerate_program_cycles_without_blands_rule():
    with pytest.raises(IterationLimit):
        simplex(CYCLING_A, [0, 0, 1], CYCLING_c, [4, 5, 6], rule="dantzig", max_iterations=60)


def test_blands_rule_solves_the_cycling_program():
    value, x = simplex(CYCLING_A, [0, 0, 1], CYCLING_c, [4, 5, 6], max_iterations=60)
    # optimum by hand: x1 = x3 = 1, x5 = 2, objective -10 + 9 = -1 (max 1 in Chvatal's form)
    assert value == -1 and x == Q(1, 0, 1, 0, 2, 0, 0)
    assert (CYCLING_A * flint.fmpq_mat(7, 1, x)).entries() == Q(0, 0, 1)


def test_unbounded_program_raises():
    # min -x with x - y = 0: x = y = t for every t >= 0
    with pytest.raises(UnboundedProgram):
        simplex(flint.fmpq_mat(1, 2, [1, -1]), [0], [-1, 0], [0])


@pytest.mark.parametrize("A, b, c, basis, message", [
    (flint.fmpq_mat(1, 2, [1, 1]), [-1], [1, 1], [0], "not feasible"),
    (flint.fmpq_mat(2, 2, [1, 1, 1, 1]), [1, 1], [1, 1], [0, 1], "singular"),
    (flint.fmpq_mat(1, 2, [1, 1]), [1], [1], [0], "shapes"),
    (flint.fmpq_mat(1, 2, [1, 1]), [1], [1, 1], [0, 0], "shapes"),
])
def test_bad_starting_data_is_rejected(A, b, c, basis, message):
    with pytest.raises(ValueError, match=message):
        simplex(A, b, c, basis)


def test_unknown_pivot_rule_is_rejected():
    with pytest.raises(ValueError, match="pivot rule"):
        simplex(flint.fmpq_mat(1, 2, [1, 1]), [1], [1, -1], [0], rule="steepest")


small = st.fractions(min_value=-3, max_value=3, max_denominator=3)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 3).flatmap(lambda n: st.tuples(
    st.lists(st.lists(small, min_size=n, max_size=n), min_size=1, max_size=4),
    st.lists(small, min_size=n, max_size=n))))
def test_matches_vertex_enumeration(data):
    vectors, y = data
    V = [[fmpq(f.numerator, f.denominator) for f in v] for v in vectors]
    yq = [fmpq(f.numerator, f.denominator) for f in y]
    result = min_l1_combination(V, yq)
    expected = brute_force_l1(V, yq)
    if expected is None:
        assert result is None
        return
    value, c = result
    assert value == expected
    assert sum((abs(v) for v in c), fmpq(0)) == value
    assert [sum((c[j] * V[j][i] for j in range(len(V))), fmpq(0)) for i in range(len(yq))] == yq
