"""Figures of a paper's stationary schemes: approximate basic limit functions.

The basic limit function phi of a scheme with mask a and arity m satisfies
phi = sum_i a_i phi(m . - i); k steps of subdivision of the delta sequence,
f^{k+1}_i = sum_j a_{i - m j} f^k_j, give values f^k_i close to phi(i / m^k) for a
convergent scheme.  The figures use the exact mask rounded to floats (subdivided by
:mod:`verify.analysis.subdivide`) and say so: they illustrate, no verdict rests on them.
Schemes are taken through the loader's Scheme (``laurent``) for every instance the claims
fix (no free parameters, or the claim's ``at``); anything that has no such exact stationary
mask (e.g. a level-dependent scheme) is skipped.
"""
from __future__ import annotations

import io
import math
import re
import textwrap
from pathlib import Path

from ..analysis.subdivide import subdivide_to

MAX_FIGURES = 8            # per paper: the first instances, in the order the claims name them
TARGET_POINTS = 128        # subdivide until m^k >= this (k = 7 binary, 5 ternary)
PLOT_DPS = 20              # decimal digits of the subdivision; the plot rounds to floats
_RC = {"svg.hashsalt": "subdivision-verify", "svg.fonttype": "none",
       "font.size": 9, "axes.titlesize": 9}


def instances(paper) -> list[tuple[str, dict]]:
    """(scheme key, parameter values) of each scheme instance a claim is about, deduplicated."""
    found, seen = [], set()
    for claim in paper.claims:
        scheme = paper.schemes.get(claim.scheme) if claim.scheme else None
        if scheme is None or claim.domain:
            continue
        at = {k: v for k, v in claim.at.items() if k in scheme.parameters}
        if set(at) != set(scheme.parameters):
            continue
        key = (scheme.key, tuple(sorted((k, str(v)) for k, v in at.items())))
        if key not in seen:
            seen.add(key)
            found.append((scheme.key, at))
    return found[:MAX_FIGURES]


def limit_function(coefficients: dict, m: int, steps: int):
    """(x, y) as float arrays, for plotting: f^steps of the delta sequence at the points
    i / m^steps, by :func:`verify.analysis.subdivide.subdivide_to` (mpmath, then rounded to
    floats; illustration only)."""
    import numpy as np
    seq = subdivide_to([coefficients] * steps, m, dps=PLOT_DPS)
    x = np.array([float(v) for v in seq.points()])
    return x, np.array([float(v) for v in seq.values])


def _figure(scheme, at):
    from matplotlib.figure import Figure
    a = scheme.laurent(at)
    m = scheme.arity
    steps = max(1, math.ceil(math.log(TARGET_POINTS) / math.log(m)))
    x, y = limit_function({i: int(c.p) / int(c.q) for i, c in a.terms().items()}, m, steps)
    import numpy as np
    if not np.all(np.isfinite(y)):
        raise ArithmeticError("the iterates overflow")
    params = ", ".join(f"{k} = {v}" for k, v in sorted(at.items()))
    label = scheme.name + (f" ({params})" if params else "")
    fig = Figure(figsize=(6.5, 2.8))
    ax = fig.add_subplot()
    ax.plot(x, y, lw=1.2, color="#1565c0")
    ax.axhline(0, color="#999", lw=0.6)
    ax.grid(True, lw=0.3)
    ax.set_xlabel("x")
    ax.set_title("\n".join(textwrap.wrap(f"{label}: basic limit function, approximated by "
                                          f"{steps} subdivision steps of delta", 90)))
    fig.tight_layout()
    title = f"Basic limit function of {label} (approximation)"
    caption = (f"Approximation, not a certified result: {steps} steps of subdivision of the delta "
               f"sequence with the exact mask rounded to floats (arity {m}), plotted at the "
               f"points i/{m}^{steps}.")
    return fig, title, caption


def exponent_profiles(claims: list[dict]) -> list[dict]:
    """JSON claim records of the optimality claims whose derivation sampled the exponent."""
    return [c for c in claims if c.get("kind") == "optimal-parameter"
            and (c.get("derived") or {}).get("profile")]


def _exponent_figure(record: dict):
    """Rioul's exponent against the parameter: certified enclosures at the sampled values and
    the pieces on which the covering bounds it by the value at the claimed optimum."""
    from matplotlib.figure import Figure
    name, value = record["stated"]["parameter"], record["stated"]["value"]
    derived = record["derived"]
    rows = [(float(_fraction(t)), float(lo), float(hi)) for t, lo, hi in derived["profile"]]
    xs = [r[0] for r in rows]
    fig = Figure(figsize=(6.5, 2.8))
    ax = fig.add_subplot()
    ax.vlines(xs, [r[1] for r in rows], [r[2] for r in rows], color="#1565c0", lw=2)
    ax.plot(xs, [(r[1] + r[2]) / 2 for r in rows], ".", color="#1565c0", ms=3,
            label="certified enclosure at a sampled value")
    best = next((r for r in rows if abs(r[0] - float(_fraction(str(value)))) < 1e-15), None)
    covering = derived.get("covering") or {}
    if best is not None:
        ax.axhline(best[2], color="#c62828", lw=0.8, ls="--",
                   label=f"exponent at {name} = {value}")
        for lo, hi, *_ in covering.get("pieces", ()):
            ax.axvspan(float(_fraction(lo)), float(_fraction(hi)), color="#2e7d32", alpha=0.08, lw=0)
        for lo, hi in covering.get("not_covered", ()):
            ax.axvspan(float(_fraction(lo)), float(_fraction(hi)), color="#ef6c00", alpha=0.25, lw=0)
    ax.axvline(float(_fraction(str(value))), color="#c62828", lw=0.6)
    ax.grid(True, lw=0.3)
    ax.set_xlabel(name)
    ax.set_ylabel("Hoelder exponent")
    ax.legend(loc="best", fontsize=7, frameon=False)
    ax.set_title(f"{record['id']}: Rioul's Hoelder exponent against {name}")
    fig.tight_layout()
    pieces = len(covering.get("pieces", ()))
    title = f"Hoelder exponent against {name} ({record['id']})"
    caption = (f"Certified enclosures of Rioul's exponent at {len(rows)} parameter values (bars); "
               f"shaded green: {pieces} piece(s) on which the exponent is certified not to exceed "
               f"its value at {name} = {value} (dashed)"
               + ("; orange: pieces the covering did not close" if covering.get("not_covered") else "")
               + ". Plotted in floating point from the certified values.")
    return fig, title, caption


def _fraction(text: str):
    from fractions import Fraction
    return Fraction(text)


def _render(audit, record, problems, save):
    """Limit functions from the audit's masks (none without an audit), exponent profiles
    from the claim records' derivations (so `report` draws them from the JSON alone)."""
    from matplotlib import rc_context
    out = []
    if audit is not None:
        paper = audit.paper
        for n, (key, at) in enumerate(instances(paper), start=1):
            scheme = paper.schemes[key]
            if not scheme.is_stationary:
                continue                  # no single mask; level-k figures are not drawn yet
            try:
                with rc_context(_RC):
                    fig, title, caption = _figure(scheme, at)
                    out.append(dict(save(fig, n), title=title, caption=caption))
            except (AttributeError, TypeError, KeyError):
                continue                  # not an exact stationary mask: nothing to draw
            except (ValueError, ArithmeticError) as err:
                problems.append(f"{paper.file}: figure of scheme {key} skipped: {err}")
    if record is None:
        from .json_out import claim_record
        claims = [claim_record(o, timing=False) for o in audit.outcomes] if audit else []
        where = audit.paper.file if audit else "?"
    else:
        claims, where = record["claims"], record.get("file", record["id"])
    for n, claim in enumerate(exponent_profiles(claims), start=len(out) + 1):
        try:
            with rc_context(_RC):
                fig, title, caption = _exponent_figure(claim)
                out.append(dict(save(fig, n), title=title, caption=caption))
        except (ValueError, ArithmeticError, KeyError, TypeError, ZeroDivisionError) as err:
            problems.append(f"{where}: exponent figure of claim {claim.get('id')} skipped: {err}")
    return out


def paper_figures(audit, problems: list[str], record: dict | None = None) -> list[dict]:
    """[{"title", "caption", "svg"}]: SVG text to inline in the HTML report.  ``audit`` may
    be None (rendering from JSON): then only the figures the claim records carry."""
    def save(fig, n):
        buf = io.StringIO()
        fig.savefig(buf, format="svg", metadata={"Date": None})
        svg = buf.getvalue()
        svg = svg[svg.index("<svg"):]                   # drop the XML prolog and DOCTYPE
        return {"svg": re.sub(r"<metadata>.*?</metadata>\s*", "", svg, flags=re.S)}
    return _render(audit, record, problems, save)


def pdf_figures(audit, folder: Path, problems: list[str], record: dict | None = None) -> list[dict]:
    """[{"title", "caption", "pdf"}]: PDF files under folder/figures for the LaTeX report."""
    from .html import report_name
    stem = report_name(record["id"] if record is not None else audit.paper.id)

    def save(fig, n):
        rel = f"figures/{stem}-figure-{n}.pdf"
        (Path(folder) / "figures").mkdir(parents=True, exist_ok=True)
        fig.savefig(Path(folder) / rel, format="pdf", metadata={"CreationDate": None})
        return {"pdf": rel}
    return _render(audit, record, problems, save)
