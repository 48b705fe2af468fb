"""Claim kind `convergence`: S_a converges iff (1/m) S_1 is contractive (Dyn-Gregory-Levin 1991)."""
from helpers import audit_toml, bad_input_tests, claims_toml, paper_toml, scheme_toml

HEADER = (paper_toml()
          # DD4: (1/2) S_1 has the mask 2a/(1 + z), contractive for some L (textbook: C^1)
          + scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3)
          # the hat function dilated by 3: a_-3 = 1/2, a_0 = 1, a_3 = 1/2; f_(2j) = f_j and
          # f_(2j+1) = (f_(j+2) + f_(j-1))/2 keep data on 3Z on 3Z, so from delta f_0 = 1, f_1 = 0
          # at every level: |f_1 - f_0| = 1 never shrinks, no continuous limit
          + scheme_toml("dil3", symbol="(1 + z^3)^2/(2*z^3)")
          # a(1) = 3 != 2: the sub-mask sums are 3/2, constants are not even preserved
          + scheme_toml("big", symbol="3*(1 + z)^2/(4*z)")
          + scheme_toml("fam", parameters={"w": "(0, 1/8)"},
                        rules=[(0, [0], [1]), (1, [-1, 0, 1, 2], ["-w", "1/2 + w", "1/2 + w", "-w"])]))


def run(tmp_path, *claims):
    return audit_toml(tmp_path, HEADER + claims_toml(*claims))


def test_verdicts(tmp_path):
    results = run(tmp_path, ("convergence", "{}", "dd4"), ("convergence", "{}", "dil3"), ("convergence", "{}", "big"),
                  ("convergence", "{}", "fam", 'at = { w = "1/16" }'))
    assert [r.verdict.value for r in results] == ["verified", "refuted", "refuted", "verified"]


BAD_INPUT = [
    ("{ converges = true }", "dd4", "", "stated.converges", "unknown field"),
    ("{}", "fam", "", "at", "give their values in 'at'"),
    ("{}", "fam", 'at = { w = "1/2" }', "at.w", "domain"),
]
test_bad_input_names_file_claim_and_field, test_bad_input_exits_2_from_the_cli = bad_input_tests(
    "convergence", HEADER, "dd4", BAD_INPUT,
    cli=("{ converges = true }", "t.toml: claim c0: field 'stated.converges': unknown field"),
    argnames="stated, scheme, extra, field, match")
