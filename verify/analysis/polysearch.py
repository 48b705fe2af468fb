"""Floating-point search for a spectrum-maximising product and an invariant polytope.

Find in floats, certify exactly: nothing here is a proof.  :func:`search_polytope` returns a
word and float vertices that :func:`verify.analysis.polytope.certify_rounded` rounds to short
rationals and certifies over Q; a wrong float answer can only make that certificate fail.

Guglielmi-Protasov (Found. Comput. Math. 13 (2013)): the orbit of the leading eigenvectors of
the spectrum-maximising products under A_k = T_k / rho, pruned of the points inside the
absolutely convex hull of the others, is an invariant polytope when the products are dominant.
Membership is the program min sum |c_j| s.t. V c = y, solved by the small dense two-phase
simplex below (its optimal basis is the hint for the exact solve).
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass

__all__ = ["FloatPolytope", "best_products", "search_polytope", "l1_float", "numpy_available"]


def numpy_available() -> bool:
    try:
        import numpy  # noqa: F401
    except ImportError:
        return False
    return True


@dataclass(frozen=True)
class FloatPolytope:
    """A float hint: the words of the tied best products, rho = their rho^(1/|w|), vertices."""
    words: list[tuple[int, ...]]
    rho: float
    vertices: list[list[float]]


def best_products(mats, max_length: int = 8, max_words: int = 20000, tie: float = 1e-10):
    """(rho, words): the largest rho(T_w)^(1/|w|) over words up to max_length (fewer when
    m^L would exceed max_words) and every primitive word, up to rotation, tied with it."""
    import numpy as np
    m = len(mats)
    found: list[tuple[float, tuple[int, ...]]] = []
    total = 0
    for length in range(1, max_length + 1):
        total += m ** length
        if total > max_words and length > 1:
            break
        for w in itertools.product(range(m), repeat=length):
            if w != min(w[i:] + w[:i] for i in range(length)) or _is_proper_power(w):
                continue
            P = mats[w[0]]
            for e in w[1:]:
                P = mats[e] @ P
            found.append((float(np.max(np.abs(np.linalg.eigvals(P)))) ** (1.0 / length), w))
    rho = max(r for r, _ in found)
    return rho, [w for r, w in found if r >= rho * (1 - tie)]


def _is_proper_power(w) -> bool:
    n = len(w)
    return any(n % d == 0 and w == w[:d] * (n // d) for d in range(1, n))


def _leading_real(P):
    """The real leading eigenvector of P (max |entry| 1), None for a complex leading pair."""
    import numpy as np
    values, vectors = np.linalg.eig(P)
    j = int(np.argmax(np.abs(values)))
    if abs(values[j].imag) > 1e-9 * abs(values[j]):
        return None
    v = vectors[:, j]
    v = v / v[int(np.argmax(np.abs(v)))]
    return np.real(v)


def search_polytope(mats, max_length: int = 8, max_vertices: int = 600, slack: float = 0.0,
                    tol: float = 1e-12) -> FloatPolytope | None:
    """The float Guglielmi-Protasov polytope of the float matrices ``mats`` for the scale
    rho (1 + slack), or None (complex leading eigenvalue, or more than max_vertices vertices).
    A slack below the certificate's margin leaves room for rounding and ends the orbit sooner."""
    import numpy as np
    rho, words = best_products(mats, max_length)
    A = [t / (rho * (1 + slack)) for t in mats]
    vertices = []
    for w in words:
        P = mats[w[0]]
        for e in w[1:]:
            P = mats[e] @ P
        v = _leading_real(P)
        if v is None:
            return None
        vertices.append(v)
    queue = list(range(len(vertices)))
    while queue:
        x = vertices[queue.pop(0)]
        for Ak in A:
            y = Ak @ x
            value = l1_float(np.array(vertices).T, y)
            if value is not None and value[0] <= 1 + tol:
                continue
            vertices.append(y)
            if len(vertices) > max_vertices:
                return None
            queue.append(len(vertices) - 1)
    kept = _prune(vertices, len(words))
    return FloatPolytope(words, rho, [list(map(float, v)) for v in kept])


def _prune(vertices, fixed: int):
    """Drop the vertices (after the first ``fixed``) inside absconv of the others."""
    import numpy as np
    kept = list(vertices)
    i = len(kept) - 1
    while i >= fixed:
        others = kept[:i] + kept[i + 1:]
        value = l1_float(np.array(others).T, kept[i])
        if value is not None and value[0] <= 1 - 1e-9:
            kept = others
        i -= 1
    return kept


def l1_float(V, y, tol: float = 1e-12):
    """(min sum |c_j|, c, basis) with V c = y in floats, or None when infeasible; basis lists
    the columns of V that the optimal basis uses (a hint for the exact solve)."""
    # one solver everywhere: the answer must not depend on what else is installed (scipy's
    # HiGHS, tried, returns interior points of degenerate optima, not the n-column basis the
    # exact solve needs, so its certificates failed: DD10 fell back to a 0.063-wide enclosure)
    return _two_phase(V, y, tol)


def _pivot(T, basis, i, j):
    T[i] /= T[i, j]
    col = T[:, j].copy()
    col[i] = 0.0
    T -= col[:, None] * T[i][None, :]
    basis[i] = j


def _run(T, basis, allowed: int, tol: float, limit: int) -> bool:
    """Dantzig's rule on the tableau T (last row the reduced costs); False if it stalls."""
    import numpy as np
    for _ in range(limit):
        j = int(np.argmin(T[-1, :allowed]))
        if T[-1, j] >= -tol:
            return True
        col = T[:-1, j]
        rows = np.nonzero(col > tol)[0]
        if rows.size == 0:
            return False
        i = int(rows[np.argmin(T[rows, -1] / col[rows])])
        _pivot(T, basis, i, j)
    return False


def _two_phase(V, y, tol: float):
    """min sum (u + w) s.t. V (u - w) = y, u, w >= 0: a dense two-phase simplex in floats."""
    import numpy as np
    n, N = V.shape
    sign = np.where(y < 0, -1.0, 1.0)
    T = np.zeros((n + 1, 2 * N + n + 1))
    T[:n, :N] = V * sign[:, None]
    T[:n, N:2 * N] = -T[:n, :N]
    T[:n, 2 * N:2 * N + n] = np.eye(n)
    T[:n, -1] = y * sign
    T[-1, :2 * N] = -T[:n, :2 * N].sum(axis=0)
    T[-1, -1] = -T[:n, -1].sum()
    basis = list(range(2 * N, 2 * N + n))
    if not _run(T, basis, 2 * N, tol, 50 * n + 100) or -T[-1, -1] > 1e-9 * max(1.0, float(np.abs(y).max())):
        return None
    for i in range(n):          # drive the artificial variables out of the basis
        if basis[i] >= 2 * N:
            j = int(np.argmax(np.abs(T[i, :2 * N])))
            if abs(T[i, j]) > tol:
                _pivot(T, basis, i, j)
    T[-1] = 0.0
    T[-1, :2 * N] = 1.0
    for i, b in enumerate(basis):
        if b < 2 * N:
            T[-1] -= T[i]
    if not _run(T, basis, 2 * N, tol, 50 * n + 100):
        return None
    x = np.zeros(2 * N + n)
    for i, b in enumerate(basis):
        x[b] = T[i, -1]
    c = x[:N] - x[N:2 * N]
    columns = sorted({b % N for b in basis if b < 2 * N})
    if columns:       # the tableau drifts over many pivots: re-solve on the basis, once
        c = np.zeros(N)
        c[columns] = np.linalg.lstsq(V[:, columns], y, rcond=None)[0]
    return float(np.sum(np.abs(c))), c, columns
