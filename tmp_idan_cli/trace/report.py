"""Trace: the run report — the paper's Table II columns for one run, its JSON form and its table.

The report joins what the planner did (``PlanResult`` and its events) with what the simulator
shows at the end (``FinalScene``, read by perception), so a reader can check that the two agree.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Sequence

from tmp_idan_cli.task_planner import events as ev
from tmp_idan_cli.task_planner.result import PlanResult


@dataclass(frozen=True)
class FinalScene:
    """Where every object is at the end, as perception reads it from the simulator."""

    target_in_goal: bool
    in_storage: tuple[str, ...]
    on_table: tuple[str, ...]
    fallen: tuple[str, ...]  # off the table, not in storage or the goal area
    held: tuple[str, ...] = ()
    positions: dict[str, tuple[float, float, float]] = field(default_factory=dict)  # base frame, metres

    def to_json(self) -> dict[str, Any]:
        return {
            "target_in_goal": self.target_in_goal,
            "in_storage": list(self.in_storage),
            "on_table": list(self.on_table),
            "fallen": list(self.fallen),
            "held": list(self.held),
            "positions": {k: [round(v, 4) for v in xyz] for k, xyz in sorted(self.positions.items())},
        }


@dataclass
class EventLog:
    """An observer that keeps every event, for ``--json`` and the golden files."""

    events: list[ev.PlanEvent] = field(default_factory=list)

    def __call__(self, event: ev.PlanEvent) -> None:
        self.events.append(event)


@dataclass(frozen=True)
class RunReport:
    scenario: str
    seed: int
    selection: str
    planner: str
    result: PlanResult
    final_scene: FinalScene | None
    events: Sequence[ev.PlanEvent] = ()
    wall_s: float = 0.0
    perception: dict[str, Any] | None = None  # which perception ran and, for the camera, its measured quality
    decisions_s: Sequence[float] = ()  # each selection query's time (blockers, fewest), for the bench
    # the same queries' CPU time (process_time): on a loaded machine wall time is 3-8x inflated
    decisions_cpu_s: Sequence[float] = ()

    @property
    def rearranged(self) -> list[str]:
        return [m.object_id for m in self.result.rearranged]

    def to_json(self, with_events: bool = True) -> dict[str, Any]:
        r = self.result
        c = r.counts
        data: dict[str, Any] = {
            "scenario": self.scenario,
            "seed": self.seed,
            "selection": self.selection,
            "planner": self.planner,
            "solved": r.solved,
            "status": r.status.value,
            "message": r.message,
            "target": r.target,
            "depth": r.depth,
            "objects_rearranged": len(self.rearranged),
            "rearranged": self.rearranged,
            "objects_pushed": len(r.pushed),
            "pushed": list(r.pushed),
            "faults_injected": dict(r.faults_injected),
            "moved": [m.to_json() for m in r.moved],
            "task_planning_s": r.task_planning_s,
            "task_planning_per_graph_s": r.task_planning_s / r.depth if r.depth else 0.0,
            "scene_query_s": c.scene_query_s,
            "motion_planning_s": c.motion_planning_s,
            "motion_planning_attempts": c.motion_attempts,
            "motion_plans_solved": c.motion_solved,
            "motion_queries_cut_by_clock": c.motion_cut_by_clock,
            "motion_executions": c.executions,
            "execution_s": c.execution_s,
            "graphs": c.graphs,
            "wall_s": self.wall_s,
            "final_scene": self.final_scene.to_json() if self.final_scene else None,
            "perception": self.perception,
        }
        if with_events:
            data["events"] = [e.to_json() for e in self.events]
        return data


def render_summary(console: Any, report: RunReport) -> None:
    """The end-of-run summary: Table II's columns for this run, then the moved objects in order."""
    from rich.table import Table

    r = report.result
    c = r.counts
    verdict = "[bold green]solved[/]" if r.solved else f"[bold red]not solved[/] ({r.status.value})"
    console.print(f"\n{report.scenario}: {verdict}" + (f" — {r.message}" if r.message else ""))

    table = Table(title="run summary (the paper's Table II columns)", title_justify="left", show_header=False)
    table.add_column("quantity")
    table.add_column("value", justify="right")
    rows = (
        ("solved", "yes" if r.solved else "no"),
        ("network depth d", str(r.depth)),
        ("objects re-arranged", str(len(report.rearranged))),
        ("  of them pushed", str(len(r.pushed))),
        ("faults injected", ", ".join(f"{k} {v}" for k, v in r.faults_injected.items()) or "none"),
        ("task planning (s)", f"{r.task_planning_s:.4f}"),
        ("  per graph (ms)", f"{1000 * r.task_planning_s / r.depth:.3f}" if r.depth else "-"),
        ("knowledge-base and blocker queries (s)", f"{c.scene_query_s:.3f}"),
        ("motion planning (s)", f"{c.motion_planning_s:.3f}"),
        ("motion-planning attempts", str(c.motion_attempts)),
        ("  cut by the clock", str(c.motion_cut_by_clock)),
        ("motion executions", str(c.executions)),
        ("execution (s)", f"{c.execution_s:.2f}"),
        ("wall time (s)", f"{report.wall_s:.1f}"),
    )
    for name, value in rows:
        table.add_row(name, value)
    console.print(table)
    if c.motion_cut_by_clock:
        console.print(f"[yellow]{c.motion_cut_by_clock} motion queries ended on the clock before their check budget[/] "
                      "(the machine was slower than the budget assumes): this run may not reproduce with the same "
                      "seed. Set limits.motion_checks and a larger limits.motion_time_s to make the count the bound.")

    if r.moved:
        moved = Table(title="objects moved, in order", title_justify="left")
        for column in ("#", "object", "arms", "graph"):
            moved.add_column(column)
        for i, m in enumerate(r.moved, start=1):
            name = f"{m.object_id} (target)" if m.object_id == r.target else m.object_id
            moved.add_row(str(i), name, " → ".join(a.value for a in m.arms), f"G{m.graph}")
        console.print(moved)

    if report.final_scene is not None:
        f = report.final_scene
        goal = "in the goal area" if f.target_in_goal else "[red]not in the goal area[/]"
        console.print(
            f"simulator: target {goal}; {len(f.in_storage)} in storage, {len(f.on_table)} on the table"
            + (f", [red]{len(f.fallen)} fallen: {', '.join(f.fallen)}[/]" if f.fallen else "")
        )
