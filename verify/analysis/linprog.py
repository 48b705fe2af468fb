"""Exact linear programming over Q: a revised simplex method on python-flint fmpq.

:func:`simplex` minimises c.x subject to A x = b, x >= 0 from a given feasible basis,
with Bland's smallest-subscript rule (Bland, Math. Oper. Res. 2 (1977)): the entering
variable is the lowest-numbered one with a negative reduced cost, the leaving variable the
lowest-numbered one among the tied minimum ratios, so the method cannot cycle on a
degenerate program and terminates (Chvatal, *Linear Programming* (1983), Theorem 3.3).
Every quantity is an exact rational; there is no tolerance anywhere.

:func:`min_l1_combination` solves the program of the invariant-polytope method
(Guglielmi-Protasov): the least sum |c_j| with sum_j c_j v_j = y, as the standard-form
program min sum (u_j + w_j) s.t. sum (u_j - w_j) v_j = y, u, w >= 0.  A first basic
feasible solution comes from exact linear algebra (a column basis of the v_j and the
coordinates of y in it), so no phase one is needed; y outside the span of the v_j is
infeasible and gives None.

The answer of a solver is a hint, not a proof: callers re-check the returned c
(see ``verify.analysis.polytope._represents``).

>>> from flint import fmpq
>>> value, c = min_l1_combination([[1, 0], [0, 1], [1, 1]], [fmpq(1, 2), fmpq(1, 2)])
>>> value, c
(1/2, [0, 0, 1/2])
>>> min_l1_combination([[1, 0]], [0, 1]) is None
True
"""
from __future__ import annotations

import flint

__all__ = ["UnboundedProgram", "IterationLimit", "simplex", "min_l1_combination", "pivot_columns"]

ZERO = flint.fmpq(0)


class UnboundedProgram(ArithmeticError):
    """The objective decreases without bound along an edge of the feasible set."""


class IterationLimit(RuntimeError):
    """The pivot budget ran out (only possible with a rule that may cycle)."""


def _column(A: flint.fmpq_mat, j: int) -> flint.fmpq_mat:
    return flint.fmpq_mat(A.nrows(), 1, [A[i, j] for i in range(A.nrows())])


def _ratio_test(x_B: list, d: list, basis: list[int]) -> tuple[int, flint.fmpq] | None:
    """(row, ratio) of the leaving variable: the least x_B[i]/d[i] over d[i] > 0, ties to the
    lowest-numbered basic variable (Bland); None when no d[i] > 0 (the edge is unbounded)."""
    leave: int | None = None
    ratio = ZERO
    for i in range(len(d)):
        if d[i] > 0:
            t = x_B[i] / d[i]
            if leave is None or t < ratio or (t == ratio and basis[i] < basis[leave]):
                leave, ratio = i, t
    return None if leave is None else (leave, ratio)


def simplex(A: flint.fmpq_mat, b, c, basis, rule: str = "bland",
            max_iterations: int | None = None) -> tuple[flint.fmpq, list[flint.fmpq]]:
    """min c.x s.t. A x = b, x >= 0, from the feasible basis ``basis`` (column indices).

    Returns (value, x).  ``rule`` is "bland" (never cycles) or "dantzig" (most negative
    reduced cost; can cycle, kept to test the point).  Raises UnboundedProgram, and
    IterationLimit after ``max_iterations`` pivots.

    >>> A = flint.fmpq_mat(1, 2, [1, 1])
    >>> simplex(A, [1], [2, 1], [0])          # min 2x + y, x + y = 1
    (1, [0, 1])
    """
    r, N = A.nrows(), A.ncols()
    b = flint.fmpq_mat(r, 1, [flint.fmpq(v) for v in b])
    cost = [flint.fmpq(v) for v in c]
    if len(cost) != N or b.nrows() != r or len(basis) != r or len(set(basis)) != r:
        raise ValueError("simplex: the shapes of A, b, c and the basis do not agree")
    basis = list(basis)
    cost_row = flint.fmpq_mat(1, N, cost)
    B = flint.fmpq_mat(r, r, [A[i, basis[j]] for i in range(r) for j in range(r)])
    if r and B.det() == 0:
        raise ValueError("simplex: the starting basis is singular")
    Binv = B.inv() if r else B
    x_B = (Binv * b).entries() if r else []
    if any(v < 0 for v in x_B):
        raise ValueError("simplex: the starting basis is not feasible")
    iterations = 0
    while True:
        # reduced costs c_j - c_B B^-1 A_j (zero on the basis)
        if r:
            duals = flint.fmpq_mat(1, r, [cost[j] for j in basis]) * Binv
            reduced = (cost_row - duals * A).entries()
        else:
            reduced = cost
        in_basis = set(basis)
        candidates = [j for j in range(N) if j not in in_basis and reduced[j] < 0]
        if not candidates:
            break
        if rule == "bland":
            q = candidates[0]
        elif rule == "dantzig":
            q = min(candidates, key=lambda j: (reduced[j], j))
        else:
            raise ValueError(f"simplex: unknown pivot rule {rule!r}")
        d = (Binv * _column(A, q)).entries() if r else []
        found = _ratio_test(x_B, d, basis)
        if found is None:
            raise UnboundedProgram(f"simplex: unbounded along column {q}")
        leave, ratio = found
        iterations += 1
        if max_iterations is not None and iterations > max_iterations:
            raise IterationLimit(f"simplex: more than {max_iterations} pivots")
        x_B = [x_B[i] - ratio * d[i] for i in range(r)]
        x_B[leave] = ratio
        basis[leave] = q
        B = flint.fmpq_mat(r, r, [A[i, basis[j]] for i in range(r) for j in range(r)])
        Binv = B.inv()
    x = [ZERO] * N
    for i, j in enumerate(basis):
        x[j] = x_B[i]
    return sum((cost[j] * x[j] for j in range(N)), ZERO), x


def pivot_columns(R: flint.fmpq_mat, rank: int) -> list[int]:
    """The pivot columns of a reduced row echelon form of the given rank."""
    pivots, j = [], 0
    for i in range(rank):
        while R[i, j] == 0:
            j += 1
        pivots.append(j)
    return pivots


def min_l1_combination(vectors, y, rule: str = "bland"):
    """(min sum |c_j|, c) over all c with sum_j c_j vectors[j] = y; None if y is not in
    the span of the vectors.  Exact over Q."""
    y = [flint.fmpq(v) for v in y]
    n, N = len(y), len(vectors)
    if N == 0 or n == 0:
        return (ZERO, [ZERO] * N) if all(v == 0 for v in y) else None
    V = flint.fmpq_mat(n, N, [flint.fmpq(vectors[j][i]) for i in range(n) for j in range(N)])
    R, rank = V.rref()
    if rank == 0:
        return (ZERO, [ZERO] * N) if all(v == 0 for v in y) else None
    cols = pivot_columns(R, rank)                           # a basis of the column space
    VS = flint.fmpq_mat(n, rank, [V[i, j] for i in range(n) for j in cols])
    RT, _ = VS.transpose().rref()
    rows = pivot_columns(RT, rank)                          # independent equations
    square = flint.fmpq_mat(rank, rank, [V[i, j] for i in rows for j in cols])
    coords = square.solve(flint.fmpq_mat(rank, 1, [y[i] for i in rows])).entries()
    if (VS * flint.fmpq_mat(rank, 1, coords)).entries() != y:
        return None                                          # y is not in the span
    # the other equations are combinations of these rows (rank of V), and so is y
    A = flint.fmpq_mat(rank, 2 * N, [(V[i, j] if j < N else -V[i, j - N])
                                     for i in rows for j in range(2 * N)])
    basis = [j if coords[k] >= 0 else N + j for k, j in enumerate(cols)]
    value, x = simplex(A, [y[i] for i in rows], [1] * (2 * N), basis, rule=rule)
    return value, [x[j] - x[N + j] for j in range(N)]
