"""The skills' failure paths on the real robot model: refused preconditions, a grasp that closes on
nothing, the taker's miss in a handover, and ``limits.execution_retries``.

A physical miss cannot be set up reliably in the simulator (a grasp holds once both fingers touch),
so two tests make ``approach_and_close`` report one, at the moment a real miss would be seen;
everything else (IK, planning, execution, the put-back) runs for real.
"""

from __future__ import annotations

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
    monkeypatch.setattr(free_scene.toolkit, "approach_and_close", lambda *args: False)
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
