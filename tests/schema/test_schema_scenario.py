"""Scenarios: shipped files, footprint geometry, deterministic clutter, resolution of the domain."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from schema_paths import ROOT

from tmp_idan_cli.errors import FileMissingError
from tmp_idan_cli.schema.clutter import TRIES_PER_OBJECT, TableFull, generate_clutter
from tmp_idan_cli.schema.scenario import (
    DEFAULT_GOAL,
    DEFAULT_STORAGE,
    DEFAULT_TABLE,
    MAX_GRASP_WIDTH,
    Clutter,
    Cylinder,
    Region,
    ScenarioFile,
    usable_area,
)
from tmp_idan_cli.schema.scenario_geometry import Footprint, footprint, gap, inside
from tmp_idan_cli.schema.scenario_loader import load_scenario

SHIPPED = sorted((ROOT / "scenarios").glob("*.yaml"))
COUNTS = (4, 8, 15, 20, 30, 42, 49, 64)


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_shipped_scenarios_validate_without_warnings(path: Path) -> None:
    loaded = load_scenario(str(path))
    assert loaded.warnings == () and loaded.domain.warnings == ()
    assert loaded.scenario.target in {o.id for o in loaded.scenario.objects}


def test_shipped_clutter_scenarios_match_the_paper_counts() -> None:
    for n in COUNTS:
        scenario = load_scenario(str(ROOT / "scenarios" / f"clutter-{n}.yaml")).scenario
        assert len(scenario.objects) == n
        assert {o.shape for o in scenario.objects} == {"cylinder", "box"} or n < 8
        assert scenario.object(scenario.target).color == "red"


def test_target_free_target_is_clear() -> None:
    scenario = load_scenario(str(ROOT / "scenarios" / "target-free.yaml")).scenario
    target = footprint(scenario.object(scenario.target))
    others = [footprint(o) for o in scenario.objects if o.id != scenario.target]
    assert min(gap(target, o) for o in others) > 0.15


def test_domain_resolves_relative_to_the_scenario(at_root: Path) -> None:
    loaded = load_scenario("scenarios/pick-place.yaml")
    assert loaded.scenario.domain == "domains/pick-place.yaml" == loaded.domain.path
    assert loaded.path == "scenarios/pick-place.yaml"


def test_defaults(tmp_path: Path) -> None:
    spec = ScenarioFile.model_validate({"domain": "d.yaml", "clutter": {"count": 3}})
    assert (spec.seed, spec.limits.depth, spec.limits.motion_time_s, spec.selection.value) == (0, 100, 1.0, "paper")
    assert spec.limits.motion_checks is None  # the motion planner derives it from motion_time_s
    assert spec.table == DEFAULT_TABLE and spec.table.x_range == (0.45, 0.8)
    assert usable_area(DEFAULT_TABLE) == ((0.5, 0.8), (-0.45, 0.45))
    # storage beside the right arm, goal beside the left, neither on the table top
    assert DEFAULT_STORAGE.center[1] < 0 < DEFAULT_GOAL.center[1]
    for region in (DEFAULT_STORAGE, DEFAULT_GOAL):
        assert region.y_range[0] > 0.45 or region.y_range[1] < -0.45


def test_missing_domain_is_file_missing(tmp_path: Path) -> None:
    path = tmp_path / "s.yaml"
    path.write_text("domain: nowhere.yaml\ntarget: b\nobjects: []\n", encoding="utf-8")
    with pytest.raises(FileMissingError) as info:  # the worst kind names the class ...
        load_scenario(str(path))
    domain, target = info.value.problems  # ... and the other problems are reported too
    assert (domain.line, domain.column, domain.key_path) == (1, 9, "domain")
    assert domain.message == f"domain file not found: {tmp_path / 'nowhere.yaml'}"
    assert target.message == "unknown target 'b'"


# --- geometry ---------------------------------------------------------------------------------

def test_gap_circle_circle() -> None:
    assert gap(Footprint(0, 0, radius=0.02), Footprint(0.05, 0, radius=0.02)) == pytest.approx(0.01)


def test_gap_circle_rotated_rectangle() -> None:
    square = Footprint(0, 0, yaw=math.pi / 4, half=(0.01, 0.01))  # a corner points along +x
    assert gap(Footprint(0.03, 0, radius=0.01), square) == pytest.approx(0.02 - 0.01 * math.sqrt(2))
    assert gap(Footprint(0.0, 0.0, radius=0.005), square) < 0


def test_gap_rectangles_separating_axis() -> None:
    a = Footprint(0, 0, half=(0.01, 0.01))
    assert gap(a, Footprint(0.03, 0, half=(0.01, 0.01))) == pytest.approx(0.01)
    # rotated 45°: its corner reaches 0.0141 towards a, so 0.023 apart they overlap
    assert gap(a, Footprint(0.023, 0, yaw=math.pi / 4, half=(0.01, 0.01))) < 0
    # but the axis-aligned boxes' corners alone would not
    assert gap(a, Footprint(0.021, 0.021, half=(0.01, 0.01))) > 0


def test_inside_uses_the_rotated_extent() -> None:
    assert inside(Footprint(0.79, 0, half=(0.005, 0.005)), (0.45, 0.8), (-0.45, 0.45))
    assert not inside(Footprint(0.79, 0, yaw=math.pi / 4, half=(0.008, 0.008)), (0.45, 0.8), (-0.45, 0.45))


# --- clutter ------------------------------------------------------------------------------------

@pytest.mark.parametrize("count", COUNTS)
def test_clutter_is_deterministic_on_table_graspable_and_apart(count: int) -> None:
    spec = Clutter(count=count)
    first = generate_clutter(spec, 11, DEFAULT_TABLE)
    assert first == generate_clutter(spec, 11, DEFAULT_TABLE)
    assert len(first.objects) == count and len({o.id for o in first.objects}) == count
    xs, ys = usable_area(DEFAULT_TABLE)
    prints = [footprint(o) for o in first.objects]
    for obj, fp in zip(first.objects, prints):
        assert inside(fp, xs, ys)
        assert obj.grasp_width <= MAX_GRASP_WIDTH
    assert min((gap(a, b) for i, a in enumerate(prints) for b in prints[i + 1:]), default=1) >= spec.clearance
    assert [o.id for o in first.objects if o.color == "red"] == [first.target]


def test_clutter_seed_changes_the_scene() -> None:
    spec = Clutter(count=20)
    assert generate_clutter(spec, 1, DEFAULT_TABLE) != generate_clutter(spec, 2, DEFAULT_TABLE)


def test_clutter_mixes_shapes_by_fraction() -> None:
    only_cylinders = generate_clutter(Clutter(count=30, cylinders_fraction=1.0), 4, DEFAULT_TABLE)
    assert all(isinstance(o, Cylinder) for o in only_cylinders.objects)
    mixed = generate_clutter(Clutter(count=64), 4, DEFAULT_TABLE)
    assert 16 < sum(isinstance(o, Cylinder) for o in mixed.objects) < 48


def test_clutter_named_target_is_coloured() -> None:
    generated = generate_clutter(Clutter(count=8), 4, DEFAULT_TABLE, target="obj05")
    assert generated.target == "obj05"
    assert {o.id for o in generated.objects if o.color == "red"} == {"obj05"}


def test_clutter_table_full() -> None:
    small = Region(center=(0.6, 0.0), size=(0.12, 0.12), height=-0.1)
    with pytest.raises(TableFull) as info:
        generate_clutter(Clutter(count=40), 1, small)
    assert 0 < info.value.placed < 40


def test_clutter_gathers_around_the_target() -> None:
    import math

    for seed in range(5):
        generated = generate_clutter(Clutter(count=8), seed, DEFAULT_TABLE)
        target = next(o for o in generated.objects if o.id == generated.target)
        nearest = sorted(math.dist(o.position, target.position) for o in generated.objects if o is not target)
        # the default spread (0.06 m) widens only when full: 7 neighbours fit well inside 0.2 m
        assert nearest[-1] < 0.2, (seed, nearest)


def test_clutter_without_spread_uses_the_whole_table() -> None:
    import math

    spread_out = generate_clutter(Clutter(count=8, spread=None), 3, DEFAULT_TABLE)
    target = next(o for o in spread_out.objects if o.id == spread_out.target)
    assert max(math.dist(o.position, target.position) for o in spread_out.objects) > 0.2
