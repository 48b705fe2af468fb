"""Claim kind `matrix`: stated matrices, their spectral radius and infinity norm (no scheme).
The eigenvalues are derived by hand below and cross-checked with sympy."""
import pytest
import sympy
from helpers import assert_input_error, audit_toml, claims_toml, cli_check, paper_toml

# A = [[1/2, 1/4], [1/4, 1/2]]: det(x I - A) = (x - 1/2)^2 - 1/16, eigenvalues 1/2 +- 1/4 = 3/4, 1/4,
# so rho(A) = 3/4; row sums 1/2 + 1/4 = 3/4, so ||A||_inf = 3/4.
A = '[["1/2", "1/4"], ["1/4", "1/2"]]'
# B = [[0, 1/2], [1/2, 0]]: eigenvalues +-1/2, rho = 1/2 = ||B||_inf.
B = '[[0, "1/2"], ["1/2", 0]]'
# R = diag(1, rotation by pi/2): eigenvalues 1, i, -i, all of modulus 1: rho = 1, but the
# eigenvalues +-i are not certified to be smaller than 1 in modulus (they are not): undecided.
R = "[[1, 0, 0], [0, 0, -1], [0, 1, 0]]"


def run(tmp_path, *claims):
    return audit_toml(tmp_path, paper_toml() + claims_toml(*claims))


def test_the_hand_eigenvalues_are_sympys():
    assert set(sympy.Matrix([[sympy.Rational(1, 2), sympy.Rational(1, 4)],
                             [sympy.Rational(1, 4), sympy.Rational(1, 2)]]).eigenvals()) == {
        sympy.Rational(3, 4), sympy.Rational(1, 4)}
    assert {abs(e) for e in sympy.Matrix([[1, 0, 0], [0, 0, -1], [0, 1, 0]]).eigenvals()} == {1}


def test_verdicts(tmp_path):
    results = run(tmp_path,
                  ("matrix", f'{{ matrices = [{A}], spectral_radius = "3/4", norm = "3/4" }}'),
                  ("matrix", f"{{ matrices = [{A}] }}"),                      # nothing stated: nothing wrong
                  ("matrix", f'{{ matrices = [{A}], spectral_radius = "1/2" }}'),
                  ("matrix", f"{{ matrices = [{A}, {B}], norm = 1 }}"),          # max norm is 3/4
                  ("matrix", f'{{ matrices = [{B}], spectral_radius = "1/2" }}'),  # +-1/2 both eigenvalues
                  ("matrix", f"{{ matrices = [{R}], spectral_radius = 1 }}"))
    assert [r.verdict.value for r in results] == [
        "verified", "verified", "refuted", "refuted", "verified", "inconclusive"]
    assert results[0].derived["norm"] == "3/4"
    assert results[3].derived["norm"] == "3/4"
    assert "not 1/2" in results[2].correction
    assert "max ||A_i||_inf = 3/4, not 1" in results[3].correction


@pytest.mark.parametrize("stated, field, match", [
    ("{ norm = 1 }", "stated.matrices", "expected a list"),                       # missing
    ("{ matrices = 3 }", "stated.matrices", "expected a list"),
    ("{ matrices = [] }", "stated.matrices", "expected a list"),
    ('{ matrices = [[[1, 2]]] }', "stated.matrices[0]", "square"),               # 1 x 2
    ('{ matrices = [[[1, 2], [3]]] }', "stated.matrices[0]", "square"),           # ragged
    ("{ matrices = [[1, 2]] }", "stated.matrices[0]", "square"),                  # a row, not a matrix
    (f"{{ matrices = [{[[0] * 13] * 13}] }}", "stated.matrices[0]", "12 rows"),
    ('{ matrices = [[["pi"]]] }', "stated.matrices[0]*", "rational"),
    ("{ matrices = [[[0.5]]] }", "stated.matrices[0]*", "float"),
    ('{ matrices = [[[1]]], spectral_radius = "sqrt(2)" }', "stated.spectral_radius", "rational"),
    ('{ matrices = [[[1]]], norm = 0.5 }', "stated.norm", "float"),
    ('{ matrices = [[[1]]], radius = 1 }', "stated.radius", "unknown field"),
])
def test_bad_input_names_file_claim_and_field(tmp_path, stated, field, match):
    assert_input_error(tmp_path, paper_toml() + claims_toml(("matrix", stated)), field, match)


def test_bad_input_exits_2_from_the_cli(tmp_path, capsys):
    status, err = cli_check(tmp_path, paper_toml() + claims_toml(("matrix", "{ matrices = [[[1, 2]]] }")), capsys)
    assert status == 2
    assert err.count("\n") == 1 and "t.toml: claim c0: field 'stated.matrices[0]'" in err


def test_a_bad_entry_is_named_by_its_place_in_the_matrix(tmp_path):
    err = assert_input_error(tmp_path, paper_toml() + claims_toml(("matrix", '{ matrices = [[[1, 0], [0, "pi"]]] }')),
                             "stated.matrices[0]*", "rational")
    assert err.where.field == "stated.matrices[0][1][1]"
