"""Trace events: their order, their JSON form, and determinism across runs."""

from __future__ import annotations

import json

from planner_doubles import NO_PLAN, OK, ScriptedExecutor, TableScene, pick_only_domain
from test_planner_loop import GROWTH_SCRIPT, _terms
from tmp_idan_cli.task_planner import events as ev
from tmp_idan_cli.task_planner.loop import run_plan


def _trace() -> list[ev.PlanEvent]:
    scene = TableScene("red", _terms("b1", "b2", "b3"))
    events: list[ev.PlanEvent] = []
    run_plan(pick_only_domain(), scene, ScriptedExecutor(scene, GROWTH_SCRIPT), depth_limit=10, observer=events.append)
    return events


def test_events_are_deterministic_apart_from_timings() -> None:
    first = [ev.drop_timings(e.to_json()) for e in _trace()]
    second = [ev.drop_timings(e.to_json()) for e in _trace()]
    assert first == second
    assert json.loads(json.dumps(first)) == first  # plain JSON types only


def test_every_event_names_its_type_and_graph_and_timings_end_in_s() -> None:
    events = _trace()
    for event in events:
        data = event.to_json()
        assert data["type"] == type(event).__name__ and "graph" in data
    finished = events[-1].to_json()
    assert {"task_planning_s", "status", "depth", "moved", "counts", "network"} <= set(finished["result"])
    assert "task_planning_s" not in ev.drop_timings(finished)["result"]
    acks = [e.to_json()["ack"] for e in events if isinstance(e, ev.Acknowledged)]
    assert acks and all("execution_s" in ack for ack in acks)
    assert all("time_s" in attempt for ack in acks for attempt in ack["attempts"])
    assert any(ack["attempts"] for ack in acks)


def test_the_second_graph_is_one_execution_failure() -> None:
    events = [e for e in _trace() if e.graph == 1]
    assert [type(e).__name__ for e in events] == ["GraphGrown", "FeasibleStates", "StateChosen", "TaskSent",
                                                 "Acknowledged", "GraphEnded"]
    grown, feasible, chosen, sent, ack, ended = (e.to_json() for e in events)
    assert grown == {"type": "GraphGrown", "graph": 1, "label": "INIT#1", "reason": "failure_terminal"}
    assert feasible["candidates"][0] == {"hyper_arc": "pick_target_left", "object": "red", "cost": 0.2}
    assert len(feasible["candidates"]) == 6
    assert chosen == {"type": "StateChosen", "graph": 1, "strategy": "paper", "cost": 0.2,
                      "candidate": {"hyper_arc": "pick_target_left", "object": "red", "cost": 0.2}}
    assert sent == {"type": "TaskSent", "graph": 1, "hyper_arc": "pick_target_left", "step": 0, "steps": 1,
                    "task": {"skill": "pick", "object": "red", "arm": "left", "to": None}}
    assert ack["ack"]["status"] == "execution_failed" and ack["ack"]["executions"] == 1
    assert ev.drop_timings(ack)["ack"]["attempts"] == [
        {"planner": "RRTConnect", "arm": "left", "purpose": "pick", "solved": True, "validity_checks": 42,
         "path_length": 1.5}]
    assert ended == {"type": "GraphEnded", "graph": 1, "status": "abandoned", "terminal": None,
                     "reason": "execution_failure", "achieved": ["INIT#1"]}


def test_a_run_opens_with_the_reachability_check_and_ends_with_the_result() -> None:
    events = _trace()
    assert events[0].to_json() == {"type": "TargetChecked", "graph": None, "target": "red",
                                   "arms": ["left", "right"], "reachable": ["left", "right"]}
    assert isinstance(events[-1], ev.PlanFinished) and events[-1].graph == 3
    assert events[-1].to_json()["result"]["status"] == "solved"
    excluded = [e.to_json() for e in events if isinstance(e, ev.CandidateExcluded)]
    assert excluded[0] == {"type": "CandidateExcluded", "graph": 0, "status": "no_motion_plan",
                           "candidate": {"hyper_arc": "pick_target_left", "object": "red", "cost": 0.2}}
    ends = [e.to_json() for e in events if isinstance(e, ev.GraphEnded)]
    assert [(e["status"], e["terminal"], e["reason"]) for e in ends] == [
        ("failed", "object_stored", "failure_terminal"), ("abandoned", None, "execution_failure"),
        ("failed", "object_stored", "failure_terminal"), ("solved", "target_retrieved", None)]
    assert ends[0]["achieved"] == ["object_held_left", "object_held_right", "object_stored", "INIT#0"]


def test_a_graph_left_for_want_of_candidates_says_so() -> None:
    fails = [("pick", "red", "left", NO_PLAN), ("pick", "red", "right", NO_PLAN),
             ("pick", "b1", "left", NO_PLAN), ("pick", "b1", "right", NO_PLAN)]
    scene = TableScene("red", _terms("b1"))
    events: list[ev.PlanEvent] = []
    run_plan(pick_only_domain(), scene, ScriptedExecutor(scene, [*fails, *fails[:2], ("pick", "b1", "left", OK),
                                                               ("handover", "b1", "left", OK),
                                                               ("place", "b1", "right", OK)]),
             depth_limit=2, observer=events.append)
    ends = [e.to_json() for e in events if isinstance(e, ev.GraphEnded)]
    assert [e["reason"] for e in ends] == ["no_candidates", "failure_terminal"]
    assert events[-1].to_json()["result"]["status"] == "depth_limit"
