"""Algorithm 1: network growth, transitions, stopping conditions, interruption, engine time."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from planner_doubles import (
    EXEC_FAILED, NO_IK, NO_PLAN, OK, BlockingScene, ScriptedExecutor, Step, TableScene, pick_only_domain,
)
from tmp_idan_cli.andor.augmented import GraphStatus
from tmp_idan_cli.andor.network import Transition, TransitionReason
from tmp_idan_cli.bench.engine import clutter_domain
from tmp_idan_cli.schema.domain import Arm, CostTerm, Place
from tmp_idan_cli.schema.domain_loader import load_domain
from tmp_idan_cli.task_planner.events import StateChosen
from tmp_idan_cli.task_planner.loop import run_plan
from tmp_idan_cli.task_planner.protocol import AckStatus
from tmp_idan_cli.task_planner.result import MovedObject, PlanStatus

TD, LG, RG = CostTerm.TARGET_DISTANCE, CostTerm.LEFT_GRIPPER_DISTANCE, CostTerm.RIGHT_GRIPPER_DISTANCE
R = TransitionReason
L, Rt = Arm.LEFT, Arm.RIGHT


def _terms(*others: str) -> dict[str, dict[CostTerm, float]]:
    # The left arm is nearer everything; objects nearer the target come first in the given order.
    terms = {"red": {LG: 0.2, RG: 0.3}}
    for i, name in enumerate(others):
        terms[name] = {TD: 0.1 * (i + 1), RG: 0.2}
    return terms


def _store_left(obj: str) -> list[Step]:
    return [("pick", obj, "left", OK), ("handover", obj, "left", OK), ("place", obj, "right", OK)]


def _store_right(obj: str) -> list[Step]:
    return [("pick", obj, "right", OK), ("place", obj, "right", OK)]


GROWTH_SCRIPT: list[Step] = [
    # G0: the target fails with both arms, b1 is picked left, handed over and stored
    ("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_IK), *_store_left("b1"),
    # G1: the target pick fails in execution: a new graph on the same configuration
    ("pick", "red", "left", EXEC_FAILED),
    # G2: the target fails again; b2 has no IK with the left arm, so the right arm takes it to storage
    ("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_PLAN), ("pick", "b2", "left", NO_IK),
    ("pick", "b2", "right", OK), ("place", "b2", "right", OK),
    # G3: the target is free
    ("pick", "red", "left", OK), ("place", "red", "left", OK),
]


def _growth_run(**kwargs: object):  # type: ignore[no-untyped-def]
    scene = TableScene("red", _terms("b1", "b2", "b3"))
    executor = ScriptedExecutor(scene, GROWTH_SCRIPT)
    result = run_plan(pick_only_domain(), scene, executor, depth_limit=10, **kwargs)  # type: ignore[arg-type]
    assert executor.script == []  # every scripted task was sent, in order
    return result


def test_the_network_grows_through_every_kind_of_transition() -> None:
    result = _growth_run()
    assert result.status is PlanStatus.SOLVED and result.solved
    assert result.depth == 4
    assert result.network.transitions == [Transition(0, 1, R.FAILURE_TERMINAL), Transition(1, 2, R.EXECUTION_FAILURE),
                                          Transition(2, 3, R.FAILURE_TERMINAL)]
    assert [g.status for g in result.network.graphs] == [GraphStatus.FAILED, GraphStatus.ABANDONED,
                                                         GraphStatus.FAILED, GraphStatus.SOLVED]
    assert [g.label for g in result.network.graphs] == ["INIT#0", "INIT#1", "INIT#2", "INIT#3"]
    assert result.network.graphs[2].excluded == {("pick_target_left", "red"), ("pick_target_right", "red"),
                                                 ("pick_other_left", "b2")}
    assert result.moved == (MovedObject("b1", (L, Rt), 0), MovedObject("b2", (Rt,), 2), MovedObject("red", (L,), 3))
    assert [m.object_id for m in result.rearranged] == ["b1", "b2"]
    counts = result.counts
    assert (counts.graphs, counts.tasks_sent, counts.states_chosen) == (4, 13, 13)
    assert counts.motion_attempts == 11  # NO_IK answers carry no motion attempt
    assert counts.motion_solved == 8 and counts.executions == 8  # the failed execution was planned
    # G0: 2 target + 3×2 other picks, then hand_over, then store or buffer; G1: 2 + 2×2;
    # G2: 6, then store or buffer; G3: 2 + 1×2, then place_target_left
    assert counts.candidates_evaluated == 11 + 6 + 8 + 5
    assert counts.execution_s == pytest.approx(2.0)


def test_the_blockers_strategy_moves_the_reported_object_first() -> None:
    # Under ``paper`` the target is tried first and the object nearest to it (b1) goes; under
    # ``blockers`` the reported blocker b3 goes first, before the target is even tried.
    target_fails = [("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_PLAN)]
    target_ok = [("pick", "red", "left", OK), ("place", "red", "left", OK)]
    for strategy, script, moved in (("paper", [*target_fails, *_store_left("b1"), *target_ok], "b1"),
                                    ("blockers", [*_store_left("b3"), *target_ok], "b3")):
        scene = BlockingScene("red", _terms("b1", "b2", "b3"), blockers=["b3"])
        executor = ScriptedExecutor(scene, script)
        result = run_plan(pick_only_domain(), scene, executor, strategy=strategy)
        assert result.solved and [m.object_id for m in result.rearranged] == [moved]
        assert executor.script == []


def test_two_idle_graphs_in_a_row_stop_with_no_feasible_state() -> None:
    every_pick_fails = [("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_PLAN),
                        ("pick", "b1", "left", NO_IK), ("pick", "b1", "right", NO_PLAN)]
    scene = TableScene("red", _terms("b1"))
    result = run_plan(pick_only_domain(), scene, ScriptedExecutor(scene, every_pick_fails * 2), idle_retries=1)
    assert result.status is PlanStatus.NO_FEASIBLE_STATE
    assert result.depth == 2 and result.network.transitions == [Transition(0, 1, R.NO_CANDIDATES)]
    assert result.moved == () and "INIT#1" in result.message


def test_a_graph_that_made_progress_earns_another_try_without_its_dead_end() -> None:
    # G0 picks b1 with the left arm and then cannot hand it over: that first choice is a dead end,
    # so G1 and G2 (same configuration) do not try it again; they try everything else and stop.
    other_picks_fail = [("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_PLAN),
                        ("pick", "b1", "right", NO_PLAN)]
    script = [("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_PLAN),
              ("pick", "b1", "left", OK), ("handover", "b1", "left", NO_PLAN),  # stuck holding b1
              *other_picks_fail, *other_picks_fail]
    scene = TableScene("red", _terms("b1"))
    executor = ScriptedExecutor(scene, script)
    result = run_plan(pick_only_domain(), scene, executor, idle_retries=1)
    assert result.status is PlanStatus.NO_FEASIBLE_STATE and result.depth == 3
    assert [t.reason for t in result.network.transitions] == [R.NO_CANDIDATES, R.NO_CANDIDATES]
    assert result.network.graphs[0].progress and not result.network.graphs[1].progress
    assert ("pick_other_left", "b1") in result.network.graphs[2].excluded
    assert len(executor.sent) == len(script)


def test_a_dead_end_is_forgotten_once_a_graph_reaches_a_terminal() -> None:
    target_fails = [("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_PLAN)]
    script = [*target_fails, ("pick", "b1", "left", OK), ("handover", "b1", "left", NO_PLAN),  # dead end
              *target_fails, *_store_right("b1"),  # G1: b1-left excluded, b1 stored by the right arm
              ("pick", "red", "left", OK), ("place", "red", "left", OK)]  # G2: a new configuration
    scene = TableScene("red", _terms("b1", "b2"))
    result = run_plan(pick_only_domain(), scene, ScriptedExecutor(scene, script))
    assert result.solved and result.depth == 3
    assert ("pick_other_left", "b1") in result.network.graphs[1].excluded
    assert result.network.graphs[2].excluded == set()


def test_the_depth_limit_stops_the_network() -> None:
    target_fails = [("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_PLAN)]
    script = [*target_fails, *_store_left("b1"), *target_fails, *_store_left("b2")]
    scene = TableScene("red", _terms("b1", "b2", "b3"))
    result = run_plan(pick_only_domain(), scene, ScriptedExecutor(scene, script), depth_limit=2)
    assert result.status is PlanStatus.DEPTH_LIMIT and result.depth == 2
    assert [m.object_id for m in result.moved] == ["b1", "b2"]
    assert result.network.transitions == [Transition(0, 1, R.FAILURE_TERMINAL)]


def test_an_unreachable_target_ends_before_the_first_graph() -> None:
    scene = TableScene("red", _terms("b1"), unreachable=[("red", L), ("red", Rt)])
    executor = ScriptedExecutor(scene, [])
    result = run_plan(pick_only_domain(), scene, executor)
    assert result.status is PlanStatus.TARGET_UNREACHABLE
    assert result.depth == 0 and executor.sent == [] and result.counts.graphs == 0
    assert result.message == "target 'red' is out of reach of left, right"


def test_a_target_reachable_by_one_arm_is_tried_with_that_arm_only() -> None:
    scene = TableScene("red", _terms("b1"), unreachable=[("red", L)])
    # The goal area is the left arm's: the right arm hands the target over before it is placed.
    script: list[Step] = [("pick", "red", "right", OK), ("handover", "red", "right", OK), ("place", "red", "left", OK)]
    result = run_plan(pick_only_domain(), scene, ScriptedExecutor(scene, script))
    assert result.solved and result.moved == (MovedObject("red", (Rt, L), 0),)


def test_cancellation_between_tasks_keeps_the_partial_result() -> None:
    scene = TableScene("red", _terms("b1"))
    executor = ScriptedExecutor(scene, [("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_PLAN),
                                        ("pick", "b1", "left", OK)])
    result = run_plan(pick_only_domain(), scene, executor, cancel=lambda: len(executor.sent) >= 3)
    assert result.status is PlanStatus.INTERRUPTED
    assert result.moved == (MovedObject("b1", (L,), 0),) and len(executor.sent) == 3
    assert result.network.graphs[0].status is GraphStatus.ABANDONED


def test_ctrl_c_in_the_executor_ends_the_run_as_interrupted() -> None:
    scene = TableScene("red", _terms("b1"))
    executor = ScriptedExecutor(scene, [("pick", "red", "left", NO_PLAN)], interrupt_at=1)
    seen: list[str] = []
    result = run_plan(pick_only_domain(), scene, executor, observer=lambda e: seen.append(type(e).__name__))
    assert result.status is PlanStatus.INTERRUPTED and result.depth == 1
    assert seen[-2:] == ["GraphEnded", "PlanFinished"]
    assert result.network.graphs[0].status is GraphStatus.ABANDONED


class SlowReachScene(TableScene):
    """Reachability that takes as long as inverse kinematics would."""

    def reachable(self, object_id: str, arm: Arm) -> bool:
        time.sleep(0.005)
        return super().reachable(object_id, arm)


def test_task_planning_time_excludes_the_executor_the_observer_and_the_scene() -> None:
    # An accounting check, not a speed check: the sleeps lie inside the wall time and outside
    # task planning, so planning + sleeps <= wall holds on any machine, and fails if any sleep is counted.
    scene = SlowReachScene("red", _terms("b1"))
    executor = ScriptedExecutor(scene, [("pick", "red", "left", OK), ("place", "red", "left", OK)], sleep_s=0.05)
    observed: list[object] = []

    def slow_observer(event: object) -> None:
        observed.append(event)
        time.sleep(0.01)

    start = time.perf_counter()
    result = run_plan(pick_only_domain(), scene, executor, observer=slow_observer)
    wall = time.perf_counter() - start
    assert result.solved and result.counts.tasks_sent == 2  # two executor calls, 0.05 s each
    # 2 arms for the target up front, then 2 target picks and 2 other picks: 6 slow answers
    assert result.counts.scene_query_s >= 6 * 0.005
    slept = 2 * 0.05 + 0.01 * len(observed) + result.counts.scene_query_s
    assert 0 < result.task_planning_s <= wall - slept


def test_an_unknown_strategy_is_refused() -> None:
    scene = TableScene("red", _terms("b1"))
    with pytest.raises(ValueError, match="unknown selection strategy"):
        run_plan(pick_only_domain(), scene, ScriptedExecutor(scene, []), strategy="nope")


def test_the_loop_follows_another_domain_with_logical_steps() -> None:
    # domains/pick-place.yaml (the paper's Fig. 2): two action-less entry hyper-arcs, then one arm
    # picks ``any`` object and ``when`` conditions split target from obstacle.
    domain = load_domain(str(Path(__file__).resolve().parents[2] / "domains" / "pick-place.yaml")).domain
    scene = TableScene("red", _terms("b1", "b2"))
    script: list[Step] = [("pick", "red", "right", NO_PLAN), ("pick", "b1", "right", OK),
                          ("place", "b1", "right", OK), ("pick", "red", "right", OK), ("place", "red", "right", OK)]
    executor = ScriptedExecutor(scene, script)
    events: list[object] = []
    result = run_plan(domain, scene, executor, observer=events.append)
    assert result.solved and executor.script == [] and result.depth == 2
    assert result.moved == (MovedObject("b1", (Rt,), 0), MovedObject("red", (Rt,), 1))
    chosen = [e.candidate.hyper_arc for e in events if isinstance(e, StateChosen)]
    assert chosen[:4] == ["observe_graspable", "observe_gripper_empty", "pick_object", "pick_object"]
    assert chosen[4:] == ["place_object", "observe_graspable", "observe_gripper_empty", "pick_object", "place_target"]
    assert result.network.graphs[1].achieved_nodes() == (
        "graspable", "gripper_empty", "object_picked", "target_placed", "CURRENT_CONFIGURATION#1")


class _NothingMovedExecutor(ScriptedExecutor):
    """Reports execution failures as a skill does when a precondition fails: nothing executed."""

    def execute(self, task):  # type: ignore[no-untyped-def]
        ack = super().execute(task)
        if ack.status is EXEC_FAILED:
            from dataclasses import replace

            return replace(ack, executions=0, execution_s=0.0)
        return ack


def test_an_execution_failure_that_moved_nothing_chooses_again_instead_of_growing() -> None:
    script = [("pick", "red", "left", EXEC_FAILED),  # e.g. the left hand still holds something
              ("pick", "red", "right", OK), ("handover", "red", "right", OK), ("place", "red", "left", OK)]
    scene = TableScene("red", _terms("b1"))
    result = run_plan(pick_only_domain(), scene, _NothingMovedExecutor(scene, script))
    assert result.solved and result.depth == 1
    assert ("pick_target_left", "red") in result.network.graphs[0].excluded


def test_an_execution_failure_after_moving_grows_a_graph_on_the_same_configuration() -> None:
    script = [("pick", "red", "left", EXEC_FAILED),  # the grasp slipped: the robot did move
              ("pick", "red", "left", OK), ("place", "red", "left", OK)]
    scene = TableScene("red", _terms("b1"))
    result = run_plan(pick_only_domain(), scene, ScriptedExecutor(scene, script))
    assert result.solved and result.depth == 2
    assert [t.reason for t in result.network.transitions] == [R.EXECUTION_FAILURE]


_EVERY_PICK_FAILS: list[Step] = [("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_PLAN),
                                 ("pick", "b1", "left", NO_IK), ("pick", "b1", "right", NO_PLAN)]


@pytest.mark.parametrize("retries", [0, 3])
def test_idle_retries_bounds_the_graphs_grown_on_one_configuration(retries: int) -> None:
    scene = TableScene("red", _terms("b1"))
    executor = ScriptedExecutor(scene, _EVERY_PICK_FAILS * (retries + 1))
    result = run_plan(pick_only_domain(), scene, executor, idle_retries=retries)
    assert result.status is PlanStatus.NO_FEASIBLE_STATE and result.depth == retries + 1
    assert executor.script == []


def test_without_idle_retries_an_idle_configuration_is_retried_until_the_depth_limit() -> None:
    scene = TableScene("red", _terms("b1"))
    result = run_plan(pick_only_domain(), scene, ScriptedExecutor(scene, _EVERY_PICK_FAILS * 5), depth_limit=5)
    assert result.status is PlanStatus.DEPTH_LIMIT and result.depth == 5


def test_an_object_no_hand_can_pick_is_pushed_and_the_next_graph_grows() -> None:
    script = [*_EVERY_PICK_FAILS, ("push", "b1", "left", OK),  # G0: pushed aside
              ("pick", "red", "left", OK), ("place", "red", "left", OK)]  # G1: the target is free
    scene = TableScene("red", _terms("b1"))
    executor = ScriptedExecutor(scene, script)
    result = run_plan(clutter_domain(), scene, executor)
    assert result.solved and result.depth == 2 and executor.script == []
    assert result.network.graphs[0].terminal == "object_pushed"
    assert result.pushed == ("b1",) and [m.object_id for m in result.rearranged] == ["b1"]


def test_storage_and_table_out_of_room_end_with_storage_full() -> None:
    script = [("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_PLAN),
              ("pick", "b1", "right", OK), ("place", "b1", "right", AckStatus.NO_ROOM),
              ("place", "b1", "right", AckStatus.NO_ROOM)]
    scene = TableScene("red", _terms("b1"), unreachable=[("b1", Arm.LEFT)])
    executor = ScriptedExecutor(scene, script)
    result = run_plan(pick_only_domain(), scene, executor)
    assert result.status is PlanStatus.STORAGE_FULL and executor.script == []
    assert [t.to for t in executor.sent[-2:]] == [Place.STORAGE, Place.TABLE]


class _FaultyExecutor(ScriptedExecutor):
    """Marks the scripted execution failures as injected grasp misses."""

    def execute(self, task):  # type: ignore[no-untyped-def]
        ack = super().execute(task)
        if ack.status is EXEC_FAILED:
            from dataclasses import replace

            return replace(ack, faults=("grasp_miss",))
        return ack


def test_injected_faults_are_events_and_counted() -> None:
    script = [("pick", "red", "left", EXEC_FAILED), ("pick", "red", "left", EXEC_FAILED),
              ("pick", "red", "left", OK), ("place", "red", "left", OK)]
    scene = TableScene("red", _terms("b1"))
    events: list[object] = []
    result = run_plan(pick_only_domain(), scene, _FaultyExecutor(scene, script), observer=events.append)
    assert result.solved and result.depth == 3  # each fault grows a graph on the same configuration
    assert result.faults_injected == {"grasp_miss": 2}
    faults = [e for e in events if type(e).__name__ == "FaultInjected"]
    assert [(e.graph, e.kind) for e in faults] == [(0, "grasp_miss"), (1, "grasp_miss")]  # type: ignore[attr-defined]


class FallingScene(TableScene):
    """The target falls off the table while the first graph's object is moved (``LossReport``)."""

    def __init__(self, *args: object, **kwargs: object):
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]
        self.fallen: set[str] = set()

    def lost(self, object_id: str) -> bool:
        return object_id in self.fallen


def test_a_target_that_fell_ends_the_run_instead_of_growing_graphs_to_the_limit() -> None:
    scene = FallingScene("red", _terms("b1", "b2"))
    target_fails = [("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_PLAN)]

    class KnockingExecutor(ScriptedExecutor):
        def execute(self, task: Task) -> Acknowledgement:
            ack = super().execute(task)
            if task.skill == "place":  # storing b1 knocked the target over
                scene.fallen.add("red")
                scene.on_table.remove("red")
            return ack

    executor = KnockingExecutor(scene, [*target_fails, *_store_left("b1")])
    result = run_plan(pick_only_domain(), scene, executor, depth_limit=10)
    assert result.status is PlanStatus.TARGET_LOST and not result.solved
    assert result.depth == 1 and [m.object_id for m in result.rearranged] == ["b1"]
    assert executor.script == []  # nothing more was tried once the target was gone
