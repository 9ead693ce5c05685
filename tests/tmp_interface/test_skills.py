"""Skills end to end on the real robot model: pick, handover, place, read back from the simulator."""

from __future__ import annotations

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm, Place
from tmp_idan_cli.task_planner.protocol import AckStatus, Task
from tmp_idan_cli.tmp_interface.skills import SKILLS


def test_registry_names_the_four_skills() -> None:
    assert set(SKILLS) == {"pick", "handover", "place", "push"}


def test_pick_lifts_a_free_cylinder(free_scene) -> None:  # type: ignore[no-untyped-def]
    table_top = free_scene.scene.table.height
    ack = free_scene.execute(Task("pick", "red", Arm.RIGHT))
    assert ack.status is AckStatus.SUCCESS, ack.message
    assert ack.attempts and all(a.arm is Arm.RIGHT for a in ack.attempts)
    assert ack.executions >= 3
    (x, y, z), _ = free_scene.sim.object_pose("red")
    assert z - 0.06 > table_top + 0.05  # the base of the 12 cm cylinder is well above the table
    gx, gy, gz = free_scene.sim.gripper_pose(Arm.RIGHT)[0]
    assert abs(gx - x) < 0.02 and abs(gy - y) < 0.02


def test_pick_then_place_in_storage(free_scene) -> None:  # type: ignore[no-untyped-def]
    assert free_scene.execute(Task("pick", "red", Arm.RIGHT)).ok
    ack = free_scene.execute(Task("place", "red", Arm.RIGHT, Place.STORAGE))
    assert ack.status is AckStatus.SUCCESS, ack.message
    (x, y, z), _ = free_scene.sim.object_pose("red")
    storage = free_scene.scene.storage
    assert storage.contains(x, y)
    assert abs(z - (storage.height + 0.06)) < 0.01  # standing upright on the storage top
    assert free_scene.knowledge.location("red") is Location.STORAGE
    assert "red" not in free_scene.knowledge.movable_objects()


def test_pick_handover_place_moves_an_object_into_storage(free_scene) -> None:  # type: ignore[no-untyped-def]
    for task in (Task("pick", "g1", Arm.LEFT), Task("handover", "g1", Arm.LEFT, Arm.RIGHT),
                 Task("place", "g1", Arm.RIGHT, Place.STORAGE)):
        ack = free_scene.execute(task)
        assert ack.status is AckStatus.SUCCESS, f"{task.skill}: {ack.message}"
        if task.skill == "handover":
            assert free_scene.sim.holding(Arm.RIGHT) == "g1" and free_scene.sim.holding(Arm.LEFT) is None
    (x, y, _), _ = free_scene.sim.object_pose("g1")
    assert free_scene.scene.storage.contains(x, y)
    assert free_scene.perception.observe_object("g1").location is Location.STORAGE


def test_goal_placement_ends_inside_the_goal(free_scene) -> None:  # type: ignore[no-untyped-def]
    assert free_scene.execute(Task("pick", "b1", Arm.LEFT)).ok
    ack = free_scene.execute(Task("place", "b1", Arm.LEFT, Place.GOAL))
    assert ack.status is AckStatus.SUCCESS, ack.message
    (x, y, _), _ = free_scene.sim.object_pose("b1")
    assert free_scene.scene.goal.contains(x, y)
    assert free_scene.perception.observe_object("b1").location is Location.GOAL


def test_place_without_holding_fails_without_moving(free_scene) -> None:  # type: ignore[no-untyped-def]
    ack = free_scene.execute(Task("place", "red", Arm.LEFT, Place.STORAGE))
    assert ack.status is AckStatus.EXECUTION_FAILED
    assert ack.executions == 0


def test_an_object_out_of_reach_is_a_motion_failure_before_any_execution(free_scene) -> None:  # type: ignore[no-untyped-def]
    # The right arm reaches nothing at the far left: stand g1 on the goal pad's far corner first
    # (at its far edge, x 0.60, a descending side grasp reaches it; at x 0.64 none has IK).
    sim = free_scene.sim
    sim.p.resetBasePositionAndOrientation(sim.bodies.objects["g1"], (0.64, 0.665, -0.04), (0, 0, 0, 1),
                                          physicsClientId=sim.client)
    sim.step(30)
    ack = free_scene.execute(Task("pick", "g1", Arm.RIGHT))
    # IK may find an arm pose that no path reaches: either answer is "out of reach", nothing moved
    assert ack.status in (AckStatus.NO_IK, AckStatus.NO_MOTION_PLAN)
    assert ack.executions == 0


def test_a_ringed_target_cannot_be_picked_and_names_its_blockers(ringed_scene) -> None:  # type: ignore[no-untyped-def]
    for arm in Arm:
        ack = ringed_scene.execute(Task("pick", "red", arm))
        assert ack.is_motion_failure, ack.message
    blockers = ringed_scene.blocking_objects("red")
    assert blockers and set(blockers) <= {f"n{i}" for i in range(6)}


def test_clearing_the_reported_blockers_makes_the_target_pickable(ringed_scene) -> None:  # type: ignore[no-untyped-def]
    blockers = ringed_scene.blocking_objects("red")
    assert blockers
    sim = ringed_scene.sim
    for k, oid in enumerate(blockers):  # set them aside, off the table, as storing them would
        sim.p.resetBasePositionAndOrientation(sim.bodies.objects[oid], (0.1 + 0.06 * k, -0.9, -0.9), (0, 0, 0, 1),
                                              physicsClientId=sim.client)
    sim.step(30)
    acks = [ringed_scene.execute(Task("pick", "red", arm)) for arm in Arm]
    assert any(a.ok for a in acks), [a.message for a in acks]


def test_a_free_target_has_no_blockers(free_scene) -> None:  # type: ignore[no-untyped-def]
    assert free_scene.blocking_objects("red") == []


def test_handover_works_from_the_right_arm_to_the_left(free_scene) -> None:  # type: ignore[no-untyped-def]
    assert free_scene.execute(Task("pick", "red", Arm.RIGHT)).ok
    ack = free_scene.execute(Task("handover", "red", Arm.RIGHT, Arm.LEFT))
    assert ack.status is AckStatus.SUCCESS, ack.message
    assert free_scene.sim.holding(Arm.LEFT) == "red" and free_scene.sim.holding(Arm.RIGHT) is None
    # The planning copy carries it with the left hand, and it still collides (mass > 0 there).
    world = free_scene.world
    assert world.held == {Arm.LEFT: "red"}
    assert world.p.getDynamicsInfo(world.bodies.objects["red"], -1, physicsClientId=world.client)[0] > 0
    ack = free_scene.execute(Task("place", "red", Arm.LEFT, Place.GOAL))
    assert ack.status is AckStatus.SUCCESS, ack.message
    (x, y, _), _ = free_scene.sim.object_pose("red")
    assert free_scene.scene.goal.contains(x, y)


def test_a_failed_place_puts_the_object_back_and_frees_the_hand(free_scene) -> None:  # type: ignore[no-untyped-def]
    before = free_scene.sim.object_pose("red")[0]
    assert free_scene.execute(Task("pick", "red", Arm.RIGHT)).ok
    # The goal lies beside the left arm: the right arm cannot reach it.
    ack = free_scene.execute(Task("place", "red", Arm.RIGHT, Place.GOAL))
    assert ack.is_motion_failure
    assert free_scene.sim.holding(Arm.RIGHT) is None
    (x, y, z), _ = free_scene.sim.object_pose("red")
    assert abs(x - before[0]) < 0.02 and abs(y - before[1]) < 0.02 and abs(z - before[2]) < 0.01
    assert free_scene.knowledge.location("red") is Location.TABLE
