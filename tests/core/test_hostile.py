"""Hostile scheme files: code-execution attempts, resource exhaustion and huge inputs all end
in the documented clean error (ExprError from the parser, InputError from the loader, exit 2
from the CLI), and nothing in them runs.

Proof that nothing runs: every attack calls or imports a *sentinel* (a builtin named
``pwn`` that records its call, an environment-variable path that ``os.system``/``open``
would create).  If the parser ever evaluated a string, the sentinel would fire.
"""
from __future__ import annotations

import builtins
import subprocess
import sys
import time
from pathlib import Path

import pytest
import sympy
from helpers import claim_toml, paper_toml, scheme_toml

from verify.cli import main
from verify.core import loader
from verify.core.errors import InputError
from verify.core.expr import ExprError, Limits, parse_expr_safe, parse_list_safe
from verify.core.loader import load_paper

ROOT = Path(__file__).resolve().parents[2]
CALLS: list = []


@pytest.fixture(autouse=True)
def sentinel(monkeypatch, tmp_path):
    """A builtin `pwn()` that records its call: eval/exec of any string would find it."""
    CALLS.clear()
    monkeypatch.setattr(builtins, "pwn", lambda *a: CALLS.append(a) or 1, raising=False)
    yield tmp_path / "SENTINEL"
    assert not CALLS, "a hostile string ran code"
    assert not (tmp_path / "SENTINEL").exists(), "a hostile string ran code"


def attacks(target: str) -> list[str]:
    """Code-execution attempts that would call pwn() or create the file ``target``."""
    return [
        "pwn()",
        "__import__('os').system('touch " + target + "')",
        "open('" + target + "', 'w')",
        "().__class__.__base__.__subclasses__()",
        "x.__class__.__mro__[1].__subclasses__()",
        "sin.__globals__['__builtins__']['pwn']()",
        "sin.__call__(1)",
        "sympy.core.sympify('pwn()')",
        "(lambda: pwn())()",
        "[pwn() for _ in [1]]",
        "{pwn() for _ in [1]}",
        "{k: pwn() for k in [1]}",
        "(pwn() for _ in [1])",
        "(y := pwn())",
        "f'{pwn()}'",
        "import os",
        "exec('pwn()')",
        "eval('pwn()')",
        "compile('pwn()', '', 'eval')",
        "getattr(sin, '__globals__')",
        "sin(pwn())",
        "sqrt(*[pwn()])",
        "sqrt(**{'x': pwn()})",
        "pwn() if 1 else 0",
        "x[0]",
        "_x",
        "__builtins__",
        "1; pwn()",
        "1\npwn()",
        "'pwn()'",
        "b'pwn()'",
        "pwn",
        "await pwn()",
        "yield pwn()",
        "not pwn()",
        "pwn() < 1",
        "pwn() and 1",
        "~pwn()",
        "1 @ pwn()",
        "...",
    ]


def test_code_execution_attempts_are_rejected(sentinel):
    x = sympy.Symbol("x")
    for text in attacks(str(sentinel)):
        with pytest.raises(ExprError):
            parse_expr_safe(text, {"x": x})
        with pytest.raises(ExprError):
            parse_list_safe("[1, " + text + "]", {"x": x})


@pytest.mark.parametrize("text, message", [
    ("10**10**10", "power too large"),
    ("10^10^10", "power too large"),
    ("2^2^2^2^2", "exceeds the limit"),
    ("9^9^9", "too large"),
    ("(2^1000)^1000", "too large"),
    ("*".join(["2^1000"] * 30), "number too large"),        # each power is allowed, the product not
    ("binomial(1/2, 10000)", "number too large"),
    ("binomial(10000, 1/2)", "number too large"),
    ("binomial(10^9, 3)", "binomial arguments"),
    ("1" * 1000, "digits"),
    ("(" * 10000 + "1" + ")" * 10000, "longer than"),
    ("1+" * 20_000 + "1", "longer than"),
    ("-" * 5000 + "1", "nested"),
    ("1" + "+1" * 4000, "nested"),
    ("sin(" * 100 + "1" + ")" * 100, "nested"),
    ("1" + "*x" * 6000, "nested|too large"),
])
def test_resource_exhaustion_is_a_clean_error(text, message):
    start = time.perf_counter()
    with pytest.raises(ExprError, match=message):
        parse_expr_safe(text, {"x": sympy.Symbol("x")})
    assert time.perf_counter() - start < 10      # a bound against hangs, not a benchmark


@pytest.mark.parametrize("text", [
    "(" * 10000 + "1" + ")" * 10000,           # the parser's own nesting limit, not RecursionError
    "-" * 100_000 + "1",
    "[" * 10000 + "1" + "]" * 10000,
    "sqrt(" * 10000 + "1" + ")" * 10000,
])
def test_deep_nesting_beyond_the_length_limit_is_a_clean_error(text):
    with pytest.raises(ExprError, match="nested|syntax error"):
        parse_list_safe(text, limits=Limits(max_length=10 ** 7))


# ----------------------------------------------------------------------------- whole files
PAPER = paper_toml("h", "hostile", "h.txt")


def mask_file(coefficient: str) -> str:
    return (PAPER + '\n[schemes.s]\narity = 2\n[schemes.s.mask]\nlowest = -1\n'
            f'coefficients = ["1/2", {coefficient}, "1/2"]\n')


def claim_file(stated: str, kind: str = "support-size") -> str:
    return PAPER + scheme_toml("s", symbol="(1 + z)^2/(2*z)") + claim_toml(kind, stated, "s")


def toml_string(text: str) -> str:
    return "'''" + text + "'''"


def check_exits_2(tmp_path, capsys, text, fragment=""):
    path = tmp_path / "h.toml"
    path.write_bytes(text) if isinstance(text, bytes) else path.write_text(text, encoding="utf-8")
    status = main(["check", str(path), "--quiet"])
    err = capsys.readouterr().err
    assert status == 2, err
    lines = err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("subdivision-verify: h.toml: "), err
    assert "Traceback" not in err and fragment in err, err


def test_attacks_in_a_mask_exit_2_and_run_nothing(tmp_path, capsys, sentinel):
    for text in attacks(str(sentinel)):
        if "'''" not in text:
            check_exits_2(tmp_path, capsys, mask_file(toml_string(text)), "field 'mask.coefficients[1]'")


def test_attacks_in_stated_values_exit_2_and_run_nothing(tmp_path, capsys, sentinel):
    for text in attacks(str(sentinel))[:12]:
        check_exits_2(tmp_path, capsys, claim_file("{ size = " + toml_string(text) + " }"),
                      "claim c: field 'stated.size'")


@pytest.mark.parametrize("text, fragment", [
    (mask_file('"10**10**10"'), "power too large"),
    (claim_file('{ size = "' + "*".join(["2^1000"] * 30) + '" }'), "number too large"),
    (PAPER + '\n[schemes.s]\narity = 2\nsymbol = "(1+z)^1000*(1-z)^1000/z^1000"\n', "at most 1001"),
    (PAPER + '\n[schemes.s]\narity = 2\nsymbol = "(z^1024)^98"\n', "beyond the limit"),
    (PAPER + "x = " + "[" * 100_000 + "]" * 100_000 + "\n", "nested too deeply"),
    (PAPER + "x = " + "{a = " * 3000 + "1" + "}" * 3000 + "\n", "nested too deeply"),
    (claim_file("{ coefficients = " + "[" * 40 + "1" + "]" * 40 + " }", kind="mask"), "nested more than"),
    (PAPER + "# " + "x" * (loader.MAX_FILE_BYTES + 10) + "\n", "file larger than"),
    (b"\xff\xfe" + "[paper]".encode("utf-16-le"), "not UTF-8"),
    (PAPER + "x = \"\x00\"\n", "malformed TOML"),
])
def test_hostile_files_exit_2(tmp_path, capsys, text, fragment):
    check_exits_2(tmp_path, capsys, text, fragment)


def test_many_megabyte_file_is_refused_before_parsing(tmp_path, monkeypatch):
    path = tmp_path / "h.toml"
    path.write_text(PAPER + "".join(f"k{i} = {i}\n" for i in range(400_000)))   # about 5 MB
    assert path.stat().st_size > 4_000_000
    parsed = []
    monkeypatch.setattr(loader.tomllib, "loads", lambda *a: parsed.append(1))
    with pytest.raises(InputError, match=f"file larger than {loader.MAX_FILE_BYTES} bytes"):
        load_paper(path)
    assert not parsed


def test_file_size_cap_is_configurable(tmp_path, monkeypatch):
    path = tmp_path / "h.toml"
    path.write_text(mask_file("1"))
    monkeypatch.setattr(loader, "MAX_FILE_BYTES", 100)
    with pytest.raises(InputError, match="file larger than 100 bytes"):
        load_paper(path)


@pytest.mark.skipif(not hasattr(__import__("signal"), "setitimer"), reason="POSIX time limits")
def test_slow_load_is_stopped_by_the_load_time_limit(tmp_path, monkeypatch):
    """A parametric coefficient whose sympy expansion takes many seconds: a clean InputError."""
    text = (PAPER + '\n[schemes.s]\narity = 2\n[schemes.s.parameters.w]\ndomain = "(0, 1)"\n'
            '[schemes.s.mask]\nlowest = -1\n'
            'coefficients = ["1/2", "1 + (1+w)^400*(1-w)^400 - (1-w^2)^400", "1/2"]\n')
    path = tmp_path / "h.toml"
    path.write_text(text)
    sympy.core.cache.clear_cache()          # an expansion cached by an earlier test is instant
    monkeypatch.setattr(loader, "MAX_LOAD_SECONDS", 0.3)
    with pytest.raises(InputError, match="loading took longer than 0.3 s"):
        load_paper(path)


def test_large_symbol_powers_expand_exactly_and_fast(tmp_path):
    """The flint expansion of a large product agrees with the binomial theorem."""
    path = tmp_path / "h.toml"
    path.write_text(PAPER + '\n[schemes.s]\narity = 2\nsymbol = "(1+z)^500*(1-z)^500/(2^1000*z^500)"\n')
    mask = load_paper(path).schemes["s"].mask
    # (1+z)^500 (1-z)^500 = (1-z^2)^500: only even powers, coefficients (-1)^j C(500, j)
    assert mask[0 - 500 + 2 * 7] == sympy.Rational((-1) ** 7 * sympy.binomial(500, 7), 2 ** 1000)
    assert all((i + 500) % 2 == 0 for i in mask) and len(mask) == 501


def test_python_m_verify_on_an_attack_exits_2_and_runs_nothing(tmp_path, sentinel):
    path = tmp_path / "h.toml"
    path.write_text(mask_file(toml_string("__import__('os').system('touch " + str(sentinel) + "')")))
    run = subprocess.run([sys.executable, "-m", "verify", "check", str(path)], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 2, run.stderr
    assert "only calls of named functions" in run.stderr


@pytest.mark.parametrize("text", ["1if 1 else 2", "2in x", "0x1for", '"\\>"'])
def test_python_syntax_warnings_do_not_escape(text):
    """ast.parse warns about such strings; under -W always that would add lines to the CLI's
    one-line error."""
    import warnings
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        with pytest.raises(ExprError):
            parse_expr_safe(text, {"x": sympy.Symbol("x")})
    assert not caught, [str(w.message) for w in caught]
