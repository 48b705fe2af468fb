"""What a claim's argument rests on (verify.claims.dependencies): transitive through
depends_on, one entry per refuted / gap / inconclusive claim with a shortest chain; bad
graphs (unknown ids, cycles) are input errors naming file, claim and field, exit status 2."""
from __future__ import annotations

import dataclasses

import pytest
from helpers import paper_toml, scheme_toml, write_toml

from verify.claims.dependencies import UNSETTLED, Dependency, check_graph, find_cycle, rests_on
from verify.claims.verdict import Verdict
from verify.cli import main
from verify.core.errors import InputError
from verify.core.loader import load_paper

V = Verdict


def records(graph, verdicts):
    return {cid: [d.record() for d in deps]
            for cid, deps in rests_on(graph, {k: V(v) for k, v in verdicts.items()}).items()}


# ----------------------------------------------------------------------------- propagation
def test_transitive_chain_names_the_refuted_claim_and_the_way_to_it():
    out = records({"A": ["B"], "B": ["C"], "C": []},
                  {"A": "verified", "B": "verified", "C": "refuted"})
    assert out["A"] == [{"id": "C", "verdict": "refuted", "via": ["B"]}]
    assert out["B"] == [{"id": "C", "verdict": "refuted", "via": []}]
    assert out["C"] == []


def test_a_long_chain_keeps_every_intermediate_claim_in_order():
    graph = {f"c{n}": [f"c{n + 1}"] for n in range(2000)} | {"c2000": []}
    verdicts = {cid: "verified" for cid in graph} | {"c2000": "gap"}
    (entry,) = records(graph, verdicts)["c0"]
    assert entry["id"] == "c2000" and entry["via"] == [f"c{n}" for n in range(1, 2000)]


def test_diamond_lists_the_shared_claim_once_by_the_first_shortest_chain():
    graph = {"A": ["B", "C"], "B": ["D"], "C": ["D"], "D": []}
    out = records(graph, {"A": "verified", "B": "verified", "C": "verified", "D": "refuted"})
    assert out["A"] == [{"id": "D", "verdict": "refuted", "via": ["B"]}]
    # the order of depends_on breaks the tie
    out = records(graph | {"A": ["C", "B"]},
                  {"A": "verified", "B": "verified", "C": "verified", "D": "refuted"})
    assert out["A"] == [{"id": "D", "verdict": "refuted", "via": ["C"]}]


def test_diamond_with_a_short_cut_takes_the_shortest_chain():
    graph = {"A": ["B", "D"], "B": ["C"], "C": ["D"], "D": []}
    out = records(graph, {"A": "verified", "B": "verified", "C": "verified", "D": "gap"})
    assert out["A"] == [{"id": "D", "verdict": "gap", "via": []}]


def test_propagation_goes_through_unsettled_claims_and_lists_the_nearest_first():
    graph = {"A": ["B", "C"], "B": ["D"], "C": [], "D": []}
    out = records(graph, {"A": "verified", "B": "gap", "C": "inconclusive", "D": "refuted"})
    assert out["A"] == [{"id": "B", "verdict": "gap", "via": []},
                        {"id": "C", "verdict": "inconclusive", "via": []},
                        {"id": "D", "verdict": "refuted", "via": ["B"]}]
    assert out["B"] == [{"id": "D", "verdict": "refuted", "via": []}]


def test_a_verified_claim_resting_on_an_inconclusive_one_lists_it():
    out = records({"thm": ["lemma"], "lemma": []}, {"thm": "verified", "lemma": "inconclusive"})
    assert out["thm"] == [{"id": "lemma", "verdict": "inconclusive", "via": []}]


@pytest.mark.parametrize("verdict", ["verified", "discrepancy", "uncheckable"])
def test_settled_or_informal_claims_are_not_listed_but_passed_through(verdict):
    out = records({"A": ["B"], "B": ["C"], "C": []},
                  {"A": "verified", "B": verdict, "C": "refuted"})
    assert out["A"] == [{"id": "C", "verdict": "refuted", "via": ["B"]}]
    assert records({"A": ["B"], "B": []}, {"A": "verified", "B": verdict})["A"] == []


def test_unsettled_are_refuted_gap_inconclusive():
    assert UNSETTLED == (V.REFUTED, V.GAP, V.INCONCLUSIVE)
    assert Dependency("x", V.GAP, ("y", "z")).record() == {"id": "x", "verdict": "gap",
                                                           "via": ["y", "z"]}


# ----------------------------------------------------------------------------- bad graphs
def test_find_cycle_names_the_cycle_from_its_first_claim_in_file_order():
    assert find_cycle({"x": ["b"], "a": [], "b": ["c"], "c": ["b"]}) == ["b", "c", "b"]
    assert find_cycle({"a": ["c"], "b": ["a"], "c": ["b"]}) == ["a", "c", "b", "a"]
    assert find_cycle({"a": ["a"]}) == ["a", "a"]
    assert find_cycle({"A": ["B", "C"], "B": ["D"], "C": ["D"], "D": []}) is None  # a diamond
    assert find_cycle({f"c{n}": [f"c{n + 1}"] for n in range(5000)} | {"c5000": ["c0"]})[:3] \
        == ["c0", "c1", "c2"]


HEAD = paper_toml("p", "t", "t.txt") + scheme_toml("s", mask="[-1, 0, 9, 16, 9, 0, -1]/16", lowest=-3)


def claim(cid, deps=()):
    return (f'\n[[claims]]\nid = "{cid}"\nkind = "support-size"\nscheme = "s"\nlocation = "l"\n'
            f'quote = "q"\nstated = {{ size = 6 }}\ndepends_on = {list(deps)!r}\n'
            ).replace("'", '"')


def write(tmp_path, *claims):
    return write_toml(tmp_path, HEAD + "".join(claims), "x.toml")


def test_a_cycle_is_an_input_error_naming_it(tmp_path, capsys):
    path = write(tmp_path, claim("a", ["b"]), claim("b", ["c"]), claim("c", ["a"]), claim("d"))
    with pytest.raises(InputError) as info:
        check_graph(load_paper(path).claims)
    assert str(info.value).startswith("x.toml: claim a: field 'depends_on': dependency cycle "
                                      "a -> b -> c -> a")
    assert main(["check", "--quiet", str(path)]) == 2
    err = capsys.readouterr().err.strip()
    assert "x.toml: claim a: field 'depends_on': dependency cycle a -> b -> c -> a" in err
    assert len(err.splitlines()) == 1 and "Traceback" not in err


def test_an_unknown_dependency_is_an_input_error_exit_2(tmp_path, capsys):
    path = write(tmp_path, claim("a", ["ghost"]))
    assert main(["check", "--quiet", str(path)]) == 2
    err = capsys.readouterr().err
    assert "x.toml: claim a: field 'depends_on': unknown claim 'ghost'" in err


def test_check_graph_rejects_an_unknown_id_in_a_paper_built_in_code(tmp_path):
    paper = load_paper(write(tmp_path, claim("a")))
    bad = dataclasses.replace(paper.claims[0], depends_on=("ghost",))
    with pytest.raises(InputError, match=r"^x.toml: claim a: field 'depends_on': unknown claim "
                                         r"'ghost'"):
        check_graph([bad])
