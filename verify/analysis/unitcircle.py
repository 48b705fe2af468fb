"""Roots of integer polynomials on the unit circle: cyclotomic factors and an exact count.

An irreducible p in Z[x] of degree >= 2 with a root z on |z| = 1 also has the root
conj(z) = 1/z, so p is proportional to its reversal; anti-reciprocal or odd-degree reciprocal
polynomials vanish at 1 or -1 and are not irreducible.  So p is self-reciprocal of even degree
2d, p(z) = z^d h(z + 1/z), and z = exp(i theta) is a root iff 2 cos(theta) is a real root of h
in [-2, 2]: the roots of p on |z| = 1 are twice the real roots of h in (-2, 2), counted
exactly by a Sturm sequence over Q (h(+-2) != 0 is checked exactly).  Such roots need not be
roots of unity: x^2 - 6/5 x + 1 has the roots (3 +- 4i)/5.  The roots of unity among them are
the cyclotomic factors, found by python-flint's factorisation.  Used by
:mod:`verify.analysis.stability` (symmetric zeros on |z| = 1) and
:mod:`verify.analysis.reproduction` (Strang-Fix orders).

>>> unit_circle_root_count(flint.fmpz_poly([1, -1, 1]))[0]     # Phi_6
2
>>> cyclotomic_factors(Laurent.from_coeffs([1, 2, 2, 1]))      # (1 + z)(1 + z + z^2)
{2: 1, 3: 1}
"""
from __future__ import annotations

from math import gcd

import flint

from ..core.laurent import Laurent
from ..core.precision import complex_roots

__all__ = ["unit_circle_root_count", "cyclotomic_factors", "primitive_part", "poly_text"]


def primitive_part(q) -> flint.fmpz_poly:
    """The primitive integer polynomial with positive leading coefficient proportional to q."""
    q = flint.fmpq_poly(q)
    z = q.numer()
    coeffs = [int(c) for c in z.coeffs()]
    content = 0
    for c in coeffs:
        content = gcd(content, c)
    if coeffs[-1] < 0:
        content = -content
    return flint.fmpz_poly([c // content for c in coeffs])


def poly_text(coeffs, var: str = "x") -> str:
    parts = []
    for i in range(len(coeffs) - 1, -1, -1):
        c = flint.fmpq(coeffs[i])
        if c == 0:
            continue
        sign = "-" if c < 0 else "+"
        mag = -c if c < 0 else c
        mono = "" if i == 0 else (var if i == 1 else f"{var}^{i}")
        body = str(mag) if (mono == "" or mag != 1) else ""
        term = f"{body}*{mono}" if body and mono else (body or mono)
        parts.append((sign, term))
    if not parts:
        return "0"
    first_sign, first = parts[0]
    text = ("-" if first_sign == "-" else "") + first
    for sign, term in parts[1:]:
        text += f" {sign} {term}"
    return text


def _eval(p, x) -> flint.fmpq:
    total = flint.fmpq(0)
    for c in reversed(list(p.coeffs())):
        total = total * x + c
    return total


def _sturm_sign_changes(seq, x) -> int:
    signs = []
    for s in seq:
        v = _eval(s, x)
        if v != 0:
            signs.append(v > 0)
    return sum(1 for u, v in zip(signs, signs[1:]) if u != v)


def _real_roots_between(h: flint.fmpq_poly, lo, hi) -> int:
    """Number of distinct real roots of h in (lo, hi] (Sturm); needs h(lo) != 0."""
    if h.degree() <= 0:
        return 0
    seq = [h, h.derivative()]
    while seq[-1].degree() > 0:
        r = seq[-2] % seq[-1]
        if r.is_zero():
            break
        seq.append(-r)
    return _sturm_sign_changes(seq, flint.fmpq(lo)) - _sturm_sign_changes(seq, flint.fmpq(hi))


def _trace_polynomial(coeffs) -> flint.fmpq_poly:
    """h with f(z) = z^d h(z + 1/z) for a self-reciprocal f of degree 2d."""
    d = (len(coeffs) - 1) // 2
    x = flint.fmpq_poly([0, 1])
    prev, cur = flint.fmpq_poly([2]), x           # D_0 = 2, D_1 = x, D_k = z^k + z^-k
    h = flint.fmpq_poly([coeffs[d]])
    for k in range(1, d + 1):
        h += coeffs[d + k] * cur
        prev, cur = cur, x * cur - prev
    return h


def unit_circle_root_count(p: flint.fmpz_poly) -> tuple[int, str]:
    """(number of roots on |z| = 1, reason) for an irreducible p in Z[x], exactly.

    >>> unit_circle_root_count(flint.fmpz_poly([5, -6, 5]))[0]   # roots (3 +- 4i)/5
    2
    >>> unit_circle_root_count(flint.fmpz_poly([-2, 1]))[0]
    0
    """
    coeffs = [int(c) for c in p.coeffs()]
    deg = len(coeffs) - 1
    if deg < 1:
        return 0, "constant"
    if deg == 1:
        root = flint.fmpq(-coeffs[0], coeffs[1])
        if root in (1, -1):
            return 1, f"root z = {root}"
        return 0, f"root z = {root}, |z| != 1"
    rev = coeffs[::-1]
    if rev != coeffs and rev != [-c for c in coeffs]:
        # a root z on |z| = 1 gives the root conj(z) = 1/z, so p and its reversal share a
        # root, hence (both irreducible) are proportional, i.e. p = +-reversal
        return 0, "not self-reciprocal: no root on |z| = 1"
    if rev != coeffs or deg % 2:
        # anti-reciprocal forces p(1) = 0, self-reciprocal of odd degree forces p(-1) = 0
        raise ArithmeticError(f"{poly_text(coeffs)} is not irreducible of degree >= 2")
    h = _trace_polynomial([flint.fmpq(c) for c in coeffs])
    if _eval(h, 2) == 0 or _eval(h, -2) == 0:
        raise ArithmeticError(f"{poly_text(coeffs)} has a root z = +-1: not irreducible")
    count = _real_roots_between(h, -2, 2)
    return 2 * count, (f"self-reciprocal, p(z) = z^{deg // 2} h(z + 1/z) with h(x) = "
                       f"{poly_text(list(h.coeffs()))}; {count} real root(s) of h in (-2, 2) "
                       f"(exact Sturm count)" + _angles(h, count))


def _angles(h: flint.fmpq_poly, count: int) -> str:
    """Certified enclosures of the arguments theta of the roots exp(+-i theta) (display)."""
    if count == 0:
        return ""
    old = flint.ctx.prec
    flint.ctx.prec = 64
    try:
        shown = []
        roots = complex_roots(primitive_part(h))
        for root, _mult in roots:
            if root.imag.contains(0) and abs(root.real).upper() < 2:
                shown.append(str((root.real / 2).acos()))
        if len(shown) != count:
            return ""
        return "; roots exp(+-i theta), theta in " + ", ".join(shown)
    finally:
        flint.ctx.prec = old


def cyclotomic_factors(a: Laurent) -> dict[int, int]:
    """{n: multiplicity of Phi_n in a} (the monomial factor z^low of a is not counted)."""
    if a.poly.degree() < 1:
        return {}
    _content, factors = primitive_part(a.poly).factor()
    found: dict[int, int] = {}
    for f, e in factors:
        n = f.is_cyclotomic()
        if n:
            found[int(n)] = found.get(int(n), 0) + int(e)
    return found


