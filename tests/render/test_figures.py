"""Figures: the approximate basic limit functions against closed forms, inline SVG, PDF files."""
from pathlib import Path

import numpy as np
import pytest
from helpers import claim_toml, paper_toml, scheme_toml, write_toml

from verify.claims.engine import audit
from verify.core.loader import load_paper
from verify.render.figures import instances, limit_function, paper_figures, pdf_figures

HERE = Path(__file__).parent


def test_linear_bspline_gives_the_hat_function_exactly():
    x, y = limit_function({-1: 0.5, 0: 1.0, 1: 0.5}, 2, 6)
    assert np.allclose(y, np.maximum(0.0, 1 - np.abs(x)), atol=1e-12)


def test_chaikin_approximates_the_quadratic_bspline():
    # Chaikin [1, 3, 3, 1]/4 from index -2: phi = N_2(x + 2), the quadratic B-spline on [-2, 1]
    x, y = limit_function({-2: .25, -1: .75, 0: .75, 1: .25}, 2, 8)

    def n2(t):
        return np.where(t < 0, 0, np.where(t < 1, t * t / 2, np.where(
            t < 2, (-2 * t * t + 6 * t - 3) / 2, np.where(t < 3, (3 - t) ** 2 / 2, 0))))
    assert np.max(np.abs(y - n2(x + 2))) < 0.01
    assert x[0] == pytest.approx(-2, abs=0.01) and x[-1] == pytest.approx(1, abs=0.01)


def test_ternary_iterates_keep_unit_integral():
    # sub-mask sums 1 (each residue class sums to 1): sum_i f^k_i = 3^k, i.e. integral 1
    a = {-2: 1 / 9, -1: 1 / 3, 0: 2 / 3, 1: 7 / 9, 2: 2 / 3, 3: 1 / 3, 4: 1 / 9}   # (1+z+z^2)^3/9 shifted
    x, y = limit_function(a, 3, 4)
    assert y.sum() / 3 ** 4 == pytest.approx(1.0)


@pytest.fixture(scope="module")
def fixture_audit():
    return audit(load_paper(HERE / "fixture.toml"))


def test_figures_are_inline_svg_labelled_as_approximations_and_deterministic(fixture_audit):
    problems = []
    figs = paper_figures(fixture_audit, problems)
    assert not problems
    assert len(instances(fixture_audit.paper)) == 1
    assert len(figs) == 2                        # the limit function and the exponent profile
    svg = figs[0]["svg"]
    assert svg.startswith("<svg") and "<?xml" not in svg and "DOCTYPE" not in svg
    assert "approximat" in figs[0]["title"].lower() and "not a certified" in figs[0]["caption"]
    assert paper_figures(fixture_audit, []) == figs


def test_optimality_claims_get_an_exponent_figure_from_their_derivation(fixture_audit):
    figs = paper_figures(fixture_audit, [])
    exponent = [f for f in figs if f["title"].startswith("Hoelder exponent against w")]
    assert len(exponent) == 1
    assert exponent[0]["svg"].startswith("<svg")
    caption = exponent[0]["caption"]
    assert "Certified enclosures" in caption and "w = 1/16" in caption
    assert "floating point" in caption                       # says what the drawing is


def test_parametric_scheme_without_values_gets_no_figure(tmp_path):
    path = write_toml(tmp_path, paper_toml("p", "T", "t.txt")
                      + scheme_toml("s", mask="[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]", lowest=-3,
                                    parameters={"w": "(0, 1/8)"})
                      + claim_toml("uncheckable", '{ reason = "r" }', cid="t")
                      + claim_toml("type", '{ type = "interpolating" }', "s", 'at = { w = "1/16" }', cid="u"),
                      "p.toml")
    paper = load_paper(path)
    assert [(k, {n: str(v) for n, v in at.items()}) for k, at in instances(paper)] == [("s", {"w": "1/16"})]


def test_pdf_figures_are_written_beside_the_tex(fixture_audit, tmp_path):
    figs = pdf_figures(fixture_audit, tmp_path, [])
    assert figs and all((tmp_path / f["pdf"]).read_bytes().startswith(b"%PDF-") for f in figs)
