"""The wrist cameras under a shelf board: the arms move to their look poses, the objects are measured
from the side, and an object hidden behind a front one is seen once that one is gone.

Real parts throughout: the Baxter URDF in PyBullet, OMPL for the look motions, the tiny renderer.
"""

from __future__ import annotations

import math

from scene_objects import box, cylinder

from tmp_idan_cli.perception.protocol import PerceptionSettings
from tmp_idan_cli.perception.quality import size_error
from tmp_idan_cli.robot import baxter
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Limits, Scene, Table
from tmp_idan_cli.tmp_interface.interface import TmpInterface

# A narrow shelf (the look poses at y = ±0.10): the wide box in front hides the short cylinder
# behind it from both wrist cameras, below the board 18 cm over the top.
SHELF = Scene(
    objects=(
        cylinder("hidden", (0.86, 0.0), radius=0.015, height=0.08, color="red"),
        box("front", (0.76, 0.0), size=(0.035, 0.10, 0.13)),
        cylinder("aside", (0.80, 0.13), radius=0.017, height=0.12),
        box("turned", (0.82, -0.12), size=(0.028, 0.034, 0.11), yaw=0.5),
    ),
    target="hidden",
    table=Table(center=(0.785, 0.0), size=(0.25, 0.40), height=-0.10, ceiling=0.18),
    grasps=("side",),
    limits=Limits(depth=10, motion_time_s=1.0, motion_checks=8000),
    seed=3,
)
CAMERA = PerceptionSettings(mode="camera")


def test_the_hand_cameras_measure_the_objects_under_the_board_and_the_arms_come_back() -> None:
    with TmpInterface(SHELF, perception=CAMERA) as tmpi:
        perception, kb = tmpi.perception, tmpi.knowledge
        assert perception.hand_views == 2 and perception.look_problems() == []
        assert set(kb.observation.objects) == {"front", "aside", "turned"}  # not the hidden one
        for oid in ("front", "aside", "turned"):
            seen, truth = kb.obj(oid), SHELF.object(oid)
            true_position, _ = tmpi.sim.object_pose(oid)
            assert math.dist(seen.position, true_position) < 0.003, oid
            assert size_error(seen.spec, truth) < 0.004, oid
        # the looks are motions (two per arm, there and back) that end where they began
        assert tmpi.sim.sim_time > 0
        for arm in Arm:
            assert max(abs(a - b) for a, b in zip(kb.arm_joints(arm), baxter.HOME[arm.value])) < 0.05


def test_an_object_behind_the_front_one_is_seen_once_the_front_one_is_gone() -> None:
    with TmpInterface(SHELF, perception=CAMERA) as tmpi:
        kb = tmpi.knowledge
        assert not kb.knows("hidden")
        assert kb.observation.hidden  # the shelf behind the box could hide the target
        measured = {oid: kb.obj(oid).position for oid in ("aside", "turned")}
        # the front box goes to the storage pad, as a pick and place would put it
        p = tmpi.sim.p
        p.resetBasePositionAndOrientation(tmpi.sim.bodies.objects["front"], (0.45, -0.62, -0.03), (0, 0, 0, 1),
                                          physicsClientId=tmpi.sim.client)
        tmpi.sim.step(10)
        kb.refresh()
        assert kb.knows("hidden") and tmpi.perception.first_seen["hidden"] == 1
        seen = kb.obj("hidden")
        assert math.dist(seen.position, tmpi.sim.object_pose("hidden")[0]) < 0.003
        assert size_error(seen.spec, SHELF.object("hidden")) < 0.004
        # ids stay with their objects across the two observations
        for oid, before in measured.items():
            assert math.dist(kb.obj(oid).position, before) < 0.002
