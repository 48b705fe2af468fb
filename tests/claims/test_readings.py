"""Declared interpretations and several readings of one sentence (issue 19)."""
import pytest
from helpers import audit_toml, paper_toml, scheme_toml

from verify.claims.engine import prepare
from verify.cli import main
from verify.core.errors import InputError
from verify.core.loader import load_paper

HEADER = paper_toml() + scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3)

# DD4: mask support [-3, 3], basic limit function support [-3, 3] of size 6
TWO_READINGS = HEADER + """
[[claims]]
id = "supp"
kind = "support-size"
scheme = "dd4"
location = "Table 1"
quote = "support 6"
stated = { size = 6 }
reading = "the size of the basic limit function's support"
[[claims.readings]]
name = "the mask's support, as the paper's Definition 1 says"
kind = "mask-support"
stated = { lower = 0, upper = 6 }
"""


def test_each_reading_gets_its_verdict_and_the_claim_keeps_its_own(tmp_path):
    path = tmp_path / "t.toml"
    path.write_text(TWO_READINGS)
    from verify.claims.engine import audit
    (outcome,) = audit(load_paper(path)).outcomes
    assert outcome.result.verdict.value == "verified"            # size 6
    ((name, other),) = outcome.readings
    assert name.startswith("the mask's support") and other.verdict.value == "refuted"   # [-3, 3]


def test_readings_need_the_claims_own_reading_named(tmp_path):
    path = tmp_path / "t.toml"
    path.write_text(TWO_READINGS.replace('reading = "the size of the basic limit function\'s support"\n', ""))
    with pytest.raises(InputError, match="'reading'"):
        load_paper(path)


def test_reading_names_are_distinct(tmp_path):
    path = tmp_path / "t.toml"
    path.write_text(TWO_READINGS + '[[claims.readings]]\nname = "the mask\'s support, as the paper\'s '
                    'Definition 1 says"\nstated = { size = 6 }\n')
    with pytest.raises(InputError, match="distinct"):
        load_paper(path)


def test_a_bad_stated_field_in_a_reading_names_the_reading(tmp_path):
    path = tmp_path / "t.toml"
    path.write_text(TWO_READINGS.replace("stated = { lower = 0, upper = 6 }", "stated = { lower = 0 }"))
    with pytest.raises(InputError, match=r"claim supp \(reading 'the mask's support.*upper"):
        prepare(load_paper(path))


TIMES = HEADER + """
[[claims]]
id = "d"
kind = "mask"
scheme = "dd4"
location = "here"
quote = "q"
stated = { difference = 1, coefficients = "[-1, 1, 8, 8, 1, -1]/16", times = "1/2" }
"""


def test_strict_refuses_an_undeclared_departure(tmp_path, capsys):
    path = tmp_path / "t.toml"
    path.write_text(TIMES)
    assert main(["check", str(path), "--quiet", "--strict"]) == 2
    assert "field 'interpretation'" in capsys.readouterr().err
    path.write_text(TIMES + 'interpretation = "the list is half the first difference mask"\n')
    assert main(["check", str(path), "--quiet", "--strict"]) != 2


def test_the_interpretation_is_in_the_record(tmp_path):
    from verify.claims.engine import audit
    from verify.render.json_out import claim_record
    path = tmp_path / "t.toml"
    path.write_text(TIMES + 'interpretation = "the list is half the first difference mask"\n')
    (outcome,) = audit(load_paper(path)).outcomes
    record = claim_record(outcome)
    assert record["interpretation"] == "the list is half the first difference mask"
    assert record["readings"] == [] and record["reading"] is None


FAMILY = HEADER + """
[schemes.fp]
arity = 2
mask = { lowest = -3, coefficients = "[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]" }
[schemes.fp.parameters.w]
"""


def test_a_reading_of_the_same_scheme_inherits_the_claims_parameters(tmp_path):
    # at w = 1/16 the family is DD4: support size 6 (both readings about that member)
    text = FAMILY + """
[[claims]]
id = "c"
kind = "support-size"
scheme = "fp"
location = "here"
quote = "q"
stated = { size = 6 }
at = { w = "1/16" }
reading = "size"
[[claims.readings]]
name = "mask"
kind = "mask-support"
stated = { lower = -3, upper = 3 }
"""
    (result,) = audit_toml(tmp_path, text)
    assert result.verdict.value == "verified"
    path = tmp_path / "t.toml"
    (claim,) = load_paper(path).claims
    assert dict(claim.readings[0].claim.at) == dict(claim.at)


def test_strict_checks_the_readings_too(tmp_path):
    path = tmp_path / "t.toml"
    path.write_text(TWO_READINGS + """
[[claims.readings]]
name = "half"
kind = "mask"
stated = { difference = 1, coefficients = "[-1, 1, 8, 8, 1, -1]/16", times = "1/2" }
""")
    assert main(["check", str(path), "--quiet", "--strict"]) == 2


@pytest.mark.parametrize("text, match", [
    (TWO_READINGS + '[[claims.readings]]\nname = "the size of the basic limit function\'s support"\n'
     'stated = { size = 6 }\n', "must differ"),
    (TIMES + 'interpretation = "  "\n', "empty"),
])
def test_bad_readings_and_interpretations(tmp_path, text, match):
    path = tmp_path / "t.toml"
    path.write_text(text)
    with pytest.raises(InputError, match=match):
        load_paper(path)


def test_the_baseline_gates_each_reading(tmp_path):
    from verify.analysis.stationary import Budget
    from verify.claims.engine import audit
    from verify.render.json_out import document, verdict_map
    path = tmp_path / "t.toml"
    path.write_text(TWO_READINGS)
    doc = document([audit(load_paper(path))], Budget())
    assert verdict_map(doc) == {"t/supp": "verified",
                                "t/supp#the mask's support, as the paper's Definition 1 says": "refuted"}
