"""Fuzzing the parser and the loader: random and mutated expression strings, and mutated
copies of the real scheme files.  The only exceptions allowed are the documented clean
errors: ExprError from the parser, InputError from the loader and from claim preparation.

Normal runs use a few dozen examples per test (a few seconds in all); `make fuzz` selects
the hypothesis profile 'fuzz' (tests/conftest.py: thousands of examples, random seeds).
"""
from __future__ import annotations

import os
import re
import shutil
from fractions import Fraction
from pathlib import Path

import pytest
import sympy
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from verify.claims.engine import prepare
from verify.core.errors import InputError
from verify.core.expr import ExprError, parse_expr_safe, parse_list_safe
from verify.core.loader import load_paper

ROOT = Path(__file__).resolve().parents[2]
SCHEMES = ROOT / "schemes"
FUZZING = os.environ.get("HYPOTHESIS_PROFILE") == "fuzz"


def examples(n: int):
    """n examples in a normal run; the profile's (large) number under `make fuzz`."""
    return settings(max_examples=settings.default.max_examples if FUZZING else n,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.function_scoped_fixture])


PAPER_FILES = sorted(SCHEMES.glob("*.toml"))
TEXTS = {p.name: p.read_text(encoding="utf-8") for p in PAPER_FILES}
# every quoted string of the real files that looks like an expression: seeds for mutation
SEEDS = sorted({s for t in TEXTS.values() for s in re.findall(r'"([^"\n]{1,200})"', t)
                if re.search(r"[0-9z]", s) and re.fullmatch(r"[-+*/^()\[\], 0-9a-zA-Z_.]+", s)})
X, Z, K = sympy.Symbol("x"), sympy.Symbol("z"), sympy.Symbol("k")
SYMBOLS = {"x": X, "z": Z, "k": K}
ALPHABET = "0123456789+-*/^()[], .xzkpiEsqrtbinomialex_=:'\"{}!<>%&|~@#\\\n\t"
TOKENS = ["sqrt", "binomial", "sin", "log", "exp", "abs", "pi", "E", "z", "x", "k", "**", "^",
          "(", ")", "[", "]", ",", "/", "*", "-", "+", "0", "1", "2", "9", "1024", "10**10",
          "__import__", "__class__", ".", "lambda", "for", ":=", "'", "1e9", "0.5"]


def parse_either(text):
    try:
        parse_expr_safe(text, SYMBOLS)
    except ExprError:
        pass
    try:
        parse_list_safe(text, SYMBOLS)
    except ExprError:
        pass


@examples(300)
@given(st.text(alphabet=ALPHABET, max_size=80))
def test_random_strings_give_only_expr_errors(text):
    parse_either(text)


@examples(300)
@given(st.lists(st.sampled_from(TOKENS), max_size=30).map(" ".join))
def test_random_token_sequences_give_only_expr_errors(text):
    parse_either(text)


@st.composite
def mutated_seed(draw):
    text = draw(st.sampled_from(SEEDS))
    for _ in range(draw(st.integers(1, 4))):
        i = draw(st.integers(0, len(text)))
        op = draw(st.sampled_from(["insert", "delete", "replace"]))
        piece = draw(st.one_of(st.sampled_from(TOKENS), st.text(alphabet=ALPHABET, max_size=3)))
        if op == "insert":
            text = text[:i] + piece + text[i:]
        elif op == "delete":
            text = text[:i] + text[i + draw(st.integers(1, 5)):]
        else:
            text = text[:i] + piece + text[i + len(piece):]
    return text


@examples(300)
@given(mutated_seed())
def test_mutated_real_expressions_give_only_expr_errors(text):
    parse_either(text)


@st.composite
def rational_expression(draw, depth=0):
    """(text, exact value) of a random expression over small integers: an independent evaluator."""
    if depth > 4 or draw(st.booleans()):
        n = draw(st.integers(0, 50))
        return str(n), Fraction(n)
    op = draw(st.sampled_from("+-*/^u"))
    a, va = draw(rational_expression(depth + 1))
    if op == "u":
        return f"-({a})", -va
    if op == "^":
        e = draw(st.integers(-3, 3))
        assume(not (va == 0 and e < 0))
        return f"({a})^({e})", va ** e
    b, vb = draw(rational_expression(depth + 1))
    if op == "/":
        assume(vb != 0)
    value = {"+": va + vb, "-": va - vb, "*": va * vb, "/": va / vb if vb else None}[op]
    return f"({a}) {op} ({b})", value


@examples(200)
@given(rational_expression())
def test_random_rational_expressions_are_exact(case):
    text, value = case
    assert parse_expr_safe(text) == sympy.Rational(value.numerator, value.denominator)


# ----------------------------------------------------------------------------- files
HOSTILE_VALUES = ['"1/0"', "-1", "0", "1e400", "0.5", "nan", "inf", '"x"', "true", "[]", "{}",
                  '"10**10**10"', "99999999999999999999999", '"(1+z)^1000"', '"pi"',
                  '"sqrt(-1)"', '"[1, 2]"', '{ approx = "x" }', '{ approx = "1.5" }',
                  '"__import__(\'os\')"', '"z"', '"k"', '""', '"1/3"', "1000000", "-1000000",
                  '["1/2", 1]', '"(0, 1)"', '"[1, 0)"', '"dd4"', '"magic"', "2"]
VALUE = re.compile(r"(?<== )(\"[^\"\n]*\"|-?\d+|true|false|\[[^\]\n]*\])")


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    """A copy of schemes/ (with its catalogue, so that includes resolve)."""
    target = tmp_path_factory.mktemp("fuzz") / "schemes"
    shutil.copytree(SCHEMES, target)
    return target


@st.composite
def mutated_file(draw):
    name = draw(st.sampled_from(sorted(TEXTS)))
    text = TEXTS[name]
    for _ in range(draw(st.integers(1, 3))):
        kind = draw(st.sampled_from(["value", "value", "value", "line-delete", "line-dup",
                                     "line-swap", "bytes"]))
        lines = text.split("\n")
        if kind == "value":
            spots = list(VALUE.finditer(text))
            m = spots[draw(st.integers(0, len(spots) - 1))]
            new = draw(st.one_of(st.sampled_from(HOSTILE_VALUES),
                                 mutated_seed().map(lambda s: '"' + s.replace('"', "") + '"')))
            text = text[:m.start()] + new + text[m.end():]
        elif kind == "line-delete":
            del lines[draw(st.integers(0, len(lines) - 1))]
            text = "\n".join(lines)
        elif kind == "line-dup":
            i = draw(st.integers(0, len(lines) - 1))
            lines.insert(i, lines[i])
            text = "\n".join(lines)
        elif kind == "line-swap":
            i, j = draw(st.integers(0, len(lines) - 1)), draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
            text = "\n".join(lines)
        else:
            data = bytearray(text.encode("utf-8"))
            i = draw(st.integers(0, len(data) - 1))
            data[i:i + draw(st.integers(0, 4))] = draw(st.binary(max_size=4))
            return bytes(data)
    return text.encode("utf-8")


@pytest.mark.slow              # 60 whole scheme files loaded and prepared: seconds
@examples(60)
@given(data=mutated_file())
def test_mutated_scheme_files_give_only_input_errors(workdir, data):
    path = workdir / "mutant.toml"
    path.write_bytes(data)
    try:
        prepare(load_paper(path))
    except InputError as err:
        assert "\n" not in str(err).strip() or "malformed TOML" in str(err)


def test_the_unmutated_files_load(workdir):
    for name in TEXTS:
        prepare(load_paper(workdir / name))
