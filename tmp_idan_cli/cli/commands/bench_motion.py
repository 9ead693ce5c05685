"""CLI layer: ``tmp-idan bench-motion`` — OMPL's search on blocked queries of the real Baxter world."""

from __future__ import annotations

from typing import Any

import click

from tmp_idan_cli.cli.error_boundary import debug_option
from tmp_idan_cli.cli.output import console, echo_json, progress_console
from tmp_idan_cli.motion.planners import DEFAULT_PLANNER, planner_names

SCENES = ("packed", "shelf", "scatter")  # world/bench_scenes.py's SCENE_KINDS, without importing it


@click.command("bench-motion")
@click.option("--queries", type=click.IntRange(1), default=60, show_default=True,
              help="Blocked queries wanted, spread over the scenes and query kinds.")
@click.option("--planner", type=click.Choice(planner_names()), default=DEFAULT_PLANNER, show_default=True)
@click.option("--scene", "scenes", type=click.Choice(SCENES), multiple=True,
              help="Scenes to draw from (repeatable; default: all three).")
@click.option("--scene-seed", type=click.IntRange(0), default=0, show_default=True, help="Seed of the scenes' layouts.")
@click.option("--json", "as_json", is_flag=True, help="Print the figures (and every query) as JSON.")
@debug_option
def bench_motion(queries: int, planner: str, scenes: tuple[str, ...], scene_seed: int, as_json: bool) -> None:
    """Measure motion planning where the straight line is blocked.

    Draws blocked queries (home -> pre-grasp, pre-grasp -> grasp, carrying an object out of the
    clutter or from under the shelf board, carrying it to the handover point) on real Baxter
    planning worlds: packed (a hexagonal lattice 4-10 mm apart), shelf (a board 0.25 m above the
    table) and scatter. Query k is planned with seed k under the 1 s bound; the figures are the
    median and p95 time, the share solved within the bound, checks per query and time per check.

    \b
    Example:
      tmp-idan bench-motion --scene packed --queries 4 --json
    """
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from tmp_idan_cli.world.motion_bench import run_bench

    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  console=progress_console(), transient=True) as progress:
        task = progress.add_task("drawing blocked queries", total=None)

        def drawn(n: int) -> None:
            progress.update(task, description=f"planning ({planner})", total=n, completed=0)

        summary = run_bench(queries=queries, planner=planner, scenes=scenes or SCENES, scene_seed=scene_seed,
                            on_drawn=drawn, on_query=lambda record: progress.advance(task))
    result = summary.to_json()
    if as_json:
        echo_json(result)
        return
    _print_tables(result)


def _print_tables(result: dict[str, Any]) -> None:
    from rich.table import Table

    out = console()
    table = Table(title=f"blocked queries, {result['planner']}, {result['time_limit_s']:g} s bound",
                  title_justify="left")
    for column in ("group", "queries", "solved", "median ms", "p95 ms", "max ms", "mean checks", "us/check"):
        table.add_column(column, justify="right" if column != "group" else "left", no_wrap=True)

    def row(name: str, s: dict[str, Any]) -> None:
        if not s["queries"]:
            return
        table.add_row(name, str(s["queries"]), f"{s['solved']} {100 * s['solved_share']:.0f}%",
                      f"{1e3 * s['median_s']:.1f}", f"{1e3 * s['p95_s']:.1f}", f"{1e3 * s['max_s']:.1f}",
                      f"{s['mean_checks']:.0f}", f"{s['time_per_check_us']:.1f}")

    for name, s in result["by_scene"].items():
        row(name, s)
    for name, s in result["by_kind"].items():
        row(name, s)
    row("all", result)
    out.print(table)
    out.print(f"drawing the queries took {result['draw_s']:.1f} s (not counted above)")
