"""Command line: ``subdivision-verify check | analyze | report | kinds`` (also ``python -m verify``).

Exit status: 0 success; 1 verdicts differ from the baseline (or --strict and a claim is
not verified); 2 bad input (one line naming file, claim and field); 3 internal error.
"""
from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import __version__
from .analysis.stationary import Budget

EXIT_OK, EXIT_DIFFERS, EXIT_INPUT, EXIT_INTERNAL = 0, 1, 2, 3


def _budget(args) -> Budget:
    return Budget(max_steps=args.max_steps, max_word_length=args.max_word_length,
                  max_class=args.max_class)


def _add_budget(p):
    g = p.add_argument_group("budget (reaching it gives 'inconclusive', never a guess)")
    g.add_argument("--max-steps", type=int, default=10, metavar="L",
                   help="largest L tried in ||((1/m) S_n)^L|| < 1 (default 10)")
    g.add_argument("--max-word-length", type=int, default=6, metavar="N",
                   help="longest product of transition matrices tried for a certified lower "
                        "bound on the joint spectral radius (default 6)")
    g.add_argument("--max-class", type=int, default=16, metavar="K",
                   help="highest C^k the smoothness search tries to certify (default 16)")


def build_parser() -> argparse.ArgumentParser:
    """Every subcommand and option in one declarative list (long, but one add_argument per
    option and its --help text: split up, the help would be scattered)."""
    parser = argparse.ArgumentParser(
        prog="subdivision-verify",
        description="Re-derive the claims of papers on subdivision schemes from their masks "
                    "and compare them with what the papers state.",
        epilog="Exit status: 0 ok, 1 verdicts differ from the baseline (or --strict), "
               "2 bad input, 3 internal error.")
    parser.add_argument("--version", action="version", version=f"%(prog)s {__version__}")
    parser.add_argument("--debug", action="store_true", help="show tracebacks")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")

    check = sub.add_parser("check", help="check the claims of scheme files",
                           description="Check every claim of the given scheme files "
                                       "(directories: their *.toml files).")
    check.add_argument("paths", nargs="*", default=["schemes"], metavar="PATH",
                       help="scheme files or directories (default: schemes/)")
    check.add_argument("--json", metavar="FILE", help="write the verdicts as JSON")
    check.add_argument("--html", metavar="FILE",
                       help="write the HTML index to FILE and one report per paper beside it "
                            "(<paper-id>.html)")
    check.add_argument("--latex", metavar="DIR",
                       help="write one LaTeX report per paper to DIR (<paper-id>.tex)")
    check.add_argument("--pdf", action="store_true",
                       help="compile the LaTeX reports with latexmk or pdflatex (needs --latex); "
                            "without a compiler the .tex files are still written")
    check.add_argument("--junit", metavar="FILE",
                       help="write JUnit XML: a claim whose verdict differs from --baseline "
                            "is a failure; without a baseline nothing fails")
    check.add_argument("--baseline", metavar="FILE",
                       help="compare verdicts with this baseline; exit 1 and print the "
                            "difference when they differ")
    check.add_argument("--update-baseline", action="store_true",
                       help="write the current verdicts to --baseline instead of comparing")
    check.add_argument("--strict", action="store_true",
                       help="exit 1 when any claim is not verified, and refuse (exit 2) a claim "
                            "or reading whose stated fields depart from the printed object in a "
                            "way its kind can see (so far: a mask claim's 'times') without an "
                            "'interpretation'; other departures (a retargeted difference scheme, "
                            "a parameter value) only a reader of the quote can see")
    check.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    check.add_argument("--no-timing", action="store_true",
                       help="leave 'seconds' out of the JSON (byte-identical reruns)")
    check.add_argument("--debug", action="store_true", default=argparse.SUPPRESS, help="show tracebacks")
    check.add_argument("--jobs", type=int, default=1, metavar="N",
                       help="check the claims in N worker processes (default 1); the outputs "
                            "are the same as with 1, in the same order (progress lines come "
                            "as claims finish)")
    _add_budget(check)
    check.add_argument("--max-seconds-per-claim", type=float, default=120.0, metavar="S",
                       help="wall-clock limit of one claim; a claim that reaches it is "
                            "'inconclusive' (default 120; POSIX only, no limit elsewhere)")

    analyze = sub.add_parser("analyze", help="full analysis of one mask typed on the command line",
                             description="Analyse a stationary mask: sub-mask sums, smoothing "
                                         "factors, difference masks and norms, smoothness, "
                                         "support, reproduction, approximation order.",
                             epilog='Examples: analyze --arity 2 --lowest -3 --mask '
                                    '"[-1, 0, 9, 16, 9, 0, -1]/16"   |   analyze --arity 2 '
                                    '--mask "(1 + z)^4/(8*z^2)"   |   analyze --arity 2 --lowest -3 '
                                    '--mask "[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]" --parameter w '
                                    '--interval "(0, 1/8)" [--optimum 1/16]')
    analyze.add_argument("--arity", type=int, required=True, metavar="M", help="arity m >= 2")
    analyze.add_argument("--mask", required=True, metavar="EXPR",
                         help="a coefficient list such as \"[1, 3, 3, 1]/4\" (with --lowest) "
                              "or a Laurent polynomial in z; one that starts with '-' is written "
                              "--mask=\"-z^-1 + ...\"")
    analyze.add_argument("--lowest", type=int, metavar="I",
                         help="index of the first coefficient of a list (default: centred)")
    analyze.add_argument("--parameter", metavar="NAME",
                         help="the mask is a polynomial in this parameter; needs --interval")
    analyze.add_argument("--interval", metavar="RANGE",
                         help="parameter range such as \"(0, 1/50)\": prints the certified "
                              "smoothness range of the family")
    analyze.add_argument("--optimum", metavar="VALUE",
                         help="with --parameter and --interval: decide whether Rioul's Hoelder "
                              "exponent is largest at this parameter value (certified covering "
                              "of the interval) instead of the smoothness range; write a negative "
                              "value as --optimum=-1/2")
    analyze.add_argument("--debug", action="store_true", default=argparse.SUPPRESS, help="show tracebacks")
    _add_budget(analyze)

    report = sub.add_parser("report", help="render reports from a verdicts JSON file",
                            description="Render the HTML / LaTeX / JUnit reports from the JSON "
                                        "that check --json wrote, without checking again "
                                        "(no figures of limit functions: those need the masks).")
    report.add_argument("json_file", metavar="JSON", help="a verdicts file written by check --json")
    report.add_argument("--html", metavar="FILE", help="HTML index (+ one page per paper beside it)")
    report.add_argument("--latex", metavar="DIR", help="one LaTeX report per paper")
    report.add_argument("--pdf", action="store_true", help="compile the LaTeX reports")
    report.add_argument("--junit", metavar="FILE", help="JUnit XML")
    report.add_argument("--baseline", metavar="FILE", help="baseline for the JUnit failures")
    report.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    report.add_argument("--debug", action="store_true", default=argparse.SUPPRESS, help="show tracebacks")

    sub.add_parser("kinds", help="list the claim kinds a scheme file may use")
    return parser


def _scheme_files(paths) -> list[Path]:
    from .core.errors import InputError, Where
    files = []
    for p in map(Path, paths):
        if p.is_dir():
            found = sorted(p.glob("*.toml"))
            if not found:
                raise InputError(Where(str(p)), "directory holds no *.toml scheme files")
            files.extend(found)
        elif p.exists():
            files.append(p)
        else:
            raise InputError(Where(str(p)), "no such file or directory")
    return files


def _progress(quiet, paper, done, total):
    """One stderr line per claim, numbered over the whole run (done = claims before this paper)."""
    if quiet:
        return None
    width = len(str(total))

    def report(n, _, claim, result, seconds):
        print(f"  [{done + n:>{width}}/{total}] {paper.id} {claim.id:<32} "
              f"{result.verdict.value:<12} ({seconds:.2f} s)", file=sys.stderr, flush=True)
    return report


def _pool_progress(quiet, total):
    """--jobs N: one stderr line per claim as it finishes, numbered in order of finishing."""
    if quiet:
        return None
    width, finished = len(str(total)), [0]

    def report(paper, claim, result, seconds):
        finished[0] += 1
        print(f"  [{finished[0]:>{width}}/{total}] {paper.id} {claim.id:<32} "
              f"{result.verdict.value:<12} ({seconds:.2f} s)", file=sys.stderr, flush=True)
    return report


def _run_audits(args, files, papers, budget) -> list:
    """The audits of the papers: one by one (--jobs 1), or their claims in a process pool."""
    from .claims.engine import audit, audit_parallel
    total = sum(len(p.claims) for p in papers)
    if args.jobs > 1:
        if not args.quiet:
            for paper in papers:
                print(f"{paper.file}: {len(paper.claims)} claims", file=sys.stderr, flush=True)
        return audit_parallel(papers, files, args.jobs, budget, _pool_progress(args.quiet, total),
                              debug=args.debug, max_seconds=args.max_seconds_per_claim)
    audits, done = [], 0
    for paper in papers:
        if not args.quiet:
            print(f"{paper.file}: {len(paper.claims)} claims", file=sys.stderr, flush=True)
        audits.append(audit(paper, budget, _progress(args.quiet, paper, done, total),
                            debug=args.debug, max_seconds=args.max_seconds_per_claim))
        done += len(paper.claims)
    return audits


def _compare_baseline(current: dict[str, str], baseline: dict[str, str]) -> list[str]:
    lines = []
    for key in sorted(set(current) | set(baseline)):
        old, new = baseline.get(key), current.get(key)
        if old != new:
            lines.append(f"  {key}: baseline {old or '(absent)'} -> now {new or '(absent)'}")
    return lines


def _read_baseline(path: Path) -> dict[str, str]:
    from .core.errors import InputError, Where
    try:
        baseline = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise InputError(Where(str(path)), "baseline file not found "
                         "(create it with --update-baseline)") from None
    except json.JSONDecodeError as err:
        raise InputError(Where(str(path)), f"malformed JSON: {err}") from None
    if not isinstance(baseline, dict) or not all(isinstance(v, str) for v in baseline.values()):
        raise InputError(Where(str(path)), "a baseline maps 'paper-id/claim-id' to a verdict")
    return baseline


def _refuse_undeclared_departures(papers) -> None:
    """--strict: a claim (or reading) that departs from the printed text must say so."""
    from .claims.engine import departures, prepare
    from .core.errors import InputError
    for p in papers:
        for item in prepare(p):
            for sub in [item] + [r for _, r in item.readings]:
                found = departures(sub)
                if found and not sub.claim.interpretation.strip():
                    raise InputError(sub.claim.where("interpretation"),
                                     "; ".join(found) + ": declare the departure from the printed "
                                     "text in 'interpretation' (--strict)")


def _write_outputs(args, doc, audits, baseline) -> None:
    from .render.json_out import dumps
    if args.json:
        Path(args.json).parent.mkdir(parents=True, exist_ok=True)
        Path(args.json).write_text(dumps(doc), encoding="utf-8")
    if args.junit:
        from .render.junit import junit_xml
        Path(args.junit).parent.mkdir(parents=True, exist_ok=True)
        Path(args.junit).write_text(junit_xml(doc, baseline), encoding="utf-8")
    if args.html or args.latex:
        from .render.reports import write_reports
        log = None if args.quiet else (lambda line: print(line, file=sys.stderr, flush=True))
        for line in write_reports(doc, audits, html_index=args.html, latex_dir=args.latex,
                                  pdf=args.pdf, log=log):
            print(f"subdivision-verify: {line}", file=sys.stderr)


def _gate(args, doc, baseline) -> int:
    """The exit status: verdicts against the baseline (or rewrite it), and --strict."""
    from .render.json_out import verdict_map
    status = EXIT_OK
    if args.baseline:
        current = verdict_map(doc)
        path = Path(args.baseline)
        if args.update_baseline:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(json.dumps(current, indent=2, sort_keys=True) + "\n", encoding="utf-8")
            print(f"baseline written: {path} ({len(current)} verdicts)")
        else:
            diff = _compare_baseline(current, baseline)
            if diff:
                print("verdicts differ from the baseline " + str(path) + ":")
                print("\n".join(diff))
                status = EXIT_DIFFERS
            else:
                print(f"all {len(current)} verdicts match the baseline {path}")
    if args.strict and any(c["verdict"] != "verified" for p in doc["papers"] for c in p["claims"]):
        status = EXIT_DIFFERS
    return status


def cmd_check(args) -> int:
    from .core.errors import InputError, Where
    from .core.loader import load_paper
    from .render.json_out import document

    budget = _budget(args)
    files = _scheme_files(args.paths)
    papers = [load_paper(f) for f in files]    # all input errors before any work
    if args.strict:
        _refuse_undeclared_departures(papers)
    if args.pdf and not args.latex:
        raise InputError(Where("command line", field="--pdf"), "--pdf needs --latex DIR")
    baseline = None
    if args.baseline and not args.update_baseline:       # a bad baseline is bad input: before any work
        baseline = _read_baseline(Path(args.baseline))
    audits = _run_audits(args, files, papers, budget)
    doc = document(audits, budget, timing=not args.no_timing,
                   max_seconds_per_claim=args.max_seconds_per_claim)
    counts = doc["summary"]["verdicts"]
    print(f"{doc['summary']['claims']} claims: "
          + ", ".join(f"{v} {n}" for v, n in counts.items() if n))
    _write_outputs(args, doc, audits, baseline)
    return _gate(args, doc, baseline)


def cmd_report(args) -> int:
    from .core.errors import InputError, Where
    from .render.junit import junit_xml
    from .render.reports import write_reports
    path = Path(args.json_file)
    try:
        doc = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError) as err:
        raise InputError(Where(str(path)), f"cannot read the verdicts: {err}") from None
    if not (isinstance(doc, dict) and isinstance(doc.get("papers"), list) and "summary" in doc):
        raise InputError(Where(str(path)), "not a verdicts file of check --json")
    if args.pdf and not args.latex:
        raise InputError(Where("command line", field="--pdf"), "--pdf needs --latex DIR")
    if args.junit:
        baseline = _read_baseline(Path(args.baseline)) if args.baseline else None
        Path(args.junit).parent.mkdir(parents=True, exist_ok=True)
        Path(args.junit).write_text(junit_xml(doc, baseline), encoding="utf-8")
    log = None if args.quiet else (lambda line: print(line, file=sys.stderr, flush=True))
    for line in write_reports(doc, (), html_index=args.html, latex_dir=args.latex, pdf=args.pdf,
                              log=log):
        print(f"subdivision-verify: {line}", file=sys.stderr)
    return EXIT_OK


def cmd_kinds(args) -> int:
    from .claims import kinds  # noqa: F401
    from .claims.base import KINDS
    for name in sorted(KINDS):
        print(f"{name:<24} {KINDS[name].summary}")
    return EXIT_OK


def cmd_analyze(args) -> int:
    from .core.errors import InputError, Where
    from .render.analysis_text import analyze_text, family_text, optimum_text
    if (args.parameter is None) != (args.interval is None):
        raise InputError(Where("command line", field="--parameter"),
                         "give --parameter and --interval together")
    if args.optimum is not None:
        if args.parameter is None:
            raise InputError(Where("command line", field="--optimum"),
                             "--optimum needs --parameter and --interval")
        print(optimum_text(args.arity, args.mask, args.lowest, args.parameter, args.interval,
                           args.optimum, _budget(args)))
    elif args.parameter is not None:
        print(family_text(args.arity, args.mask, args.lowest, args.parameter, args.interval,
                          _budget(args)))
    else:
        print(analyze_text(args.arity, args.mask, args.lowest, _budget(args)))
    return EXIT_OK


def main(argv=None) -> int:
    from .claims.engine import InternalError
    from .core.errors import InputError
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return EXIT_INPUT
    if getattr(args, "max_steps", 1) < 1 or getattr(args, "max_word_length", 1) < 1 \
            or getattr(args, "max_class", 0) < 0:
        print("subdivision-verify: --max-steps and --max-word-length must be >= 1, "
              "--max-class >= 0", file=sys.stderr)
        return EXIT_INPUT
    if getattr(args, "jobs", 1) < 1:
        print("subdivision-verify: --jobs must be >= 1", file=sys.stderr)
        return EXIT_INPUT
    if not getattr(args, "max_seconds_per_claim", 1) > 0:       # also rejects nan
        print("subdivision-verify: --max-seconds-per-claim must be > 0", file=sys.stderr)
        return EXIT_INPUT
    handlers = {"check": cmd_check, "analyze": cmd_analyze, "report": cmd_report,
                "kinds": cmd_kinds}
    try:
        return handlers[args.command](args)
    except InputError as err:
        if args.debug:
            raise
        print(f"subdivision-verify: {err}", file=sys.stderr)
        return EXIT_INPUT
    except InternalError as err:
        print(f"subdivision-verify: {err}", file=sys.stderr)
        return EXIT_INTERNAL
    except Exception as err:          # a bug outside the checkers: say so, exit 3
        if args.debug:
            raise
        print(f"subdivision-verify: internal error: {type(err).__name__}: {err} "
              "(rerun with --debug for the traceback)", file=sys.stderr)
        return EXIT_INTERNAL
