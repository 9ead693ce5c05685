"""Small real-PyBullet scenes for the world tests (one planning copy per module keeps them fast)."""

from __future__ import annotations

import pytest

from tmp_idan_cli.world.planning_world import PlanningWorld
from tmp_idan_cli.world.specs import ObjectSpec, SceneSpec

SCENE = SceneSpec(
    objects=(
        ObjectSpec("red", "cylinder", (0.65, 0.10), color="red"),
        ObjectSpec("b1", "box", (0.72, -0.10), size=(0.04, 0.04, 0.12), yaw=0.3),
        ObjectSpec("g1", "cylinder", (0.58, -0.20), color="green"),
    ),
    target="red",
)


@pytest.fixture(scope="module")
def scene() -> SceneSpec:
    return SCENE


@pytest.fixture(scope="module")
def world(scene: SceneSpec):  # type: ignore[no-untyped-def]
    w = PlanningWorld(scene)
    yield w
    w.close()
