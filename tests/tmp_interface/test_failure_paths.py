"""The skills' failure paths on the real robot model: refused preconditions, a grasp that closes on
nothing, the taker's miss in a handover, and ``limits.execution_retries``.

A physical miss cannot be set up reliably in the simulator (a grasp holds once both fingers touch),
so two tests make ``approach_and_close`` report one, at the moment a real miss would be seen;
everything else (IK, planning, execution, the put-back) runs for real.
"""

from __future__ import annotations

import math

from interface_scenes import FREE, LIMITS

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm, Place
from tmp_idan_cli.schema.scenario import Faults
from tmp_idan_cli.task_planner.protocol import AckStatus, Task
from tmp_idan_cli.tmp_interface.interface import TmpInterface


def test_refused_preconditions_move_nothing(free_scene) -> None:  # type: ignore[no-untyped-def]
    assert free_scene.execute(Task("pick", "g1", Arm.LEFT)).ok
    refused = [
        (Task("pick", "b1", Arm.LEFT), "the left arm already holds g1"),
        (Task("pick", "g1", Arm.RIGHT), "g1 is held"),
        (Task("handover", "g1", Arm.RIGHT, Arm.LEFT), "the right arm does not hold g1"),
        (Task("place", "b1", Arm.RIGHT, Place.STORAGE), None),
    ]
    for task, message in refused:
        ack = free_scene.execute(task)
        assert ack.status is AckStatus.EXECUTION_FAILED and ack.executions == 0, (task, ack.message)
        if message is not None:
            assert ack.message == message
    assert free_scene.sim.holding(Arm.LEFT) == "g1" and free_scene.sim.holding(Arm.RIGHT) is None
    assert free_scene.execute(Task("pick", "b1", Arm.RIGHT)).ok  # the right hand was kept free
    ack = free_scene.execute(Task("handover", "g1", Arm.LEFT, Arm.RIGHT))
    assert ack.status is AckStatus.EXECUTION_FAILED and ack.message == "the right arm is not empty"


def test_fingers_that_close_on_nothing_fail_the_pick_with_an_empty_hand(free_scene, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr(free_scene.toolkit, "approach_and_close", lambda *args, **kwargs: False)
    ack = free_scene.execute(Task("pick", "red", Arm.RIGHT))
    assert ack.status is AckStatus.EXECUTION_FAILED, ack.message
    assert ack.message == "the fingers closed on nothing: red moved"
    assert free_scene.sim.holding(Arm.RIGHT) is None and free_scene.knowledge.location("red") is Location.TABLE


def test_the_takers_miss_fails_the_handover_and_the_giver_puts_the_object_back(free_scene, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    assert free_scene.execute(Task("pick", "g1", Arm.LEFT)).ok
    monkeypatch.setattr(free_scene.toolkit, "approach_and_close", lambda *args: False)
    ack = free_scene.execute(Task("handover", "g1", Arm.LEFT, Arm.RIGHT))
    assert ack.status is AckStatus.EXECUTION_FAILED, ack.message
    assert ack.message.startswith("the right fingers missed g1")
    assert ack.executions > 0  # the robot moved: the next graph grows on the new configuration
    assert free_scene.sim.holding(Arm.RIGHT) is None
    if ack.message == "the right fingers missed g1":  # put back: both hands empty, g1 on the table
        assert free_scene.sim.holding(Arm.LEFT) is None and free_scene.knowledge.location("g1") is Location.TABLE
    else:  # no way back: the giver keeps it, and says so
        assert ack.message.endswith("; g1 is still in the left hand") and free_scene.sim.holding(Arm.LEFT) == "g1"


def test_execution_retries_run_a_failed_skill_again_and_count_every_attempt() -> None:
    scene = FREE.model_copy(update={"faults": Faults(grasp_miss=1.0, seed=7),
                                   "limits": LIMITS.model_copy(update={"execution_retries": 2})})
    with TmpInterface(scene) as tmpi:
        ack = tmpi.execute(Task("pick", "red", Arm.RIGHT))
        assert ack.status is AckStatus.EXECUTION_FAILED
        assert ack.faults == ("grasp_miss",) * 3  # the first try and two retries, each a miss
        assert sum(1 for a in ack.attempts if a.purpose == "pre-grasp red") >= 3
        assert tmpi.sim.holding(Arm.RIGHT) is None and tmpi.knowledge.location("red") is Location.TABLE


def test_an_object_that_came_by_handover_is_handed_back_when_its_hand_cannot_set_it_down(free_scene, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    tk = free_scene.toolkit
    assert free_scene.execute(Task("pick", "g1", Arm.LEFT)).ok
    assert free_scene.execute(Task("handover", "g1", Arm.LEFT, Arm.RIGHT)).ok
    real_plan = tk.plan

    def right_cannot_put_it_back(episode, arm, start, goal, purpose, *rest):  # type: ignore[no-untyped-def]
        if arm is Arm.RIGHT and purpose in ("put g1 back", "carry g1 to storage"):
            return None  # no path for the right arm: only handing it back can free the hand
        return real_plan(episode, arm, start, goal, purpose, *rest)

    monkeypatch.setattr(tk, "plan", right_cannot_put_it_back)
    ack = free_scene.execute(Task("place", "g1", Arm.RIGHT, Place.STORAGE))
    assert ack.status in (AckStatus.NO_IK, AckStatus.NO_MOTION_PLAN), ack.message
    purposes = [a.purpose for a in ack.attempts]
    assert any(p.startswith("handover") for p in purposes), (ack.message, purposes)  # handed back to the left arm
    assert any(a.arm is Arm.LEFT and a.purpose.startswith("put g1 back") and a.solved for a in ack.attempts)
    assert free_scene.sim.holding(Arm.RIGHT) is None and free_scene.sim.holding(Arm.LEFT) is None
    assert free_scene.knowledge.location("g1") is Location.TABLE
    assert ack.message.endswith("; put back where it was picked")


def _teleport(sim, object_id: str, xy: tuple[float, float]) -> None:  # type: ignore[no-untyped-def]
    (_, _, z), orn = sim.object_pose(object_id)
    sim.p.resetBasePositionAndOrientation(sim.bodies.objects[object_id], (*xy, z), orn, physicsClientId=sim.client)


def test_the_approach_is_checked_again_only_when_the_transit_moved_something(free_scene) -> None:  # type: ignore[no-untyped-def]
    from tmp_idan_cli.tmp_interface.pick import _approach_still_clear, approach_and_lift, grasp_plans, preshaped

    tk, sim = free_scene.toolkit, free_scene.sim
    tk.refresh()
    gp = grasp_plans(tk, "red", Arm.RIGHT)[0]
    with preshaped(tk, Arm.RIGHT, gp.grasp):
        approach, _ = approach_and_lift(tk, gp, "red", Arm.RIGHT)
    assert _approach_still_clear(tk, Arm.RIGHT, approach, "red")()  # nothing moved
    still_clear = _approach_still_clear(tk, Arm.RIGHT, approach, "red")
    _teleport(sim, "g1", (0.60, 0.32))  # moved 14 cm, away from red's approach
    assert still_clear()
    still_clear = _approach_still_clear(tk, Arm.RIGHT, approach, "red")
    # where a finger comes down beside red (a top grasp's heading is its finger axis)
    assert gp.grasp.kind == "top"
    (rx, ry, _), _ = sim.object_pose("red")
    _teleport(sim, "g1", (rx + 0.035 * math.cos(gp.grasp.heading), ry + 0.035 * math.sin(gp.grasp.heading)))
    assert not still_clear()


def test_a_pick_whose_approach_was_blocked_on_the_way_backs_out_without_approaching(free_scene, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    tk, sim = free_scene.toolkit, free_scene.sim
    start = sim.arm_config(Arm.RIGHT)
    real = tk.approach_and_close
    monkeypatch.setattr(tk, "approach_and_close",
                        lambda *args, **kwargs: real(*args, **{**kwargs, "still_clear": lambda: False}))
    red_before, _ = sim.object_pose("red")
    ack = free_scene.execute(Task("pick", "red", Arm.RIGHT))
    assert ack.status is AckStatus.EXECUTION_FAILED and "brushed a neighbour into its approach" in ack.message
    assert ack.executions == 2  # to the pre-grasp and back the same way: no approach
    assert sim.holding(Arm.RIGHT) is None and free_scene.knowledge.location("red") is Location.TABLE
    assert max(abs(a - b) for a, b in zip(sim.arm_config(Arm.RIGHT), start)) < 0.05
    red_after, _ = sim.object_pose("red")
    assert max(abs(a - b) for a, b in zip(red_before, red_after)) < 0.002
