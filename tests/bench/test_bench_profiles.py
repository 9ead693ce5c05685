"""The sweep's scene profiles: paper-like tables by default, the axes in each row's key and scenario."""

from __future__ import annotations

from tmp_idan_cli.bench.profiles import DEFAULT_PROFILE, MINIMUM_MAX_OBJECTS, PROFILES, SceneAxes, scene_axes
from tmp_idan_cli.bench.runs import load_run_scenario, sweep_runs
from tmp_idan_cli.bench.store import row_key


def test_the_default_profile_is_the_papers_clutter() -> None:
    axes = PROFILES[DEFAULT_PROFILE]
    assert (DEFAULT_PROFILE, axes.layout, axes.grasps) == ("paper-like", "packed", ("side",))
    assert PROFILES["scatter"] == SceneAxes() and SceneAxes().label == ""  # old rows stay resumable
    assert scene_axes("scatter", grasps=("side",)).label == "grasps=side"
    assert scene_axes("paper-like", layout="rows").label == "layout=rows grasps=side"


def test_the_axes_reach_the_scenario_and_the_key() -> None:
    paper_like = PROFILES["paper-like"]
    spec, = sweep_runs((8,), 1, 0, ("fewest",), pddl=False, axes=paper_like)
    scatter, = sweep_runs((8,), 1, 0, ("fewest",), pddl=False)
    assert spec.key != scatter.key and spec.seed == scatter.seed
    assert spec.minimum and not sweep_runs((MINIMUM_MAX_OBJECTS + 1,), 1, 0, ("paper",))[0].minimum
    scenario = load_run_scenario(spec).scenario
    assert scenario.clutter.layout.value == "packed" and [g.value for g in scenario.grasps] == ["side"]
    assert scenario.selection.value == "fewest" and len(scenario.objects) == 8
    plain = load_run_scenario(scatter).scenario
    assert plain.clutter.layout.value == "scatter" and [g.value for g in plain.grasps] == ["top", "side"]
    row = {"objects": 8, "run": 0, "seed": spec.seed, "selection": "fewest", "scene": paper_like.label}
    assert row_key(row) == spec.key
