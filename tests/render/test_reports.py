"""Golden tests of the rendered outputs (regenerate with ``pytest --update-golden``)."""
from pathlib import Path

from verify.analysis.stationary import Budget
from verify.claims.engine import audit
from verify.core.loader import load_paper
from verify.render.html import summary_html
from verify.render.json_out import document, dumps

HERE = Path(__file__).parent


def rendered():
    doc = document([audit(load_paper(HERE / "fixture.toml"))], Budget(), timing=False)
    return {"verdicts.json": dumps(doc), "summary.html": summary_html(doc)}


def test_golden_files(update_golden):
    for name, text in rendered().items():
        golden = HERE / "golden" / name
        if update_golden:
            golden.write_text(text, encoding="utf-8")
        assert text == golden.read_text(encoding="utf-8"), f"{name} differs from its golden file"


def test_html_escapes_quotes():
    assert "&lt;sic&gt; &amp; more" in rendered()["summary.html"]


def test_rendering_is_deterministic():
    assert rendered() == rendered()
