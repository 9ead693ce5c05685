"""The blocking relation's searches on hand-made relations with known answers, and against each other.

Each relation maps an object to its grasps, a grasp being the set of objects in its way.
"""

from __future__ import annotations

import random

import pytest

from tmp_idan_cli.knowledge import blocking
from tmp_idan_cli.knowledge.blocking import (
    BlockingRelation,
    complete,
    exhaustive_minimum,
    explore,
    fewest_removal,
)


def _source(grasps: dict[str, list[set[str]]]):  # type: ignore[no-untyped-def]
    asked: list[str] = []

    def blockers_of(o: str) -> list[frozenset[str]]:
        asked.append(o)
        return [frozenset(s) for s in grasps.get(o, [])]

    return blockers_of, asked


# t's cheap-looking grasp needs a and b gone, but a needs c and d first; its other grasp needs only
# e, which needs f: the minimum is {f, e} (2 objects), not the greedy {a, b, c, d} (4).
CHAIN = {
    "t": [{"a", "b"}, {"e", "x1", "x2"}, {"e"}],
    "a": [{"c", "d"}],
    "b": [set()],
    "c": [set()],
    "d": [set()],
    "e": [{"f"}],
    "f": [set()],
    "x1": [set()],
    "x2": [set()],
}


def test_the_shortest_sequence_frees_the_target_with_the_fewest_objects() -> None:
    blockers_of, _ = _source(CHAIN)
    assert fewest_removal("t", blockers_of, CHAIN) == ["f", "e"]
    assert exhaustive_minimum(complete("t", blockers_of, CHAIN)) == ["f", "e"]


def test_a_free_target_needs_nothing_moved_and_nothing_else_is_asked() -> None:
    blockers_of, asked = _source({"t": [{"a"}, set()], "a": [set()]})
    assert fewest_removal("t", blockers_of, ["t", "a"]) == []
    assert asked == ["t"]


def test_objects_needing_the_target_gone_first_cannot_free_it_by_picks() -> None:
    # a stands behind t: every grasp of a passes through t.  By picks nothing frees t; with
    # pushes assumed, the fallback names t's least obstructed grasp's blockers.
    rel = {"t": [{"a"}], "a": [{"t"}]}
    blockers_of, _ = _source(rel)
    assert exhaustive_minimum(complete("t", blockers_of, rel)) is None
    assert fewest_removal("t", blockers_of, rel) == ["a"]


def test_a_blocking_cycle_is_no_removal_order() -> None:
    relation = BlockingRelation("t", {"t": (frozenset({"a", "b"}),), "a": (frozenset({"b"}),),
                                      "b": (frozenset({"a"}),)})
    assert relation.removal_order({"a", "b"}) is None
    assert relation.removal_order({"a"}) is None
    ok = BlockingRelation("t", {"t": (frozenset({"a", "b"}),), "a": (frozenset({"b"}),), "b": (frozenset(),)})
    assert ok.removal_order({"a", "b"}) == ["b", "a"]


def test_an_object_without_any_grasp_counts_as_pushed_aside() -> None:
    rel = {"t": [{"p"}], "p": []}
    blockers_of, _ = _source(rel)
    assert fewest_removal("t", blockers_of, rel) == ["p"]


def test_only_objects_on_the_table_block() -> None:
    blockers_of, _ = _source({"t": [{"gone"}], "gone": [set()]})
    assert fewest_removal("t", blockers_of, ["t"]) == []


def test_explore_reaches_only_what_is_transitively_in_the_way() -> None:
    blockers_of, _ = _source(CHAIN)
    relation = explore("t", blockers_of, CHAIN)
    # t's grasp through e, x1 and x2 is dropped (its other grasp needs only e): x1, x2 never matter.
    assert sorted(relation.grasps) == ["a", "b", "c", "d", "e", "f", "t"]
    assert relation.grasps["t"] == (frozenset({"e"}), frozenset({"a", "b"}))
    far = {**CHAIN, "z": [set()]}
    blockers_of, _ = _source(far)
    assert "z" not in explore("t", blockers_of, far).grasps
    assert relation.edges()["a"] == ["c", "d"]


def _random_relation(rng: random.Random, n: int) -> dict[str, list[set[str]]]:
    names = ["t", *(f"o{i}" for i in range(n - 1))]
    rel: dict[str, list[set[str]]] = {}
    for o in names:
        others = [x for x in names if x != o]
        rel[o] = [set(rng.sample(others, min(len(others), rng.choice((0, 0, 1, 1, 2, 3))))) for _ in range(rng.randint(1, 3))]
    return rel


@pytest.mark.parametrize("seed", range(40))
def test_branch_and_bound_finds_the_exhaustive_minimum(seed: int) -> None:
    rng = random.Random(seed)
    rel = _random_relation(rng, rng.randint(3, 9))
    blockers_of, _ = _source(rel)
    reference = exhaustive_minimum(complete("t", blockers_of, rel))
    found = fewest_removal("t", blockers_of, rel)
    relation = complete("t", blockers_of, rel)
    if reference is None:
        return  # fewest_removal falls back on pushes then: covered above
    assert found is not None and len(found) == len(reference)
    assert relation.removal_order(found) is not None and relation.frees_target(frozenset(found))


def test_the_exhaustive_reference_is_for_small_scenes_only() -> None:
    big = {f"o{i}": [set()] for i in range(20)} | {"t": [{"o1"}]}
    blockers_of, _ = _source(big)
    with pytest.raises(ValueError, match="at most 13 objects"):
        exhaustive_minimum(complete("t", blockers_of, big))


# t needs a, b and c gone; b and c are costly to ask about (many grasps with IK), a is cheap and
# every grasp of a passes through d, which stands behind t (its grasps all pass through t).
TRAPPED = {
    "t": [{"a", "b", "c"}],
    "a": [{"d"}, {"d", "e"}],
    "b": [set()],
    "c": [{"e"}],
    "d": [{"t"}],
    "e": [set()],
}
COSTS = {"t": 10.0, "a": 1.0, "b": 50.0, "c": 50.0, "d": 1.0, "e": 1.0}


def test_a_trap_proves_picks_cannot_free_the_target_without_asking_the_costly() -> None:
    blockers_of, asked = _source(TRAPPED)
    assert fewest_removal("t", blockers_of, TRAPPED, cost_of=COSTS.__getitem__) == ["a", "b", "c"]  # pushes then
    assert sorted(set(asked)) == ["a", "d", "t"]
    blockers_of, asked = _source(TRAPPED)
    fewest_removal("t", blockers_of, TRAPPED)  # without costs too: a's one blocker d comes before b and c
    assert sorted(set(asked)) == ["a", "d", "t"]


def test_after_a_first_answer_a_bounded_search_asks_only_so_many_more() -> None:
    # t's first grasp (fewest new objects: a) leads through a chain of 4; its second needs b and c,
    # whose own grasps are free: the minimum is 2, found only by asking about b and c too.
    rel = {"t": [{"a"}, {"b", "c"}], "a": [{"a1"}], "a1": [{"a2"}], "a2": [{"a3"}], "a3": [set()],
           "b": [set()], "c": [set()]}
    blockers_of, asked = _source(rel)
    assert fewest_removal("t", blockers_of, rel, extra_asks=0) == ["a3", "a2", "a1", "a"]
    assert "b" not in asked and "c" not in asked
    blockers_of, asked = _source(rel)
    assert fewest_removal("t", blockers_of, rel, extra_asks=2) == ["b", "c"]
    blockers_of, _ = _source(rel)
    assert fewest_removal("t", blockers_of, rel) == ["b", "c"]


def test_a_blocking_cycle_is_a_trap() -> None:
    rel = {"t": [{"a"}], "a": [{"b"}], "b": [{"a"}, {"t"}]}
    blockers_of, _ = _source(rel)
    assert blocking._picks_cannot_free("t", lambda o: blocking._useful(o, "t", blockers_of(o), frozenset(rel)), None)
    freeable = {**rel, "b": [{"a"}, set()]}
    blockers_of, _ = _source(freeable)
    assert not blocking._picks_cannot_free("t", lambda o: blocking._useful(o, "t", blockers_of(o), frozenset(rel)), None)


@pytest.mark.parametrize("seed", range(200))
def test_the_proof_never_changes_the_answer(seed: int) -> None:
    # The same search without the proof first: picks, then the pushes' fallback.
    rng = random.Random(1000 + seed)
    rel = _random_relation(rng, rng.randint(3, 25))
    costs = {o: rng.choice((1.0, 5.0, 50.0)) for o in rel}
    blockers_of, _ = _source(rel)
    table = frozenset(rel)
    useful = lambda o: blocking._useful(o, "t", blockers_of(o), table)  # noqa: E731
    plain = blocking._fewest("t", useful, blocking.MAX_SEARCH_NODES, pushes=False)
    if plain is None:
        plain = blocking._fewest("t", useful, blocking.MAX_SEARCH_NODES, pushes=True)
    assert fewest_removal("t", blockers_of, table, cost_of=costs.__getitem__) == plain
