"""Claim kind `lagrange-reproduction`: sum_a p(a) L_a(x) = p(x) for every p of degree <= d (no
scheme).  Textbook: interpolation at n distinct nodes reproduces exactly the polynomials of degree
<= n - 1; x^n at nodes 0, 1 is interpolated by x, so x^2 is not reproduced (x^2 - x != 0)."""
from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml


def run(tmp_path, *claims):
    return audit_toml(tmp_path, paper_toml() + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(tmp_path,
                  ("lagrange-reproduction", "{ nodes = [-1, 0, 1, 2], degree = 3 }"),
                  ("lagrange-reproduction", "{ nodes = [-1, 0, 1, 2], degree = 2 }"),
                  ("lagrange-reproduction", "{ nodes = [-1, 0, 1, 2], degree = 4 }"),
                  ("lagrange-reproduction", "{ nodes = [0, 1], degree = 2 }"),
                  ("lagrange-reproduction", "{ nodes = [5], degree = 0 }"))
    assert [r.verdict.value for r in results] == ["verified", "verified", "refuted", "refuted", "verified"]


BAD_INPUT = [
    ("{ degree = 1 }", "stated.nodes", "missing"),
    ("{ nodes = [], degree = 0 }", "stated.nodes", "at least 1"),
    ("{ nodes = [0, 0], degree = 0 }", "stated.nodes", "distinct"),
    (f"{{ nodes = {list(range(33))}, degree = 1 }}", "stated.nodes", "more than 32"),
    ('{ nodes = [0, "1"], degree = 1 }', "stated.nodes[1]", "integer"),
    ("{ nodes = [0, 1] }", "stated.degree", "missing"),
    ("{ nodes = [0, 1], degree = -1 }", "stated.degree", ">= 0"),
    ("{ nodes = [0, 1], degree = 33 }", "stated.degree", "above 32"),
    ("{ nodes = [0, 1], degree = 1, x = 0 }", "stated.x", "unknown field"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "lagrange-reproduction", paper_toml(), None, BAD_INPUT,
    cli=("{ nodes = [0, 0], degree = 0 }", "t.toml: claim c0: field 'stated.nodes': nodes must be distinct"))
