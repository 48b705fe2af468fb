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

from dataclasses import dataclass, replace
from typing import Callable

import flint
import sympy

from ..core.laurent import Laurent, to_fmpq
from ..core.precision import complex_roots, exact_ball, interval_text, working_precision
from .jsr import jsr_lower_bound, spectral_radius, transition_matrices, word_product
from .norms import iterated_norm
from .polytope import all_words, float_polytope_bound, polytope_bound, rational_near
from .symbol import factor_chain, submask_sums

__all__ = ["JSREnclosure", "jsr_enclosure", "HolderExponent", "holder_exponent", "rioul_exponent",
           "rioul_lower_bound"]


@dataclass(frozen=True)
class JSREnclosure:
    lower: flint.arb                  # rho >= lower (certified)
    upper: flint.arb                  # rho <= upper (certified)
    word: tuple[int, ...]             # the product giving the lower bound
    exact: sympy.Expr | None          # rho in closed form, when proven
    lower_form: sympy.Expr | None     # closed form of the lower bound rho(T_w)^(1/|w|)
    products_examined: int
    complete: bool                    # the branch and bound ran to the end
    found_in_floats: bool = False     # the upper bound's polytope was found in floats (proved exactly)

    @property
    def width(self) -> float:
        return float((self.upper - self.lower).upper())

    def __repr__(self) -> str:
        word = "".join(map(str, self.word))
        if self.exact is not None:
            return f"JSREnclosure(rho = {self.exact} exactly, word {word})"
        how = "" if self.complete else ", budget reached"
        return f"JSREnclosure(rho in {interval_text(self.lower, self.upper)}, word {word}{how})"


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
    moduli: list[tuple[sympy.Expr, flint.arb]] = []
    others: list[flint.arb] = []
    for f, _ in t.charpoly().numer().factor()[1]:
        if f.degree() <= 2:
            moduli.extend(_root_moduli(f))
        else:
            roots = complex_roots(f)
            others.extend(abs(r) for r, _ in roots)
    for i, (value, cand) in enumerate(moduli):
        if not ball.overlaps(cand):
            continue
        if any(not o < cand for o in others):
            continue
        if all(j == i or b < cand or _same_value(v, value) for j, (v, b) in enumerate(moduli)):
            return value if value.is_Rational else sympy.simplify(value)     # exact: never rounded
    return None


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
    P = flint.fmpq_mat(n, n, [rational_near(columns[j][i] / scale[j]) for i in range(n) for j in range(n)])
    if P.det() == 0:
        return None
    return P


def _inf_norm(t: flint.fmpq_mat) -> flint.fmpq:
    return max(sum((abs(t[i, j]) for j in range(t.ncols())), flint.fmpq(0)) for i in range(t.nrows()))


def _root_upper(value: flint.fmpq, k: int) -> flint.arb:
    ball = flint.arb(value)
    return ball if k == 1 else ball ** (flint.arb(1) / k)


def _extremal_basis(mats: list[flint.fmpq_mat], best_product: flint.fmpq_mat) -> list[flint.fmpq_mat]:
    """B_k = P^-1 T_k P with P near the eigenvectors of the best product (T_k when singular):
    the infinity norm of the B_k is then nearly extremal.  Any P gives valid bounds."""
    P = _basis(best_product)
    if P is None:
        return list(mats)
    Pinv = P.inv()
    return [Pinv * t * P for t in mats]


def _branch_and_bound(mats_b: list[flint.fmpq_mat], lower: flint.arb, max_depth: int, max_products: int,
                      tolerance: float) -> tuple[flint.arb, int, bool]:
    """Gripenberg's branch and bound: (upper, products examined, complete).

    A product B_w is refined only while min over its prefixes of ||B_u||^(1/|u|) may exceed
    lower (1 + tolerance); the upper bound is the largest such minimum left when the
    frontier empties (complete) or the depth or product budget stops it (not complete)."""
    threshold = lower.mid() * (1 + flint.arb(tolerance))
    frontier = [(B, _root_upper(_inf_norm(B), 1)) for B in mats_b]
    upper = threshold
    examined = len(frontier)
    depth = 1
    complete = True
    while frontier:
        if depth >= max_depth or examined > max_products:
            complete = False
            for _, bound in frontier:
                upper = max(upper, bound, key=lambda b: b.upper())
            break
        new = []
        for B, bound in frontier:
            if bound < threshold:
                continue
            for Bk in mats_b:
                C = Bk * B
                examined += 1
                b2 = _root_upper(_inf_norm(C), depth + 1)
                new.append((C, b2 if b2.upper() < bound.upper() else bound))
        frontier = [item for item in new if not item[1] < threshold]
        depth += 1
    return flint.arb(upper.upper()), examined, complete


def jsr_enclosure(mats: list[flint.fmpq_mat], max_word_length: int = 6, max_depth: int = 24,
                  max_products: int = 20000, tolerance: float = 1e-12,
                  prec: int = 128, max_programs: int | None = None) -> JSREnclosure:
    """Certified [lower, upper] enclosure of the JSR of exact rational matrices.

    Tried in order, the first proof wins: the extremal norm at the best word's length, an
    invariant polytope (:mod:`verify.analysis.polytope`), then the branch and bound.

    >>> half = [flint.fmpq_mat(1, 1, [flint.fmpq(1, 2)]), flint.fmpq_mat(1, 1, [flint.fmpq(-1, 3)])]
    >>> jsr_enclosure(half)
    JSREnclosure(rho = 1/2 exactly, word 0)
    """
    with working_precision(prec):
        lb = jsr_lower_bound(mats, max_word_length, prec, stop_above_one=False)
        word = lb.word
        lower = lb.ball
        best_product = word_product(mats, word)
        lower_form = _eigen_closed_form(best_product, lb.radius.ball)
        if lower_form is not None and len(word) > 1:
            lower_form = lower_form ** sympy.Rational(1, len(word))
        mats_b = _extremal_basis(mats, best_product)
        # exact extremality check at the length of the best word
        rho_w = lower_form ** len(word) if lower_form is not None else None
        if rho_w is not None and rho_w.is_Rational:
            lam = flint.fmpq(int(rho_w.p), int(rho_w.q))
            if all(_inf_norm(word_product(mats_b, w)) <= lam for w in all_words(len(mats), len(word))):
                return JSREnclosure(lower, lower, word, lower_form, lower_form, len(mats) ** len(word), True)
        if rho_w is None or not rho_w.is_Rational:       # no exact closure: find in floats first
            found = _float_certified(mats, word, lower, lower_form, max_word_length)
            if found is not None:
                return found
        r, is_exact = polytope_bound(mats, word, lower, lower_form, max_programs=max_programs)
        if r is not None:
            upper = lower if is_exact else exact_ball(r)
            return JSREnclosure(lower, upper, word, lower_form if is_exact else None, lower_form, 0, True)
        upper, examined, complete = _branch_and_bound(mats_b, lower, max_depth, max_products, tolerance)
        return JSREnclosure(lower, upper, word, None, lower_form, examined, complete)


def _float_certified(mats: list[flint.fmpq_mat], word: tuple[int, ...], lower: flint.arb,
                     lower_form: sympy.Expr | None, max_word_length: int) -> JSREnclosure | None:
    """JSR <= r from a polytope found in floats and certified exactly over Q
    (:func:`verify.analysis.polytope.float_polytope_bound`); the lower end is the better of
    the given word and the float search's word, each certified from its exact product."""
    found = float_polytope_bound(mats, max_length=max_word_length)     # the budget's word length
    if found is None:
        return None
    w, r = found
    if w != word:
        radius = spectral_radius(word_product(mats, w)).ball
        ball = radius if len(w) == 1 else radius ** (flint.arb(1) / len(w))
        if ball.lower() > lower.upper():
            form = _eigen_closed_form(word_product(mats, w), radius)
            word, lower = w, ball
            lower_form = form ** sympy.Rational(1, len(w)) if form is not None and len(w) > 1 else form
    return JSREnclosure(lower, exact_ball(r), word, None, lower_form, 0, True, found_in_floats=True)


def _exact_log(rho: sympy.Expr, m: int) -> sympy.Expr | None:
    """e with rho = m^e exactly, for rho a rational or the root of one; else None."""
    base, root = rho, sympy.Integer(1)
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

    def __repr__(self) -> str:
        if self.exact_form is not None:
            value = f"alpha = {self.exact_form} exactly"
        else:
            value = f"alpha in {interval_text(self.lower, self.upper)}"
        return f"HolderExponent(m={self.arity}, n={self.order}, {value})"


def _norm_bound(enc: JSREnclosure, m: int, norm: Callable[[int], flint.fmpq]) -> JSREnclosure:
    """rho <= ||S^L||^(1/L) for every L: a second upper bound, exact when it meets the lower."""
    best = enc.upper
    p = len(enc.word)
    lam_form = sympy.expand(enc.lower_form ** p) if enc.lower_form is not None else None
    lam = to_fmpq(lam_form) if lam_form is not None and lam_form.is_Rational else None
    if lam is None and enc.upper - enc.lower < enc.lower * flint.arb(1e-9):
        return enc          # a closed polytope is already this tight: no norm can close it
    for L in range(1, 13):
        if m ** L > 2 ** 20:
            break
        value = norm(L)
        if lam is not None and L % p == 0 and value == lam ** (L // p):
            # rho(T_w)^(1/p) <= rho <= ||S^L||^(1/L) = rho(T_w)^(1/p): exact
            return replace(enc, upper=enc.lower, exact=enc.lower_form, found_in_floats=False)
        bound = exact_ball(value) ** (flint.arb(1) / L)
        if bound.upper() < best.upper():
            best = flint.arb(bound.upper())
    if best is enc.upper:
        return enc
    return replace(enc, upper=best, found_in_floats=False)


def rioul_exponent(m: int, n: int, matrices: list[flint.fmpq_mat], norm: Callable[[int], flint.fmpq],
                   max_word_length: int = 6, max_depth: int = 24, max_products: int = 20000,
                   prec: int = 128) -> HolderExponent:
    """alpha = (n - 1) - log_m rho((1/m) S_n) from the pieces a StationaryAnalysis caches: the
    transition matrices of (1/m) S_n and L -> ||((1/m) S_n)^L||_inf, so nothing is derived twice."""
    enc = jsr_enclosure(matrices, max_word_length, max_depth, max_products, prec=prec)
    with working_precision(prec):
        if enc.exact is None:
            enc = _norm_bound(enc, m, norm)
        log_m = flint.arb(m).log()
        lo = flint.arb(n - 1) - enc.upper.log() / log_m
        hi = flint.arb(n - 1) - enc.lower.log() / log_m

    def form(rho: sympy.Expr | None) -> sympy.Expr | None:
        if rho is None:
            return None
        e = _exact_log(rho, m)
        if e is not None:               # rho = m^e: the exponent is rational, print it so
            return sympy.Integer(n - 1) - e
        return sympy.Integer(n - 1) - sympy.log(rho) / sympy.log(m)

    return HolderExponent(m, n, enc, lo, hi, form(enc.exact), form(enc.lower_form))


def holder_exponent(a: Laurent, m: int, max_word_length: int = 6, max_depth: int = 24,
                    max_products: int = 20000, prec: int = 128) -> HolderExponent:
    """Certified enclosure of Rioul's exponent of a bare mask (n = its smoothing factors).

    StationaryAnalysis.holder gives the same answer from its cache (:func:`rioul_exponent`).

    >>> from verify.core.laurent import Laurent
    >>> holder_exponent(Laurent.from_coeffs([-1, 0, 9, 16, 9, 0, -1], lowest=-3) / 16, 2)
    HolderExponent(m=2, n=4, alpha = 2 exactly)
    """
    if any(s != 1 for s in submask_sums(a, m)):
        raise ValueError("the sub-mask sums are not all 1: the scheme does not converge")
    n, matrices, norm = _pieces(a, m)
    return rioul_exponent(m, n, matrices, norm, max_word_length, max_depth, max_products, prec)


def _pieces(a: Laurent, m: int) -> tuple[int, list[flint.fmpq_mat], Callable[[int], flint.fmpq]]:
    """(n, the transition matrices of (1/m) S_n, L -> ||((1/m) S_n)^L||_inf) of a bare mask."""
    chain = factor_chain(a, m)
    n = chain.factors
    b = chain.masks[n] / m

    def norm(L: int) -> flint.fmpq:
        return iterated_norm(b, m, L).value

    return n, transition_matrices(b, m), norm


def rioul_lower_bound(a: Laurent, m: int) -> HolderExponent | None:
    """Rioul's exponent of a mask with the small sample budget (verify.analysis.optimality), or
    None without sum rules or smoothing factors: a certified lower bound of the Hoelder exponent
    of phi for every mask (profiles and witnesses; no stability is decided)."""
    from .optimality import SAMPLE_BUDGET
    if any(s != 1 for s in submask_sums(a, m)):
        return None
    n, matrices, norm = _pieces(a, m)
    return rioul_exponent(m, n, matrices, norm, **SAMPLE_BUDGET) if n else None
