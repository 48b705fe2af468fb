"""Rendered reports: golden files (regenerate with ``pytest --update-golden``), escaping,
determinism, and the HTML structure that readers and filters rely on."""
import re
from html.parser import HTMLParser
from pathlib import Path

from verify.analysis.stationary import Budget
from verify.claims.engine import audit
from verify.cli import main
from verify.core.loader import load_paper
from verify.render.graph import dependencies, graph_svg
from verify.render.html import index_html, paper_html, report_name
from verify.render.json_out import document, dumps
from verify.render.latex import paper_tex

HERE = Path(__file__).parent


def fixture_doc():
    return document([audit(load_paper(HERE / "fixture.toml"))], Budget(), timing=False)


def rendered():
    doc = fixture_doc()
    paper = doc["papers"][0]
    return {"verdicts.json": dumps(doc), "index.html": index_html(doc),
            "fixture.html": paper_html(paper, doc["tool"]),
            "fixture.tex": paper_tex(paper, doc["tool"])}


def test_golden_files(update_golden):
    for name, text in rendered().items():
        golden = HERE / "golden" / name
        if update_golden:
            golden.write_text(text, encoding="utf-8")
        assert text == golden.read_text(encoding="utf-8"), f"{name} differs from its golden file"


def test_html_escapes_quotes():
    page = rendered()["fixture.html"]
    assert "&lt;sic&gt; &amp; more" in page and "<sic>" not in page


def test_rendering_is_deterministic():
    assert rendered() == rendered()


class Outline(HTMLParser):
    """Tags with their attributes, and whether every opened element was closed."""
    VOID = {"meta", "br", "input", "img", "link", "hr", "rect", "line", "path", "stop"}

    def __init__(self):
        super().__init__()
        self.tags, self.stack, self.errors = [], [], []

    def handle_starttag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))
        if tag not in self.VOID:
            self.stack.append(tag)

    def handle_startendtag(self, tag, attrs):
        self.tags.append((tag, dict(attrs)))

    def handle_endtag(self, tag):
        if tag in self.VOID:
            return
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"</{tag}> closes {self.stack[-1:] or 'nothing'}")
        else:
            self.stack.pop()


def outline(html):
    parser = Outline()
    parser.feed(html)
    parser.close()
    assert not parser.errors and not parser.stack, (parser.errors, parser.stack)
    return parser.tags


def test_paper_report_shows_every_claim_with_its_verdict_badge():
    doc = fixture_doc()
    paper = doc["papers"][0]
    tags = outline(paper_html(paper, doc["tool"]))
    articles = [a for t, a in tags if t == "article"]
    assert [a["id"] for a in articles] == [f"claim-{c['id']}" for c in paper["claims"]]
    assert [a["data-verdict"] for a in articles] == [c["verdict"] for c in paper["claims"]]
    badges = [a["class"] for t, a in tags if t == "span" and "badge" in a.get("class", "")]
    for c in paper["claims"]:
        assert f"badge verdict-{c['verdict']}" in badges
    # evidence is expandable: one <details> per claim that has evidence
    assert sum(t == "details" for t, _ in tags) == sum(bool(c["evidence"]) for c in paper["claims"])


def test_no_external_resources():
    for name, page in rendered().items():
        if name.endswith(".html"):
            for tag, attrs in outline(page):
                for key in ("src", "href"):
                    value = attrs.get(key) or ""
                    assert not re.match(r"(https?:)?//", value), (name, tag, value)
            assert "<link" not in page


def synthetic(verdicts, edges, rests=None):
    """A paper record; ``rests_on`` as the engine computes it unless ``rests`` is given."""
    from verify.claims.dependencies import rests_on
    from verify.claims.verdict import Verdict
    if rests is None:
        graph = {cid: edges.get(cid, []) for cid in verdicts}
        rests = {cid: [d.record() for d in ds] for cid, ds in
                 rests_on(graph, {k: Verdict(v) for k, v in verdicts.items()}).items()}
    claims = [{"id": cid, "kind": "mask", "scheme": None, "at": {}, "domain": {}, "location": "",
               "quote": "q", "stated": {}, "derived": {}, "verdict": v, "method": "exact",
               "evidence": [], "correction": None, "depends_on": edges.get(cid, []),
               "rests_on": rests.get(cid, []), "note": ""}
              for cid, v in verdicts.items()]
    return {"id": "p", "title": "T", "authors": [], "year": None, "venue": "", "source": "",
            "file": "p.toml", "claims": claims, "facts": []}


def marked(page):
    return {a["id"][len("claim-"):] for t, a in outline(page)
            if t == "article" and a["data-rests-on"] == "1"}


def test_a_claim_resting_on_an_unsettled_claim_is_marked_with_the_chain():
    paper = synthetic({"a": "refuted", "b": "verified", "c": "verified", "d": "gap",
                       "e": "verified", "f": "verified", "g": "inconclusive", "h": "verified"},
                      {"b": ["a"], "c": ["b"], "e": ["d"], "h": ["g"]})
    deps = dependencies(paper)
    assert deps["c"]["rests_on"] == [{"id": "a", "verdict": "refuted", "via": ["b"]}]
    page = paper_html(paper)
    assert marked(page) == {"b", "c", "e", "h"}
    assert ('<dt>rests on</dt><dd><span class="rests-on r-refuted">refuted claim '
            '<a href="#claim-a">a</a> (via <a href="#claim-b">b</a>)</span></dd>') in page
    assert ('<span class="rests-on r-inconclusive">inconclusive claim <a href="#claim-g">g</a>'
            '</span>') in page
    assert 'title="rests on refuted claim a (via b)">rests on refuted claim</span>' in page
    assert "4 claims rest on a refuted, gap or inconclusive claim" in page
    assert "2 on a refuted claim, 1 on a gap claim, 1 on an inconclusive claim" in page
    assert 'id="only-rests-on"' in page
    svg = graph_svg(paper)
    assert "<title>c: verified; rests on refuted claim a (via b)</title>" in svg
    assert svg.count('stroke-dasharray="5 3"') == 4
    index = index_html({"papers": [paper], "summary": {"claims": 8, "verdicts": {}}, "tool": {}})
    assert "4 of them rest on a refuted, gap or inconclusive claim" in index
    assert '<td class="rests-count">4 (refuted 2, gap 1, inconclusive 1)</td>' in index


def test_render_reads_rests_on_and_never_recomputes_it():
    # depends_on reaches a refuted claim, but the record says nothing: nothing is marked
    paper = synthetic({"a": "refuted", "b": "verified"}, {"b": ["a"]}, rests={})
    assert marked(paper_html(paper)) == set() and 'class="rests-on' not in paper_html(paper)
    assert "rest on" not in paper_tex(paper) and r"rests on \restson" not in paper_tex(paper)
    # and a record's entry is shown as it is, whatever depends_on says
    paper = synthetic({"a": "verified", "b": "verified"}, {},
                      rests={"b": [{"id": "a", "verdict": "gap", "via": ["x", "y"]}]})
    page = paper_html(paper)
    assert marked(page) == {"b"}
    assert ('gap claim <a href="#claim-a">a</a> (via <a href="#claim-x">x</a> → '
            '<a href="#claim-y">y</a>)') in page
    tex_source = paper_tex(paper)
    assert r"\item[Rests on] \restson{gap} claim \hyperlink{claim1}{a} (via x $\to$ y)" in tex_source
    assert r"rests on \restson{gap} claim}" in tex_source       # the claim's heading line


def test_unknown_dependency_is_shown_not_fatal():
    paper = synthetic({"a": "verified"}, {"a": ["ghost"]})
    assert "ghost (no such claim)" in paper_html(paper)


def test_index_links_every_paper_report_and_counts_its_verdicts():
    doc = fixture_doc()
    tags = outline(index_html(doc))
    links = [a["href"] for t, a in tags if t == "a"]
    assert links == [report_name(p["id"]) + ".html" for p in doc["papers"]]
    paper = doc["papers"][0]
    page = index_html(doc)
    for v in {c["verdict"] for c in paper["claims"]}:
        n = sum(c["verdict"] == v for c in paper["claims"])
        assert f'<span class="badge verdict-{v}">{v} {n}</span>' in page


def test_report_names_are_file_safe_and_never_the_index():
    assert report_name("ko2007") == "ko2007"
    assert report_name("index") == "index-paper"
    assert "/" not in report_name("../x/y") and not report_name("../x").startswith(".")


def test_check_writes_index_and_paper_reports(tmp_path, capsys):
    index = tmp_path / "out" / "index.html"
    assert main(["check", str(HERE / "fixture.toml"), "--html", str(index)]) == 0
    err = capsys.readouterr().err
    assert (tmp_path / "out" / "fixture.html").exists() and index.exists()
    assert "fixture.html" in err                      # rendering shows progress too
    assert main(["check", "--quiet", str(HERE / "fixture.toml"), "--html", str(index)]) == 0
    assert capsys.readouterr().err == ""


def test_report_command_renders_from_the_json_alone(tmp_path, capsys):
    verdicts = tmp_path / "verdicts.json"
    assert main(["check", "--quiet", "--no-timing", str(HERE / "fixture.toml"),
                 "--json", str(verdicts)]) == 0
    out = tmp_path / "r"
    assert main(["report", "--quiet", str(verdicts), "--html", str(out / "index.html"),
                 "--latex", str(out), "--junit", str(out / "junit.xml")]) == 0
    doc = fixture_doc()
    page = (out / "fixture.html").read_text(encoding="utf-8")
    # from the JSON alone: the same page as from the engine, without limit-function figures
    # but with the exponent profile, which the claim record carries
    from verify.render.figures import paper_figures
    figs = paper_figures(None, [], doc["papers"][0])
    assert [f["title"] for f in figs] == ["Hoelder exponent against w (smoothest)"]
    assert page == paper_html(doc["papers"][0], doc["tool"], figs)
    assert (out / "fixture.tex").exists() and (out / "junit.xml").exists()


def test_report_command_rejects_other_json(tmp_path, capsys):
    bad = tmp_path / "x.json"
    bad.write_text("[1, 2]")
    assert main(["report", str(bad), "--html", str(tmp_path / "i.html")]) == 2
    assert "not a verdicts file" in capsys.readouterr().err


def test_json_round_trip_through_report_gives_identical_html(tmp_path):
    """check --html and report --html (from check's --json) write the same index, and the
    same paper pages except for the limit-function figures that only the masks can give."""
    scheme = tmp_path / "chain.toml"
    scheme.write_text((HERE / "fixture.toml").read_text(encoding="utf-8").replace(
        'stated = { size = 5 }', 'stated = { size = 5 }\ndepends_on = ["order"]'))
    first, second = tmp_path / "check", tmp_path / "report"
    verdicts = tmp_path / "verdicts.json"
    assert main(["check", "--quiet", "--no-timing", str(scheme), "--json", str(verdicts),
                 "--html", str(first / "index.html")]) == 0
    assert main(["report", "--quiet", str(verdicts), "--html", str(second / "index.html")]) == 0
    import json
    doc = json.loads(verdicts.read_text(encoding="utf-8"))
    claims = {c["id"]: c for c in doc["papers"][0]["claims"]}
    v = claims["c2"]["verdict"]                       # DD4 is not C^2: gap or refuted
    assert v in ("gap", "refuted")
    assert claims["size"]["rests_on"] == [{"id": "c2", "verdict": v, "via": ["order"]}]
    assert (first / "index.html").read_text() == (second / "index.html").read_text()

    def without_limit_figures(page):
        return re.sub(r'<figure class="figure" id="figure-\d+">.*?</figure>\n', "", page,
                      flags=re.S)
    one, two = ((d / "fixture.html").read_text(encoding="utf-8") for d in (first, second))
    assert without_limit_figures(one) == without_limit_figures(two)
    assert (f'{v} claim <a href="#claim-c2">c2</a> (via <a href="#claim-order">order</a>)'
            in two)
    # and rendering the parsed JSON equals rendering the engine's record
    assert paper_html(doc["papers"][0], doc["tool"]) == paper_html(
        json.loads(dumps(doc))["papers"][0], doc["tool"])
