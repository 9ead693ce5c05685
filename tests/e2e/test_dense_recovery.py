"""End to end on the real Baxter: a run that starts with a full hand, and a run with injected grasp misses.

Both read the final scene back from the simulator (``planning.final_scene``): the target in the
goal area, nothing left in a hand.
"""

from __future__ import annotations

import json
from dataclasses import replace
from functools import lru_cache
from pathlib import Path

from golden_files import check_golden
from scene_objects import cylinder, region
from test_trace_goldens import GOLDENS, normalised

from tmp_idan_cli.planning import PlanOptions, final_scene, plan_scenario
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.domain_loader import load_domain
from tmp_idan_cli.schema.scenario_loader import load_scenario
from tmp_idan_cli.task_planner import events as ev
from tmp_idan_cli.task_planner.loop import run_plan
from tmp_idan_cli.task_planner.protocol import Task
from tmp_idan_cli.tmp_interface.interface import TmpInterface
from tmp_idan_cli.trace.report import RunReport

ROOT = Path(__file__).resolve().parents[2]


def test_a_run_that_starts_with_an_object_in_hand_resumes_from_it() -> None:
    loaded = load_scenario(str(ROOT / "scenarios" / "target-free.yaml"))
    others = [o.id for o in loaded.scenario.objects if o.id != loaded.scenario.target]
    with TmpInterface(loaded.scenario) as tmpi:
        # as if a skill had failed part-way: the left hand holds the first object it can pick
        other = next(o for o in others if tmpi.execute(Task("pick", o, Arm.LEFT)).ok)
        events: list[ev.PlanEvent] = []
        result = run_plan(load_domain(str(ROOT / "domains" / "baxter-clutter.yaml")).domain, tmpi.knowledge, tmpi,
                          depth_limit=6, observer=events.append)
        scene = final_scene(tmpi.perception, loaded.scenario.target)
    chosen = [(e.candidate.hyper_arc, e.candidate.object_id) for e in events if isinstance(e, ev.StateChosen)]
    assert chosen[0] == ("resume_object_left", other)  # the next graph starts from what the hand holds
    assert result.solved, result.message
    assert scene.target_in_goal and scene.held == ()
    assert other not in scene.on_table  # it went on to storage (or a buffer off the target's way)


def test_injected_grasp_misses_grow_graphs_and_leave_no_hand_full() -> None:
    loaded = load_scenario(str(ROOT / "scenarios" / "target-free.yaml"))
    report = plan_scenario(loaded, PlanOptions(faults={"grasp_miss": 0.5, "seed": 3}))
    r = report.result
    assert r.solved, r.message
    misses = r.faults_injected.get("grasp_miss", 0)
    assert misses >= 1 and r.depth == misses + 1  # each miss grows one graph on the same configuration
    assert sum(isinstance(e, ev.FaultInjected) for e in report.events) == misses
    assert report.final_scene is not None and report.final_scene.target_in_goal and report.final_scene.held == ()
    again = plan_scenario(loaded, PlanOptions(faults={"grasp_miss": 0.5, "seed": 3}))
    assert again.result.faults_injected == r.faults_injected and again.result.depth == r.depth


@lru_cache(maxsize=None)
def _boxed() -> tuple[RunReport, dict[str, tuple[float, float]]]:
    loaded = load_scenario(str(ROOT / "scenarios" / "boxed-target.yaml"))
    # The check budget of a 1 s query with a wall-clock bound loose enough never to fire on a
    # loaded machine, so that the golden reproduces (the way home after the second push is planned).
    limits = loaded.scenario.limits.model_copy(update={"motion_time_s": 5.0, "motion_checks": 5000})
    loaded = replace(loaded, scenario=loaded.scenario.model_copy(update={"limits": limits}))
    return plan_scenario(loaded, PlanOptions()), {o.id: o.position for o in loaded.scenario.objects}


def test_a_target_boxed_in_by_boxes_no_centred_grasp_can_pick_is_freed_by_off_centre_picks() -> None:
    # No centred grasp fits any of the four boxes.  Before off-centre grasps (off_centre.py) the
    # planner pushed `front` and `back` aside (d = 3); now the side boxes are picked at their free
    # outer ends and `front` at its end past the target, and nothing needs pushing.
    report, start = _boxed()
    r, scene = report.result, report.final_scene
    assert r.solved, r.message
    assert r.pushed == () and [m.object_id for m in r.rearranged] == ["left", "front", "right"] and r.depth == 4
    picks = [e.ack.message for e in report.events if isinstance(e, ev.Acknowledged) and e.ack.task.skill == "pick"
             and e.ack.ok and e.ack.task.object_id != "t"]
    assert len(picks) == 3 and all("off its centre" in m for m in picks), picks
    # read from the simulator: the target delivered, the three in storage, `back` where it stood
    assert scene is not None and scene.target_in_goal and scene.held == () and scene.fallen == ()
    assert {"left", "front", "right"} <= set(scene.in_storage)
    x, y, _ = scene.positions["back"]
    assert ((x - start["back"][0]) ** 2 + (y - start["back"][1]) ** 2) ** 0.5 < 0.002


def test_the_boxed_target_trace_matches_its_golden() -> None:
    # The dense case's golden: three off-centre picks, then the target (rewrite with TMP_IDAN_UPDATE_GOLDENS=1).
    report, _ = _boxed()
    actual = normalised({k: v for k, v in report.to_json().items() if k != "scenario"})
    check_golden(GOLDENS / "boxed-target.json", json.dumps(actual, indent=1) + "\n", parse=json.loads)


def test_no_room_in_storage_nor_on_the_table_ends_storage_full() -> None:
    from tmp_idan_cli.task_planner.result import PlanStatus
    from tmp_idan_cli.schema.scenario import Limits, Scene, Table

    # A table too small for a buffer 15 cm from the target, beside a one-slot storage already
    # taken; the domain's target picks made dearer than any other, so b1 is removed first.
    c = (0.68, 0.05)
    scene = Scene(objects=(cylinder("red", c, color="red"), cylinder("b1", (0.68, -0.03)),
                           cylinder("s1", (0.50, -0.62))),
                  target="red", table=Table(center=c, size=(0.24, 0.24), height=-0.10),
                  storage=region((0.50, -0.62), (0.05, 0.05), -0.10),
                  limits=Limits(depth=4, motion_checks=8000), seed=1)
    domain = load_domain(str(ROOT / "domains" / "baxter-clutter.yaml")).domain
    arcs = {k: (a.model_copy(update={"cost": 50.0}) if k.startswith("pick_target") else a)
            for k, a in domain.hyper_arcs.items()}
    with TmpInterface(scene) as tmpi:
        events: list[ev.PlanEvent] = []
        result = run_plan(domain.model_copy(update={"hyper_arcs": arcs}), tmpi.knowledge, tmpi, depth_limit=4,
                          observer=events.append)
        final = final_scene(tmpi.perception, "red")
    no_room = [e.ack.task.to.value for e in events if isinstance(e, ev.Acknowledged)  # type: ignore[union-attr]
               and e.ack.status.value == "no_room"]
    assert result.status is PlanStatus.STORAGE_FULL, result.message
    assert no_room == ["storage", "table"] and result.depth == 1
    assert final.held == () and final.in_storage == ("s1",) and "b1" in final.on_table  # put back
