"""Benchmarks: the sweep's runs — (object count, run index, selection) → a seeded clutter scenario.

A run's seed is derived from ``--seed``, the object count and the run index alone, so the same
sweep gives the same scenarios on any machine, in any order, on any executor.  The seed drives
both the clutter generator (hence where the target lies, which the paper samples at random per
run) and the planner's own random numbers (OMPL).  The scenario is ``scenarios/clutter-N.yaml``
when it exists (its table, limits and clutter settings) and clutter-4's settings with N objects
otherwise, with ``clutter.seed`` and ``seed`` replaced.
"""

from __future__ import annotations

import dataclasses
import zlib
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

from tmp_idan_cli.bench.profiles import MINIMUM_MAX_OBJECTS, SceneAxes
from tmp_idan_cli.schema.scenario_loader import LoadedScenario

TABLE_II_OBJECTS: tuple[int, ...] = (4, 8, 15, 20, 30, 42, 49, 64)
RUNS_PER_COUNT = 3  # the paper: "for each object number, we perform the experiment 3 times"
SCENARIOS_DIR = Path(__file__).resolve().parents[2] / "scenarios"


@dataclass(frozen=True)
class RunSpec:
    """Everything a worker needs to do one run; plain data, so it pickles to any executor."""

    objects: int
    run: int
    seed: int
    selection: str
    pddl: bool = False  # also run the PDDL baseline on this scenario
    pddl_depth: int = 1
    scenarios_dir: str = str(SCENARIOS_DIR)
    perception: str = "truth"  # truth | camera (the PDDL baseline always runs on truth)
    faults: tuple[tuple[str, float], ...] = ()  # --faults, sorted (kind, probability) pairs
    axes: SceneAxes = SceneAxes()  # the profile's layout and grasps (bench/profiles.py)
    minimum: bool = False  # also compute the exhaustive minimum number of objects to move

    @property
    def key(self) -> tuple[int, int, int, str, str, str, str]:
        """Rows with the same key are the same run: a resumed sweep skips them."""
        return (self.objects, self.run, self.seed, self.selection, self.perception,
                faults_label(dict(self.faults)), self.axes.label)


def faults_label(faults: dict[str, float]) -> str:
    """``grasp_miss=0.3,slip=0.05`` (sorted; empty without faults): part of a row's key."""
    return ",".join(f"{k}={v:g}" for k, v in sorted(faults.items()))


def run_seed(base_seed: int, objects: int, run: int) -> int:
    """A 31-bit seed from (base seed, count, run): stable across Python versions (unlike ``hash``)."""
    return zlib.crc32(f"tmp-idan-bench:{base_seed}:{objects}:{run}".encode()) & 0x7FFFFFFF


def sweep_runs(objects: Sequence[int], runs: int, base_seed: int, selections: Sequence[str],
               pddl: bool = True, pddl_depth: int = 1, perception: str = "truth",
               faults: dict[str, float] | None = None, axes: SceneAxes = SceneAxes()) -> list[RunSpec]:
    """All runs of a sweep; the PDDL baseline runs once per scenario, with the first selection."""
    injected = tuple(sorted((faults or {}).items()))
    return [
        RunSpec(n, r, run_seed(base_seed, n, r), sel, pddl=pddl and i == 0, pddl_depth=pddl_depth,
                perception=perception, faults=injected, axes=axes, minimum=n <= MINIMUM_MAX_OBJECTS)
        for n in objects for r in range(runs) for i, sel in enumerate(selections)
    ]


def base_file(objects: int, scenarios_dir: str | Path = SCENARIOS_DIR) -> Path:
    shipped = Path(scenarios_dir) / f"clutter-{objects}.yaml"
    return shipped if shipped.is_file() else Path(scenarios_dir) / "clutter-4.yaml"


def load_run_scenario(spec: RunSpec) -> LoadedScenario:
    """The run's scenario: the base file's settings, ``spec.objects`` objects, the run's seed."""
    from tmp_idan_cli.schema.clutter import generate_clutter
    from tmp_idan_cli.schema.scenario import Clutter, GraspKind, Layout, Selection
    from tmp_idan_cli.schema.scenario_loader import load_scenario

    loaded = load_scenario(str(base_file(spec.objects, spec.scenarios_dir)))
    base = loaded.scenario
    # validated, not model_copy'd: a count beyond the generator's limit is refused here, by the schema
    layout = {"layout": spec.axes.layout} if spec.axes.layout is not None else {}
    clutter = Clutter.model_validate({**(base.clutter or Clutter(count=spec.objects)).model_dump(),
                                      "count": spec.objects, "seed": spec.seed, **layout})
    grasps = tuple(GraspKind(g) for g in spec.axes.grasps) if spec.axes.grasps else base.grasps
    # The generator raises TableFull for an impossible count; the sweep reports that run as failed.
    generated = generate_clutter(clutter, spec.seed, base.table)
    limits = base.limits if spec.axes.idle_retries is None else base.limits.model_copy(
        update={"idle_retries": spec.axes.idle_retries})
    scenario = base.model_copy(update={
        "seed": spec.seed, "clutter": clutter, "objects": generated.objects, "target": generated.target,
        "selection": Selection(spec.selection), "grasps": grasps, "limits": limits,
    })
    return dataclasses.replace(loaded, scenario=scenario, path=f"clutter-{spec.objects} run {spec.run}")
