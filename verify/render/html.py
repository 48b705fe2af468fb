"""A simple self-contained HTML summary of the verdicts (no network at view time)."""
from __future__ import annotations

import jinja2

_ENV = jinja2.Environment(loader=jinja2.PackageLoader("verify.render", "templates"),
                          autoescape=jinja2.select_autoescape(["html", "j2"]),
                          keep_trailing_newline=True)


def summary_html(doc: dict) -> str:
    return _ENV.get_template("summary.html.j2").render(papers=doc["papers"], summary=doc["summary"])
