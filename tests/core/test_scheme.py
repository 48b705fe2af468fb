import copy
import dataclasses

import pytest
import sympy

from verify.core.scheme import Domain, Paper, Scheme, bspline_piece, lagrange_function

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


# ----------------------------------------------------------------------------- frozen records
def hat(key="s", **kwargs):
    half = sympy.Rational(1, 2)
    return Scheme(key, key, 2, {-1: half, 0: sympy.Integer(1), 1: half}, {}, "mask", "x.toml", **kwargs)


def test_scheme_is_frozen():
    s = hat()
    with pytest.raises(dataclasses.FrozenInstanceError):
        s.arity = 3
    with pytest.raises(TypeError):
        s.mask[0] = sympy.Integer(2)           # a read-only view, not the loader's dict
    with pytest.raises(TypeError):
        s.weights["w"] = sympy.Integer(1)


def test_scheme_copies_its_mask():
    mask = {0: sympy.Integer(1), 1: sympy.Integer(1)}
    s = Scheme("s", "s", 2, mask, {}, "mask", "x.toml")
    mask[0] = sympy.Integer(5)
    assert s.mask[0] == 1


def test_scheme_equality_and_hash_ignore_the_memo():
    a, b = hat(), hat()
    a.laurent()                                 # fills a's memo only
    assert a == b and hash(a) == hash(b) and len({a, b}) == 1
    assert hat(functions={"f": lambda x: x}) == a
    assert hat(key="t") != a


def test_scheme_copies_are_the_record_itself():
    s = hat()
    assert copy.copy(s) is s and copy.deepcopy({"s": s})["s"] is s


def test_symbol_memo_returns_the_same_value():
    s = hat()
    assert s.laurent() is s.laurent()
    assert s.laurent().coeffs() == [sympy.Rational(1, 2), 1, sympy.Rational(1, 2)]


def test_paper_is_frozen():
    p = Paper("p", "t", (), None, "", "p.txt", "p.toml", {"s": hat()}, [])
    with pytest.raises(dataclasses.FrozenInstanceError):
        p.title = "other"
    assert dataclasses.replace(p, claims=[]).schemes["s"] == hat()
