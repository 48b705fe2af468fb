"""Write the report files of a run: HTML index and per-paper pages, LaTeX (and PDF), figures."""
from __future__ import annotations

import time
from pathlib import Path
from typing import Callable

from .html import index_html, paper_html, report_name


def _timed(log, label, work):
    start = time.perf_counter()
    value = work()
    failed = isinstance(value, tuple) and value[0] is None        # compile_pdf's (None, why)
    if log is not None:
        log(f"  {'failed' if failed else 'wrote'} {label} ({time.perf_counter() - start:.2f} s)")
    return value


def write_reports(doc: dict, audits=(), html_index: str | None = None,
                  latex_dir: str | None = None, pdf: bool = False, figures: bool = True,
                  log: Callable[[str], None] | None = None) -> list[str]:
    """Write the reports; return the problems met (e.g. no LaTeX compiler) as lines.

    ``audits`` (the engine's PaperAudit records, same papers as ``doc``) give access to the
    masks for limit-function figures; without them only the figures drawn from the claim
    records (exponent profiles) appear, and with ``figures=False`` none.
    """
    problems: list[str] = []
    by_id = {a.paper.id: a for a in audits}
    if html_index:
        index = Path(html_index)
        index.parent.mkdir(parents=True, exist_ok=True)
        for paper in doc["papers"]:
            out = index.parent / (report_name(paper["id"]) + ".html")

            def html(paper=paper, out=out):
                figs = []
                if figures:
                    from .figures import paper_figures
                    figs = paper_figures(by_id.get(paper["id"]), problems, paper)
                out.write_text(paper_html(paper, doc.get("tool"), figs, index.name), encoding="utf-8")
            _timed(log, f"{out} with figures" if figures else str(out), html)
        _timed(log, str(index), lambda: index.write_text(index_html(doc), encoding="utf-8"))
    if latex_dir:
        from .latex import compile_pdf, paper_tex
        folder = Path(latex_dir)
        folder.mkdir(parents=True, exist_ok=True)
        for paper in doc["papers"]:
            out = folder / (report_name(paper["id"]) + ".tex")

            def latex(paper=paper, out=out):
                figs = []
                if figures:
                    from .figures import pdf_figures
                    figs = pdf_figures(by_id.get(paper["id"]), folder, problems, paper)
                out.write_text(paper_tex(paper, doc.get("tool"), figs), encoding="utf-8")
            _timed(log, f"{out} with figures" if figures else str(out), latex)
            if pdf:
                made, why = _timed(log, str(out.with_suffix(".pdf")), lambda: compile_pdf(out))
                if made is None:
                    problems.append(why)
    return problems
