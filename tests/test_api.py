"""The public API (verify/api.py): what a notebook user calls, and its bad-input paths."""
import re
import subprocess
import sys
from fractions import Fraction
from pathlib import Path

import pytest

import verify
from verify.core.errors import InputError

ROOT = Path(__file__).resolve().parents[1]


def test_every_exported_name_resolves():
    for name in verify.__all__:
        assert getattr(verify, name) is not None, name
    with pytest.raises(AttributeError):
        verify.no_such_name          # noqa: B018


def test_import_verify_stays_light():
    # the re-export is lazy: `python -m verify --help` must not pay for sympy and flint
    out = subprocess.run([sys.executable, "-c", "import sys, verify; print('sympy' in sys.modules)"],
                         capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.strip() == "False"


def test_three_spellings_of_one_mask_agree():
    # Chaikin: (1 + z)^3 / (4 z^2) = [1, 3, 3, 1]/4 from index -2
    by_text = verify.analyze("(1 + z)^3/(4*z^2)", arity=2)
    by_list = verify.analyze([Fraction(1, 4), "3/4", "3/4", Fraction(1, 4)], arity=2, lowest=-2)
    by_scale = verify.analyze([1, 3, 3, 1], arity=2, lowest=-2, scale="1/4")
    assert by_text.a == by_list.a == by_scale.a
    assert by_text.regularity.exact_class == 1      # the quadratic B-spline is exactly C^1


def test_a_family_over_an_interval():
    fam = verify.analyze_family("[-w, 0, 1/2 + w, 1, 1/2 + w, 0, -w]", 2, "w", "(0, 1/8)", lowest=-3)
    assert fam.smoothness_range(0).complete


def test_bad_types_are_input_errors_naming_the_argument(tmp_path):
    path = ROOT / "tests" / "render" / "fixture.toml"
    cases = [
        (lambda: verify.analyze("1 + z", arity="2"), "arity"),
        (lambda: verify.analyze("1 + z", arity=None), "arity"),
        (lambda: verify.analyze("1 + z", arity=2.0), "arity"),
        (lambda: verify.analyze(None, arity=2), "mask"),
        (lambda: verify.analyze(5, arity=2), "mask"),
        (lambda: verify.analyze("1 + z", arity=2, budget="x"), "budget"),
        (lambda: verify.analyze("1 + z", arity=2, budget=verify.Budget(max_steps=0)), "budget.max_steps"),
        (lambda: verify.analyze("1 + z", arity=2, budget=verify.Budget(max_class=-1)), "budget.max_class"),
        (lambda: verify.analyze_family("[w, 1, w]", 2, ["w", "v"]), "parameter"),
        (lambda: verify.analyze_family("[w, 1, w]", "2", "w"), "arity"),
        (lambda: verify.analyze_family("[w, 1, v]", 2, "w"), "mask"),
        (lambda: verify.analyze_family("[w, 1, w]", 2, "w", lowest=10 ** 9), "lowest"),
        (lambda: verify.audit(5), "paper"),
        (lambda: verify.audit(None), "paper"),
        (lambda: verify.audit(path, max_seconds="1"), "max_seconds"),
    ]
    for call, field in cases:
        with pytest.raises(InputError) as err:
            call()
        assert err.value.where.field == field, (field, str(err.value))
        assert str(err.value).startswith("verify.api: ")


def test_a_laurent_over_q_t_is_a_family_not_a_mask():
    import flint

    from verify.core.laurent import QQ_T, Laurent
    t = flint.fmpq_poly([0, 1])
    family = Laurent.from_dict({-1: t, 0: 2 - 2 * t, 1: t}, QQ_T)
    with pytest.raises(InputError, match="analyze_family") as err:
        verify.analyze(family, arity=2)
    assert err.value.where.field == "mask"
    # constant coefficients: the same mask as over Q (the hat function, exactly C^0)
    half = flint.fmpq(1, 2)
    constant = Laurent.from_dict({-1: flint.fmpq_poly([half]), 0: flint.fmpq_poly([1]), 1: flint.fmpq_poly([half])}, QQ_T)
    assert verify.analyze(constant, arity=2).regularity.exact_class == 0


@pytest.mark.parametrize("call, field", [
    (lambda: verify.analyze("1 + z", arity=1), "arity"),
    (lambda: verify.analyze([0, 0], arity=2), "mask"),
    (lambda: verify.analyze(["pi"], arity=2), "mask"),
    (lambda: verify.analyze([1, 1], arity=2, scale="x"), "scale"),
    (lambda: verify.analyze("1 + q", arity=2), "mask"),
])
def test_bad_input_names_the_argument(call, field):
    with pytest.raises(InputError) as err:
        call()
    assert err.value.where.field == field


def test_audit_accepts_a_path_and_a_paper():
    path = ROOT / "tests" / "render" / "fixture.toml"
    by_path = verify.audit(path)
    by_paper = verify.audit(verify.load_paper(path))
    assert [o.result.verdict for o in by_path.outcomes] == [o.result.verdict for o in by_paper.outcomes]
    assert all(isinstance(o.result.verdict, verify.Verdict) for o in by_path.outcomes)


def test_the_readme_example_runs(monkeypatch, capsys):
    monkeypatch.chdir(ROOT)
    block = re.search(r"^## Python API\n.*?^```python\n(.*?)^```", (ROOT / "README.md").read_text(encoding="utf-8"),
                      re.S | re.M)
    assert block, "no ```python block under '## Python API' in README.md"
    exec(compile(block.group(1), "README.md", "exec"), {})
    out = capsys.readouterr().out
    assert "C^2 holds" in out and "alpha = 3 exactly" in out and "certified (0, 1/8)" in out


def test_results_print_readably():
    audit = verify.audit(ROOT / "tests" / "render" / "fixture.toml")
    counts = {}
    for o in audit.outcomes:
        counts[o.result.verdict.value] = counts.get(o.result.verdict.value, 0) + 1
    text = repr(audit)
    assert text.startswith(f"PaperAudit(fixture: {len(audit.outcomes)} claims; ")
    assert all(f"{v} {n}" in text for v, n in counts.items())
    first = audit.outcomes[0]
    assert repr(first) == f"ClaimOutcome({first.claim.id}: {first.result.verdict.value}, {first.result.method.value})"
