"""The wrist cameras under a shelf board: the arms move to their look poses, the objects are measured
from the side, and an object hidden behind a front one is seen once that one is gone.

Real parts throughout: the Baxter URDF in PyBullet, OMPL for the look motions, the tiny renderer.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

from click.testing import CliRunner
from scene_objects import box, cylinder

from tmp_idan_cli.cli.main import cli
from tmp_idan_cli.perception.protocol import PerceptionSettings
from tmp_idan_cli.perception.quality import size_error
from tmp_idan_cli.robot import baxter
from tmp_idan_cli.schema.domain import Arm, Place
from tmp_idan_cli.schema.scenario import Limits, Scene, Table
from tmp_idan_cli.task_planner.protocol import Task
from tmp_idan_cli.task_planner.result import PlanStatus
from tmp_idan_cli.tmp_interface.interface import TmpInterface

# A narrow shelf (the look poses at y = ±0.10), the board 18 cm over its top: the wide box in
# front hides the short cylinder behind it from both wrist cameras.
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
ROOT = Path(__file__).resolve().parents[2]


def test_the_hand_cameras_measure_the_objects_under_the_board_and_the_arms_come_back() -> None:
    with TmpInterface(SHELF, perception=CAMERA) as tmpi:
        perception, kb = tmpi.perception, tmpi.knowledge
        assert perception.hand_views == 2 and perception.look_problems() == []
        assert set(kb.observation.objects) == {"front", "aside", "turned"}  # not the hidden one
        assert kb.observation.hidden
        for oid in ("front", "aside", "turned"):
            seen, truth = kb.obj(oid), SHELF.object(oid)
            true_position, _ = tmpi.sim.object_pose(oid)
            assert math.dist(seen.position, true_position) < 0.003, oid
            assert size_error(seen.spec, truth) < 0.004, oid
        # the looks are motions (two per arm, there and back) that end where they began
        assert tmpi.sim.sim_time > 0
        for arm in Arm:
            assert max(abs(a - b) for a, b in zip(kb.arm_joints(arm), baxter.HOME[arm.value])) < 0.05


# Two tall cylinders side by side, far enough apart for a side grasp between them, hide a short one
# behind from both wrist cameras (each sees it through a different one): one removal reveals it.
ROW = Scene(
    objects=(
        cylinder("hidden", (0.88, 0.0), radius=0.012, height=0.07, color="red"),
        cylinder("front_l", (0.74, 0.032), radius=0.019, height=0.13),
        cylinder("front_r", (0.74, -0.032), radius=0.019, height=0.13),
    ),
    target="hidden",
    table=Table(center=(0.785, 0.0), size=(0.25, 0.30), height=-0.10, ceiling=0.18),
    grasps=("side",),
    limits=Limits(depth=10, motion_time_s=1.0, motion_checks=8000),
    seed=3,
)


def test_an_object_behind_the_front_row_is_seen_once_a_pick_and_place_clears_its_way() -> None:
    with TmpInterface(ROW, perception=CAMERA) as tmpi:
        kb = tmpi.knowledge
        assert set(kb.observation.objects) == {"front_l", "front_r"}
        assert kb.observation.hidden  # the shelf behind the row could hide the target
        left_before = kb.obj("front_l").position
        assert tmpi.execute(Task("pick", "front_r", Arm.RIGHT)).ok
        assert not kb.knows("hidden")  # no look while the skill runs
        ack = tmpi.execute(Task("place", "front_r", Arm.RIGHT, Place.STORAGE))
        assert ack.ok, ack.message
        # the look after the action sees behind the gap
        assert kb.knows("hidden") and tmpi.perception.first_seen["hidden"] > 0
        seen = kb.obj("hidden")
        assert math.dist(seen.position, tmpi.sim.object_pose("hidden")[0]) < 0.003
        assert size_error(seen.spec, ROW.object("hidden")) < 0.004
        # ids stay with their objects across the observations
        assert math.dist(kb.obj("front_l").position, left_before) < 0.002


def test_a_shelf_out_of_the_wrist_cameras_reach_says_so_in_the_run_status(tmp_path: Path) -> None:
    # the shelf's opening 1.1 m in front of the robot: no arm can hold its camera there
    path = tmp_path / "far-shelf.yaml"
    path.write_text(f"domain: {ROOT / 'domains' / 'baxter-clutter.yaml'}\ntarget: a\nperception: camera\n"
                    "limits: {depth: 1}\ngrasps: [side]\n"
                    "table: {center: [1.35, 0.0], size: [0.25, 0.40], height: -0.10, ceiling: 0.18}\n"
                    "objects:\n  - {id: a, shape: cylinder, radius: 0.018, height: 0.10, position: [1.35, 0.0]}\n",
                    encoding="utf-8")
    result = CliRunner().invoke(cli, ["plan", str(path), "--json"])
    assert result.exit_code == 1, result.output
    report = json.loads(result.output[result.output.index("{"):])
    assert report["status"] == PlanStatus.TARGET_NOT_SEEN.value
    assert "the hand cameras never saw the target 'a'" in report["message"]
    for arm in ("left", "right"):
        assert f"the {arm} hand camera's look pose in front of the shelf is out of reach" in report["message"]


def test_an_object_knocked_off_the_shelf_leaves_the_knowledge_base_once_its_place_is_seen_empty() -> None:
    with TmpInterface(SHELF, perception=CAMERA) as tmpi:
        kb, sim = tmpi.knowledge, tmpi.sim
        assert kb.knows("aside")
        # knocked off the shelf's edge onto the floor, as a neighbour's release once threw a box
        sim.p.resetBasePositionAndOrientation(sim.bodies.objects["aside"], (0.80, 0.50, -0.90), (0.7071, 0, 0, 0.7071),
                                              physicsClientId=sim.client)
        sim.step(60)
        kb.refresh()
        # the wrist cameras see the shelf through where it stood: it is nowhere the planner could pick it
        assert not kb.knows("aside") and kb.lost("aside")
        assert "aside" not in kb.movable_objects()
        assert {"front", "turned"} <= set(kb.observation.objects)
        kb.sync(tmpi.world)  # the planning copy has no body left where it stood
        assert math.dist(tmpi.world.object_pose("aside")[0], (0.80, 0.13, -0.04)) > 1.0
