"""Certified enclosures of the joint spectral radius and the Hoelder exponent.

For a scheme with n smoothing factors, Rioul (SIAM J. Math. Anal. 23 (1992)) and
Dyn-Levin (2002) give the Hoelder exponent of the basic limit function as
alpha = (n - 1) - log_m rho, rho the joint spectral radius (JSR) of the transition
matrices of (1/m) S_n (a lower bound in general, the exact value for stable shifts).

The JSR is enclosed rigorously:

* lower bound: rho(T_w)^(1/|w|) for the best product found (certified eigenvalue
  enclosures, see :mod:`verify.analysis.jsr`);
* upper bound: Gripenberg's branch and bound (Linear Algebra Appl. 234 (1996)) on
  ||B_w||_inf^(1/|w|) with B_k = P^-1 T_k P, where P is a rational approximation of
  the eigenvectors of the best product, so that the norm is nearly extremal.  Every norm
  is computed exactly over Q, every root in arb, so the bound holds whatever P is;
* exact value: when the best product has a rational spectral radius lambda and
  max_{|w|=p} ||B_w||_inf <= lambda exactly, P turns the infinity norm into an extremal
  norm and rho = lambda^(1/p) exactly;
* invariant polytope (Guglielmi-Protasov, Found. Comput. Math. 13 (2013)): the absolutely
  convex hull of an orbit of leading eigenvectors, mapped into itself by every T_k / r,
  proves rho <= r.  Its membership programs are solved exactly
  (:mod:`verify.analysis.linprog`), and every answer, then the whole certificate, is
  re-checked in exact arithmetic independently of the solver.

>>> from verify.core.laurent import Laurent
>>> cubic = Laurent.from_coeffs([1, 4, 6, 4, 1], -2) / 8
>>> h = holder_exponent(cubic, 2)
>>> h.exact_form
3
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import flint
import sympy

from ..core.laurent import Laurent, to_fmpq
from ..core.precision import exact_ball, working_precision
from .jsr import _canonical_cycles, _product, jsr_lower_bound, spectral_radius, transition_matrices
from .linprog import min_l1_combination, pivot_columns
from .symbol import factor_chain

__all__ = ["JSREnclosure", "jsr_enclosure", "HolderExponent", "holder_exponent"]

ZERO, ONE = flint.fmpq(0), flint.fmpq(1)


@dataclass(frozen=True)
class JSREnclosure:
    lower: flint.arb                  # rho >= lower (certified)
    upper: flint.arb                  # rho <= upper (certified)
    word: tuple[int, ...]             # the product giving the lower bound
    exact: sympy.Expr | None          # rho in closed form, when proven
    lower_form: sympy.Expr | None     # closed form of the lower bound rho(T_w)^(1/|w|)
    products_examined: int
    complete: bool                    # the branch and bound ran to the end

    @property
    def width(self) -> float:
        return float((self.upper - self.lower).upper())


def _root_moduli(f: flint.fmpz_poly) -> list[tuple[sympy.Expr, flint.arb]]:
    """(|r| in closed form, a ball containing |r|) for every root r of f (degree 1 or 2).

    The ball is computed from f's integer coefficients (a square root of an exact ball),
    so it contains the algebraic number by construction."""
    c = [int(v) for v in f.coeffs()]
    if f.degree() == 1:
        value = abs(flint.fmpq(-c[0], c[1]))
        return [(sympy.Rational(int(value.p), int(value.q)), exact_ball(value))]
    c0, b, a = c
    disc = b * b - 4 * a * c0
    if disc < 0:        # a complex pair, both of modulus sqrt(c0 / a)
        modulus = flint.fmpq(c0, a)
        form = sympy.sqrt(sympy.Rational(c0, a))
        return [(form, exact_ball(modulus).sqrt())] * 2
    out = []
    for s in (1, -1):
        root = (-b + s * sympy.sqrt(disc)) / (2 * a)
        ball = abs((exact_ball(-b) + s * exact_ball(disc).sqrt()) / exact_ball(2 * a))
        out.append((sympy.Abs(root), ball))
    return out


def _same_value(x: sympy.Expr, y: sympy.Expr) -> bool:
    """True only when x = y is proven (structurally equal, or x - y simplifies to 0)."""
    if x == y:
        return True
    try:
        return sympy.simplify(x - y) == 0
    except (TypeError, ValueError):
        return False


def _eigen_closed_form(t: flint.fmpq_mat, ball: flint.arb) -> sympy.Expr | None:
    """rho(t) in closed form when the eigenvalue of largest modulus is a root of a factor
    of degree <= 2 of the characteristic polynomial; None when that is not proven.

    A candidate |r| is rho(t) when every other eigenvalue modulus lies strictly below it
    (certified balls) or is proven equal to it."""
    moduli, others = [], []
    for f, _ in t.charpoly().numer().factor()[1]:
        if f.degree() <= 2:
            moduli.extend(_root_moduli(f))
        else:
            others.extend(abs(r) for r, _ in f.complex_roots())
    for i, (value, cand) in enumerate(moduli):
        if not ball.overlaps(cand):
            continue
        if any(not o < cand for o in others):
            continue
        if all(j == i or b < cand or _same_value(v, value) for j, (v, b) in enumerate(moduli)):
            return value if value.is_Rational else sympy.simplify(value)     # exact: never rounded
    return None


def _rational(x: float, limit: int = 10 ** 9) -> flint.fmpq:
    f = Fraction(x).limit_denominator(limit)
    return flint.fmpq(f.numerator, f.denominator)


def _basis(product: flint.fmpq_mat) -> flint.fmpq_mat | None:
    """A rational matrix close to a real eigenbasis of ``product`` (None if singular)."""
    n = product.nrows()
    try:
        _, vectors = flint.acb_mat(product).eig(right=True)
    except (ValueError, ZeroDivisionError):
        return None
    columns, used = [], set()
    for j in range(n):
        col = [vectors[i, j] for i in range(n)]
        if j in used:
            continue
        imag = max(abs(float(c.imag.mid())) for c in col)
        columns.append([float(c.real.mid()) for c in col])
        if imag > 1e-12 and len(columns) < n:
            columns.append([float(c.imag.mid()) for c in col])
            # the conjugate eigenvector adds nothing new
            for k in range(j + 1, n):
                if k not in used and all(abs(complex(float(vectors[i, k].real.mid()), float(vectors[i, k].imag.mid())) -
                                             complex(float(col[i].real.mid()), -float(col[i].imag.mid()))) < 1e-9
                                         for i in range(n)):
                    used.add(k)
                    break
    columns = columns[:n]
    if len(columns) < n:
        return None
    scale = [max(abs(v) for v in c) or 1.0 for c in columns]
    P = flint.fmpq_mat(n, n, [_rational(columns[j][i] / scale[j]) for i in range(n) for j in range(n)])
    if P.det() == 0:
        return None
    return P


def _inf_norm(t: flint.fmpq_mat) -> flint.fmpq:
    return max(sum((abs(t[i, j]) for j in range(t.ncols())), flint.fmpq(0)) for i in range(t.nrows()))


def _root_upper(value: flint.fmpq, k: int) -> flint.arb:
    ball = flint.arb(value)
    return ball if k == 1 else ball ** (flint.arb(1) / k)


def _polytope_norm(vertices: list[list[flint.fmpq]], y: list[flint.fmpq]):
    """(min sum |c_j|, c) with sum c_j v_j = y, from the exact simplex of
    :mod:`verify.analysis.linprog`; None if y is not in the span of the vertices.
    A hint only: :func:`_represents` decides whether it proves anything."""
    return min_l1_combination(vertices, y)


def _represents(vertices: list[list[flint.fmpq]], c, y: list[flint.fmpq]) -> bool:
    """The exact check, independent of any solver: sum_j c_j v_j = y over Q and
    sum_j |c_j| <= 1, i.e. y lies in the absolutely convex hull of the vertices."""
    if c is None or len(c) > len(vertices):
        return False
    try:
        c = [to_fmpq(v) for v in c]
    except TypeError:
        return False
    if sum((abs(v) for v in c), ZERO) > 1:
        return False
    for i, target in enumerate(y):
        if sum((c[j] * vertices[j][i] for j in range(len(c))), ZERO) != target:
            return False
    return True


def _certified(A: list[flint.fmpq_mat], vertices: list[list[flint.fmpq]], certificate) -> bool:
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
    return [_rational(float(c.real.mid()), 10 ** 12) for c in col]


MAX_VERTEX_BITS = 1024     # numerator/denominator size of a polytope vertex coordinate
MAX_PROGRAMS = 200         # exact linear programs per polytope attempt


def _too_large(y: list[flint.fmpq]) -> bool:
    return any(max(abs(c.p).bit_length(), c.q.bit_length()) > MAX_VERTEX_BITS for c in y)


def invariant_polytope(mats: list[flint.fmpq_mat], words: list[tuple[int, ...]], r,
                       lam=None, max_vertices: int = 24, max_programs: int = None) -> bool:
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
    vertices = []
    for word in words:        # every spectrum-maximising candidate contributes its eigenvector
        product = _product(mats, word)
        v = _leading_vector(product, _signed_rational_eigenvalue(product, lam) if lam is not None else None)
        if v is None or all(c == 0 for c in v):
            return False
        vertices.append(list(v))
    A = [t / r for t in mats]
    certificate = {}        # (vertex index, k) -> c with A_k v_i = sum_j c_j v_j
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
            if _represents(vertices, c, y):
                certificate[(i, k)] = list(c)
                continue
            vertices.append(y)          # not certified inside: y becomes a vertex
            if len(vertices) > max_vertices:
                return False
            certificate[(i, k)] = [ZERO] * (len(vertices) - 1) + [ONE]
            queue.append(len(vertices) - 1)
    return _certified(A, vertices, certificate)


def _tied_words(mats, word, rho_ball: flint.arb, max_length: int = 3):
    """Words (up to rotation) whose rho^(1/len) cannot be told apart from the best one."""
    words = [word]
    for length in range(1, max_length + 1):
        for w in _canonical_cycles(len(mats), length):
            if w == word:
                continue
            ball = spectral_radius(_product(mats, w)).ball
            ball = ball if length == 1 else ball ** (flint.arb(1) / length)
            if ball.overlaps(rho_ball) and not any(_is_power(w, u) for u in words):
                words.append(w)
    return words


def _is_power(w, u) -> bool:
    return len(w) % len(u) == 0 and w == u * (len(w) // len(u))


def _polytope_bound(mats, word, rho_ball: flint.arb, rho_form, tolerance=1e-13, max_programs=None):
    """(r, exact): the best proven JSR <= r from an invariant polytope, or (None, False)."""
    words = _tied_words(mats, word, rho_ball)
    lam = sympy.expand(rho_form ** len(word)) if rho_form is not None else None
    single = all(len(w) == 1 for w in words)
    if (lam is not None and lam.is_Rational and single
            and invariant_polytope(mats, words, lam, lam, max_programs=max_programs)):
        return lam, True
    if lam is not None and lam.is_Rational and not single:
        # JSR(S)^p = JSR(S^p): on the set of products of length p the best word is one matrix
        p = len(word)
        all_p = list(_all_words(len(mats), p))
        mats_p = [_product(mats, w) for w in all_p]
        starts = [(all_p.index(w),) for w in words if len(w) == p]
        if invariant_polytope(mats_p, starts, lam, lam, max_programs=max_programs):
            return rho_form, True
    lam_exact = lam if lam is not None and lam.is_Rational and single else None
    r = sympy.Rational(str(_rational(float(rho_ball.upper()) * (1 + tolerance), 10 ** 15)))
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


def jsr_enclosure(mats: list[flint.fmpq_mat], max_word_length: int = 6, max_depth: int = 24,
                  max_products: int = 20000, tolerance: float = 1e-12,
                  prec: int = 128, max_programs: int | None = None) -> JSREnclosure:
    """Certified [lower, upper] enclosure of the JSR of exact rational matrices."""
    with working_precision(prec):
        lb = jsr_lower_bound(mats, max_word_length, prec, stop_above_one=False)
        word = lb.word
        lower = lb.ball
        best_product = _product(mats, word)
        lower_form = _eigen_closed_form(best_product, lb.radius.ball)
        if lower_form is not None and len(word) > 1:
            lower_form = lower_form ** sympy.Rational(1, len(word))
        P = _basis(best_product)
        if P is not None:
            Pinv = P.inv()
            mats_b = [Pinv * t * P for t in mats]
        else:
            mats_b = list(mats)
        # exact extremality check at the length of the best word
        exact = None
        rho_w = lower_form ** len(word) if lower_form is not None else None
        if rho_w is not None and rho_w.is_Rational:
            lam = flint.fmpq(int(rho_w.p), int(rho_w.q))
            if all(_inf_norm(_product(mats_b, w)) <= lam
                   for w in _all_words(len(mats), len(word))):
                exact = lower_form
        if exact is not None:
            return JSREnclosure(lower, lower, word, exact, lower_form, len(mats) ** len(word), True)
        r, is_exact = _polytope_bound(mats, word, lower, lower_form, max_programs=max_programs)
        if r is not None:
            upper = lower if is_exact else exact_ball(r)
            return JSREnclosure(lower, upper, word, lower_form if is_exact else None, lower_form, 0, True)
        # Gripenberg branch and bound
        threshold = lower.mid() * (1 + flint.arb(tolerance))
        frontier = [((k,), mats_b[k], _root_upper(_inf_norm(mats_b[k]), 1)) for k in range(len(mats))]
        upper = threshold
        examined = len(frontier)
        depth = 1
        complete = True
        while frontier:
            if depth >= max_depth or examined > max_products:
                complete = False
                for _, _, bound in frontier:
                    upper = max(upper, bound, key=lambda b: b.upper())
                break
            new = []
            for w, B, bound in frontier:
                if bound < threshold:
                    continue
                for k in range(len(mats)):
                    C = mats_b[k] * B
                    examined += 1
                    b2 = _root_upper(_inf_norm(C), depth + 1)
                    nb = b2 if b2.upper() < bound.upper() else bound
                    new.append((w + (k,), C, nb))
            frontier = [item for item in new if not item[2] < threshold]
            depth += 1
        upper = flint.arb(upper.upper())
        return JSREnclosure(lower, upper, word, None, lower_form, examined, complete)


def _all_words(m: int, length: int):
    import itertools
    return itertools.product(range(m), repeat=length)


def _exact_log(rho, m: int):
    """e with rho = m^e exactly, for rho a rational or the root of one; else None."""
    base, root = rho, 1
    if isinstance(rho, sympy.Pow) and rho.exp.is_Rational and rho.base.is_Rational:
        base, root = rho.base, rho.exp          # rho = base^root
    if not (isinstance(base, sympy.Basic) and base.is_Rational and base > 0):
        return None
    p, q = int(base.p), int(base.q)
    for num, den, sign in ((p, q, 1), (q, p, -1)):
        if den != 1:
            continue
        e, value = 0, 1
        while value < num:
            value, e = value * m, e + 1
        if value == num:
            return sympy.Integer(sign * e) * root
    return None


@dataclass(frozen=True)
class HolderExponent:
    """alpha = (n - 1) - log_m rho for the n-th difference scheme, n = smoothing factors."""
    arity: int
    order: int
    jsr: JSREnclosure
    lower: flint.arb
    upper: flint.arb
    exact_form: sympy.Expr | None       # proven closed form of alpha
    upper_form: sympy.Expr | None       # closed form of the certified upper end

    @property
    def width(self) -> float:
        return float((self.upper - self.lower).upper())


def holder_exponent(a: Laurent, m: int, max_word_length: int = 6, max_depth: int = 24,
                    max_products: int = 20000, prec: int = 128) -> HolderExponent:
    from .symbol import submask_sums
    if any(s != 1 for s in submask_sums(a, m)):
        raise ValueError("the sub-mask sums are not all 1: the scheme does not converge")
    chain = factor_chain(a, m)
    n = chain.factors
    b = chain.masks[n] / m
    enc = jsr_enclosure(transition_matrices(b, m), max_word_length, max_depth, max_products, prec=prec)
    with working_precision(prec):
        if enc.exact is None:        # rho <= ||S^L||^(1/L) for every L: a second upper bound
            from dataclasses import replace

            from .norms import iterated_norm
            best = enc.upper
            p = len(enc.word)
            lam = sympy.expand(enc.lower_form ** p) if enc.lower_form is not None else None
            lam = to_fmpq(lam) if lam is not None and lam.is_Rational else None
            for L in range(1, 13):
                if m ** L > 2 ** 20:
                    break
                norm = iterated_norm(b, m, L).value
                if lam is not None and L % p == 0 and norm == lam ** (L // p):
                    # rho(T_w)^(1/p) <= rho <= ||S^L||^(1/L) = rho(T_w)^(1/p): exact
                    enc = replace(enc, upper=enc.lower, exact=enc.lower_form)
                    break
                bound = exact_ball(norm) ** (flint.arb(1) / L)
                if bound.upper() < best.upper():
                    best = flint.arb(bound.upper())
            if enc.exact is None:
                enc = replace(enc, upper=best)
        log_m = flint.arb(m).log()
        lo = flint.arb(n - 1) - enc.upper.log() / log_m
        hi = flint.arb(n - 1) - enc.lower.log() / log_m

    def form(rho):
        if rho is None:
            return None
        e = _exact_log(rho, m)
        if e is not None:               # rho = m^e: the exponent is rational, print it so
            return sympy.Integer(n - 1) - e
        return sympy.Integer(n - 1) - sympy.log(rho) / sympy.log(m)

    return HolderExponent(m, n, enc, lo, hi, form(enc.exact), form(enc.lower_form))
