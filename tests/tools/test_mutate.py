"""tools/mutate.py on a handful of claims, so that the mutation machinery stays tested.

Independent facts: DD4's a_1 = 2z/(1+z) a(z) is (-1, 1, 8, 8, 1, -1)/8 from index -2 (Dyn-Levin),
and a digit change of an exact coefficient is a different number."""
import importlib.util
import json
import sys
from fractions import Fraction
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("mutate", ROOT / "tools" / "mutate.py")
mutate = importlib.util.module_from_spec(spec)
sys.modules["mutate"] = mutate          # dataclasses look the module up
spec.loader.exec_module(mutate)

SUBSET = {"ko2007/table1-mask", "ko2007/eq3-rules", "ko2007/norm-S1", "ko2007/a1-condition9",
          "ko2007/c1", "ko2007/lagrange-basis", "ko2007/intro-support"}


def test_operators():
    ops = dict(mutate.value_mutants("-35/1296"))
    assert ops["digit"] == "-45/1296" and ops["sign"] == "-(-35/1296)"
    assert dict(mutate.value_mutants("1/3^2"))["exponent"] == "1/3^3"
    assert dict(mutate.value_mutants([1, 2, 2]))["swap"] == [2, 1, 2]
    assert dict(mutate.value_mutants(True))["flip"] is False
    assert dict(mutate.value_mutants("< 1"))["negate"] == ">= 1"
    assert dict(mutate.value_mutants({"approx": "5.75"}))["approx-digit"] == {"approx": "6.75"}


def test_independent_difference_mask():
    dd4 = {i - 3: Fraction(c, 16) for i, c in enumerate([-1, 0, 9, 16, 9, 0, -1])}
    a1 = mutate._divided(dd4, 2, 1)
    assert a1 == {i - 2: Fraction(c, 8) for i, c in enumerate([-1, 1, 8, 8, 1, -1])}
    assert mutate._divided({0: Fraction(1)}, 2, 1) is None      # 1 + z does not divide 1


def test_subset_kills_every_mutant_and_matches_the_baseline():
    baseline = json.loads((ROOT / "baseline" / "verdicts.json").read_text())
    mutants, diffs = mutate.run([ROOT / "schemes" / "ko2007.toml"], baseline, only=SUBSET)
    assert not diffs
    assert {f"{m.paper}/{m.claim}" for m in mutants} == SUBSET
    assert not [m for m in mutants if m.status == "survived"]
    killed = [m for m in mutants if m.status == "killed"]
    assert len(killed) >= 30
    assert {"digit", "sign", "swap", "entry-digit"} <= {m.operator for m in killed}
    # weakenings and set reorderings are excluded with a reason, never counted as survivors
    assert all(m.reason for m in mutants if m.status == "excluded")
    text = mutate.summary(mutants, diffs)
    assert "surviving mutants: 0" in text and "all match" in text


def test_weaker_level_statements_are_excluded_and_stronger_ones_are_not():
    assert mutate.exclusion("level-limit", "order", "minus-one", 2, 1, {}).startswith("weaker")
    assert mutate.exclusion("level-limit", "order", "plus-one", 2, 3, {}) is None
    lower = {"lhs": "125/1296", "relation": "<=", "rhs": "eta0"}
    assert mutate.exclusion("level-relation", "lhs", "sign", "125/1296", "-(125/1296)", lower).startswith("weaker")
    assert mutate.exclusion("level-relation", "lhs", "digit", "125/1296", "225/1296", lower) is None
    upper = {"lhs": "eta0", "relation": "<", "rhs": "1/2"}
    assert mutate.exclusion("level-relation", "rhs", "digit", "1/2", "2/2", upper).startswith("weaker")


def test_level_oracle_samples_the_weights():
    from verify.core.loader import load_paper
    paper = load_paper(ROOT / "schemes" / "siddiqi-younis.toml")
    claim = next(c for c in paper.claims if c.id == "sec3-limit-omega1")
    # omega_1 = omega_2 by the symmetry of the rules, both tend to 23/48 (Section 3)
    assert mutate.level_oracle(paper, claim, dict(claim.stated, of="omega2")) is True
    assert mutate.level_oracle(paper, claim, dict(claim.stated, limit="1/2")) is False


def test_optimum_mutants_stay_inside_the_claimed_range():
    from verify.core.loader import load_paper
    paper = load_paper(ROOT / "schemes" / "ko2007.toml")
    claim = next(c for c in paper.claims if c.id == "hassan3-optimal")
    (dom,) = claim.domain.values()
    moved = [mutate._exact(v) for _, v in mutate.kind_mutants(claim, "value", claim.stated["value"])]
    assert len(moved) == 2 and all(dom.contains(v) and v != Fraction(-1, 15) for v in moved)
