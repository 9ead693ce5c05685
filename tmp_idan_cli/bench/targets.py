"""Benchmarks: the issue's performance targets, checked against what this sweep measured.

Each target is reported as measured here, met or not, or "not measured" when the sweep lacks the
runs it needs (e.g. no 64-object run); nothing is asserted in a test, the command reports.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Iterable

from tmp_idan_cli.bench import summary as s

DEFAULT_SWEEP_RUNS = 24
SWEEP_BUDGET_S = 30 * 60
SELECTIONS_SWEEP_BUDGET_S = 45 * 60  # every selection, 3 runs per count, on this 2-core machine
SWEEP_WORKERS = 2


@dataclass(frozen=True)
class Target:
    name: str
    goal: str
    measured: str
    met: bool | None  # None: not measured by this sweep
    note: str = ""


def _fmt(value: float | None, unit: str, digits: int = 3) -> str:
    return "—" if value is None else f"{value:.{digits}g} {unit}".strip()


def check_targets(rows: Iterable[dict[str, Any]], sweep_wall_s: float | None = None) -> list[Target]:
    rows = s.ok(rows)
    paper_rows = [r for r in rows if r["selection"] == "paper"] or rows
    largest = max((int(r["objects"]) for r in rows), default=None)
    at_largest = [r for r in rows if int(r["objects"]) == largest]
    out: list[Target] = []

    graph = s.median(s.column(paper_rows, "tp_graph_median_ms"))
    engine = s.median(s.column(paper_rows, "tp_graph_with_geometry_median_ms"))
    out.append(Target("task planning per graph (median)", "≤ 0.1 ms", _fmt(graph, "ms"),
                      None if graph is None else graph <= 0.1,
                      f"AND/OR graph work; with the reach tests and blocker queries: {_fmt(engine, 'ms')}"))

    fit = s.tp_fit(paper_rows)
    r2 = fit.r2 if fit else None
    depths = sorted({int(r["d"]) for r in paper_rows if r.get("d")})
    spread = f"d = {depths[0]}..{depths[-1]}, {len(depths)} distinct" if depths else ""
    # a fit over mostly d = 1 runs is decided by its few deep runs: the note says how many depths
    out.append(Target("total TP linear in d", "R² ≥ 0.95", _fmt(r2, "", 3), None if r2 is None else r2 >= 0.95,
                      f"engine clock over {fit.points} runs, {spread}" if fit else "needs runs of 3 depths or more"))

    ours = s.mean(s.column([r for r in at_largest if "pddl_total_s" in r], "tp_s"))
    fd = s.mean(s.column(at_largest, "pddl_total_s"))
    ratio = fd / ours if ours and fd is not None else None
    note = "" if largest == 64 else f"measured at {largest} objects, not 64"
    out.append(Target("our TP ≤ 1/10 of Fast Downward's (64 objects)", "FD / ours ≥ 10", _fmt(ratio, "×"),
                      None if ratio is None or largest != 64 else ratio >= 10, note))

    mp = s.median(s.column(paper_rows, "mp_attempt_median_ms"))
    out.append(Target("motion planning per attempt (median)", "≤ 20 ms", _fmt(mp, "ms"),
                      None if mp is None else mp <= 20))

    blockers64 = [r for r in rows if r["selection"] == "blockers" and int(r["objects"]) == 64]
    moved = s.mean(s.column(blockers64, "objects_rearranged"))
    out.append(Target("blockers: objects re-arranged at 64 objects", "≤ 15 (paper: 29, d = 76)", _fmt(moved, ""),
                      None if moved is None else moved <= 15))

    rss = [r for r in rows if int(r["objects"]) == 64]
    peak = max(s.column(rss, "peak_rss_mb"), default=None)
    out.append(Target("peak memory of a 64-object run", "≤ 500 MB", _fmt(peak, "MB"),
                      None if peak is None else peak <= 500))

    cpu_estimate, cpu_note = _selections_sweep_cpu_estimate(rows)
    if cpu_estimate is not None:
        out.append(Target(f"every selection's sweep, {SWEEP_WORKERS} workers, from CPU time", "≤ 45 min",
                          _fmt(cpu_estimate / 60, "min"), cpu_estimate <= SELECTIONS_SWEEP_BUDGET_S
                          if "estimated" not in cpu_note else None, cpu_note))
    estimate, note = _default_sweep_estimate(paper_rows)
    if estimate is not None:
        out.append(Target("default sweep (24 runs) on this machine", "≤ 30 min", _fmt(estimate / 60, "min"),
                          estimate <= SWEEP_BUDGET_S if "estimated" not in note else None, note))
    return out


def _selections_sweep_cpu_estimate(rows: list[dict[str, Any]]) -> tuple[float | None, str]:
    """The sweep of every selection in these rows over Table II's counts, 3 runs each, on
    ``SWEEP_WORKERS`` idle cores: the mean CPU time per (count, selection) × 3, summed, / workers.

    CPU time, not wall: on a loaded machine wall times are 3-8x inflated.  Rows from before the
    ``cpu_s`` column count nothing; a (count, selection) without rows makes it an estimate, its
    runs taken at the mean of the measured ones.
    """
    from tmp_idan_cli.bench.runs import RUNS_PER_COUNT, TABLE_II_OBJECTS

    selections = sorted({r["selection"] for r in rows})
    measured = {(n, sel): s.mean(s.column([r for r in g if r["selection"] == sel], "cpu_s"))
                for n, g in s.by_count(rows).items() for sel in selections}
    known = [v for v in measured.values() if v is not None]
    if not known:
        return None, ""
    fill = sum(known) / len(known)
    cells = [(n, sel) for n in TABLE_II_OBJECTS for sel in selections]
    total = sum(RUNS_PER_COUNT * (measured.get(c) if measured.get(c) is not None else fill) for c in cells)
    missing = sum(1 for c in cells if measured.get(c) is None)
    label = f"{len(selections)} selections × {len(TABLE_II_OBJECTS)} counts × {RUNS_PER_COUNT} runs"
    if missing:
        return total / SWEEP_WORKERS, f"estimated: {label}, {missing} of {len(cells)} count/selection cells unmeasured"
    return total / SWEEP_WORKERS, f"projected from CPU time: {label}"


def _default_sweep_estimate(rows: list[dict[str, Any]]) -> tuple[float | None, str]:
    """The default sweep's serial wall time: 3 runs per Table II count at this sweep's mean per count.

    A run's wall time (``wall_s``) includes its PDDL baseline when the sweep ran one, as the
    default sweep does.  With every count measured the figure is a projection of measured runs;
    otherwise the mean run is scaled to 24 runs and labelled an estimate.
    """
    from tmp_idan_cli.bench.runs import RUNS_PER_COUNT, TABLE_II_OBJECTS

    groups = s.by_count(rows)
    walls = s.column(rows, "wall_s")
    if not walls:
        return None, ""
    if all(n in groups for n in TABLE_II_OBJECTS):
        total = sum(RUNS_PER_COUNT * (s.mean(s.column(groups[n], "wall_s")) or 0.0) for n in TABLE_II_OBJECTS)
        runs = sum(len(groups[n]) for n in TABLE_II_OBJECTS)
        return total, f"projected from {runs} measured runs ({RUNS_PER_COUNT} per count)"
    per_run = sum(walls) / len(walls)
    return per_run * DEFAULT_SWEEP_RUNS, f"estimated: {len(walls)} runs measured, {per_run:.0f} s a run, × 24"
