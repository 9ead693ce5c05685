"""One scene model: what the world, perception and the TMP interface are built from is the schema's."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from pydantic import ValidationError

from tmp_idan_cli.schema.scenario import DEFAULT_STORAGE, Box, Cylinder, Scene, ShelfBoard
from tmp_idan_cli.schema.scenario_loader import load_scenario

ROOT = Path(__file__).resolve().parents[2]


def _scene(**changes: Any) -> dict[str, Any]:
    data: dict[str, Any] = {
        "seed": 7, "target": "red",
        "table": {"center": [0.625, 0.0], "size": [0.35, 0.9], "height": -0.1},
        "limits": {"depth": 5, "motion_time_s": 0.5},
        "objects": [
            {"id": "red", "shape": "cylinder", "radius": 0.02, "height": 0.12, "position": [0.7, 0.05], "color": "red"},
            {"id": "b1", "shape": "box", "size": [0.04, 0.03, 0.10], "position": [0.62, 0.05], "yaw": 0.3},
        ],
    }
    data.update(changes)
    return data


def test_a_loaded_scenario_is_the_scene_the_world_takes() -> None:
    scenario = load_scenario(str(ROOT / "scenarios" / "pick-place.yaml")).scenario
    assert isinstance(scenario, Scene)


def test_a_scene_keeps_what_it_was_given_and_derives_the_rest() -> None:
    scene = Scene.model_validate(_scene())
    assert scene.seed == 7 and scene.limits.depth == 5 and scene.limits.motion_checks is None
    red, b1 = scene.object("red"), scene.object("b1")
    assert isinstance(red, Cylinder) and isinstance(b1, Box)
    assert (red.full_height, red.footprint_radius) == (0.12, 0.02)
    assert b1.full_height == 0.10 and b1.footprint_radius == pytest.approx(0.025)
    assert red.rgba == (0.85, 0.1, 0.1, 1.0) and b1.rgba == (0.5, 0.5, 0.5, 1.0)  # unnamed: gray
    assert scene.storage == DEFAULT_STORAGE and scene.shelf_board is None
    assert scene.fault_seed == 7 and Scene.model_validate(_scene(faults={"seed": 3})).fault_seed == 3


def test_a_ceiling_makes_the_shelf_board_over_the_whole_table() -> None:
    scene = Scene.model_validate(_scene(table={"center": [0.625, 0.0], "size": [0.35, 0.9], "height": -0.1,
                                               "ceiling": 0.2}))
    assert scene.shelf_board == ShelfBoard((0.625, 0.0), (0.35, 0.9), pytest.approx(0.1))
    assert scene.shelf_board.covers(0.7, 0.4) and not scene.shelf_board.covers(0.7, 0.5)


@pytest.mark.parametrize("bad_object", [
    {"id": "s", "shape": "sphere", "radius": 0.02, "position": [0.7, 0.0]},  # was silently a cylinder
    {"id": "c", "shape": "cylinder", "radius": 0.02, "height": 0.12, "position": [0.7, 0.0], "color": "mauve"},  # was grey
    {"id": "c", "shape": "cylinder", "radius": 0.0, "height": 0.12, "position": [0.7, 0.0]},
])
def test_an_impossible_object_raises_instead_of_falling_back(bad_object: dict[str, Any]) -> None:
    with pytest.raises(ValidationError):
        Scene.model_validate(_scene(objects=[bad_object]))


def test_zero_limits_raise_instead_of_becoming_the_defaults() -> None:
    with pytest.raises(ValidationError):
        Scene.model_validate(_scene(limits={"depth": 0}))
    with pytest.raises(ValidationError):
        Scene.model_validate(_scene(limits={"motion_time_s": 0.0}))
