"""The template kind of docs/kinds.md, registered for these tests only: it parses, checks, and
rejects bad input the way every kind must (the docs' code block is this file's template)."""
# --- template start
from dataclasses import dataclass

from verify.claims.base import Kind, Stated, refuted, verified


@dataclass(frozen=True)
class MaskLengthStated(Stated):
    length: int                       # the number of coefficients from the first nonzero one


class MaskLengthKind(Kind):           # in a kind module: decorate with @register
    """'The mask has n coefficients': a_lo .. a_hi, both nonzero."""
    name = "mask-length"
    summary = "the number of coefficients of the mask, from the first to the last nonzero one"

    def parse(self, reader, claim, scheme, paper):
        # the only place that reads the stated fields; bad input raises InputError (exit 2)
        return MaskLengthStated(reader.integer("length", minimum=1))

    def check(self, ctx, stated: MaskLengthStated):
        # ask the facade, map its answer to a verdict with the evidence and the correction
        lo, hi = ctx.analysis().mask_support
        length = hi - lo + 1
        info = {"length": length}
        evidence = [f"the nonzero coefficients of a run from a_{lo} to a_{hi}: {length} coefficients"]
        if length == stated.length:
            return verified(info, evidence)
        return refuted(info, evidence, f"the mask has {length} coefficients")
# --- template end

import re  # noqa: E402  (the template above is the block docs/kinds.md shows)
from pathlib import Path  # noqa: E402

import pytest  # noqa: E402
from helpers import audit_toml, claim_toml, input_error, paper_toml, scheme_toml, write_toml  # noqa: E402

from verify.claims.base import KINDS  # noqa: E402

DOC = Path(__file__).resolve().parents[3] / "docs" / "kinds.md"

HEADER = paper_toml("t", "T", "t.pdf") + scheme_toml("cubic", symbol="(1 + z)^4/(8*z^2)")


@pytest.fixture(autouse=True)
def mask_length_kind(monkeypatch):
    monkeypatch.setitem(KINDS, "mask-length", MaskLengthKind())


def audit_text(tmp_path, stated: str):
    return audit_toml(tmp_path, HEADER + claim_toml("mask-length", stated, "cubic"))[0]


def test_the_docs_show_this_template():
    block = re.search(r"^```python\n(.*?)^```", DOC.read_text(encoding="utf-8"), re.S | re.M)
    source = Path(__file__).read_text(encoding="utf-8")
    template = source.split("# --- template start\n")[1].split("# --- template end\n")[0]
    assert block is not None and block.group(1) == template


def test_a_true_statement_is_verified(tmp_path):
    result = audit_text(tmp_path, "{ length = 5 }")
    assert result.verdict.value == "verified" and result.derived == {"length": 5}


def test_a_false_statement_is_refuted_with_the_correction(tmp_path):
    result = audit_text(tmp_path, "{ length = 4 }")
    assert result.verdict.value == "refuted" and result.correction == "the mask has 5 coefficients"


def test_parse_returns_a_frozen_record(tmp_path):
    import dataclasses

    from verify.claims.engine import prepare
    from verify.core.loader import load_paper
    path = write_toml(tmp_path, HEADER + claim_toml("mask-length", "{ length = 5 }", "cubic"))
    [item] = prepare(load_paper(path))
    assert item.stated == MaskLengthStated(5) and item.stated.length == 5
    with pytest.raises(dataclasses.FrozenInstanceError):
        item.stated.length = 6


@pytest.mark.parametrize("stated, field, fragment", [
    pytest.param("{ }", "stated.length", "", id="missing"),
    pytest.param("{ length = 0 }", "stated.length", ">= 1", id="below-minimum"),
    pytest.param('{ length = "five" }', "stated.length", "", id="not-an-integer"),
    pytest.param("{ length = 5, size = 2 }", "stated", "size", id="unknown-field"),
])
def test_bad_input_names_the_claim_and_the_field(tmp_path, stated, field, fragment):
    message = str(input_error(tmp_path, HEADER + claim_toml("mask-length", stated, "cubic")))
    assert "claim c" in message and field in message and fragment in message
