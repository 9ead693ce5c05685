"""Benchmarks: the sweep's rows aggregated — Table II per object count, Table I per graph, the PDDL
comparison, the object-choice heuristics, and the linear fit of task planning against depth.

Plain functions of rows to plain dataclasses; rendering lives in ``tables.py``, plotting in
``plots.py``.  Errored runs are left out of every average and counted apart.
"""

from __future__ import annotations

import statistics
from dataclasses import dataclass
from typing import Any, Iterable, Sequence

Row = dict[str, Any]


def ok(rows: Iterable[Row]) -> list[Row]:
    return [r for r in rows if r.get("status") != "error"]


def mean(values: Sequence[float]) -> float | None:
    return statistics.fmean(values) if values else None


def std(values: Sequence[float]) -> float | None:
    return statistics.pstdev(values) if len(values) > 1 else (0.0 if values else None)


def median(values: Sequence[float]) -> float | None:
    return statistics.median(values) if values else None


def by_count(rows: Iterable[Row]) -> dict[int, list[Row]]:
    out: dict[int, list[Row]] = {}
    for r in rows:
        out.setdefault(int(r["objects"]), []).append(r)
    return dict(sorted(out.items()))


def column(rows: Iterable[Row], key: str) -> list[float]:
    return [float(r[key]) for r in rows if r.get(key) is not None]


@dataclass(frozen=True)
class CountSummary:
    """One row of our Table II: averages over the runs of one object count."""

    objects: int
    runs: int
    solved: int
    d: float | None
    tp_s: float | None
    tp_search_s: float | None
    mp_s: float | None
    mp_attempts: float | None
    rearranged: float | None
    tp_graph_median_ms: float | None
    mp_attempt_median_ms: float | None
    peak_rss_mb: float | None
    wall_s: float | None


def table_ii(rows: Iterable[Row]) -> list[CountSummary]:
    out = []
    for n, group in by_count(ok(rows)).items():
        out.append(CountSummary(
            n, len(group), sum(1 for r in group if r.get("solved")), mean(column(group, "d")),
            mean(column(group, "tp_s")), mean(column(group, "tp_search_s")), mean(column(group, "mp_s")),
            mean(column(group, "mp_attempts")), mean(column(group, "objects_rearranged")),
            median(column(group, "tp_graph_median_ms")), median(column(group, "mp_attempt_median_ms")),
            max(column(group, "peak_rss_mb"), default=None), mean(column(group, "wall_s")),
        ))
    return out


# Table I's modules, per augmented graph: (label, per-graph key, caption of what we measure)
TABLE_I_MODULES: tuple[tuple[str, str, str], ...] = (
    ("AND/OR graph (s)", "search_s", "engine time per graph, geometric queries excluded"),
    ("Graph network (s)", "engine_s", "engine time per graph with the reach tests and blocker queries it asks"),
    ("Motion-planning attempts", "attempts", "motion queries per graph"),
    ("Motion executions", "executions", "trajectories executed per graph"),
    ("Motion-planning time (s)", "motion_s", "motion-planning time per graph"),
    ("Motion-execution time (s)", "execution_s", "execution time per graph"),
)


def table_i(rows: Iterable[Row]) -> list[tuple[str, float | None, float | None, int, str]]:
    """(module, average, std. dev., graphs, what we measure) over every graph of every run."""
    graphs = [g for r in ok(rows) for g in r.get("graphs", ())]
    out = []
    for label, key, caption in TABLE_I_MODULES:
        values = [float(g[key]) for g in graphs]
        out.append((label, mean(values), std(values), len(values), caption))
    return out


@dataclass(frozen=True)
class PddlComparison:
    objects: int
    runs: int
    ours_tp_s: float | None  # our total task planning (engine clock), average per run
    ours_search_s: float | None  # of which the AND/OR graph work alone
    ours_graph_ms: float | None  # our median engine time per graph
    fd_steps: float | None
    fd_search_s: float | None  # FD search alone, total per run
    fd_translate_s: float | None  # FD's translator (parse, ground, SAS+), total per run
    fd_total_s: float | None  # whole FD calls (translation, process start), total per run
    fd_step_search_ms: float | None
    fd_step_total_ms: float | None
    fd_solved: int
    fd_removed: float | None
    ratio: float | None  # FD total / our TP total
    search_ratio: float | None  # FD search alone / our TP total


def pddl_comparison(rows: Iterable[Row]) -> list[PddlComparison]:
    out = []
    for n, group in by_count(r for r in ok(rows) if "pddl_total_s" in r).items():
        ours, fd = mean(column(group, "tp_s")), mean(column(group, "pddl_total_s"))
        out.append(PddlComparison(
            n, len(group), ours, mean(column(group, "tp_search_s")), median(column(group, "tp_graph_median_ms")),
            mean(column(group, "pddl_steps")), mean(column(group, "pddl_search_s")),
            mean(column(group, "pddl_translate_s")), fd,
            median(column(group, "pddl_step_search_median_ms")), median(column(group, "pddl_step_total_median_ms")),
            sum(1 for r in group if r.get("pddl_solved")), mean(column(group, "pddl_objects_removed")),
            fd / ours if fd is not None and ours else None,
            _ratio(mean(column(group, "pddl_search_s")), ours),
        ))
    return out


def _ratio(a: float | None, b: float | None) -> float | None:
    return a / b if a is not None and b else None


def heuristics(rows: Iterable[Row]) -> list[tuple[int, str, int, int, float | None, float | None]]:
    """(objects, selection, runs, solved, re-arranged, d) for each count and selection present."""
    out = []
    for n, group in by_count(ok(rows)).items():
        for sel in sorted({r["selection"] for r in group}):
            g = [r for r in group if r["selection"] == sel]
            out.append((n, sel, len(g), sum(1 for r in g if r.get("solved")),
                        mean(column(g, "objects_rearranged")), mean(column(g, "d"))))
    return out


@dataclass(frozen=True)
class LinearFit:
    slope: float
    intercept: float
    r2: float | None  # None with fewer than three distinct depths
    points: int


def linear_fit(xs: Sequence[float], ys: Sequence[float]) -> LinearFit | None:
    """Least squares y = slope·x + intercept and its coefficient of determination."""
    if len(xs) < 2 or len(set(xs)) < 2:
        return None
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    intercept = my - slope * mx
    ss_tot = sum((y - my) ** 2 for y in ys)
    ss_res = sum((y - (slope * x + intercept)) ** 2 for x, y in zip(xs, ys))
    r2 = 1 - ss_res / ss_tot if ss_tot > 0 and len(set(xs)) >= 3 else None
    return LinearFit(slope, intercept, r2, len(xs))


def tp_fit(rows: Iterable[Row], key: str = "tp_s") -> LinearFit | None:
    good = [r for r in ok(rows) if r.get(key) is not None and r.get("d")]
    return linear_fit([float(r["d"]) for r in good], [float(r[key]) for r in good])
