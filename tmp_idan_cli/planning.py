"""The planner run: wires a scenario to the PyBullet world, the TMP interface and Algorithm 1.

This is the one function the CLI (and tests, and benchmarks) call to retrieve a target; it owns the
simulator's lifetime and reads the final scene back from perception, never from the planner's own
bookkeeping, so the report can be checked against what the simulator shows.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable

from tmp_idan_cli.schema.scenario import Scenario
from tmp_idan_cli.schema.scenario_loader import LoadedScenario
from tmp_idan_cli.task_planner import events as ev
from tmp_idan_cli.trace.report import EventLog, FinalScene, RunReport


@dataclass(frozen=True)
class PlanOptions:
    """Command-line overrides of the scenario; ``None`` keeps the scenario's own value."""

    seed: int | None = None
    depth_limit: int | None = None
    selection: str | None = None
    planner: str | None = None
    gui: bool = False
    faults: dict[str, float] | None = None  # --faults: overrides the scenario's faults key by key


def effective_scenario(loaded: LoadedScenario, options: PlanOptions) -> Scenario:
    """The scenario with the command line's overrides applied (the file's values otherwise)."""
    scenario = loaded.scenario
    updates: dict[str, object] = {}
    if options.seed is not None:
        updates["seed"] = options.seed
    if options.depth_limit is not None:
        updates["limits"] = scenario.limits.model_copy(update={"depth": options.depth_limit})
    if options.faults:
        merged = {**scenario.faults.model_dump(), **options.faults}
        if "seed" in merged and merged["seed"] is not None:
            merged["seed"] = int(merged["seed"])
        updates["faults"] = type(scenario.faults).model_validate(merged)
    return scenario.model_copy(update=updates) if updates else scenario


def final_scene(perception, target: str) -> FinalScene:  # type: ignore[no-untyped-def]
    """Where every object is now, classified by perception from the simulator's state."""
    from tmp_idan_cli.perception.scene_perception import Location

    objects = perception.observe().objects
    by = lambda where: tuple(sorted(o for o, obs in objects.items() if obs.location is where))  # noqa: E731
    return FinalScene(
        target_in_goal=objects[target].location is Location.GOAL,
        in_storage=by(Location.STORAGE),
        on_table=by(Location.TABLE),
        fallen=by(Location.FALLEN) + by(Location.ELSEWHERE),
        held=by(Location.HELD),
        positions={o: tuple(obs.position) for o, obs in objects.items()},
    )


def plan_scenario(
    loaded: LoadedScenario,
    options: PlanOptions = PlanOptions(),
    observer: ev.Observer | None = None,
    cancel: Callable[[], bool] | None = None,
) -> RunReport:
    """Retrieve the scenario's target: grow the AND/OR graph network online against the simulator."""
    from tmp_idan_cli.motion.planners import DEFAULT_PLANNER
    from tmp_idan_cli.task_planner.loop import run_plan
    from tmp_idan_cli.tmp_interface.interface import TmpInterface

    started = time.perf_counter()
    scenario = effective_scenario(loaded, options)
    selection = options.selection or scenario.selection.value
    planner = options.planner or DEFAULT_PLANNER
    log = EventLog()

    def observe(event: ev.PlanEvent) -> None:
        log(event)
        if observer is not None:
            observer(event)

    with TmpInterface(scenario, planner=planner, gui=options.gui, cancel=cancel) as tmpi:
        result = run_plan(
            loaded.domain.domain,
            tmpi.knowledge,
            tmpi,
            depth_limit=scenario.limits.depth,
            idle_retries=scenario.limits.idle_retries,
            strategy=selection,
            observer=observe,
            cancel=cancel,
        )
        scene = final_scene(tmpi.perception, scenario.target)
    return RunReport(
        scenario=loaded.path,
        seed=scenario.seed,
        selection=selection,
        planner=planner,
        result=result,
        final_scene=scene,
        events=tuple(log.events),
        wall_s=time.perf_counter() - started,
    )
