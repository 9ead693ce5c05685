"""Benchmarks: one run in a worker process — plan the scenario, then (optionally) the PDDL baseline.

``execute_run`` is what every executor calls: a top-level function of plain data in and a plain
dict out, so it pickles to a process pool and to Dask alike.  The PyBullet clients are created
here, inside the worker.  Peak memory is the worker's own peak resident set, read before the PDDL
baseline starts (a fresh process per run for the local executors, so the peak is this run's).
"""

from __future__ import annotations

import resource
import statistics
import sys
import time
import traceback
from typing import Any

from tmp_idan_cli.bench.runs import RunSpec, faults_label, load_run_scenario
from tmp_idan_cli.bench.timeline import Timeline, geometry_timed, median_ms


def peak_rss_mb() -> float:
    """This process's peak resident set size (ru_maxrss is KiB on Linux, bytes on macOS)."""
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return peak / (1024 * 1024) if sys.platform == "darwin" else peak / 1024


def execute_run(spec: RunSpec) -> dict[str, Any]:
    """One row of the sweep; a run that raises becomes a row with ``status: error`` and the reason."""
    started, started_cpu = time.perf_counter(), time.process_time()
    row: dict[str, Any] = {"objects": spec.objects, "run": spec.run, "seed": spec.seed, "selection": spec.selection,
                           "perception": spec.perception, "faults": faults_label(dict(spec.faults)),
                           "scene": spec.axes.label}
    try:
        if spec.minimum:
            row.update(_minimum(spec))
        row.update(_our_run(spec))
        if row.get("minimum") is not None and row.get("solved"):  # a failed run's moves say nothing
            row["from_minimum"] = row["objects_rearranged"] + row["objects_pushed"] - row["minimum"]
        row["peak_rss_mb"] = peak_rss_mb()
    except Exception as error:  # a failed run is a result to report, not the end of the sweep
        row.update(status="error", solved=False, error=f"{type(error).__name__}: {error}",
                   traceback=traceback.format_exc(limit=6))
    if spec.pddl and row.get("status") != "error":
        try:
            row.update(_baseline(spec))
        except Exception as error:  # the baseline failing leaves our run's figures standing
            row.update(pddl_status=f"error: {type(error).__name__}: {error}",
                       pddl_traceback=traceback.format_exc(limit=6))
    row["wall_s"] = time.perf_counter() - started
    row["cpu_s"] = time.process_time() - started_cpu  # load-independent, unlike wall_s
    return row


def _our_run(spec: RunSpec) -> dict[str, Any]:
    from tmp_idan_cli.planning import PlanOptions, plan_scenario

    loaded = load_run_scenario(spec)
    timeline = Timeline()
    with geometry_timed(timeline):
        options = PlanOptions(selection=spec.selection, perception=spec.perception,
                              faults=dict(spec.faults) or None)
        over_cap = _cpu_cap(spec.axes.cpu_cap_s)
        report = plan_scenario(loaded, options, observer=timeline, cancel=over_cap)
    r, c = report.result, report.result.counts
    graphs = timeline.per_graph()
    search = [g.search_s for g in graphs]
    engine = [g.engine_s for g in graphs]
    d = r.depth
    final = report.final_scene
    capped = r.status.value == "interrupted" and over_cap is not None and over_cap()
    return {
        "target": r.target,
        "solved": r.solved,
        # a run stopped by the profile's CPU cap is its own status, not an interruption by the user
        "status": "cpu_cap" if capped else r.status.value,
        "d": d,
        "objects_rearranged": len(report.rearranged),
        "rearranged": report.rearranged,
        "objects_pushed": len(r.pushed),
        "faults_injected": dict(r.faults_injected),
        "left_in_hand": list(final.held) if final else [],
        "target_in_goal": bool(final and final.target_in_goal),
        # The engine's own clock (PlanResult.task_planning_s), and the same time summed from the
        # event gaps per graph (timeline.py) with the geometric queries taken out: the two agree
        # to within the observer's overhead, which checks the per-graph attribution.
        "tp_s": r.task_planning_s,
        "tp_search_s": sum(search),
        "tp_geometry_s": sum(g.geometry_s for g in graphs),
        "scene_query_s": getattr(c, "scene_query_s", None),
        # per graph, measured (event gaps), not TP total / d
        "tp_graph_median_ms": median_ms(search),
        "tp_graph_with_geometry_median_ms": median_ms(engine),
        "mp_s": c.motion_planning_s,
        "mp_attempts": c.motion_attempts,
        "mp_cut_by_clock": c.motion_cut_by_clock,  # queries the clock ended: the row may not reproduce
        "mp_attempt_median_ms": median_ms(timeline.attempt_s),
        "executions": c.executions,
        "execution_s": c.execution_s,
        "plan_wall_s": report.wall_s,
        "decisions": len(report.decisions_s),
        "decision_median_s": statistics.median(report.decisions_s) if report.decisions_s else None,
        "decision_max_s": max(report.decisions_s, default=None),
        # CPU time: the first decision is the cold one (IK of every object it asks about)
        "decision_cpu_first_s": report.decisions_cpu_s[0] if report.decisions_cpu_s else None,
        "decision_cpu_median_s": statistics.median(report.decisions_cpu_s) if report.decisions_cpu_s else None,
        "decision_cpu_max_s": max(report.decisions_cpu_s, default=None),
        **perception_columns(report.perception),
        "graphs": [
            {"engine_s": g.engine_s, "search_s": g.search_s, "geometry_s": g.geometry_s, "attempts": g.attempts,
             "motion_s": g.motion_s, "executions": g.executions, "execution_s": g.execution_s}
            for g in graphs
        ],
    }


def _cpu_cap(cap_s: float | None):  # type: ignore[no-untyped-def]
    """A ``cancel`` callable true once this process has used ``cap_s`` of CPU since now (None: never)."""
    if cap_s is None:
        return None
    started = time.process_time()
    return lambda: time.process_time() - started > cap_s


def _minimum(spec: RunSpec) -> dict[str, Any]:
    """The exhaustive minimum of objects to move on the run's scene, before anything moves
    (collision queries only, truth perception); ``None`` when no set of picks frees the target."""
    from tmp_idan_cli.tmp_interface.interface import TmpInterface

    started = time.perf_counter()
    with TmpInterface(load_run_scenario(spec).scenario) as tmpi:
        minimum = tmpi.fewest_objects()
    return {"minimum": minimum, "minimum_s": time.perf_counter() - started}


def perception_columns(quality: dict[str, Any] | None) -> dict[str, Any]:
    """The camera's measured quality as flat columns (none for truth, which measures nothing)."""
    if not quality or quality.get("mode") == "truth":
        return {}
    return {
        "perception_position_error_median_mm": quality["position_error_mm"]["median"],
        "perception_position_error_max_mm": quality["position_error_mm"]["max"],
        "perception_size_error_median_mm": quality["size_error_mm"]["median"],
        "perception_size_error_max_mm": quality["size_error_mm"]["max"],
        "perception_seen_at_start": quality["seen_at_start"],
        "perception_observation_s": quality["observation_s"],
    }


def _baseline(spec: RunSpec) -> dict[str, Any]:
    from tmp_idan_cli.pddl.planner_call import available
    from tmp_idan_cli.pddl.replanning import run_baseline
    from tmp_idan_cli.tmp_interface.interface import TmpInterface

    missing = available()
    if missing is not None:
        return {"pddl_status": missing}
    scenario = load_run_scenario(spec).scenario  # the same scenario and seed as our run
    with TmpInterface(scenario) as tmpi:
        result = run_baseline(tmpi, depth=spec.pddl_depth)
    steps = result.steps
    totals = [s.total_s for s in steps]
    searches = [s.search_s for s in steps if s.search_s is not None]
    return {
        "pddl_planner": result.planner,
        "pddl_status": result.status,
        "pddl_solved": result.solved,
        "pddl_steps": len(steps),
        "pddl_search_s": result.search_s,
        "pddl_total_s": result.total_s,
        "pddl_translate_s": sum(s.translate_s or 0.0 for s in steps),
        "pddl_encode_s": result.encode_s,
        "pddl_step_search_median_ms": statistics.median(searches) * 1e3 if searches else None,
        "pddl_step_total_median_ms": statistics.median(totals) * 1e3 if totals else None,
        "pddl_removed": result.removed,
        "pddl_objects_removed": len(result.removed),
        "pddl_geometry_s": result.geometry_s,
        "pddl_wall_s": result.wall_s,
        "pddl_trace": [
            {"action": s.action, "ack": s.ack, "objects": s.objects, "blocks": s.blocks, "search_s": s.search_s,
             "translate_s": s.translate_s, "total_s": s.total_s, "note": s.note}
            for s in steps
        ],
    }
