"""Every quote in schemes/*.toml occurs verbatim in the paper's text (whitespace aside).

Fragments of one quote are separated by ' [...] '.  The papers live in ../shared/papers
beside the repository.
"""
import re
from pathlib import Path

import pytest

from verify.core.loader import load_paper

ROOT = Path(__file__).resolve().parents[2]
PAPERS = ROOT.parent / "shared" / "papers"
FILES = sorted((ROOT / "schemes").glob("*.toml"))


def normalise(text: str) -> str:
    return re.sub(r"\s+", " ", text).strip()


@pytest.mark.parametrize("path", FILES, ids=[p.name for p in FILES])
def test_quotes_are_verbatim(path):
    paper = load_paper(path)
    source = PAPERS / paper.source
    if not source.exists():
        pytest.skip(f"paper text {source} not available")
    text = normalise(source.read_text(encoding="utf-8"))
    missing = [c.id for c in paper.claims
               if not all(normalise(f) in text for f in c.quote.split(" [...] "))]
    assert not missing, f"quotes not found verbatim: {missing}"


@pytest.mark.parametrize("path", FILES, ids=[p.name for p in FILES])
def test_scheme_files_name_their_source(path):
    assert load_paper(path).source.endswith(".txt")
