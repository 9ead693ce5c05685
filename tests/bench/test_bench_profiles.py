"""The sweep's scene profiles: paper-like tables by default, the axes in each row's key and scenario."""

from __future__ import annotations

from tmp_idan_cli.bench.profiles import DEFAULT_PROFILE, MINIMUM_MAX_OBJECTS, PROFILES, SceneAxes, scene_axes
from tmp_idan_cli.bench.runs import load_run_scenario, sweep_runs
from tmp_idan_cli.bench.store import row_key


def test_the_default_profile_is_the_papers_clutter() -> None:
    axes = PROFILES[DEFAULT_PROFILE]
    assert (DEFAULT_PROFILE, axes.layout, axes.grasps, axes.idle_retries) == ("paper-like", "columns", ("side",), 3)
    assert axes.cpu_cap_s == 120.0 and scene_axes("paper-like", cpu_cap_s=0).cpu_cap_s is None
    assert PROFILES["scatter"] == SceneAxes() and SceneAxes().label == ""  # old rows stay resumable
    assert scene_axes("scatter", grasps=("side",)).label == "grasps=side"
    assert scene_axes("paper-like").label == "layout=columns grasps=side idle_retries=3 cpu_cap=120"
    assert scene_axes("paper-like", layout="rows").label == "layout=rows grasps=side idle_retries=3 cpu_cap=120"
    assert scene_axes("paper-like", layout="packed", grasps=("top", "side"), idle_retries=0).label == (
        "layout=packed grasps=top+side idle_retries=0 cpu_cap=120")


def test_the_axes_reach_the_scenario_and_the_key() -> None:
    paper_like = scene_axes("paper-like", layout="packed")
    spec, = sweep_runs((8,), 1, 0, ("fewest",), pddl=False, axes=paper_like)
    scatter, = sweep_runs((8,), 1, 0, ("fewest",), pddl=False)
    assert spec.key != scatter.key and spec.seed == scatter.seed
    assert spec.minimum and not sweep_runs((MINIMUM_MAX_OBJECTS + 1,), 1, 0, ("paper",))[0].minimum
    scenario = load_run_scenario(spec).scenario
    assert scenario.clutter.layout.value == "packed" and [g.value for g in scenario.grasps] == ["side"]
    assert scenario.selection.value == "fewest" and len(scenario.objects) == 8
    assert scenario.limits.idle_retries == 3 and scenario.limits.depth == 100  # only the retries change
    plain = load_run_scenario(scatter).scenario
    assert plain.clutter.layout.value == "scatter" and [g.value for g in plain.grasps] == ["top", "side"]
    assert plain.limits.idle_retries is None
    row = {"objects": 8, "run": 0, "seed": spec.seed, "selection": "fewest", "scene": paper_like.label}
    assert row_key(row) == spec.key


def test_the_selections_table_sets_each_selection_beside_the_minimum_and_the_paper() -> None:
    from tmp_idan_cli.bench.selections import HEADER, comparison_data

    def row(selection: str, run: int, moved: int, minimum: int | None, decision: float | None) -> dict:
        return {"objects": 8, "run": run, "selection": selection, "status": "solved", "solved": True, "d": moved + 1,
                "objects_rearranged": moved, "objects_pushed": 0, "minimum": minimum,
                "from_minimum": None if minimum is None else moved - minimum, "decision_median_s": decision,
                "decision_max_s": decision, "decision_cpu_first_s": decision, "cpu_s": 10.0 * run}

    rows = [row("paper", 0, 4, 1, None), row("paper", 1, 2, 1, None),
            row("fewest", 0, 1, 1, 0.2), row("fewest", 1, 2, None, 0.4)]
    header, body = comparison_data(rows)
    assert header == HEADER
    lines = {line[1]: dict(zip(header, line)) for line in body}
    assert lines["paper"]["re-arranged"] == "3.00" and lines["paper"]["within one of minimum"] == "1/2"
    assert lines["paper"]["re-arranged (paper)"] != ""  # Table II has 8 objects
    assert lines["fewest"]["from minimum"] == "0.00" and lines["fewest"]["within one of minimum"] == "1/1"
    assert lines["fewest"]["decision median (s)"] == "0.300" and lines["paper"]["decision median (s)"] == ""
    assert lines["fewest"]["cold decision CPU (s)"] == "0.300" and lines["paper"]["cold decision CPU (s)"] == ""
    assert lines["fewest"]["run CPU (s)"] == "5.0"


def test_a_run_past_its_cpu_cap_is_recorded_as_capped() -> None:
    # real PyBullet and OMPL on 4 objects; loading the world alone takes more than 0.05 s of CPU
    from tmp_idan_cli.bench.worker import execute_run

    import dataclasses

    spec, = sweep_runs((4,), 1, 0, ("paper",), pddl=False, axes=SceneAxes(cpu_cap_s=0.05))
    row = execute_run(dataclasses.replace(spec, minimum=False))
    assert row["status"] == "cpu_cap" and not row["solved"] and row["cpu_s"] > 0.05
    assert "cpu_cap=0.05" in row["scene"]


def test_the_sweep_of_every_selection_is_projected_from_cpu_time() -> None:
    from tmp_idan_cli.bench.runs import TABLE_II_OBJECTS
    from tmp_idan_cli.bench.targets import check_targets

    rows = [{"objects": n, "run": 0, "selection": sel, "status": "solved", "cpu_s": 10.0 if sel == "paper" else 30.0}
            for n in TABLE_II_OBJECTS for sel in ("paper", "fewest")]
    target, = [t for t in check_targets(rows) if t.name.startswith("every selection")]
    # (10 + 30) s × 3 runs × 8 counts / 2 workers = 480 s
    assert target.measured == "8 min" and target.met and target.note.startswith("projected")
    partial, = [t for t in check_targets(rows[:4]) if t.name.startswith("every selection")]
    assert partial.met is None and "unmeasured" in partial.note
