"""Benchmarks: the selections side by side on the same scenes, with the paper's moves and the minimum.

One line per object count and selection: runs, solved, d, objects re-arranged and pushed (means),
the paper's re-arranged column, the distance from the exhaustive minimum where it was computed
(scenes of at most ``MINIMUM_MAX_OBJECTS`` objects), the share of runs within one object of it,
the selection queries' median time (the knowledge base's, reported apart from TP), the first
(cold) decision's CPU time and the mean run's CPU time (load-independent, unlike wall times).
"""

from __future__ import annotations

from typing import Any, Iterable

from tmp_idan_cli.bench import summary as s
from tmp_idan_cli.bench.paper import TABLE_II

HEADER = ["objects", "selection", "runs", "solved", "d", "re-arranged", "pushed", "re-arranged (paper)",
          "from minimum", "within one of minimum", "decision median (s)", "decision max (s)",
          "cold decision CPU (s)", "run CPU (s)"]


def comparison_data(rows: Iterable[dict[str, Any]]) -> tuple[list[str], list[list[str]]]:
    body = []
    for n, group in s.by_count(rows).items():
        paper = TABLE_II.get(n)
        for sel in sorted({r["selection"] for r in group}):
            g = [r for r in group if r["selection"] == sel]
            good = s.ok(g)
            measured = [r for r in good if r.get("from_minimum") is not None]
            within = sum(1 for r in measured if r["from_minimum"] <= 1)
            body.append([
                str(n), sel, str(len(g)), str(sum(1 for r in g if r.get("solved"))),
                _f(s.mean(s.column(good, "d"))), _f(s.mean(s.column(good, "objects_rearranged"))),
                _f(s.mean(s.column(good, "objects_pushed"))), _f(paper.rearranged if paper else None),
                _f(s.mean(s.column(measured, "from_minimum"))),
                f"{within}/{len(measured)}" if measured else "",
                _f(s.median(s.column(good, "decision_median_s")), 3), _f(max(s.column(good, "decision_max_s"), default=None), 3),
                _f(s.median(s.column(good, "decision_cpu_first_s")), 3), _f(s.mean(s.column(g, "cpu_s")), 1),
            ])
    return HEADER, body


def render_comparison(console: Any, rows: Iterable[dict[str, Any]]) -> None:
    from rich.table import Table

    table = Table(title="selections side by side — same scenes and seeds (paper's re-arranged beside)",
                  title_justify="left")
    for name in HEADER:
        table.add_column(name, justify="right", overflow="fold")
    for line in comparison_data(rows)[1]:
        table.add_row(*(cell or "—" for cell in line))
    console.print(table)


def _f(value: float | None, digits: int = 2) -> str:
    return "" if value is None else f"{value:.{digits}f}"
