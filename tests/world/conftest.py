"""Small real-PyBullet scenes for the world tests (one planning copy per module keeps them fast)."""

from __future__ import annotations

import pytest

from scene_objects import box, cylinder

from tmp_idan_cli.schema.scenario import Scene
from tmp_idan_cli.world.planning_world import PlanningWorld

SCENE = Scene(
    objects=(
        cylinder("red", (0.65, 0.10), color="red"),
        box("b1", (0.72, -0.10), size=(0.04, 0.04, 0.12), yaw=0.3),
        cylinder("g1", (0.58, -0.20), color="green"),
    ),
    target="red",
)


@pytest.fixture(scope="module")
def scene() -> Scene:
    return SCENE


@pytest.fixture(scope="module")
def world(scene: Scene):  # type: ignore[no-untyped-def]
    w = PlanningWorld(scene)
    yield w
    w.close()
