"""LaTeX reports: TeX-special characters from the data are escaped; a PDF with pages is made
where pdflatex exists (skipped, saying so, where it does not)."""
import re
import shutil
from pathlib import Path

import pytest

from verify.analysis.stationary import Budget
from verify.claims.engine import audit
from verify.cli import main
from verify.core.loader import load_paper
from verify.render.json_out import document
from verify.render.latex import compile_pdf, paper_tex, tex

HERE = Path(__file__).parent
HOSTILE = r"50% {a} & $x^2$ #1 ~ _ \input{/etc/passwd} \\ < > | " + '"q"'


def fixture_doc():
    return document([audit(load_paper(HERE / "fixture.toml"))], Budget(), timing=False)


def test_every_special_character_is_escaped():
    out = tex(HOSTILE)
    # no unescaped special character survives: each is preceded by a backslash or is a command
    stripped = re.sub(r"\\(textbackslash|textasciicircum|textasciitilde|textless|textgreater|"
                      r"textbar|ttfamily|char34)\b(\{\})?|\\[{}$&#_%]", "", out)
    assert not re.search(r"[\\{}$&#^_%~]", stripped.replace("{", "").replace("}", "")), stripped
    assert r"\input" not in out.replace(r"\textbackslash{}input", "")


def test_non_ascii_never_reaches_tex_raw():
    assert all(ord(ch) < 128 for ch in tex("\u03d5 \u2264 \u2603 \u00e9"))
    assert "[U+2603]" in tex("\u2603")


def test_the_report_holds_every_claim_escaped():
    doc = fixture_doc()
    paper = doc["papers"][0]
    source = paper_tex(paper, doc["tool"])
    for c in paper["claims"]:
        assert tex(c["quote"]) in source and tex(c["id"]) in source
    assert "$C^2$" not in source                        # the quote's TeX is text, not mathematics
    assert source.count(r"\begin{") == source.count(r"\end{")


def test_hostile_text_in_a_claim_compiles(tmp_path):
    if shutil.which("pdflatex") is None:
        pytest.skip("pdflatex not installed (apt-get install texlive-latex-base "
                    "texlive-latex-recommended latexmk): PDF compilation not tested")
    doc = fixture_doc()
    paper = doc["papers"][0]
    paper["claims"][0]["quote"] = HOSTILE
    paper["claims"][0]["evidence"] = [HOSTILE, "\u03d5 \u2603"]
    path = tmp_path / "hostile.tex"
    path.write_text(paper_tex(paper, doc["tool"]), encoding="utf-8")
    pdf, why = compile_pdf(path)
    assert pdf is not None, why


def pdf_pages(pdf: Path) -> int:
    """Pages of a PDF: its page objects, also those in compressed object streams."""
    import zlib
    data = pdf.read_bytes()
    assert data.startswith(b"%PDF-") and data.rstrip().endswith(b"%%EOF")
    chunks = [data]
    for stream in re.findall(rb"stream\r?\n(.*?)endstream", data, re.S):
        try:
            chunks.append(zlib.decompress(stream))
        except zlib.error:
            pass
    return sum(len(re.findall(rb"/Type\s*/Page(?![a-zA-Z])", c)) for c in chunks)


def test_check_makes_a_pdf_with_pages(tmp_path, capsys):
    if shutil.which("pdflatex") is None:
        pytest.skip("pdflatex not installed (apt-get install texlive-latex-base "
                    "texlive-latex-recommended latexmk): PDF compilation not tested")
    assert main(["check", "--quiet", str(HERE / "fixture.toml"), "--latex", str(tmp_path),
                 "--pdf"]) == 0
    assert capsys.readouterr().err == ""
    pdf = tmp_path / "fixture.pdf"
    assert pdf.exists() and pdf_pages(pdf) >= 1


def test_without_a_compiler_tex_is_written_and_the_run_says_so(tmp_path, capsys, monkeypatch):
    monkeypatch.setattr(shutil, "which", lambda name: None)
    assert main(["check", "--quiet", str(HERE / "fixture.toml"), "--latex", str(tmp_path),
                 "--pdf"]) == 0
    assert (tmp_path / "fixture.tex").exists() and not (tmp_path / "fixture.pdf").exists()
    assert "no pdflatex found" in capsys.readouterr().err


def test_pdf_needs_latex(capsys):
    assert main(["check", str(HERE / "fixture.toml"), "--pdf"]) == 2
