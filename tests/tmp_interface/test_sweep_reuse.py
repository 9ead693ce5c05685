"""Carrying a grasp motion's sweep over to a new table: by hand on boxes, then on the real Baxter
world (``blocked-target``), where every carried-over set must equal a fresh sweep's."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario_loader import load_scenario
from tmp_idan_cli.tmp_interface.grasp_blockers import GraspBlockerCache
from tmp_idan_cli.tmp_interface.interface import TmpInterface
from tmp_idan_cli.tmp_interface.sweep_reuse import HandState, Recheck, Sweep, stacked, touching

ROOT = Path(__file__).resolve().parents[2]
OPEN = HandState((0.021, -0.021), frozenset())
# The motion's moving parts filled two boxes, one at each of two configurations; "a" and "b" stood
# in its way, "c" beside them.
SWEEP = Sweep(frozenset({"a", "b"}), {"a": ("table", 1), "b": ("table", 2), "c": ("table", 3)}, OPEN,
              stacked([((0.0, 0.0, 0.0), (0.1, 0.1, 0.1)), ((0.1, 0.0, 0.0), (0.2, 0.05, 0.1))]), np.array([0, 1]))
FAR_BOX = ((0.5, 0.5, 0.0), (0.6, 0.6, 0.1))
NEAR_BOX = ((0.19, 0.04, 0.0), (0.25, 0.08, 0.1))  # touches the second configuration's box only


def test_an_object_gone_from_the_table_leaves_the_hits_and_nothing_is_checked_again() -> None:
    now = {"a": ("storage", 9), "b": ("table", 2), "c": ("table", 3)}
    plan = SWEEP.recheck(now, {"b", "c"}, OPEN, lambda o: pytest.fail(f"no box needed for {o}"))
    assert plan == Recheck(frozenset({"b"}), frozenset(), ())


def test_an_object_moved_on_the_table_is_checked_where_its_box_meets_the_motions() -> None:
    moved = {"a": ("table", 1), "b": ("table", 2), "c": ("table", 4)}
    assert SWEEP.recheck(moved, {"a", "b", "c"}, OPEN, lambda o: FAR_BOX) == Recheck(frozenset({"a", "b"}),
                                                                                     frozenset({"c"}), ())
    assert SWEEP.recheck(moved, {"a", "b", "c"}, OPEN, lambda o: NEAR_BOX).configurations == (1,)
    hit_moved = {"a": ("table", 5), "b": ("table", 2), "c": ("table", 3)}  # a hit that moved is tested anew
    assert SWEEP.recheck(hit_moved, {"a", "b", "c"}, OPEN, lambda o: FAR_BOX).kept == {"b"}
    appeared = {**SWEEP.placements, "d": ("table", 6)}  # a newly seen object is a moved one
    assert SWEEP.recheck(appeared, {"a", "b", "c", "d"}, OPEN, lambda o: NEAR_BOX).moved == {"d"}


def test_a_changed_hand_or_a_robot_touching_something_is_swept_again() -> None:
    same = dict(SWEEP.placements)
    assert SWEEP.recheck(same, {"a", "b", "c"}, OPEN, lambda o: FAR_BOX) is not None
    assert SWEEP.recheck(same, {"a", "b", "c"}, HandState((0.01, -0.01), frozenset()), lambda o: FAR_BOX) is None
    assert SWEEP.recheck(same, {"a", "b", "c"}, HandState(OPEN.fingers, frozenset({"c"})), lambda o: FAR_BOX) is None


def test_the_box_margin_counts_as_touching() -> None:
    boxes = stacked([((0.0, 0.0, 0.0), (0.1, 0.1, 0.1))])
    assert touching(boxes, ((0.103, 0.0, 0.0), (0.2, 0.1, 0.1))).tolist() == [True]  # 3 mm: within the margin
    assert touching(boxes, ((0.11, 0.0, 0.0), (0.2, 0.1, 0.1))).tolist() == [False]
    assert touching(stacked([]), FAR_BOX).tolist() == []


@pytest.fixture(scope="module")
def ring():  # type: ignore[no-untyped-def]
    with TmpInterface(load_scenario(str(ROOT / "scenarios" / "blocked-target.yaml")).scenario) as tmpi:
        yield tmpi


def _move(tmpi: TmpInterface, object_id: str, xy: tuple[float, float] | None) -> None:
    """Put an object elsewhere on the table, or (``None``) on the floor far from it."""
    sim = tmpi.sim
    body = sim.bodies.objects[object_id]
    (_, _, z), orn = sim.p.getBasePositionAndOrientation(body, physicsClientId=sim.client)
    where = (2.0, 2.0, -0.9) if xy is None else (*xy, z)
    sim.p.resetBasePositionAndOrientation(body, where, orn, physicsClientId=sim.client)


def _sets(cache: GraspBlockerCache, objects: list[str]) -> dict[str, tuple[frozenset[str], ...]]:
    return {o: cache.blockers_of(o) for o in objects}


def _fresh(tmpi: TmpInterface) -> dict[str, tuple[frozenset[str], ...]]:
    cache = GraspBlockerCache(tmpi.toolkit)
    return _sets(cache, cache.begin())


def test_carried_over_sets_equal_fresh_sweeps_as_objects_move(ring) -> None:  # type: ignore[no-untyped-def]
    cache = ring.grasp_blockers
    before = _sets(cache, cache.begin())
    assert any("front" in s for s in before["red"])

    _move(ring, "far", (0.55, -0.25))  # on the table, nowhere near the ring's motions
    reused = cache.sweeps_reused
    on_table = cache.begin()
    assert _sets(cache, on_table) == _fresh(ring)
    assert cache.sweeps_reused > reused  # the ring's sweeps were carried over, not swept again

    _move(ring, "front", None)  # off the table: no longer in anyone's way
    reused = cache.sweeps_reused
    on_table = cache.begin()
    after = _sets(cache, on_table)
    assert "front" not in on_table and after == _fresh(ring)
    assert all("front" not in s for sets in after.values() for s in sets)
    assert cache.sweeps_reused > reused

    _move(ring, "far", (0.609, 0.10))  # where front stood: the motions through it must see it
    on_table = cache.begin()
    moved_in = _sets(cache, on_table)
    assert moved_in == _fresh(ring)
    assert any("far" in s for s in moved_in["red"])


def test_a_full_hand_is_swept_as_if_empty(ring) -> None:  # type: ignore[no-untyped-def]
    cache = ring.grasp_blockers
    cache.begin()
    world = ring.world
    motion = next(m for m in cache.motions("red") if m.arm is Arm.LEFT)
    empty = cache.sweeper.in_the_way("red", motion, cache.table).hits
    with world.saved():
        world.attach(Arm.LEFT, "far")  # as if the left hand had just picked it
        full = cache.sweeper.in_the_way("red", motion, cache.table).hits
        assert world.held == {Arm.LEFT: "far"}  # the sweep leaves the hand as it found it
    assert full == empty


def test_one_pass_checks_and_sweeps_as_the_two_passes_do(ring) -> None:  # type: ignore[no-untyped-def]
    """The check for the table and the robot (the other arm at home) and the sweep (the other arm as
    it stands) made in one collision query per configuration: the same motions, the same sets, the
    same boxes, as the two passes made one after the other."""
    one, two = GraspBlockerCache(ring.toolkit), GraspBlockerCache(ring.toolkit)
    on_table = one.begin()
    two.begin()
    assert one._one_pass == {Arm.LEFT: True, Arm.RIGHT: True}  # the arms at home, away from the table
    two._one_pass = {}  # the two passes, as before the one pass
    assert _sets(one, on_table) == _sets(two, on_table)
    assert {o: one.motions(o) for o in on_table} == {o: two.motions(o) for o in on_table}
    assert one._sweeps.keys() == two._sweeps.keys() and one._sweeps
    for key, sweep in one._sweeps.items():
        other = two._sweeps[key]
        assert sweep.hits == other.hits and sweep.hand == other.hand
        assert np.array_equal(sweep.boxes, other.boxes) and np.array_equal(sweep.owners, other.owners)


def test_one_pass_is_refused_for_an_arm_whose_other_arm_holds_something(ring) -> None:  # type: ignore[no-untyped-def]
    cache = GraspBlockerCache(ring.toolkit)
    with ring.world.saved():
        ring.world.attach(Arm.LEFT, "far")  # a load moves with its arm: the right arm's need two passes
        assert cache.sweeper.apart_from_objects() == {Arm.LEFT: True, Arm.RIGHT: False}
    assert cache.sweeper.apart_from_objects() == {Arm.LEFT: True, Arm.RIGHT: True}


def test_one_pass_is_refused_for_an_arm_whose_other_arm_stands_at_an_object(ring) -> None:  # type: ignore[no-untyped-def]
    cache = GraspBlockerCache(ring.toolkit)
    cache.begin()
    motion = cache.motions("red")[0]
    with ring.world.saved():
        ring.world.set_arm(motion.arm, motion.approach[-1])  # its hand around red
        apart = cache.sweeper.apart_from_objects()
    assert apart == {motion.arm.other: False, motion.arm: True}
