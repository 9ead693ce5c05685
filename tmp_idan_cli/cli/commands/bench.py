"""CLI layer: ``tmp-idan bench`` — the paper's Table II sweep, Table I, Fig. 5 and a PDDL baseline."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import click

from tmp_idan_cli.cli.commands.plan import FaultsParam
from tmp_idan_cli.cli.error_boundary import debug_option
from tmp_idan_cli.bench.profiles import DEFAULT_PROFILE, GRASP_KINDS, LAYOUTS, PROFILES, scene_axes
from tmp_idan_cli.cli.output import console
from tmp_idan_cli.task_planner.selection import STRATEGIES

_SELECTIONS = tuple(STRATEGIES)  # the registry's names; 'both' is paper and blockers, 'all' every one
_DEFAULT_OBJECTS = "4,8,15,20,30,42,49,64"  # Table II's counts (bench/runs.py: TABLE_II_OBJECTS)
_MAX_OBJECTS = 200  # the clutter generator's limit (schema/scenario.py: Clutter.count)


def _ints(ctx: click.Context, param: click.Parameter, value: str) -> tuple[int, ...]:
    try:
        counts = tuple(int(v) for v in value.split(",") if v.strip())
    except ValueError:
        raise click.BadParameter("expected object counts separated by commas, e.g. 4,8,15") from None
    if not counts or any(n < 1 for n in counts):
        raise click.BadParameter("expected positive object counts, e.g. 4,8,15")
    if any(n > _MAX_OBJECTS for n in counts):
        raise click.BadParameter(f"at most {_MAX_OBJECTS} objects per scenario (the clutter generator's limit)")
    return tuple(dict.fromkeys(counts))


def _selections(ctx: click.Context, param: click.Parameter, value: str) -> tuple[str, ...]:
    aliases = {"both": ("paper", "blockers"), "all": _SELECTIONS}
    return aliases.get(value, (value,))


def _require_bench_extra(pddl: bool, executor: str) -> None:
    """Fast Downward and Dask come with the ``bench`` extra; say so before any run, not after one."""
    import importlib.util

    needed = [(pddl, "unified_planning", "the Fast Downward baseline", "--no-pddl"),
              (pddl, "up_fast_downward", "the Fast Downward baseline", "--no-pddl"),
              (executor == "dask", "distributed", "--executor dask", "--executor process")]
    for wanted, module, what, instead in needed:
        if wanted and importlib.util.find_spec(module) is None:
            raise click.UsageError(f"{what} needs the 'bench' extra ({module} is not installed): "
                                   f"pip install -e '.[bench]', or use {instead}")


def _reject_empty(ctx: click.Context, param: click.Parameter, value: str) -> Path:
    # click turns "" into Path("."): the current folder, which the user did not name
    if not value.strip():
        raise click.BadParameter("expected a folder for the results, not an empty name")
    return Path(value)


def _grasps(ctx: click.Context, param: click.Parameter, value: str | None) -> tuple[str, ...] | None:
    if value is None:
        return None
    kinds = tuple(dict.fromkeys(v.strip() for v in value.split(",") if v.strip()))
    if not kinds or any(k not in GRASP_KINDS for k in kinds):
        raise click.BadParameter(f"expected grasp kinds from {', '.join(GRASP_KINDS)}, comma-separated, e.g. side")
    return kinds


class _Progress:
    """A rich progress bar across runs, on the real stderr (the simulator's silencing leaves it alone)."""

    def __init__(self, live: Any):
        self.live = live
        self.task: Any = None

    def start(self, total: int, skipped: int) -> None:
        done = f" ({skipped} finished earlier, skipped)" if skipped else ""
        self.task = self.live.add_task(f"runs{done}", total=total)

    def finished(self, spec: Any, row: dict[str, Any]) -> None:
        verdict = row.get("status", "?")
        self.live.console.print(
            f"{spec.objects:>3} objects, run {spec.run}, {spec.selection}: {verdict}, d = {row.get('d', '—')}, "
            f"{row.get('objects_rearranged', '—')} re-arranged, {row.get('wall_s', 0):.1f} s"
        )
        self.live.advance(self.task)


@click.command()
@click.option("--objects", default=_DEFAULT_OBJECTS, show_default=True, callback=_ints,
              help="Object counts to sweep, comma-separated (Table II's by default).")
@click.option("--runs", type=click.IntRange(1, 1000), default=3, show_default=True,
              help="Runs per object count; each run has its own seed, hence its own target location.")
@click.option("--seed", type=int, default=0, show_default=True, help="Base seed: a run's seed derives from it, "
              "the object count and the run index.")
@click.option("--selection", type=click.Choice([*_SELECTIONS, "both", "all"]), default="paper", show_default=True,
              callback=_selections, help="Object choice (as plan's --selection), 'both' (paper and blockers) or "
              "'all' to compare them on the same scenarios.")
@click.option("--profile", type=click.Choice(list(PROFILES)), default=DEFAULT_PROFILE, show_default=True,
              help="The tables: paper-like (columns layout, the target at the back, side grasps only: the paper's "
              "setting) or scatter (the clutter-N.yaml tables, top and side grasps).")
@click.option("--layout", type=click.Choice(LAYOUTS), help="Override the profile's clutter layout.")
@click.option("--grasps", callback=_grasps, help="Override the profile's grasp kinds, e.g. side or top,side.")
@click.option("--idle-retries", type=click.IntRange(0, 10_000),
              help="Override the profile's bound on graphs grown again on a table where the last found no "
              "feasible state (paper-like: 3; scatter: the files' own, unbounded).")
@click.option("--cpu-cap", "cpu_cap_s", type=click.FloatRange(0, 1e6),
              help="Override the profile's CPU seconds per run, past which a run stops as cpu_cap "
              "(paper-like: 120; scatter: none; 0: none).")
@click.option("--out", "out_dir", type=click.Path(file_okay=False), default="bench-out", callback=_reject_empty,
              show_default=True, help="Directory for runs.csv, runs.json and the plots; a re-run resumes it.")
@click.option("--pddl/--no-pddl", default=True, show_default=True,
              help="Also solve each scenario with Fast Downward, replanning after every action.")
@click.option("--pddl-depth", type=click.IntRange(0, 3), default=1, show_default=True,
              help="Levels of blocking relations asked of the geometry for the PDDL problem.")
@click.option("--perception", type=click.Choice(["truth", "camera"]), default="truth", show_default=True,
              help="How our runs know the scene: the simulator's truth, or the head camera (its errors and "
              "time per observation become columns).")
@click.option("--workers", type=click.IntRange(1, 256), default=os.cpu_count() or 1,
              show_default="the number of cores", help="Runs in parallel.")
@click.option("--executor", type=click.Choice(["process", "dask"]), default="process", show_default=True,
              help="Local worker processes, or a Dask distributed cluster.")
@click.option("--scheduler", metavar="ADDRESS", help="Dask scheduler address (default: a LocalCluster).")
@click.option("--faults", type=FaultsParam(), help="Inject failures in every run, e.g. grasp_miss=0.3,slip=0.05.")
@debug_option
def bench(objects: tuple[int, ...], runs: int, seed: int, selection: tuple[str, ...], profile: str,
          layout: str | None, grasps: tuple[str, ...] | None, idle_retries: int | None, cpu_cap_s: float | None,
          out_dir: Path, pddl: bool,
          pddl_depth: int, perception: str, workers: int, executor: str, scheduler: str | None,
          faults: dict[str, float] | None) -> None:
    """Sweep object counts × runs and report the paper's Tables I and II and Fig. 5.

    Each run retrieves a target from generated clutter (the shipped scenarios/clutter-N.yaml
    settings, a seed per run) in its own worker process. One row per run goes to DIR/runs.csv and
    DIR/runs.json as soon as it finishes; an interrupted sweep keeps them and the same command
    resumes it. Prints Table II beside the paper's values, Table I per graph, the Fast Downward
    baseline and the targets, and writes Fig. 5's histograms and the TP-vs-depth fit as PNG.

    Runs go to local worker processes, or to Dask: a LocalCluster, or an existing cluster with
    --scheduler tcp://HOST:8786 (its workers need tmp-idan installed).

    \b
    Examples:
      tmp-idan bench --objects 4,8,15 --runs 1 --out bench-small
      tmp-idan bench --selection both --workers 2
      tmp-idan bench --executor dask --workers 2 --objects 4,8 --runs 1 --out bench-dask
    """
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from tmp_idan_cli.bench.plots import write_plots
    from tmp_idan_cli.bench.sweep import SweepOptions, run_sweep, selected_rows
    from tmp_idan_cli.bench.tables import render_all, write_tables
    from tmp_idan_cli.cli.output import progress_console

    if scheduler is not None and executor != "dask":
        raise click.BadParameter("--scheduler needs --executor dask", param_hint="--scheduler")
    _require_bench_extra(pddl, executor)
    options = SweepOptions(objects, runs, seed, selection, out_dir, pddl, pddl_depth, workers, executor, scheduler,
                           perception, faults, scene_axes(profile, layout, grasps, idle_retries, cpu_cap_s))
    columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    try:
        with Progress(*columns, console=progress_console()) as live:
            result = run_sweep(options, _Progress(live))
    except KeyboardInterrupt:  # Ctrl-C or SIGTERM (cli/interrupts.py): the workers are stopped already
        click.echo(f"tmp-idan: sweep interrupted; finished runs are kept in {out_dir}/runs.json — "
                   "run the same command again to resume", err=True)
        raise
    rows = selected_rows(result.rows, options)
    out = console()
    if not out.is_terminal:  # piped or captured: room for the tables' columns, no wrapped digits
        out.width = max(out.width, 160)
    render_all(out, rows, result.wall_s if result.skipped == 0 else None)
    plots = write_plots(rows, out_dir, selection[0]) + write_tables(rows, out_dir)
    out.print(f"{result.ran} runs in {result.wall_s:.1f} s ({result.skipped} resumed); rows in {out_dir}/runs.csv "
              f"and runs.json; plots and tables: {', '.join(p.name for p in plots) or 'none'}")
    note = clock_note(rows)
    if note:
        out.print(f"[yellow]{note}[/]")


def clock_note(rows: list[dict[str, Any]]) -> str | None:
    """A warning if the clock ended some run's motion queries before their checks (a loaded machine)."""
    cut = [r for r in rows if r.get("mp_cut_by_clock")]
    if not cut:
        return None
    return (f"{len(cut)} of {len(rows)} runs had motion queries ended by the clock before their check budget "
            f"({sum(r['mp_cut_by_clock'] for r in cut)} in all, column mp_cut_by_clock): those rows may not "
            "reproduce with the same seed; fewer --workers or a quieter machine avoid it")
