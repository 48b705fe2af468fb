import pytest
import sympy

from verify.core.scheme import Domain, bspline_piece, lagrange_function

w = sympy.Symbol("w")


@pytest.mark.parametrize("d", [1, 2, 3, 5])
def test_bspline_basis_is_a_partition_of_unity(d):
    assert sympy.expand(sum(bspline_piece(d, j, w) for j in range(d + 1))) == 1


@pytest.mark.parametrize("d", [2, 3, 5])
def test_bspline_basis_is_symmetric(d):
    for j in range(d + 1):
        assert sympy.expand(bspline_piece(d, j, w) - bspline_piece(d, d - j, 1 - w)) == 0


def test_cubic_bspline_basis_textbook():
    # de Boor: B_1(t) = (3t^3 - 6t^2 + 4)/6 for the uniform cubic
    assert sympy.expand(bspline_piece(3, 1, w) - (3 * w ** 3 - 6 * w ** 2 + 4) / 6) == 0


def test_bspline_index_out_of_range():
    with pytest.raises(ValueError):
        bspline_piece(3, 4, w)


def test_lagrange_interpolates_nodes():
    L = lagrange_function([-1, 0, 1, 2])
    for k in (-1, 0, 1, 2):
        for j in (-1, 0, 1, 2):
            assert L(sympy.Integer(k), sympy.Integer(j)) == (1 if k == j else 0)


def test_domain_contains_symbolic_bounds():
    d = Domain(sympy.Integer(0), sympy.pi / 3, False, False)
    assert d.contains(sympy.Rational(1, 2)) and not d.contains(sympy.Integer(0))
    assert not d.contains(sympy.Rational(11, 10))       # pi/3 < 1.1
