"""Tests of verify.analysis.unitcircle: roots on |z| = 1 counted exactly, cyclotomic factors.

Each count is checked against an independent fact: Euler's phi for cyclotomic polynomials,
mpmath's roots (30 digits) for Lehmer's polynomial, roots computed by hand for small ones.
"""
from math import gcd

import flint
import mpmath
import pytest

from verify.analysis.unitcircle import cyclotomic_factors, poly_text, primitive_part, unit_circle_root_count
from verify.core.laurent import Laurent


def _euler_phi(n):
    return sum(1 for k in range(1, n + 1) if gcd(k, n) == 1)


@pytest.mark.parametrize("n", range(1, 31))
def test_cyclotomic_polynomials_have_all_roots_on_the_circle(n):
    count, _ = unit_circle_root_count(flint.fmpz_poly.cyclotomic(n))
    assert count == _euler_phi(n)


def test_lehmer_polynomial_has_eight_roots_on_the_circle():
    # Lehmer's polynomial: Salem, irreducible, self-reciprocal of degree 10 with two real
    # roots off the circle (Lehmer's number 1.17628... and its inverse) and 8 on it.
    lehmer = flint.fmpz_poly([1, 1, 0, -1, -1, -1, -1, -1, 0, 1, 1])
    assert len(lehmer.factor()[1]) == 1
    count, why = unit_circle_root_count(lehmer)
    assert count == 8 and "Sturm" in why
    with mpmath.workdps(30):
        roots = mpmath.polyroots([int(c) for c in reversed(lehmer.coeffs())], maxsteps=200,
                                 extraprec=200)
        assert sum(1 for r in roots if abs(abs(r) - 1) < 1e-20) == 8


@pytest.mark.parametrize("coeffs, expected", [([1, -3, 1], 0), ([5, -6, 5], 2), ([1, 1], 1),
                                              ([-2, 1], 0), ([2, 1, 2], 2), ([1, 3, 1], 0),
                                              ([1, 0, -1, 0, 1], 4), ([2, -5, 2], 0)])
def test_unit_circle_counts_small(coeffs, expected):
    p = flint.fmpz_poly(coeffs)
    # [2, -5, 2] = (2x - 1)(x - 2) is reducible: count its factors
    total = sum(unit_circle_root_count(f)[0] for f, _e in p.factor()[1])
    assert total == expected


def test_cyclotomic_factors_of_a_box_convolution():
    # (1 + z)^2 (1 + z + z^2) z^-1: Phi_2^2 Phi_3; the monomial z^-1 is no factor
    a = Laurent.from_coeffs([1, 2, 1], -1) * Laurent.from_coeffs([1, 1, 1])
    assert cyclotomic_factors(a) == {2: 2, 3: 1}
    assert cyclotomic_factors(Laurent.from_coeffs([3], 2)) == {}
    assert cyclotomic_factors(Laurent.from_coeffs([5, -6, 5])) == {}       # roots (3 +- 4i)/5


def test_primitive_part_and_text():
    p = primitive_part(flint.fmpq_poly([flint.fmpq(-1, 2), 0, flint.fmpq(-3, 2)]))
    assert p == flint.fmpz_poly([1, 0, 3])
    assert poly_text([1, 0, -3, 1]) == "x^3 - 3*x^2 + 1" and poly_text([0]) == "0"
    assert poly_text([flint.fmpq(1, 2), 1], "z") == "z + 1/2"


@pytest.mark.parametrize("coeffs", [[1, 2, 1], [1, 0, -1], [1, 1, 1, 1]])
def test_reducible_input_is_refused(coeffs):
    # the count is for irreducible p: (1 + x)^2, x^2 - 1 and (1 + x)(1 + x^2) are not
    with pytest.raises(ArithmeticError, match="irreducible"):
        unit_circle_root_count(flint.fmpz_poly(coeffs))
