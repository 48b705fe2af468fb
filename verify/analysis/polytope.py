"""Invariant polytopes (Guglielmi-Protasov) and their exact certificate.

Guglielmi and Protasov, "Exact computation of joint spectral characteristics of linear
operators", Found. Comput. Math. 13 (2013) 37-97: if the absolutely convex hull P of an orbit
of leading eigenvectors of a spectrum-maximising product is mapped into itself by every
T_k / r, then P is the unit ball of a norm with ||T_k / r||_P <= 1, so JSR(T) <= r; with
r = rho(T_w)^(1/|w|) the JSR is then known exactly.

Membership y in absconv(v_1, ..., v_N) is the linear program min sum |c_j| subject to
sum c_j v_j = y, solved exactly over Q (:mod:`verify.analysis.linprog`).  The solver only
suggests a representation: each one counts after the exact check :func:`_represents`, and a
polytope is accepted only after the whole certificate is re-checked by :func:`_certified`,
independently of the solver.  Nothing here trusts a floating-point value: rounded
eigenvectors only choose the vertices.

>>> T = [flint.fmpq_mat(1, 1, [flint.fmpq(1, 2)]), flint.fmpq_mat(1, 1, [flint.fmpq(-1, 3)])]
>>> invariant_polytope(T, [(0,)], flint.fmpq(1, 2), flint.fmpq(1, 2))   # JSR = 1/2
True
>>> invariant_polytope(T, [(0,)], flint.fmpq(2, 5))
False
"""
from __future__ import annotations

import itertools
from fractions import Fraction
from typing import Iterator, Sequence

import flint
import sympy

from ..core.laurent import to_fmpq
from .jsr import canonical_cycles, spectral_radius, word_product
from .linprog import min_l1_combination, pivot_columns

__all__ = ["invariant_polytope", "polytope_bound", "all_words", "rational_near", "certify_rounded",
           "float_polytope_bound", "MAX_VERTEX_BITS", "MAX_PROGRAMS"]

ZERO, ONE = flint.fmpq(0), flint.fmpq(1)

Word = tuple[int, ...]


def rational_near(x: float, limit: int = 10 ** 9) -> flint.fmpq:
    """The rational with denominator <= limit nearest to a float: a choice, never a proof.

    >>> rational_near(0.3333333333, 100)
    1/3
    """
    f = Fraction(x).limit_denominator(limit)
    return flint.fmpq(f.numerator, f.denominator)


def all_words(m: int, length: int) -> Iterator[Word]:
    """Every word over {0, ..., m-1} of the given length, in lexicographic order."""
    return itertools.product(range(m), repeat=length)


def _polytope_norm(vertices: list[list[flint.fmpq]], y: list[flint.fmpq]) -> tuple[flint.fmpq, list] | None:
    """(min sum |c_j|, c) with sum c_j v_j = y, from the exact simplex of
    :mod:`verify.analysis.linprog`; None if y is not in the span of the vertices.
    A hint only: :func:`_represents` decides whether it proves anything."""
    return min_l1_combination(vertices, y)


def _represents(vertices: list[list[flint.fmpq]], c: Sequence | dict | None, y: list[flint.fmpq]) -> bool:
    """The exact check, independent of any solver: sum_j c_j v_j = y over Q and
    sum_j |c_j| <= 1, i.e. y lies in the absolutely convex hull of the vertices."""
    if c is None or len(c) > len(vertices):
        return False
    items = c.items() if isinstance(c, dict) else enumerate(c)     # a dict is sparse: {j: c_j}
    try:
        coeffs = [(j, to_fmpq(v)) for j, v in items]
    except TypeError:
        return False
    if any(not (isinstance(j, int) and 0 <= j < len(vertices)) for j, _ in coeffs):
        return False
    if sum((abs(v) for _, v in coeffs), ZERO) > 1:
        return False
    for i, target in enumerate(y):
        if sum((v * vertices[j][i] for j, v in coeffs), ZERO) != target:
            return False
    return True


def _certified(A: list[flint.fmpq_mat], vertices: list[list[flint.fmpq]],
               certificate: dict[tuple[int, int], Sequence | dict]) -> bool:
    """Re-check a whole invariant-polytope certificate from scratch: the vertices span
    R^n and every image A_k v_i has a stored representation c with sum c_j v_j = A_k v_i
    and sum |c_j| <= 1.  Then P = absconv(vertices) is the unit ball of a norm with
    ||A_k||_P <= 1 for every k, so JSR(A) <= 1."""
    n = A[0].nrows()
    if not vertices or flint.fmpq_mat(len(vertices), n, [v for x in vertices for v in x]).rank() != n:
        return False
    for i, x in enumerate(vertices):
        column = flint.fmpq_mat(n, 1, x)
        for k, Ak in enumerate(A):
            if not _represents(vertices, certificate.get((i, k)), (Ak * column).entries()):
                return False
    return True


def _leading_vector(product: flint.fmpq_mat, lam: flint.fmpq | None) -> list[flint.fmpq] | None:
    """A real eigenvector of the dominant eigenvalue: exact for rational lam, else rounded."""
    n = product.nrows()
    if lam is not None:
        lam = to_fmpq(lam)
        shifted = product - flint.fmpq_mat(n, n, [lam if i == j else ZERO
                                                  for i in range(n) for j in range(n)])
        R, rank = shifted.rref()
        if n - rank != 1:
            return None
        pivots = pivot_columns(R, rank)
        free = next(j for j in range(n) if j not in pivots)
        v = [ZERO] * n              # the free variable is 1 (sympy's nullspace convention)
        v[free] = ONE
        for i, p in enumerate(pivots):
            v[p] = -R[i, free]
        return v
    try:
        values, vectors = flint.acb_mat(product).eig(right=True)
    except (ValueError, ZeroDivisionError):
        return None
    j = max(range(n), key=lambda k: float(abs(values[k]).mid()))
    col = [vectors[i, j] for i in range(n)]
    # an eigenvector comes with an arbitrary complex phase: divide by its largest entry
    pivot = max(col, key=lambda c: float(abs(c).mid()))
    if not abs(pivot) > 0:
        return None
    col = [c / pivot for c in col]
    if max(abs(float(c.imag.mid())) for c in col) > 1e-9 * max(abs(float(c.real.mid())) for c in col):
        return None
    return [rational_near(float(c.real.mid()), 10 ** 12) for c in col]


MAX_VERTEX_BITS = 1024     # numerator/denominator size of a polytope vertex coordinate
MAX_PROGRAMS = 200         # exact linear programs per polytope attempt


def _too_large(y: list[flint.fmpq]) -> bool:
    return any(max(abs(c.p).bit_length(), c.q.bit_length()) > MAX_VERTEX_BITS for c in y)


def invariant_polytope(mats: list[flint.fmpq_mat], words: Sequence[Word], r,
                       lam=None, max_vertices: int = 24, max_programs: int | None = None) -> bool:
    """Guglielmi-Protasov: is there a polytope, spanned by the orbit of the leading
    eigenvector of T_word, that every A_k = T_k / r maps into itself?  Then JSR <= r.

    Membership in the absolutely convex hull of the vertices is an exact linear program
    over Q (:mod:`verify.analysis.linprog`).  The program's answer only suggests a
    representation: it counts when it passes the exact check :func:`_represents`, and a
    True answer is returned only after the whole certificate is re-checked
    (:func:`_certified`), so it is a proof that does not depend on the solver.
    ``lam`` is the rational leading eigenvalue of T_word when it has one (its eigenvector
    is then exact).
    """
    n = mats[0].nrows()
    r = to_fmpq(r)
    if not r > 0:
        return False
    vertices: list[list[flint.fmpq]] = []
    for word in words:        # every spectrum-maximising candidate contributes its eigenvector
        product = word_product(mats, word)
        v = _leading_vector(product, _signed_rational_eigenvalue(product, lam) if lam is not None else None)
        if v is None or all(c == 0 for c in v):
            return False
        vertices.append(list(v))
    A = [t / r for t in mats]
    certificate: dict[tuple[int, int], Sequence | dict] = {}   # (vertex i, k) -> c, A_k v_i = sum_j c_j v_j
    queue = list(range(len(vertices)))
    programs = 0
    budget = MAX_PROGRAMS if max_programs is None else max_programs
    while queue:
        i = queue.pop(0)
        x = flint.fmpq_mat(n, 1, vertices[i])
        for k, Ak in enumerate(A):
            y = (Ak * x).entries()
            # exact arithmetic on growing rationals: give up rather than crawl
            if _too_large(y):
                return False
            programs += 1
            if programs > budget:
                return False
            answer = _polytope_norm(vertices, y)
            c = answer[1] if answer is not None else None
            if c is not None and _represents(vertices, c, y):
                certificate[(i, k)] = list(c)
                continue
            vertices.append(y)          # not certified inside: y becomes a vertex
            if len(vertices) > max_vertices:
                return False
            certificate[(i, k)] = [ZERO] * (len(vertices) - 1) + [ONE]
            queue.append(len(vertices) - 1)
    return _certified(A, vertices, certificate)


def _tied_words(mats: list[flint.fmpq_mat], word: Word, rho_ball: flint.arb,
                max_length: int = 3) -> list[Word]:
    """Words (up to rotation) whose rho^(1/len) cannot be told apart from the best one."""
    words = [word]
    for length in range(1, max_length + 1):
        for w in canonical_cycles(len(mats), length):
            if w == word:
                continue
            ball = spectral_radius(word_product(mats, w)).ball
            ball = ball if length == 1 else ball ** (flint.arb(1) / length)
            if ball.overlaps(rho_ball) and not any(_is_power(w, u) for u in words):
                words.append(w)
    return words


def _is_power(w: Word, u: Word) -> bool:
    return len(w) % len(u) == 0 and w == u * (len(w) // len(u))


def polytope_bound(mats: list[flint.fmpq_mat], word: Word, rho_ball: flint.arb,
                   rho_form: sympy.Expr | None, tolerance: float = 1e-13,
                   max_programs: int | None = None) -> tuple[sympy.Expr | None, bool]:
    """(r, exact): the best proven JSR <= r from an invariant polytope, or (None, False).

    ``word`` is the best product found, ``rho_ball`` and ``rho_form`` enclose and (when known)
    name rho(T_word)^(1/|word|); exact is True when the polytope proves JSR = rho_form."""
    words = _tied_words(mats, word, rho_ball)
    lam = sympy.expand(rho_form ** len(word)) if rho_form is not None else None
    single = all(len(w) == 1 for w in words)
    if (lam is not None and lam.is_Rational and single
            and invariant_polytope(mats, words, lam, lam, max_programs=max_programs)):
        return lam, True
    if lam is not None and lam.is_Rational and not single:
        # JSR(S)^p = JSR(S^p): on the set of products of length p the best word is one matrix
        p = len(word)
        all_p = list(all_words(len(mats), p))
        mats_p = [word_product(mats, w) for w in all_p]
        starts: list[Word] = [(all_p.index(w),) for w in words if len(w) == p]
        if invariant_polytope(mats_p, starts, lam, lam, max_programs=max_programs):
            return rho_form, True
    lam_exact = lam if lam is not None and lam.is_Rational and single else None
    r = sympy.Rational(str(rational_near(float(rho_ball.upper()) * (1 + tolerance), 10 ** 15)))
    if invariant_polytope(mats, words, r, lam_exact, max_programs=max_programs):
        return r, False
    return None, False


def _signed_rational_eigenvalue(product: flint.fmpq_mat, modulus) -> flint.fmpq:
    """The rational eigenvalue of the given modulus (+modulus or -modulus)."""
    modulus = to_fmpq(modulus)
    cp = product.charpoly()
    for candidate in (modulus, -modulus):
        if cp(candidate) == 0:
            return candidate
    return modulus



# --- find in floats, certify exactly -------------------------------------------------------

def dyadic(x: float, bits: int) -> flint.fmpq:
    """x rounded to a multiple of 2^-bits: a short rational, a choice, never a proof."""
    return flint.fmpq(int(round(x * 2 ** bits)), 2 ** bits)


def _basis_combination(vertices: list[list[flint.fmpq]], columns: list[int],
                       y: list[flint.fmpq]) -> dict[int, flint.fmpq] | None:
    """The exact c on the float LP's basis columns with sum c_j v_j = y (n of them)."""
    n = len(y)
    if len(columns) != n:
        return None
    B = flint.fmpq_mat(n, n, [vertices[j][i] for i in range(n) for j in columns])
    try:
        c = B.solve(flint.fmpq_mat(n, 1, y)).entries()
    except ZeroDivisionError:
        return None
    return {j: v for j, v in zip(columns, c) if v != 0}


def certify_rounded(mats: list[flint.fmpq_mat], float_vertices: list[list[float]], r,
                    bits: int = 48, max_fallbacks: int = 20) -> bool:
    """Round float vertices to multiples of 2^-bits and prove exactly over Q that their
    absolutely convex hull is invariant under every T_k / r, hence JSR <= r.

    Each image's representation is solved exactly on the basis the float LP suggests (or by the
    exact simplex of :mod:`verify.analysis.linprog`), then the whole certificate is re-checked
    by :func:`_certified`: the float phase only chooses, it proves nothing."""
    import numpy as np

    from .polysearch import l1_float
    r = to_fmpq(r)
    if not r > 0 or not float_vertices:
        return False
    n = mats[0].nrows()
    V = [[dyadic(x, bits) for x in v] for v in float_vertices]
    Vf = np.array([[float(x) for x in v] for v in V]).T
    A = [t / r for t in mats]
    certificate: dict[tuple[int, int], Sequence | dict] = {}
    fallbacks = 0
    for i, v in enumerate(V):
        column = flint.fmpq_mat(n, 1, v)
        for k, Ak in enumerate(A):
            y = (Ak * column).entries()
            hint = l1_float(Vf, np.array([float(c) for c in y]))
            c = _basis_combination(V, hint[2], y) if hint is not None else None
            if c is None or not _represents(V, c, y):
                fallbacks += 1
                answer = min_l1_combination(V, y) if fallbacks <= max_fallbacks else None
                if answer is None:
                    return False
                c = {j: x for j, x in enumerate(answer[1]) if x != 0}
                if not _represents(V, c, y):
                    return False
            certificate[(i, k)] = c
    return _certified(A, V, certificate)


def float_polytope_bound(mats: list[flint.fmpq_mat], margins=(1e-10, 5e-10, 1e-8),
                         max_length: int = 8) -> tuple[Word, flint.fmpq] | None:
    """(word, r) with JSR <= r proven by a float-found, exactly certified polytope, or None.

    The float search (:mod:`verify.analysis.polysearch`) gives the best word, rho and the
    polytope; r = rho (1 + margin) rounded up to a short rational, and the rounded polytope
    must be invariant under T_k / r exactly.  ``word`` only names the product to bound below."""
    from .polysearch import numpy_available, search_polytope
    if not numpy_available():
        return None
    import numpy as np
    floats = [np.array([[float(t[i, j]) for j in range(t.ncols())] for i in range(t.nrows())])
              for t in mats]
    for margin in margins:
        found = search_polytope(floats, max_length, slack=margin / 2)
        if found is None:
            continue
        r = dyadic(found.rho * (1 + margin), 48) + flint.fmpq(1, 2 ** 48)
        if certify_rounded(mats, found.vertices, r):
            return found.words[0], r
    return None
