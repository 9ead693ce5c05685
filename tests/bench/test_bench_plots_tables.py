"""Bench plots and table files from sweep rows: labels, units, ticks, fits, Markdown and CSV."""

from __future__ import annotations

import csv
from pathlib import Path
from typing import Any

import pytest

from tmp_idan_cli.bench.plots import write_plots
from tmp_idan_cli.bench.tables import write_tables

GRAPH = {"engine_s": 0.001, "search_s": 0.0008, "geometry_s": 0.01, "attempts": 3, "executions": 2,
         "motion_s": 0.02, "execution_s": 1.5}


def row(objects: int, run: int, d: int, tp_s: float, **extra: Any) -> dict[str, Any]:
    return {"objects": objects, "run": run, "selection": "paper", "status": "ok", "solved": True, "d": d,
            "tp_s": tp_s, "tp_search_s": tp_s / 2, "mp_s": 0.1, "mp_attempts": 5 * d, "executions": 3 * d,
            "execution_s": 2.0 * d, "objects_rearranged": d - 1, "tp_graph_median_ms": 1.0,
            "mp_attempt_median_ms": 6.0, "peak_rss_mb": 180.0, "wall_s": 3.0, "graphs": [GRAPH] * d, **extra}


@pytest.fixture
def figures(monkeypatch: pytest.MonkeyPatch) -> list[Any]:
    import matplotlib.figure

    saved: list[Any] = []
    original = matplotlib.figure.Figure.savefig

    def keep(self: Any, *args: Any, **kwargs: Any) -> None:
        saved.append(self)
        original(self, *args, **kwargs)

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", keep)
    return saved


def test_bars_name_their_run_and_times_under_a_second_are_in_ms(tmp_path: Path, figures: list[Any]) -> None:
    rows = [row(4, 0, 2, 0.002), row(8, 1, 3, 0.004), row(20, 2, 5, 0.006)]
    paths = write_plots(rows, tmp_path)
    assert [p.exists() for p in paths] == [True] * 4
    tp, motion, execution, fit = (f.axes[0] for f in figures)
    assert tp.get_ylabel() == "total task-planning time (ms)"
    assert execution.get_ylabel() == "total execution time (s)"  # 4-10 s: stays in seconds
    labels = [t.get_text() for t in tp.texts]
    assert labels == ["4 obj · run 0", "8 obj · run 1", "20 obj · run 2"]
    assert [t.get_text() for t in motion.texts] == labels  # once per bar, not per series
    assert max(b.get_height() for b in tp.patches) == pytest.approx(6.0)  # 0.006 s drawn as 6 ms
    ticks = fit.get_xticks()
    assert all(float(t).is_integer() for t in ticks)
    assert len(fit.lines) == 2  # a fitted line per series through three runs


def test_no_fitted_line_through_fewer_than_three_points(tmp_path: Path, figures: list[Any]) -> None:
    write_plots([row(4, 0, 1, 0.5), row(8, 0, 2, 2.0)], tmp_path)
    fit = figures[-1].axes[0]
    assert len(fit.lines) == 0 and "too few runs" in fit.get_title()
    assert figures[0].axes[0].get_ylabel() == "total task-planning time (s)"  # 2 s: seconds


def test_tables_are_written_as_markdown_and_csv(tmp_path: Path) -> None:
    pddl = {"pddl_total_s": 1.2, "pddl_search_s": 0.01, "pddl_translate_s": 0.8, "pddl_steps": 2, "pddl_solved": True,
            "pddl_objects_removed": 1, "pddl_step_search_median_ms": 4.0, "pddl_step_total_median_ms": 600.0}
    rows = [row(4, 0, 2, 0.002, **pddl), row(4, 1, 3, 0.003, **pddl), row(20, 0, 4, 0.005, **pddl)]
    written = {p.name for p in write_tables(rows, tmp_path)}
    assert written == {"table_ii_paper.md", "table_ii_paper.csv", "table_i.md", "table_i.csv",
                       "pddl_comparison.md", "pddl_comparison.csv"}
    with open(tmp_path / "table_ii_paper.csv", newline="") as handle:
        table = list(csv.DictReader(handle))
    assert [(r["objects"], r["runs"], r["d"], r["d (paper)"]) for r in table] == [("4", "2", "2.50", "1.67"),
                                                                                   ("20", "1", "4.00", "57.00")]
    md = (tmp_path / "table_ii_paper.md").read_text()
    assert md.startswith("# Table II") and "| 4 | 2 | 2 | 2.50 | 1.67 |" in md
    assert "| AND/OR graph (s) | 0.0008 |" in (tmp_path / "table_i.md").read_text()
    with open(tmp_path / "pddl_comparison.csv", newline="") as handle:
        fd = list(csv.DictReader(handle))
    assert fd[0]["FD total (s)"] == "1.200" and fd[0]["FD total / ours TP"] == "480"
