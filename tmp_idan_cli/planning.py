"""The planner run: wires a scenario to the PyBullet world, the TMP interface and Algorithm 1.

This is the one function the CLI (and tests, and benchmarks) call to retrieve a target; it owns the
simulator's lifetime and reads the final scene back from perception, never from the planner's own
bookkeeping, so the report can be checked against what the simulator shows.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable, Protocol, Sequence

from tmp_idan_cli.errors import SemanticError
from tmp_idan_cli.perception.protocol import PerceptionSettings
from tmp_idan_cli.schema.scenario import PerceptionMode, Scenario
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
    perception: str | None = None  # truth | camera: the scenario's perception mode, overridden
    faults: dict[str, float] | None = None  # --faults: overrides the scenario's faults key by key


class RunWatcher(Protocol):
    """Sees the simulation and every event of a run (snapshots, video): ``visual/``."""

    def start(self, sim: object) -> None: ...
    def __call__(self, event: ev.PlanEvent) -> None: ...
    def finish(self, solved: bool | None = None) -> object: ...


def effective_scenario(loaded: LoadedScenario, options: PlanOptions) -> Scenario:
    """The scenario with the command line's overrides applied (the file's values otherwise)."""
    scenario = loaded.scenario
    updates: dict[str, object] = {}
    if options.seed is not None:
        updates["seed"] = options.seed
    if options.depth_limit is not None:
        updates["limits"] = scenario.limits.model_copy(update={"depth": options.depth_limit})
    if options.perception is not None:
        updates["perception"] = scenario.perception.model_copy(update={"mode": PerceptionMode(options.perception)})
    if options.faults:
        merged = {**scenario.faults.model_dump(), **options.faults}
        if "seed" in merged and merged["seed"] is not None:
            merged["seed"] = int(merged["seed"])
        updates["faults"] = type(scenario.faults).model_validate(merged)
    return scenario.model_copy(update=updates) if updates else scenario


def perception_settings(scenario: Scenario) -> PerceptionSettings:
    p = scenario.perception
    return PerceptionSettings(p.mode.value, p.depth_noise, scenario.seed if p.seed is None else p.seed)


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
    watchers: Sequence[RunWatcher] = (),
) -> RunReport:
    """Retrieve the scenario's target: grow the AND/OR graph network online against the simulator."""
    from tmp_idan_cli.motion.planners import DEFAULT_PLANNER
    from tmp_idan_cli.perception.measure import NoTableInView
    from tmp_idan_cli.task_planner.loop import run_plan
    from tmp_idan_cli.trace.perception_events import FirstSeenEvents, target_not_seen
    from tmp_idan_cli.tmp_interface.interface import TmpInterface

    started = time.perf_counter()
    scenario = effective_scenario(loaded, options)
    selection = options.selection or scenario.selection.value
    planner = options.planner or DEFAULT_PLANNER
    log = EventLog()

    def observe(event: ev.PlanEvent) -> None:
        log(event)
        for watcher in watchers:
            watcher(event)
        if observer is not None:
            observer(event)

    seen = FirstSeenEvents(observe)
    try:
        tmpi = TmpInterface(scenario, planner=planner, gui=options.gui, cancel=cancel,
                            perception=perception_settings(scenario), on_first_seen=seen)
    except NoTableInView as exc:
        raise _no_table_problem(loaded, str(exc)) from None
    seen.perception = tmpi.perception
    with tmpi:
        for watcher in watchers:
            watcher.start(tmpi.sim)
        result = run_plan(
            loaded.domain.domain,
            tmpi.knowledge,
            tmpi,
            depth_limit=scenario.limits.depth,
            idle_retries=scenario.limits.idle_retries,
            strategy=selection,
            observer=seen.track,
            cancel=cancel,
        )
        result = target_not_seen(result, tmpi.perception)
        scene = final_scene(tmpi.truth, scenario.target)
        perception = tmpi.perception.quality()
        decisions, decisions_cpu = tuple(tmpi.decisions_s), tuple(tmpi.decisions_cpu_s)
        for watcher in watchers:
            watcher.finish(result.solved)
    return RunReport(
        scenario=loaded.path,
        seed=scenario.seed,
        selection=selection,
        planner=planner,
        result=result,
        final_scene=scene,
        events=tuple(log.events),
        wall_s=time.perf_counter() - started,
        perception=perception,
        decisions_s=decisions,
        decisions_cpu_s=decisions_cpu,
    )


def _no_table_problem(loaded: LoadedScenario, message: str) -> SemanticError:
    """A camera that sees no table is bad input: point at the scenario's table (or its file)."""
    from tmp_idan_cli.schema.yaml_positions import load_yaml

    doc = load_yaml(loaded.path)
    key = ("table",) if isinstance(doc.data, dict) and "table" in doc.data else ()
    return SemanticError([doc.problem(key, f"perception: camera: {message}: the table is out of the "
                                           "head camera's view (2.5 m deep, the head pans ±80°)")])
