"""The reports in a real browser: headless Chromium opens the index and a paper report served
from localhost, with no console message at all (errors included), the filter script run,
badges and figures in the DOM, and a screenshot taken.  Skipped when Chromium is absent."""
import functools
import re
import shutil
import subprocess
import threading
from http.server import SimpleHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

import pytest

from verify.cli import main

HERE = Path(__file__).parent
CHROMIUM = next((p for p in ("/usr/bin/chromium", shutil.which("chromium") or "",
                             shutil.which("chromium-browser") or "") if p and Path(p).exists()), None)
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="chromium not installed "
                                "(apt-get install chromium): browser test of the reports skipped")
CONSOLE = re.compile(r":CONSOLE[:(]")


class Quiet(SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """Reports of the fixture paper (with figures) served on 127.0.0.1 at a free port."""
    root = tmp_path_factory.mktemp("reports")
    assert main(["check", "--quiet", str(HERE / "fixture.toml"), "--html",
                 str(root / "index.html")]) == 0
    server = ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(root)))
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}", root
    server.shutdown()
    server.server_close()


def chromium(tmp_path, url, *extra):
    """(stdout, console lines) of one headless run."""
    done = subprocess.run(
        [CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
         "--no-first-run", "--disable-background-networking", "--disable-component-update",
         "--disable-sync", f"--user-data-dir={tmp_path / 'profile'}", "--enable-logging=stderr",
         "--v=0", *extra, url],
        capture_output=True, text=True, errors="replace", timeout=120, stdin=subprocess.DEVNULL)
    return done.stdout, [line for line in done.stderr.splitlines() if CONSOLE.search(line)]


def test_console_capture_works(tmp_path, site):
    # the check below is only worth something if a console error would be seen
    base, root = site
    (root / "broken.html").write_text("<!DOCTYPE html><script>console.error('boom'); nope();"
                                      "</script>", encoding="utf-8")
    _, console = chromium(tmp_path, f"{base}/broken.html", "--dump-dom")
    assert any("boom" in line for line in console) and any("nope" in line for line in console)


def test_index_renders_without_console_messages(tmp_path, site):
    base, _ = site
    dom, console = chromium(tmp_path, f"{base}/index.html", "--dump-dom")
    assert console == []
    assert 'href="fixture.html"' in dom and 'class="badge verdict-' in dom


def test_paper_report_runs_its_script_and_shows_badges_and_figures(tmp_path, site):
    base, _ = site
    dom, console = chromium(tmp_path, f"{base}/fixture.html", "--dump-dom")
    assert console == []
    claims = re.findall(r'<article class="claim[^"]*" id="claim-([^"]+)"', dom)
    assert claims                                          # every claim is there ...
    assert len(re.findall(r'<span class="badge verdict-\w+">\w+</span>', dom)) >= len(claims)
    assert re.search(r'id="shown">%d shown<' % len(claims), dom)   # ... and the filter script ran
    assert dom.count("<svg") >= 2                          # a limit function and the graph
    assert 'class="depgraph"' in dom and "<details>" in dom


def test_screenshot(tmp_path, site):
    base, _ = site
    shot = tmp_path / "report.png"
    _, console = chromium(tmp_path, f"{base}/fixture.html", f"--screenshot={shot}",
                          "--window-size=1200,1600", "--hide-scrollbars")
    assert console == []
    data = shot.read_bytes()
    assert data.startswith(b"\x89PNG") and len(data) > 10_000       # not a blank page
