"""The PDDL baseline's encoding, solved by the real Fast Downward (through unified-planning)."""

from __future__ import annotations

import pytest

from tmp_idan_cli.pddl.planner_call import available, solve
from tmp_idan_cli.pddl.problem import SceneFacts, encode, removed_objects, to_task
from tmp_idan_cli.pddl.relations import BlockingRelations, cyclic_pairs
from tmp_idan_cli.schema.domain import Arm, Place
from tmp_idan_cli.task_planner.protocol import Task

EMPTY = {Arm.LEFT: None, Arm.RIGHT: None}


def relations(blocks: set[tuple[str, str]], on_table: tuple[str, ...] = ("t", "a", "b", "c", "d")) -> BlockingRelations:
    return BlockingRelations("t", on_table, frozenset(blocks))


def test_fast_downward_runs_here() -> None:
    assert available() is None


def test_a_chain_of_blockers_is_cleared_from_the_outside_in() -> None:
    # a blocks the target, b blocks a; c and d are free and block nothing: a plan touches only a and b.
    call = solve(encode(SceneFacts(relations({("a", "t"), ("b", "a")}), EMPTY)))
    assert call.solved
    assert removed_objects(list(call.actions)) == ["b", "a"]
    names = [a.action.name for a in call.actions]
    assert names.count("place-goal") == 1
    # storage is beside the right arm, the goal beside the left: whatever the left arm picks it hands over
    for action in call.actions:
        if action.action.name == "place-storage":
            assert str(action.actual_parameters[0]) == "right"
    assert call.search_s is not None and call.translate_s is not None and call.total_s >= call.search_s


def test_a_free_target_is_picked_at_once() -> None:
    call = solve(encode(SceneFacts(relations(set()), EMPTY)))
    assert removed_objects(list(call.actions)) == []
    assert to_task(call.first).skill == "pick" and to_task(call.first).object_id == "t"


def test_a_held_object_is_put_away_first() -> None:
    facts = SceneFacts(relations({("a", "t")}, ("t", "b")), {Arm.LEFT: "a", Arm.RIGHT: None})
    call = solve(encode(facts))
    assert to_task(call.first) == Task("handover", "a", Arm.LEFT, Arm.RIGHT)
    assert removed_objects(list(call.actions)) == ["a"]


def test_failed_picks_make_the_planner_use_the_other_arm() -> None:
    facts = SceneFacts(relations(set()), EMPTY, failed=frozenset({(Arm.LEFT, "t")}))
    call = solve(encode(facts))
    assert to_task(call.first) == Task("pick", "t", Arm.RIGHT)
    assert [to_task(a) for a in call.actions][-1] == Task("place", "t", Arm.LEFT, Place.GOAL)


def test_a_blocking_cycle_is_unsolvable_and_found() -> None:
    cyclic = relations({("a", "t"), ("b", "a"), ("a", "b")})
    assert not solve(encode(SceneFacts(cyclic, EMPTY))).solved
    assert cyclic_pairs(cyclic) == {("b", "a"), ("a", "b")}
    assert solve(encode(SceneFacts(cyclic.without(cyclic_pairs(cyclic)), EMPTY))).solved


@pytest.mark.parametrize("unreachable", [frozenset({(Arm.LEFT, "t"), (Arm.RIGHT, "t")})])
def test_an_unreachable_target_has_no_plan(unreachable: frozenset[tuple[Arm, str]]) -> None:
    rel = BlockingRelations("t", ("t", "a"), frozenset(), unreachable)
    assert not solve(encode(SceneFacts(rel, EMPTY))).solved
