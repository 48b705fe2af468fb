"""matrix: stated matrices, their spectral radius and infinity norm, checked exactly.

The characteristic polynomial of an exact rational matrix is computed exactly; its roots are
enclosed by python-flint's certified complex root isolation, and a stated spectral radius is
verified only when it is an exact eigenvalue (up to sign) and every other eigenvalue is
certified smaller in modulus.
"""
from __future__ import annotations

from dataclasses import dataclass

import flint
import sympy

from ...core.precision import complex_roots, max_enclosure, working_precision
from ..base import Kind, Stated, bad, inconclusive, refuted, register, verified
from ..verdict import Method


@dataclass(frozen=True)
class MatrixStated(Stated):
    matrices: tuple                            # exact square sympy matrices
    spectral_radius: sympy.Expr | None
    norm: sympy.Expr | None


def _largest_is(cp: flint.fmpq_poly, q: flint.fmpq) -> bool:
    """Every eigenvalue other than +-q has a modulus certified below q (so rho = q exactly)."""
    rest = flint.fmpz_poly(cp.numer().coeffs())
    for root in (q, -q):
        factor = flint.fmpz_poly([-int(root.p), int(root.q)])
        while rest.degree() > 0 and rest % factor == 0:
            rest = rest // factor
    if rest.degree() <= 0:
        return True
    with working_precision(256):
        return all(abs(r) < flint.arb(q) for r, _ in complex_roots(rest))


@register
class MatrixKind(Kind):
    name = "matrix"
    summary = "stated matrices: their construction from coefficients, spectral radius and infinity norm"
    needs_scheme = False
    needs_instance = False

    def parse(self, reader, claim, scheme, paper) -> MatrixStated:
        raw = reader.raw("matrices")
        if not isinstance(raw, list) or not raw:
            bad(claim, "stated.matrices", "expected a list of matrices (lists of rows)")
        mats = []
        for n, rows in enumerate(raw):
            if not isinstance(rows, list) or not rows or not all(isinstance(r, list) for r in rows) \
                    or len({len(r) for r in rows}) != 1 or len(rows) != len(rows[0]) or len(rows) > 12:
                bad(claim, f"stated.matrices[{n}]", "expected a square matrix of at most 12 rows")
            # one reader per row, so that an error names the entry as the file has it: matrices[n][i][j]
            sub = type(reader)({f"[{i}]": row for i, row in enumerate(rows)}, claim.where(f"stated.matrices[{n}]"))
            flat = [x for i in range(len(rows)) for x in sub.exact_list(f"[{i}]", rational=True)]
            size = len(rows)
            mats.append(sympy.Matrix(size, size, flat))
        return MatrixStated(tuple(mats), reader.exact("spectral_radius", required=False, rational=True),
                            reader.exact("norm", required=False, rational=True))

    def check(self, ctx, stated: MatrixStated):
        radii, norms, ev = [], [], []
        with working_precision(256):
            for n, M in enumerate(stated.matrices):
                A = flint.fmpq_mat(M.rows, M.cols, [flint.fmpq(int(x.p), int(x.q)) for x in M])
                cp = A.charpoly()
                roots = complex_roots(flint.fmpz_poly(cp.numer().coeffs()))
                rho = max_enclosure([abs(r) for r, _ in roots])      # certified, no float ties
                rational = cp.roots()
                norm = max(sum(abs(x) for x in M.row(i)) for i in range(M.rows))
                radii.append((rho, cp))
                norms.append(norm)
                ev.append(f"A_{n}: characteristic polynomial {cp}; rational eigenvalues "
                          f"{', '.join(str(r) for r, _ in rational) or 'none'}; spectral radius in "
                          f"{rho.str(12)}; ||A_{n}||_inf = {norm} (exact)")
        derived = {"spectral_radii": [r.str(12) for r, _ in radii], "norm": str(max(norms))}
        wrong, undecided = [], []
        target = stated.spectral_radius
        if target is not None:
            q = flint.fmpq(int(target.p), int(target.q))
            for n, (rho, cp) in enumerate(radii):
                if not rho.overlaps(flint.arb(q)):
                    wrong.append(f"the spectral radius of A_{n} is {rho.str(30)}, not {target}")
                elif cp(q) != 0 and cp(-q) != 0:
                    undecided.append(f"A_{n}: +-{target} is not an eigenvalue, but the enclosure touches it")
                elif not _largest_is(cp, q):
                    undecided.append(f"A_{n}: +-{target} is an eigenvalue, but another eigenvalue is not "
                                     f"certified to have a smaller modulus")
        if stated.norm is not None and max(norms) != stated.norm:
            wrong.append(f"max ||A_i||_inf = {max(norms)}, not {stated.norm}")
        if wrong:
            return refuted(derived, ev + wrong, "; ".join(wrong), Method.CERTIFIED)
        if undecided:
            return inconclusive(derived, ev + undecided)
        return verified(derived, ev + ["each stated spectral radius is an exact eigenvalue (up to "
                                       "sign) and the certified maximum modulus"], Method.CERTIFIED)
