"""Benchmarks: the sweep's tables in rich — Table II beside the paper's, Table I, the PDDL baseline,
the object-choice heuristics and the targets.
"""

from __future__ import annotations

from typing import Any, Iterable

from tmp_idan_cli.bench import summary as s
from tmp_idan_cli.bench.paper import TABLE_I, TABLE_II
from tmp_idan_cli.bench.selections import comparison_data, render_comparison
from tmp_idan_cli.bench.targets import check_targets


def _f(value: float | None, digits: int = 3) -> str:
    if value is None:
        return "—"
    return f"{value:.{digits}f}" if abs(value) < 1000 else f"{value:.0f}"


def _pair(ours: float | None, paper: float | None, digits: int = 3) -> str:
    # the paper's value under ours, so that the tables fit an 80-column terminal
    return f"{_f(ours, digits)}\n[dim]({_f(paper, digits)})[/]"


def render_all(console: Any, rows: list[dict[str, Any]], sweep_wall_s: float | None = None) -> None:
    for selection in sorted({r["selection"] for r in rows}):
        render_table_ii(console, [r for r in rows if r["selection"] == selection], selection)
    render_table_i(console, [r for r in rows if r["selection"] == "paper"] or rows)
    if any("pddl_total_s" in r for r in rows):
        render_pddl(console, rows)
    if len({r["selection"] for r in rows}) > 1:
        render_heuristics(console, rows)
        render_comparison(console, rows)
    render_targets(console, rows, sweep_wall_s)
    errors = [r for r in rows if r.get("status") == "error"]
    for r in errors:
        console.print(f"[red]run {r['objects']} objects #{r['run']} ({r['selection']}) failed:[/] {r.get('error')}")


def render_table_ii(console: Any, rows: Iterable[dict[str, Any]], selection: str) -> None:
    from rich.table import Table

    table = Table(title=f"Table II — selection '{selection}': ours (paper's in brackets)", title_justify="left")
    for name in ("objects", "solved", "d", "TP (s)", "MP (s)", "MP attempts", "objects re-arranged",
                 "TP/ graph (ms)", "MP/ attempt (ms)", "peak RSS (MB)", "wall (s)"):
        table.add_column(name, justify="right", overflow="fold")
    for c in s.table_ii(rows):
        p = TABLE_II.get(c.objects)
        table.add_row(
            str(c.objects), f"{c.solved}/{c.runs}",
            _pair(c.d, p.d if p else None, 2), _pair(c.tp_s, p.tp_s if p else None),
            _pair(c.mp_s, p.mp_s if p else None), _pair(c.mp_attempts, p.mp_attempts if p else None, 1),
            _pair(c.rearranged, p.rearranged if p else None, 2),
            _f(c.tp_graph_median_ms, 2), _f(c.mp_attempt_median_ms, 2), _f(c.peak_rss_mb, 0), _f(c.wall_s, 1),
        )
    console.print(table)
    console.print("[dim]TP = the engine's task-planning clock (PlanResult.task_planning_s); TP/graph = median "
                  "engine time per augmented graph from the event gaps, the engine's geometric queries (reach "
                  "tests, blockers) taken out; MP/attempt = median motion-planning attempt.[/]")


def render_table_i(console: Any, rows: Iterable[dict[str, Any]]) -> None:
    from rich.table import Table

    table = Table(title="Table I — per augmented graph: ours (paper's in brackets)", title_justify="left")
    for name, justify in (("module", "left"), ("average", "right"), ("std. dev.", "right"), ("graphs", "right")):
        table.add_column(name, justify=justify)  # type: ignore[arg-type]
    captions = []
    for label, avg, sd, n, caption in s.table_i(rows):
        pa, ps = TABLE_I[label]
        table.add_row(label, _pair(avg, pa, 4), _pair(sd, ps, 4), str(n))
        captions.append(f"{label}: {caption}")
    console.print(table)
    console.print("[dim]" + "; ".join(captions) + ".[/]")


def render_pddl(console: Any, rows: Iterable[dict[str, Any]]) -> None:
    from rich.table import Table

    table = Table(title="PDDL baseline — Fast Downward replanning after every action, same scenarios",
                  title_justify="left")
    for name in ("objects", "ours TP (s)", "ours TP/ graph (ms)", "FD steps", "FD search (s)", "FD translate (s)", "FD total (s)",
                 "FD search/ step (ms)", "FD total/ step (ms)", "FD solved", "FD removed", "FD total/ ours TP", "FD search/ ours TP"):
        table.add_column(name, justify="right", overflow="fold")
    for c in s.pddl_comparison(rows):
        table.add_row(str(c.objects), _f(c.ours_tp_s, 4), _f(c.ours_graph_ms, 3), _f(c.fd_steps, 1),
                      _f(c.fd_search_s, 4), _f(c.fd_translate_s, 3), _f(c.fd_total_s, 3), _f(c.fd_step_search_ms, 3), _f(c.fd_step_total_ms, 1),
                      f"{c.fd_solved}/{c.runs}", _f(c.fd_removed, 1), _f(c.ratio, 0),
                      _f(c.search_ratio, 2))
    console.print(table)
    console.print("[dim]Per run, averaged per object count. FD search = FD's 'Search time'; FD translate = its "
                  "translator's wall clock; FD total = the whole unified-planning call (PDDL written, both processes "
                  "started, translation, search, plan read back). The geometry both planners ask (reach tests, "
                  "blocking relations) counts for neither.[/]")


def render_heuristics(console: Any, rows: Iterable[dict[str, Any]]) -> None:
    from rich.table import Table

    table = Table(title="object-choice heuristics — same scenarios and seeds", title_justify="left")
    for name in ("objects", "selection", "runs", "solved", "objects re-arranged", "d"):
        table.add_column(name, justify="right", overflow="fold")
    for n, sel, runs, solved, moved, d in s.heuristics(rows):
        table.add_row(str(n), sel, str(runs), str(solved), _f(moved, 2), _f(d, 2))
    console.print(table)


def render_targets(console: Any, rows: Iterable[dict[str, Any]], sweep_wall_s: float | None) -> None:
    from rich.table import Table

    table = Table(title="targets (measured by this sweep)", title_justify="left")
    for name in ("target", "goal", "measured", "verdict", "note"):
        table.add_column(name)
    verdicts = {True: "[green]met[/]", False: "[red]not met[/]"}
    for t in check_targets(rows, sweep_wall_s):
        verdict = (verdicts[t.met] if t.met is not None else "") or ("[yellow]not measured[/]" if t.measured == "—" else "[yellow]see note[/]")
        table.add_row(t.name, t.goal, t.measured, verdict, t.note)
    console.print(table)


# ----- the same tables as files: Markdown for reading, CSV for tools ------------------------------
TableData = tuple[list[str], list[list[str]]]


def _plain(value: float | None, digits: int = 3) -> str:
    return "" if value is None else f"{value:.{digits}f}"


def table_ii_data(rows: Iterable[dict[str, Any]]) -> TableData:
    header = ["objects", "runs", "solved", "d", "d (paper)", "TP (s)", "TP (s, paper)", "MP (s)", "MP (s, paper)",
              "MP attempts", "MP attempts (paper)", "re-arranged", "re-arranged (paper)", "TP/graph (ms)",
              "MP/attempt (ms)", "peak RSS (MB)", "wall (s)"]
    body = []
    for c in s.table_ii(rows):
        p = TABLE_II.get(c.objects)
        body.append([str(c.objects), str(c.runs), str(c.solved), _plain(c.d, 2), _plain(p.d if p else None, 2),
                     _plain(c.tp_s, 4), _plain(p.tp_s if p else None, 3), _plain(c.mp_s), _plain(p.mp_s if p else None),
                     _plain(c.mp_attempts, 1), _plain(p.mp_attempts if p else None, 2), _plain(c.rearranged, 2),
                     _plain(p.rearranged if p else None, 2), _plain(c.tp_graph_median_ms, 3),
                     _plain(c.mp_attempt_median_ms, 2), _plain(c.peak_rss_mb, 0), _plain(c.wall_s, 1)])
    return header, body


def table_i_data(rows: Iterable[dict[str, Any]]) -> TableData:
    header = ["module", "average", "std. dev.", "average (paper)", "std. dev. (paper)", "graphs", "what we measure"]
    body = []
    for label, avg, sd, n, caption in s.table_i(rows):
        pa, ps = TABLE_I[label]
        body.append([label, _plain(avg, 4), _plain(sd, 4), _plain(pa, 4), _plain(ps, 4), str(n), caption])
    return header, body


def pddl_data(rows: Iterable[dict[str, Any]]) -> TableData:
    header = ["objects", "runs", "ours TP (s)", "ours TP/graph (ms)", "FD steps", "FD search (s)", "FD translate (s)",
              "FD total (s)", "FD search/step (ms)", "FD total/step (ms)", "FD solved", "FD removed",
              "FD total / ours TP", "FD search / ours TP"]
    body = [[str(c.objects), str(c.runs), _plain(c.ours_tp_s, 4), _plain(c.ours_graph_ms), _plain(c.fd_steps, 1),
             _plain(c.fd_search_s, 4), _plain(c.fd_translate_s), _plain(c.fd_total_s), _plain(c.fd_step_search_ms),
             _plain(c.fd_step_total_ms, 1), str(c.fd_solved), _plain(c.fd_removed, 1), _plain(c.ratio, 0),
             _plain(c.search_ratio, 2)] for c in s.pddl_comparison(rows)]
    return header, body


def to_markdown(title: str, data: TableData) -> str:
    header, body = data
    lines = [f"# {title}", "", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cell or "—" for cell in row) + " |" for row in body]
    return "\n".join(lines) + "\n"


def write_tables(rows: list[dict[str, Any]], out: Any) -> list[Any]:
    """Tables II (per selection), I and the Fast Downward comparison as ``.md`` and ``.csv`` in ``out``."""
    import csv
    from pathlib import Path

    out = Path(out)
    tables: list[tuple[str, str, TableData]] = []
    for selection in sorted({r["selection"] for r in rows}):
        chosen = [r for r in rows if r["selection"] == selection]
        tables.append((f"table_ii_{selection}", f"Table II — selection '{selection}' (the paper's values beside)",
                       table_ii_data(chosen)))
    tables.append(("table_i", "Table I — per augmented graph", table_i_data([r for r in rows if r["selection"] == "paper"] or rows)))
    if len({r["selection"] for r in rows}) > 1:
        tables.append(("selections", "Selections side by side, same scenes (the paper's re-arranged beside)",
                       comparison_data(rows)))
    if any("pddl_total_s" in r for r in rows):
        tables.append(("pddl_comparison", "Fast Downward replanning after every action, same scenarios", pddl_data(rows)))
    written = []
    for stem, title, data in tables:
        md, csv_path = out / f"{stem}.md", out / f"{stem}.csv"
        md.write_text(to_markdown(title, data), encoding="utf-8")
        with open(csv_path, "w", newline="", encoding="utf-8") as handle:
            writer = csv.writer(handle)
            writer.writerow(data[0])
            writer.writerows(data[1])
        written += [md, csv_path]
    return written
