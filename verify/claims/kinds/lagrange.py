"""Claims about constructions from Lagrange interpolation (Ko, Lee, Yoon 2007, sec. 2)."""
from __future__ import annotations

from dataclasses import dataclass

import flint
import sympy

from ...analysis.reproduction import reproduction_degree
from ...core.laurent import Laurent, to_fmpq
from ...core.scheme import lagrange_function
from ..base import Kind, Stated, bad, discrepancy, fmt, refuted, register, verified

X = sympy.Symbol("x")


MAX_NODES = 32      # symbolic Lagrange polynomials: 2000 nodes ran for minutes


@dataclass(frozen=True)
class PolynomialsStated(Stated):
    nodes: tuple[int, ...]                   # Lagrange nodes
    polynomials: dict                        # node -> stated polynomial in x


@dataclass(frozen=True)
class BSplineStated(Stated):
    degree: int
    polynomials: dict                        # basis index -> stated polynomial in w


@dataclass(frozen=True)
class ReproductionStated(Stated):
    nodes: tuple[int, ...]
    degree: int


@dataclass(frozen=True)
class SystemStated(Stated):
    n: tuple[int, ...]                       # the constructions solved, (2n+2) points each
    points: tuple[sympy.Expr, ...]           # x_j, one per rule
    sign: int                                # +1: a_{j + m k} as printed; -1: a_{j - m k}
    scheme_n: int | None                     # the n whose mask is the scheme's


def _integer_key(claim, key: str, message: str) -> int:
    """A table key that names an integer in its canonical spelling ("01", " 1", "+1" would let
    two keys name the same node, and the later one silently replace the earlier)."""
    try:
        value = int(key)
    except ValueError:
        bad(claim, f"stated.polynomials.{key}", message)
    if str(value) != key:
        bad(claim, f"stated.polynomials.{key}", f"{message}; write {value} as \"{value}\"")
    return value

@register
class LagrangeBasisKind(Kind):
    name = "lagrange-basis"
    summary = "the fundamental Lagrange polynomials of given integer nodes"
    needs_scheme = False
    variables = ("x",)

    def parse(self, reader, claim, scheme, paper):
        nodes = reader.integer_list("nodes", min_length=2)
        if len(set(nodes)) != len(nodes):
            bad(claim, "stated.nodes", "nodes must be distinct")
        if len(nodes) > MAX_NODES:
            bad(claim, "stated.nodes", f"more than {MAX_NODES} nodes are not supported")
        table = reader.table_of("polynomials", required=True)
        polys = {}
        from ...core.reader import exact_value
        for key, text in table.items():
            node = _integer_key(claim, key, "keys must be integer nodes written plainly, e.g. \"-1\"")
            if node in polys:
                bad(claim, f"stated.polynomials.{key}", f"node {node} is given twice")
            if node not in nodes:
                bad(claim, f"stated.polynomials.{key}", f"{node} is not one of the nodes")
            polys[node] = exact_value(text, claim.where(f"stated.polynomials.{key}"), {"x": X})
        return PolynomialsStated(tuple(nodes), polys)

    def check(self, ctx, stated: PolynomialsStated):
        L = lagrange_function(list(stated.nodes))
        evidence, wrong, info = [], [], {}
        for node, poly in sorted(stated.polynomials.items()):
            derived = L(sympy.Integer(node), X)
            info[str(node)] = str(sympy.factor(derived))
            same = sympy.expand(poly - derived) == 0
            evidence.append(f"L_{node}(x) = prod_(j != {node}) (x - j)/({node} - j) = {sympy.factor(derived)}"
                            + ("" if same else f"; stated {poly}"))
            if not same:
                wrong.append(f"L_{node}(x) = {sympy.factor(derived)}")
        if not wrong:
            return verified(info, evidence)
        return refuted(info, evidence, "; ".join(wrong))


@register
class BSplineBasisKind(Kind):
    """'These polynomials in w are the uniform B-spline basis of degree d.'"""
    name = "bspline-basis"
    summary = "polynomials in w that are the uniform B-spline basis pieces of a degree"
    needs_scheme = False
    variables = ("w",)

    def parse(self, reader, claim, scheme, paper):
        degree = reader.integer("degree", minimum=0)
        if degree > 15:
            bad(claim, "stated.degree", "degree above 15 is not supported")
        table = reader.table_of("polynomials", required=True)
        from ...core.reader import exact_value
        W = sympy.Symbol("w")
        polys = {}
        for key, text in table.items():
            index = _integer_key(claim, key, f"keys must be basis indices 0..{degree}")
            if not 0 <= index <= degree:
                bad(claim, f"stated.polynomials.{key}", f"keys must be basis indices 0..{degree}")
            if index in polys:
                bad(claim, f"stated.polynomials.{key}", f"index {index} is given twice")
            polys[index] = exact_value(text, claim.where(f"stated.polynomials.{key}"), {"w": W})
        return BSplineStated(degree, polys)

    def check(self, ctx, stated: BSplineStated):
        from ...core.scheme import bspline_piece
        W = sympy.Symbol("w")
        d = stated.degree
        evidence, wrong, info = [f"uniform B-spline of degree {d}: B_j(w) = N(w + {d} - j), "
                                 "N the cardinal B-spline in truncated-power form"], [], {}
        for j, poly in sorted(stated.polynomials.items()):
            derived = bspline_piece(d, j, W)
            info[str(j)] = str(sympy.factor(derived))
            same = sympy.expand(poly - derived) == 0
            evidence.append(f"B_{j}(w) = {sympy.factor(derived)}" + ("" if same else f"; stated {poly}"))
            if not same:
                wrong.append(f"B_{j}(w) = {sympy.factor(derived)}")
        if not wrong:
            return verified(info, evidence)
        return refuted(info, evidence, "; ".join(wrong))


@register
class LagrangeReproductionKind(Kind):
    name = "lagrange-reproduction"
    summary = "sum_a p(a) L_a(x) = p(x) for every polynomial of degree <= d"
    needs_scheme = False

    def parse(self, reader, claim, scheme, paper):
        nodes = reader.integer_list("nodes", min_length=1)
        if len(set(nodes)) != len(nodes):
            bad(claim, "stated.nodes", "nodes must be distinct")
        if len(nodes) > MAX_NODES:
            bad(claim, "stated.nodes", f"more than {MAX_NODES} nodes are not supported")
        degree = reader.integer("degree", minimum=0)
        if degree > MAX_NODES:       # symbolic p of degree d: d + 1 coefficients, cost grows fast
            bad(claim, "stated.degree", f"degree above {MAX_NODES} is not supported")
        return ReproductionStated(tuple(nodes), degree)

    def check(self, ctx, stated: ReproductionStated):
        nodes, d = list(stated.nodes), stated.degree
        L = lagrange_function(nodes)
        cs = sympy.symbols(f"c0:{d + 1}")
        p = sum(c * X ** i for i, c in enumerate(cs))
        residual = sympy.expand(sum(p.subs(X, n) * L(sympy.Integer(n), X) for n in nodes) - p)
        info = {"residual": str(residual)}
        evidence = [f"with p = generic polynomial of degree {d}: sum_a p(a) L_a(x) - p(x) = {residual}"]
        if residual == 0:
            return verified(info, evidence)
        return refuted(info, evidence, f"the identity holds only up to degree {len(nodes) - 1}")


def _relation(found: Laurent, scheme: Laurent) -> str:
    """How the solved mask relates to the scheme's mask (shift or reflection)."""
    if found.coeffs() == scheme.coeffs():
        return (f"the solution is the scheme's mask shifted by {found.low - scheme.low}: "
                f"it starts at index {found.low}, not {scheme.low}")
    if found.coeffs() == scheme.coeffs()[::-1]:
        c = found.low + scheme.high
        return (f"the solution is the scheme's mask reflected, b_i = a_({c} - i) "
                f"(indices {found.low}..{found.high} instead of {scheme.low}..{scheme.high})")
    return "the solution differs from the scheme's mask"


@register
class LagrangeSystemKind(Kind):
    """The m-ary (2n+2)-point construction: a_{j + m s k} from sum_k a_{j + m s k} p(k) = p(x_j).

    The system is solved exactly for each n; the solution is checked for reproduction of
    degree 2n+1 and, for the stated n of the scheme, compared with the scheme's mask.
    ``index_sign`` is +1 for a_{j + m k} as printed, -1 for a_{j - m k} (the convention of
    rules f_{m i + j} = sum_k a_{m i + j - m k} f_k).
    """
    name = "lagrange-system"
    summary = "masks reproducing degree 2n+1 from the linear systems of a (2n+2)-point construction"

    def parse(self, reader, claim, scheme, paper):
        ns = reader.integer_list("n", min_length=1)
        if len(set(ns)) != len(ns):
            bad(claim, "stated.n", "each n is given once")
        if any(n < 0 or n > 6 for n in ns):
            bad(claim, "stated.n", "n must be in 0..6")
        points = reader.exact_list("points", min_length=1, rational=True)
        if len(points) != scheme.arity:
            bad(claim, "stated.points", f"expected {scheme.arity} evaluation points, one per rule")
        sign = reader.integer("index_sign", required=False, default=1)
        if sign not in (1, -1):
            bad(claim, "stated.index_sign", "must be 1 or -1")
        scheme_n = reader.integer("scheme_n", required=False)
        return SystemStated(tuple(ns), tuple(points), sign, scheme_n)

    def _solve(self, m, n, points, sign) -> Laurent:
        """Solve sum_k a_{j + m sign k} k^e = x_j^e (e = 0..2n+1) exactly, for each rule j."""
        nodes = list(range(-n, n + 2))
        size = len(nodes)
        V = flint.fmpq_mat(size, size, [to_fmpq(k ** e) for e in range(size) for k in nodes])
        terms = {}
        for j, x in enumerate(points):
            rhs = flint.fmpq_mat(size, 1, [to_fmpq(sympy.Rational(x) ** e) for e in range(size)])
            sol = V.solve(rhs)                       # Vandermonde: unique
            for idx, k in enumerate(nodes):
                terms[j + m * sign * k] = sol[idx, 0]
        return Laurent.from_dict(terms)

    def _outcome(self, ctx, stated: SystemStated, sign):
        m = ctx.scheme.arity
        evidence, info, ok, mismatch = [], {}, True, None
        for n in stated.n:
            mask = self._solve(m, n, stated.points, sign)
            deg = reproduction_degree(mask, m)
            info[f"n={n}"] = {"lowest": mask.low, "coefficients": fmt(mask.coeffs()),
                              "reproduction_degree": deg}
            evidence.append(f"n = {n}, a_(j {'+' if sign > 0 else '-'} {m}k): unique solution, mask "
                            f"from index {mask.low}: {fmt(mask.coeffs())}; reproduces degree {deg}"
                            f" (needed {2 * n + 1})")
            ok = ok and deg >= 2 * n + 1
            if stated.scheme_n == n and mask != ctx.analysis().a:
                mismatch = _relation(mask, ctx.analysis().a)
        return ok, mismatch, info, evidence

    def check(self, ctx, stated: SystemStated):
        m = ctx.scheme.arity
        sign = stated.sign
        ok, mismatch, info, evidence = self._outcome(ctx, stated, sign)
        if ok and not mismatch:
            return verified(info, evidence)
        if mismatch:
            evidence.append(mismatch)
        ok2, mismatch2, info2, evidence2 = self._outcome(ctx, stated, -sign)
        printed = f"a_(j {'+' if sign > 0 else '-'} {m}k)"
        other = f"a_(j {'-' if sign > 0 else '+'} {m}k)"
        if ok2 and not mismatch2:
            return discrepancy({"as_printed": info, "corrected": info2},
                               evidence + [f"with {other} instead:"] + evidence2,
                               f"with {other} in place of {printed} the systems give masks reproducing "
                               "degree 2n+1" + (", and for the scheme's n its mask"
                                                if stated.scheme_n is not None else ""))
        if ok:      # every system's solution reproduces 2n+1; for the scheme's n it is another mask
            return refuted(info, evidence, f"the solution for n = {stated.scheme_n} reproduces degree "
                           f"{2 * stated.scheme_n + 1} but is not the scheme's mask: {mismatch}")
        return refuted(info, evidence, "the solutions do not reproduce degree 2n+1")
