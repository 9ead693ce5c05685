"""The PDDL baseline's assumed blockers: the nearest object is assumed to block an object no arm could pick."""

from __future__ import annotations

from dataclasses import dataclass

from tmp_idan_cli.pddl.assumptions import Assumptions
from tmp_idan_cli.pddl.relations import BlockingRelations
from tmp_idan_cli.schema.domain import Arm

# x positions on a line; the target t stands at 0
POSITIONS = {"t": 0.0, "a": 0.05, "b": 0.08, "c": 0.20, "d": 0.40}


@dataclass
class _Obj:
    position: tuple[float, float, float]


class _KB:
    def obj(self, oid: str) -> _Obj:
        return _Obj((POSITIONS[oid], 0.0, 0.0))


def _failed(*objects: str) -> set[tuple[Arm, str]]:
    return {(arm, o) for o in objects for arm in Arm}


def _relations(blocks: set[tuple[str, str]], on_table: tuple[str, ...] = ("t", "a", "b", "c", "d")) -> BlockingRelations:
    return BlockingRelations("t", on_table, frozenset(blocks))


def test_a_stuck_blocker_of_the_target_is_assumed_blocked_by_its_nearest_neighbour() -> None:
    # a blocks t; no arm could pick a and the geometry names nothing blocking a: b (nearest, not t) is assumed
    assumptions, failed = Assumptions(), _failed("a")
    merged, note = assumptions.apply(_KB(), _relations({("a", "t")}), failed)
    assert assumptions.assumed == {"a": "b"}
    assert ("b", "a") in merged.blocks and ("a", "t") in merged.blocks
    assert note == "assumed b (nearest) blocks a"
    assert failed == set()  # the assumption explains the failures: a may be tried again


def test_an_object_the_target_does_not_need_is_left_alone() -> None:
    # d is stuck but blocks nothing on the way to the target: no assumption, its failures stand
    assumptions, failed = Assumptions(), _failed("d")
    merged, note = assumptions.apply(_KB(), _relations({("a", "t")}), failed)
    assert assumptions.assumed == {} and note == "" and merged.blocks == frozenset({("a", "t")})
    assert failed == _failed("d")


def test_an_assumed_blocker_that_cannot_be_picked_either_gives_way_to_the_next_nearest() -> None:
    assumptions = Assumptions()
    assumptions.apply(_KB(), _relations({("a", "t")}), _failed("a"))
    assert assumptions.assumed == {"a": "b"}
    # now b fails too: a's assumption moves on to c (never the target, nor b, which is stuck)
    merged, note = assumptions.apply(_KB(), _relations({("a", "t")}), _failed("a", "b"))
    assert assumptions.assumed["a"] == "c"
    assert ("c", "a") in merged.blocks and ("b", "a") not in merged.blocks
    assert "assumed c (nearest) blocks a" in note


def test_no_cycle_is_made_and_nothing_left_means_no_assumption() -> None:
    # b blocks a, a blocks t, and b is stuck: its only neighbour a is what b blocks (a cycle), t never counts
    assumptions = Assumptions()
    merged, _ = assumptions.apply(_KB(), _relations({("a", "t"), ("b", "a")}, ("t", "a", "b")), _failed("b"))
    assert "b" not in assumptions.assumed
    assert merged.blocks == frozenset({("a", "t"), ("b", "a")})
    assumptions.assumed["a"] = "b"
    assumptions.clear()
    assert assumptions.assumed == {}


def test_an_object_already_explained_by_the_geometry_needs_no_assumption() -> None:
    # a is stuck but the geometry names b as its blocker: nothing is assumed
    assumptions, failed = Assumptions(), _failed("a")
    merged, note = assumptions.apply(_KB(), _relations({("a", "t"), ("b", "a")}), failed)
    assert assumptions.assumed == {} and note == "" and failed == _failed("a")
