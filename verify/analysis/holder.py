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
  norm and rho = lambda^(1/p) exactly.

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

from ..core.laurent import Laurent
from .jsr import _canonical_cycles, _product, jsr_lower_bound, spectral_radius, transition_matrices
from .symbol import factor_chain

__all__ = ["JSREnclosure", "jsr_enclosure", "HolderExponent", "holder_exponent"]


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


def _eigen_closed_form(t: flint.fmpq_mat, ball: flint.arb) -> sympy.Expr | None:
    """|lambda| in closed form for the eigenvalue of largest modulus (degree <= 2 factors)."""
    x = sympy.Symbol("x")
    numer = t.charpoly().numer()
    for f, _ in numer.factor()[1]:
        if f.degree() > 2:
            continue
        poly = sympy.Poly([int(c) for c in reversed(f.coeffs())], x)
        for r in sympy.roots(poly, x):
            value = sympy.Abs(r)
            if value.is_Rational:
                candidate = flint.arb(flint.fmpq(int(value.p), int(value.q)))
            else:      # 60 digits, widened so that the decimal rounding cannot exclude it
                candidate = flint.arb(str(sympy.N(value, 60))) + flint.arb(0, 1e-50)
            if ball.overlaps(candidate):
                return sympy.nsimplify(value) if value.is_Rational else sympy.simplify(value)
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


def _polytope_norm(vertices: list[list[sympy.Rational]], y: list[sympy.Rational]):
    """min sum |c_j| with sum c_j v_j = y (exact simplex); None if y is not in their span."""
    from sympy.solvers.simplex import InfeasibleLPError, linprog
    n, count = len(y), len(vertices)
    A_eq = sympy.Matrix(n, 2 * count, lambda i, j: vertices[j % count][i] * (1 if j < count else -1))
    try:
        # sympy's simplex needs an inequality block: 0 <= 0 is harmless
        value, _ = linprog(sympy.Matrix([[1] * (2 * count)]), A=sympy.zeros(1, 2 * count),
                           b=sympy.Matrix([0]), A_eq=A_eq, b_eq=sympy.Matrix(y))
    except InfeasibleLPError:
        return None
    return value


def _leading_vector(product: flint.fmpq_mat, lam) -> list[sympy.Rational] | None:
    """A real eigenvector of the dominant eigenvalue: exact for rational lam, else rounded."""
    n = product.nrows()
    if isinstance(lam, sympy.Rational):
        shifted = sympy.Matrix(n, n, lambda i, j: sympy.Rational(str(product[i, j]))) - lam * sympy.eye(n)
        null = shifted.nullspace()
        if len(null) != 1:
            return None
        return list(null[0])
    try:
        values, vectors = flint.acb_mat(product).eig(right=True)
    except (ValueError, ZeroDivisionError):
        return None
    j = max(range(n), key=lambda k: float(abs(values[k]).mid()))
    col = [vectors[i, j] for i in range(n)]
    if max(abs(float(c.imag.mid())) for c in col) > 1e-9 * max(abs(float(c.real.mid())) for c in col):
        return None
    return [sympy.Rational(str(_rational(float(c.real.mid()), 10 ** 12))) for c in col]


MAX_VERTEX_BITS = 1024     # numerator/denominator size of a polytope vertex coordinate
MAX_PROGRAMS = 200         # exact linear programs per polytope attempt


def invariant_polytope(mats: list[flint.fmpq_mat], words: list[tuple[int, ...]], r: sympy.Rational,
                       lam: sympy.Rational | None, max_vertices: int = 24,
                       max_programs: int = None) -> bool:
    """Guglielmi-Protasov: is there a polytope, spanned by the orbit of the leading
    eigenvector of T_word, that every A_k = T_k / r maps into itself?  Then JSR <= r.

    Membership in the absolutely convex hull of the vertices is an exact linear program
    over Q (sympy's simplex), so a True answer is a proof.  ``lam`` is the rational
    leading eigenvalue of T_word when it has one (its eigenvector is then exact).
    """
    n = mats[0].nrows()
    vertices = []
    for word in words:        # every spectrum-maximising candidate contributes its eigenvector
        product = _product(mats, word)
        v = _leading_vector(product, _signed_rational_eigenvalue(product, lam) if lam is not None else None)
        if v is None or all(c == 0 for c in v):
            return False
        vertices.append(list(v))
    A = [sympy.Matrix(n, n, lambda i, j, t=t: sympy.Rational(str(t[i, j]))) / r for t in mats]
    queue = [sympy.Matrix(v) for v in vertices]
    programs = 0
    while queue:
        x = queue.pop(0)
        for Ak in A:
            y = list(Ak * x)
            # exact arithmetic on growing rationals: give up rather than crawl
            if any(max(abs(int(c.p)).bit_length(), int(c.q).bit_length()) > MAX_VERTEX_BITS for c in y):
                return False
            programs += 1
            if programs > (MAX_PROGRAMS if max_programs is None else max_programs):
                return False
            norm = _polytope_norm(vertices, y)
            if norm is not None and norm <= 1:
                continue
            vertices.append(y)
            if len(vertices) > max_vertices:
                return False
            queue.append(sympy.Matrix(y))
    return sympy.Matrix(vertices).rank() == n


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
    lam = sympy.nsimplify(rho_form ** len(word)) if rho_form is not None else None
    single = all(len(w) == 1 for w in words)
    if lam is not None and lam.is_Rational and single and invariant_polytope(mats, words, lam, lam, max_programs=max_programs):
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


def _signed_rational_eigenvalue(product: flint.fmpq_mat, modulus: sympy.Rational):
    """The rational eigenvalue of the given modulus (+modulus or -modulus)."""
    x = sympy.Symbol("x")
    cp = sympy.Poly([sympy.Rational(str(c)) for c in reversed(product.charpoly().coeffs())], x)
    for candidate in (modulus, -modulus):
        if cp(candidate) == 0:      # polynomial evaluation, not Python eval
            return candidate
    return modulus


def jsr_enclosure(mats: list[flint.fmpq_mat], max_word_length: int = 6, max_depth: int = 24,
                  max_products: int = 20000, tolerance: float = 1e-12,
                  prec: int = 128, max_programs: int | None = None) -> JSREnclosure:
    """Certified [lower, upper] enclosure of the JSR of exact rational matrices."""
    old = flint.ctx.prec
    flint.ctx.prec = prec
    try:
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
            upper = lower if is_exact else flint.arb(flint.fmpq(int(r.p), int(r.q)))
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
        upper = flint.arb(upper.upper()) if not isinstance(upper, flint.arb) else flint.arb(upper.upper())
        return JSREnclosure(lower, upper, word, None, lower_form, examined, complete)
    finally:
        flint.ctx.prec = old


def _all_words(m: int, length: int):
    import itertools
    return itertools.product(range(m), repeat=length)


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
    if enc.exact is None:        # rho <= ||S^L||^(1/L) for every L: a second upper bound
        from dataclasses import replace
        from .norms import iterated_norm
        old = flint.ctx.prec
        flint.ctx.prec = prec
        try:
            best = enc.upper
            for L in range(1, 13):
                if m ** L > 2 ** 20:
                    break
                bound = flint.arb(iterated_norm(b, m, L).value) ** (flint.arb(1) / L)
                if bound.upper() < best.upper():
                    best = flint.arb(bound.upper())
            enc = replace(enc, upper=best)
        finally:
            flint.ctx.prec = old
    old = flint.ctx.prec
    flint.ctx.prec = prec
    try:
        log_m = flint.arb(m).log()
        lo = flint.arb(n - 1) - enc.upper.log() / log_m
        hi = flint.arb(n - 1) - enc.lower.log() / log_m
    finally:
        flint.ctx.prec = old

    def form(rho):
        if rho is None:
            return None
        return sympy.nsimplify(n - 1) - sympy.log(rho) / sympy.log(m) if rho != 1 else sympy.Integer(n - 1)

    return HolderExponent(m, n, enc, lo, hi, form(enc.exact), form(enc.lower_form))
