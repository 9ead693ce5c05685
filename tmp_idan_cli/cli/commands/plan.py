"""CLI layer: ``tmp-idan plan`` and ``tmp-idan trace`` — retrieve the target, show what happened."""

from __future__ import annotations

from typing import Any, Callable

import click

from tmp_idan_cli.cli.error_boundary import ExitCode, debug_enabled, debug_option, exit_with
from tmp_idan_cli.cli.interrupts import Cancel, exit_status, stop_on_signals, stopping_notice
from tmp_idan_cli.cli.output import console, echo_json, progress_console
from tmp_idan_cli.motion.planners import DEFAULT_PLANNER, PLANNERS
from tmp_idan_cli.task_planner.selection import STRATEGIES


_visual_options = [  # see a run: tmp_idan_cli/visual/
    click.option("--snapshots", metavar="DIR", help="Write a PNG of the scene as each graph starts (G0.png ...) "
                 "and at the end (final.png) into DIR."),
    click.option("--record", metavar="FILE", help="Record the physics execution as a video (.mp4 or .gif)."),
    click.option("--report", metavar="FILE", help="Write a self-contained HTML report of the run (.html)."),
]


def _run_options(f: Callable[..., Any]) -> Callable[..., Any]:
    options = [
        click.argument("scenario_file", metavar="SCENARIO", type=click.Path(dir_okay=False)),
        click.option("--seed", type=int, help="Seed of the run (motion planning); default: the scenario's seed."),
        click.option(
            "--depth-limit", type=click.IntRange(1), help="Most augmented graphs to grow; default: limits.depth."
        ),
        click.option(
            "--selection",
            type=click.Choice(list(STRATEGIES)),
            help="Which object to move: the paper's cost function (paper), obstructing objects first "
            "(blockers), or the next on a shortest sequence of removals freeing the target (fewest). "
            "Default: the scenario's 'selection'.",
        ),
        click.option(
            "--planner",
            type=click.Choice(list(PLANNERS)),
            default=DEFAULT_PLANNER,
            show_default=True,
            help="OMPL geometric planner for every motion query.",
        ),
        click.option(
            "--perception",
            type=click.Choice(["truth", "camera"]),
            help="How the scene is known: the simulator's truth, or Baxter's head camera (objects "
            "known once seen). Default: the scenario's 'perception' (truth if absent).",
        ),
        click.option(
            "--faults",
            type=FaultsParam(),
            help="Inject failures, e.g. grasp_miss=0.3,slip=0.05[,seed=7]: probabilities in [0, 1]; "
            "overrides the scenario's 'faults' key by key.",
        ),
        click.option("--gui", is_flag=True, help="Open the PyBullet window to watch (default: headless)."),
        click.option("--json", "as_json", is_flag=True, help="Print the report as JSON (events included)."),
        *_visual_options,
        debug_option,
    ]
    for option in reversed(options):
        f = option(f)
    return f


class FaultsParam(click.ParamType):
    """``kind=probability,...`` (kinds: grasp_miss, slip; ``seed=N`` seeds their generator)."""

    name = "KIND=P,..."
    KINDS = ("grasp_miss", "slip")

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None) -> dict[str, float]:
        if isinstance(value, dict):
            return value
        out: dict[str, float] = {}
        for item in str(value).split(","):
            key, eq, raw = item.strip().partition("=")
            if not eq or key not in (*self.KINDS, "seed"):
                self.fail(f"{item.strip()!r}: expected KIND=P with KIND one of {', '.join(self.KINDS)} "
                          "(or seed=N)", param, ctx)
            try:
                number = int(raw) if key == "seed" else float(raw)
            except ValueError:
                self.fail(f"{key}={raw!r}: not a number", param, ctx)
            if key != "seed" and not 0.0 <= number <= 1.0:
                self.fail(f"{key}={raw}: a probability must be in [0, 1]", param, ctx)
            out[key] = number
        return out


def _execute(scenario_file: str, options: Any, observer: Any, cancel: Cancel, outputs: Any) -> Any:
    from tmp_idan_cli.planning import plan_scenario
    from tmp_idan_cli.schema.scenario_loader import load_scenario
    from tmp_idan_cli.trace.progress import LiveProgress
    from tmp_idan_cli.world.quiet import set_debug

    set_debug(debug_enabled())
    loaded = load_scenario(scenario_file)
    for warning in loaded.warnings:
        click.echo(str(warning), err=True)
    if isinstance(observer, LiveProgress):  # show the limit in force, the file's unless overridden
        observer.depth_limit = options.depth_limit or loaded.scenario.limits.depth
    return plan_scenario(loaded, options, observer=observer, cancel=cancel, watchers=outputs.make_watchers())


def _finish(report: Any, as_json: bool, render: bool) -> None:
    from tmp_idan_cli.task_planner.result import PlanStatus
    from tmp_idan_cli.trace.report import render_summary

    if as_json:
        echo_json(report.to_json())
    elif render:
        render_summary(console(), report)
    status = report.result.status
    if status is PlanStatus.INTERRUPTED:
        exit_with(exit_status())
    if not report.result.solved:
        exit_with(ExitCode.NOT_SOLVED)


def _run(options: dict[str, Any], *, traced: bool) -> None:
    """The body of both commands: ``plan`` shows progress and a summary, ``trace`` every event."""
    from tmp_idan_cli.planning import PlanOptions
    from tmp_idan_cli.trace.progress import LiveProgress
    from tmp_idan_cli.trace.render import TraceRenderer
    from tmp_idan_cli.visual.outputs import RunOutputs

    scenario_file, as_json = options.pop("scenario_file"), options.pop("as_json")
    outputs = RunOutputs.check(options.pop("snapshots"), options.pop("record"), options.pop("report"))
    plan_options = PlanOptions(**options)
    if not PLANNERS[plan_options.planner].reproducible:
        click.echo(f"tmp-idan: warning: {plan_options.planner} depends on thread timing; the same seed "
                   "may not give the same plan (the default does)", err=True)
    cancel = Cancel()
    # Ctrl-C and SIGTERM from here on: finish the report, then exit.  Installed before the progress
    # line shows "starting the simulator", so a signal during the loading still ends in a report.
    with stop_on_signals(cancel, stopping_notice):
        try:
            if traced:
                observer = None if as_json else TraceRenderer(console())
                report = _execute(scenario_file, plan_options, observer, cancel, outputs)
            else:
                with LiveProgress(progress_console(), scenario_file, plan_options.depth_limit) as progress:
                    report = _execute(scenario_file, plan_options, progress, cancel, outputs)
            outputs.write_report(report.to_json())
        finally:
            outputs.close()
    _finish(report, as_json, render=True)


@click.command()
@_run_options
def plan(**options: Any) -> None:
    """Retrieve the scenario's target with the simulated Baxter.

    Grows the AND/OR graph network online (the paper's Algorithm 1): each graph picks the next
    state by cost, its tasks are planned by OMPL and executed in PyBullet, and a graph that ends
    with an object in storage grows the next one. Shows live progress, then a summary with the
    paper's Table II columns and the objects moved, in order, by which arm. Exits 1 if the target
    is not retrieved (depth limit, unreachable target).

    \b
    Example:
      tmp-idan plan scenarios/clutter-8.yaml --seed 3
    """
    _run(options, traced=False)


@click.command()
@_run_options
def trace(**options: Any) -> None:
    """Retrieve the target and print every planning event as it happens.

    For each augmented graph G_i: its virtual node INIT#i and why it was grown, the feasible
    states with their costs, the chosen state, the tasks and agents sent to the TMP interface,
    each motion-planning attempt, each execution and the acknowledgement. With --json the events
    are printed as one JSON report at the end instead.

    \b
    Example:
      tmp-idan trace scenarios/clutter-4.yaml --depth-limit 5
    """
    _run(options, traced=True)
