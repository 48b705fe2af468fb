"""Coverage-guided fuzzing of the expression parser and the scheme-file loader (atheris).

    python fuzz/atheris_fuzz.py expr   [-atheris_runs=N]
    python fuzz/atheris_fuzz.py loader [-atheris_runs=N]
    python fuzz/atheris_fuzz.py mask   [-atheris_runs=N]

`make fuzz` runs expr and loader when atheris is importable; mask fuzzes the command line's
``--mask``/``--parameter`` reader.  Any exception other than ExprError (parser) or InputError
(loader, mask) is a finding: atheris stops and writes the crashing input.
"""
import sys
import tempfile
from pathlib import Path

import atheris

with atheris.instrument_imports():
    from verify.claims.engine import prepare
    from verify.core.errors import InputError
    from verify.core.expr import ExprError, parse_expr_safe, parse_list_safe
    from verify.core.loader import load_paper, scheme_from_text

import sympy

SYMBOLS = {"x": sympy.Symbol("x"), "z": sympy.Symbol("z")}
WORK = Path(tempfile.mkdtemp(prefix="verify-fuzz-"))


def fuzz_expr(data: bytes):
    text = atheris.FuzzedDataProvider(data).ConsumeUnicodeNoSurrogates(400)
    for parse in (parse_expr_safe, parse_list_safe):
        try:
            parse(text, SYMBOLS)
        except ExprError:
            pass


def fuzz_loader(data: bytes):
    path = WORK / "f.toml"
    path.write_bytes(data)
    try:
        prepare(load_paper(path))
    except InputError:
        pass


def fuzz_mask(data: bytes):
    fdp = atheris.FuzzedDataProvider(data)
    parameter = "w" if fdp.ConsumeBool() else None
    try:
        scheme_from_text(2 + fdp.ConsumeIntInRange(0, 3), fdp.ConsumeUnicodeNoSurrogates(400),
                         parameter=parameter)
    except InputError:
        pass


def main():
    target = sys.argv.pop(1) if len(sys.argv) > 1 and not sys.argv[1].startswith("-") else "expr"
    seeds = []
    if target == "loader":
        # start from the real files: the corpus directory atheris mutates
        corpus = WORK / "corpus"
        corpus.mkdir()
        root = Path(__file__).resolve().parents[1] / "schemes"
        for p in sorted(root.glob("*.toml")):
            (corpus / p.name).write_bytes(p.read_bytes())
        seeds = [str(corpus)]
    targets = {"loader": fuzz_loader, "mask": fuzz_mask}
    atheris.Setup(sys.argv + seeds, targets.get(target, fuzz_expr))
    atheris.Fuzz()


if __name__ == "__main__":
    main()
