"""The rich text of a run: the trace renderer, the live progress line and the end-of-run summary.

Driven by the scripted executor (no simulator): the text must name what happened, in order.
"""

from __future__ import annotations

import io

from planner_doubles import ScriptedExecutor, TableScene, pick_only_domain
from rich.console import Console
from test_planner_loop import GROWTH_SCRIPT, _terms

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.task_planner import events as ev
from tmp_idan_cli.task_planner.loop import run_plan
from tmp_idan_cli.task_planner.protocol import Task
from tmp_idan_cli.task_planner.result import PlanResult
from tmp_idan_cli.trace.perception_events import ObjectFirstSeen
from tmp_idan_cli.trace.progress import LiveProgress
from tmp_idan_cli.trace.render import TraceRenderer
from tmp_idan_cli.trace.report import FinalScene, RunReport, render_summary


def _console() -> tuple[Console, io.StringIO]:
    out = io.StringIO()
    return Console(file=out, width=200, color_system=None, highlight=False), out


def _run(observer: object, cut_by_clock: bool = False) -> PlanResult:
    scene = TableScene("red", _terms("b1", "b2", "b3"))
    executor = ScriptedExecutor(scene, list(GROWTH_SCRIPT), cut_by_clock=cut_by_clock)
    return run_plan(pick_only_domain(), scene, executor, depth_limit=10, observer=observer)  # type: ignore[arg-type]


def test_the_trace_names_every_graph_choice_exclusion_and_acknowledgement() -> None:
    console, out = _console()
    result = _run(TraceRenderer(console, max_candidates=2))
    assert result.solved
    lines = out.getvalue().splitlines()
    text = "\n".join(lines)
    assert lines[0] == "target red: reachable by left, right"
    assert "G0  virtual node INIT#0  (initial configuration)" in text
    assert "G1  virtual node INIT#1  (after failure terminal)" in text
    assert "G2  virtual node INIT#2  (after execution failure)" in text
    # candidates keep their parentheses (not eaten as markup), the cheapest two shown, the rest counted
    feasible = next(line for line in lines if line.startswith("  feasible ("))
    assert feasible.startswith("  feasible (8): pick_target_left(red) 0.200, pick_target_right(red) 0.300, … 6 more")
    assert "  excluded pick_target_left(red): no_motion_plan" in lines
    assert "  excluded pick_target_right(red): no_ik" in lines
    assert "    task 1/1: handover b1 with left arm → right" in lines
    assert "      motion RRTConnect left pick: failed 10.0 ms, 42 checks" in lines
    assert "      motion RRTConnect left handover: solved 10.0 ms, 42 checks" in lines
    assert "      executed 1 trajectories in 0.25 s" in lines
    assert "    ack execution_failed — execution_failed" in lines
    assert "  chosen pick_other_left(b1)  cost 10.400  (paper)" in lines
    assert [line.strip() for line in lines if line.strip().startswith("G") and " virtual " not in line] == [
        "G0 failed at object_stored", "G1 abandoned", "G2 failed at object_stored", "G3 solved at target_retrieved"]


def test_the_trace_shows_faults_and_objects_seen_by_the_camera() -> None:
    console, out = _console()
    render = TraceRenderer(console)
    render(ObjectFirstSeen(None, "b1", "box", (0.61, -0.02, -0.04), (0.03, 0.04, 0.12)))
    render(ObjectFirstSeen(2, "c7", "cylinder", (0.7, 0.1, -0.04), (0.04, 0.12)))
    render(ev.FaultInjected(1, "grasp_miss", Task("pick", "b1", Arm.LEFT)))
    assert out.getvalue().splitlines() == [
        "seen b1: box 30 × 40 × 120 mm at (0.610, -0.020)",
        "  seen c7: cylinder 40 × 120 mm at (0.700, 0.100)",
        "    fault injected grasp miss: pick b1",
    ]


def test_the_live_line_follows_depth_task_attempts_and_moves() -> None:
    console, out = _console()
    with LiveProgress(console, "scenarios/x.yaml", depth_limit=10) as live:
        assert live._text().startswith("scenarios/x.yaml: depth 0/10 · starting the simulator")
        result = _run(live)
    assert result.solved
    # four graphs; the last task sent was placing the target; three graphs ended at a terminal
    assert live._text() == (f"scenarios/x.yaml: depth 4/10 · place red with the left arm · "
                            f"{result.counts.motion_attempts} motion attempts · 3 moved")
    assert out.getvalue() == ""  # not a terminal: rich draws no status line into a pipe or a log
    unbounded = LiveProgress(console, "s", depth_limit=None)
    unbounded.note("loading")
    assert unbounded._text() == "s: depth 0 · loading · 0 motion attempts · 0 moved"


def _report(result: PlanResult, final: FinalScene | None) -> RunReport:
    return RunReport("scenarios/x.yaml", 1, "paper", "RRTConnect", result, final, wall_s=2.5)


def test_the_summary_has_table_ii_columns_the_moves_and_the_simulators_word() -> None:
    result = _run(None)
    final = FinalScene(True, ("b1", "b2"), ("b3",), ("b9",))
    console, out = _console()
    render_summary(console, _report(result, final))
    text = out.getvalue()
    assert text.lstrip().startswith("scenarios/x.yaml: solved — target 'red' retrieved at depth 4")
    for name, value in [("network depth d", "4"), ("objects re-arranged", "2"), ("faults injected", "none"),
                        ("motion-planning attempts", str(result.counts.motion_attempts)),
                        ("wall time (s)", "2.5")]:
        assert any(name in line and line.rstrip(" │|").endswith(value) for line in text.splitlines()), name
    moves = [line for line in text.splitlines() if " G" in line and ("→" in line or "left" in line or "right" in line)]
    assert any("b1" in m and "left → right" in m and "G0" in m for m in moves)
    assert any("red (target)" in m and "G3" in m for m in moves)
    assert "simulator: target in the goal area; 2 in storage, 1 on the table, 1 fallen: b9" in text


def test_an_unsolved_run_says_why_and_where_the_target_is() -> None:
    scene = TableScene("red", _terms("b1"), unreachable=[("red", Arm.LEFT), ("red", Arm.RIGHT)])
    result = run_plan(pick_only_domain(), scene, ScriptedExecutor(scene, []), depth_limit=1)
    assert not result.solved
    console, out = _console()
    render_summary(console, _report(result, FinalScene(False, (), ("red", "b1"), ())))
    text = out.getvalue()
    assert f"not solved ({result.status.value})" in text
    assert "objects moved, in order" not in text
    assert "simulator: target not in the goal area; 0 in storage, 2 on the table" in text


def test_queries_the_clock_cut_are_counted_shown_and_left_out_of_goldens() -> None:
    console, out = _console()
    result = _run(TraceRenderer(console), cut_by_clock=True)
    assert result.counts.motion_attempts > 0 and result.counts.motion_cut_by_clock == result.counts.motion_attempts
    assert "      motion RRTConnect left pick: failed 10.0 ms, 42 checks, cut by the clock" in out.getvalue().splitlines()
    summary, text = _console()
    render_summary(summary, _report(result, None))
    assert f"{result.counts.motion_attempts} motion queries ended on the clock" in text.getvalue()
    data = _report(result, None).to_json()
    assert data["motion_queries_cut_by_clock"] == result.counts.motion_attempts
    assert "motion_queries_cut_by_clock" not in ev.drop_timings(data)  # the machine's, not the plan's
    assert all("cut_by_clock" not in a for e in ev.drop_timings(data)["events"] if e["type"] == "Acknowledged"
               for a in e["ack"]["attempts"])


def test_a_run_the_clock_never_cut_says_nothing_of_it() -> None:
    result = _run(None)
    assert result.counts.motion_cut_by_clock == 0
    console, out = _console()
    render_summary(console, _report(result, None))
    assert "ended on the clock" not in out.getvalue()
