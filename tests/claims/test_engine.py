"""The claim engine's limits: a claim that runs too long, and every search budget, end in
'inconclusive' that names the setting to raise; size caps of claim fields are clean
InputErrors.  The facts used are textbook: DD4 is C^1 (its (1/2) S_2 is contractive), and the
4-point family at w = 13/64 has a non-contractive (1/2) S_2 whose certificate needs products of
two or more transition matrices (a single matrix and L <= 4 do not decide it)."""
from __future__ import annotations

import time

import pytest
from helpers import claim_toml, paper_toml, scheme_toml, write_toml

from verify.analysis.stationary import Budget
from verify.claims.base import KINDS
from verify.claims.engine import audit, prepare
from verify.core.errors import InputError
from verify.core.limits import time_limits_supported
from verify.core.loader import load_paper

HEADER = (paper_toml()
          + scheme_toml("dd4", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3)
          + scheme_toml("w13", mask="[-13, 0, 45, 64, 45, 0, -13]/64", lowest=-3)
          + scheme_toml("b5", symbol="(1 + z)^6/(32*z^3)")
          + scheme_toml("t", 3, symbol="(1 + z + z^2)^3/(9*z^3)"))


def claim(kind, stated, scheme="dd4", cid="c"):
    return claim_toml(kind, stated, scheme, cid=cid)


def paper(tmp_path, *claims):
    return load_paper(write_toml(tmp_path, HEADER + "".join(claims)))


def results(tmp_path, *claims, **kw):
    return [o.result for o in audit(paper(tmp_path, *claims), **kw).outcomes]


# ----------------------------------------------------------------------------- time limit
@pytest.mark.skipif(not time_limits_supported(), reason="needs POSIX setitimer")
def test_a_claim_past_the_time_limit_is_inconclusive_and_the_rest_go_on(tmp_path, monkeypatch):
    kind = KINDS["type"]
    original = kind.check

    def slow(ctx, stated):
        if ctx.claim.id == "slow":
            time.sleep(60)
        return original(ctx, stated)

    monkeypatch.setattr(kind, "check", slow)
    start = time.monotonic()
    first, slow_result, after = results(
        tmp_path, claim("smoothness", "{ class = 1 }", cid="before"),
        claim("type", '{ type = "interpolating" }', cid="slow"),
        claim("type", '{ type = "interpolating" }', cid="after"), max_seconds=0.2)
    assert time.monotonic() - start < 30
    assert first.verdict.value == "verified" and after.verdict.value == "verified"
    assert slow_result.verdict.value == "inconclusive"
    assert slow_result.method.value == "none"
    assert any("--max-seconds-per-claim" in line for line in slow_result.evidence)


@pytest.mark.skipif(not time_limits_supported(), reason="needs POSIX setitimer")
def test_an_interrupted_analysis_is_not_reused(tmp_path, monkeypatch):
    """After a timeout inside the shared analysis, later claims recompute it from scratch."""
    from verify.analysis import stationary
    original = stationary.StationaryAnalysis.test
    calls = []

    def test_slow_once(self, n):
        calls.append(n)
        if len(calls) == 1:
            time.sleep(60)
        return original(self, n)

    monkeypatch.setattr(stationary.StationaryAnalysis, "test", test_slow_once)
    slow, again = results(tmp_path, claim("contractivity", "{ difference = 2, contractive = true }", cid="a"),
                          claim("contractivity", "{ difference = 2, contractive = true }", cid="b"),
                          max_seconds=0.3)
    assert slow.verdict.value == "inconclusive"
    assert again.verdict.value == "verified"


def test_no_time_limit(tmp_path):
    (r,) = results(tmp_path, claim("smoothness", "{ class = 1 }"), max_seconds=None)
    assert r.verdict.value == "verified"


# ----------------------------------------------------------------------------- budgets
@pytest.mark.parametrize("budget, scheme, kind, stated, hint", [
    (Budget(max_steps=1), "dd4", "contractivity", "{ difference = 2, contractive = true }", "--max-steps"),
    (Budget(max_steps=1), "dd4", "smoothness", "{ class = 1 }", "--max-steps"),
    (Budget(max_steps=4, max_word_length=1), "w13", "contractivity",
     "{ difference = 2, contractive = false }", "--max-word-length"),
    (Budget(max_steps=4, max_word_length=1), "w13", "not-smooth", "{ class = 1 }", "--max-word-length"),
])
def test_reaching_a_budget_is_inconclusive_and_names_it(tmp_path, budget, scheme, kind, stated, hint):
    (r,) = results(tmp_path, claim(kind, stated, scheme), budget=budget)
    assert r.verdict.value == "inconclusive"
    assert any(hint in line for line in r.evidence), r.evidence
    (r,) = results(tmp_path, claim(kind, stated, scheme))          # default budget decides it
    assert r.verdict.value in ("verified", "gap")


# ----------------------------------------------------------------------------- size caps
@pytest.mark.parametrize("kind, stated, scheme, field, fragment", [
    ("norm", "{ difference = 1, steps = 23 }", "dd4", "stated.steps", "2^22"),
    ("norm", "{ difference = 1, steps = 14 }", "t", "stated.steps", "2^22"),
    ("holder-norm-formula", "{ difference = 3, offset = 2, check_steps = 1000 }", "dd4",
     "stated.check_steps", "2^22"),
    ("mask", "{ difference = 1, steps = 9, coefficients = [1] }", "dd4", "stated.steps", "L > 8"),
    ("parametrisation", '{ offset = "0", level_shift = 1000000000 }', "dd4", "stated.level_shift", "above 64"),
    ("lagrange-basis", '{ nodes = [' + ", ".join(map(str, range(40))) + '], polynomials = { "0" = "x" } }',
     "dd4", "stated.nodes", "more than 32"),
    ("lagrange-reproduction", "{ nodes = [-1, 0, 1, 2], degree = 1000000 }", "dd4", "stated.degree", "above 32"),
    ("bspline-basis", '{ degree = 16, polynomials = { "0" = "w" } }', "dd4", "stated.degree", "above 15"),
])
def test_size_caps_of_claim_fields_are_input_errors(tmp_path, kind, stated, scheme, field, fragment):
    with pytest.raises(InputError) as info:
        prepare(paper(tmp_path, claim(kind, stated, scheme)))
    message = str(info.value)
    assert message.startswith(f"t.toml: claim c: field '{field}': ") and fragment in message, message


@pytest.mark.parametrize("text, field, fragment", [
    ('\n[schemes.s]\narity = 2\nmask = { lowest = -1000000, coefficients = [1] }\n', "mask.lowest", "beyond the limit"),
    ('\n[schemes.s]\narity = 2\nsymbol = "(z^1024)^98"\n', "symbol", "beyond the limit"),
    ('\n[schemes.s]\narity = 1001\nsymbol = "1"\n', "arity", "arity above 1000"),
    ('\n[schemes.s]\narity = 2\nmask = { lowest = 0, coefficients = "[' + "1, " * 1001 + '1]" }\n',
     "mask", "at most 1001"),
    ('\n[schemes.s]\narity = 2\nsymbol = "1"\n[schemes.s.functions.B]\nkind = "bspline"\ndegree = 16\n',
     "functions.B.degree", "above 15"),
])
def test_scheme_size_caps_are_input_errors(tmp_path, text, field, fragment):
    path = write_toml(tmp_path, paper_toml() + text, "s.toml")
    with pytest.raises(InputError) as info:
        load_paper(path)
    message = str(info.value)
    assert message.startswith(f"s.toml: scheme s: field '{field}'") and fragment in message, message


# ----------------------------------------------------------------------------- dependencies
def with_deps(text, *deps):
    return text + f"depends_on = [{', '.join(repr(d).replace(chr(39), chr(34)) for d in deps)}]\n"


def test_audit_records_what_each_argument_rests_on_and_keeps_every_verdict(tmp_path):
    """top (verified) uses size6 (verified), which uses size (refuted: DD4's support has
    size 6), which uses mask (verified); top also uses mask directly."""
    mask = '{ lowest = -3, coefficients = "[-1, 0, 9, 16, 9, 0, -1]/16" }'
    claims = [claim("mask", mask, cid="mask"),
              with_deps(claim("support-size", "{ size = 5 }", cid="size"), "mask"),
              with_deps(claim("support-size", "{ size = 6 }", cid="size6"), "size"),
              with_deps(claim("mask", mask, cid="top"), "size6", "mask")]
    run = audit(paper(tmp_path, *claims))
    verdicts = {o.claim.id: o.result.verdict.value for o in run.outcomes}
    assert verdicts == {"mask": "verified", "size": "refuted", "size6": "verified",
                        "top": "verified"}
    rests = {o.claim.id: [d.record() for d in o.rests_on] for o in run.outcomes}
    assert rests == {"mask": [], "size": [],
                     "size6": [{"id": "size", "verdict": "refuted", "via": []}],
                     "top": [{"id": "size", "verdict": "refuted", "via": ["size6"]}]}
    # the same claims without depends_on: the same verdicts (rests_on never changes one)
    plain = audit(paper(tmp_path, *[c.split("depends_on")[0] for c in claims]))
    assert {o.claim.id: o.result for o in plain.outcomes} == {o.claim.id: o.result
                                                              for o in run.outcomes}
    assert all(o.rests_on == () for o in plain.outcomes)


def test_a_verified_claim_resting_on_an_inconclusive_one_is_marked(tmp_path):
    run = audit(paper(tmp_path, claim("smoothness", "{ class = 1 }", cid="lemma"),
                      with_deps(claim("support-size", "{ size = 6 }", cid="thm"), "lemma")),
                budget=Budget(max_steps=1))
    lemma, thm = run.outcomes
    assert lemma.result.verdict.value == "inconclusive" and thm.result.verdict.value == "verified"
    assert [d.record() for d in thm.rests_on] == [{"id": "lemma", "verdict": "inconclusive",
                                                   "via": []}]


def test_prepare_rejects_a_dependency_cycle(tmp_path):
    with pytest.raises(InputError) as info:
        prepare(paper(tmp_path, with_deps(claim("smoothness", "{ class = 1 }", cid="a"), "b"),
                      with_deps(claim("smoothness", "{ class = 1 }", cid="b"), "a")))
    assert str(info.value).startswith("t.toml: claim a: field 'depends_on': dependency cycle "
                                      "a -> b -> a")
