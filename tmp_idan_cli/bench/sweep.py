"""Benchmarks: the sweep — runs to do, skipping finished ones, executed, stored as each finishes.

``run_sweep`` is the typed function behind ``tmp-idan bench``: the command only parses options and
renders.  ``progress`` is called once with the number of runs to do, then once per finished run.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Protocol, Sequence

from tmp_idan_cli.bench.executors import EXECUTORS
from tmp_idan_cli.bench.profiles import SceneAxes
from tmp_idan_cli.bench.runs import RunSpec, load_run_scenario, sweep_runs
from tmp_idan_cli.bench.store import RowStore, row_key
from tmp_idan_cli.errors import InputError, TmpIdanError


class SweepProgress(Protocol):
    def start(self, total: int, skipped: int) -> None: ...

    def finished(self, spec: RunSpec, row: dict[str, Any]) -> None: ...


@dataclass(frozen=True)
class SweepOptions:
    objects: tuple[int, ...]
    runs: int
    seed: int
    selections: tuple[str, ...]
    out: Path
    pddl: bool = True
    pddl_depth: int = 1
    workers: int = 1
    executor: str = "process"
    scheduler: str | None = None
    perception: str = "truth"
    faults: dict[str, float] | None = None  # --faults: injected failures in every run
    axes: SceneAxes = SceneAxes()  # --profile / --layout / --grasps (bench/profiles.py)


@dataclass
class SweepResult:
    rows: list[dict[str, Any]]  # every row in the output directory, the resumed ones included
    ran: int  # runs executed now
    skipped: int  # runs found finished in the output directory
    wall_s: float  # this invocation's wall time
    run_wall_s: list[float] = field(default_factory=list)  # per run executed now


def plan_sweep(options: SweepOptions, store: RowStore) -> tuple[list[RunSpec], int]:
    """The runs still to do and how many were already done."""
    specs = sweep_runs(options.objects, options.runs, options.seed, options.selections,
                       options.pddl, options.pddl_depth, options.perception, options.faults, options.axes)
    todo = [s for s in specs if not store.has(s.key)]
    return todo, len(specs) - len(todo)


def check_runs(specs: Sequence[RunSpec]) -> None:
    """Build every run's scenario before any run starts: an impossible one is the user's to fix.

    Schema-level work only (a few ms a scenario): a count the generator refuses or a table too
    full for a seed raises ``TmpIdanError`` now, not as an ``error`` row after an hour of runs.
    """
    from pydantic import ValidationError

    from tmp_idan_cli.schema.clutter import TableFull

    for spec in specs:
        try:
            load_run_scenario(spec)
        except TableFull as full:
            raise TmpIdanError(f"--objects {spec.objects}: the table cannot hold {full.count} objects "
                               f"(placed {full.placed} for run {spec.run}): use fewer objects") from None
        except ValidationError as error:
            reason = error.errors()[0].get("msg", "invalid")
            raise TmpIdanError(f"--objects {spec.objects}: {reason}") from None
        except InputError as error:  # a shipped scenario file made invalid
            raise TmpIdanError(str(error)) from None


def run_sweep(options: SweepOptions, progress: SweepProgress | None = None,
              executor: Callable[..., Any] | None = None) -> SweepResult:
    """Open the output folder and check every run first, then execute and store them as they finish."""
    started = time.perf_counter()
    store = RowStore(options.out)
    todo, skipped = plan_sweep(options, store)
    check_runs(todo)
    if progress is not None:
        progress.start(len(todo), skipped)
    run = executor or EXECUTORS[options.executor]
    walls: list[float] = []
    if todo:
        # Largest scenes first: on several workers the longest runs do not end up last, alone.
        ordered: Sequence[RunSpec] = sorted(todo, key=lambda s: -s.objects) if options.workers > 1 else todo
        for spec, row in run(ordered, workers=options.workers, scheduler=options.scheduler):
            store.add(row)
            walls.append(float(row.get("wall_s", 0.0)))
            if progress is not None:
                progress.finished(spec, row)
    return SweepResult(store.ordered(), len(todo), skipped, time.perf_counter() - started, walls)


def selected_rows(rows: list[dict[str, Any]], options: SweepOptions) -> list[dict[str, Any]]:
    """The rows of this sweep's runs (the output directory may hold other sweeps' rows too)."""
    keys = {s.key for s in sweep_runs(options.objects, options.runs, options.seed, options.selections,
                                      perception=options.perception, faults=options.faults, axes=options.axes)}
    return [r for r in rows if row_key(r) in keys]
