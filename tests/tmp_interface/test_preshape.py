"""Pre-shaped hands: a pick opens the fingers only as wide as its grasp needs (Baxter in PyBullet)."""

from __future__ import annotations

from scene_objects import box

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.robot.baxter import FINGER_TRAVEL, GRIPPER_OPENING
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Limits, Scene
from tmp_idan_cli.task_planner.protocol import Task
from tmp_idan_cli.tmp_interface.grasps import (
    PRESHAPE_SLACK,
    GraspAccess,
    finger_preshape,
    grasp_candidates,
)
from tmp_idan_cli.tmp_interface.interface import TmpInterface
from tmp_idan_cli.tmp_interface.pick import preshaped


def test_a_preshaped_hand_opens_to_the_width_and_the_slack_either_side() -> None:
    for arm in Arm:
        closed_gap = GRIPPER_OPENING[arm] - 2 * FINGER_TRAVEL
        a, b = finger_preshape(arm, 0.03)  # type: ignore[misc]
        assert a == -b and abs(closed_gap + 2 * a - (0.03 + 2 * PRESHAPE_SLACK)) < 1e-9
        assert finger_preshape(arm, 0.2) == (FINGER_TRAVEL, -FINGER_TRAVEL)  # never past fully open
    assert finger_preshape(Arm.LEFT, None) is None


# A 3 cm box with a neighbour 26 mm from each face: the left hand fully open puts its 13.5 mm
# fingers 14 mm out from the faces, into the neighbours; opened to the box's width it fits.
_C, _D = (0.66, 0.08), 0.03 + 0.026
BOXED = Scene(
    objects=(box("c", _C, size=(0.03, 0.03, 0.12), color="red"),)
    + tuple(box(f"n{i}", (_C[0] + dx * _D, _C[1] + dy * _D), size=(0.03, 0.03, 0.12))
            for i, (dx, dy) in enumerate(((1, 0), (-1, 0), (0, 1), (0, -1)))),
    target="c", grasps=("top",), limits=Limits(depth=4, motion_time_s=1.0, motion_checks=8000), seed=1)


def test_only_the_preshaped_left_hand_fits_between_the_neighbours_and_it_lifts_the_box() -> None:
    with TmpInterface(BOXED) as tmpi:
        tk = tmpi.toolkit
        tk.refresh()
        o, start = tk.kb.obj("c"), tk.kb.arm_joints(Arm.LEFT)
        fits_open, fits_shaped = 0, 0
        for g in grasp_candidates(o.spec, o.position, o.yaw, Arm.LEFT, GraspAccess(frozenset({"top"}))):
            q = tk.ik(Arm.LEFT, g.pose, start)
            assert q is not None
            with tk.world.touching_allowed(Arm.LEFT, "c"):
                fits_open += tk.valid(Arm.LEFT, q)
                with preshaped(tk, Arm.LEFT, g):
                    fits_shaped += tk.valid(Arm.LEFT, q)
        assert fits_open == 0 and fits_shaped > 0
        ack = tmpi.execute(Task("pick", "c", Arm.LEFT))
        assert ack.ok, ack.message
        assert tmpi.knowledge.location("c") is Location.HELD
        tk.refresh()
        for i in range(4):  # the fingers came down between the neighbours without moving them
            n, spec = tk.kb.obj(f"n{i}"), BOXED.objects[i + 1]
            assert n.location is Location.TABLE
            assert abs(n.position[0] - spec.position[0]) < 0.003 and abs(n.position[1] - spec.position[1]) < 0.003
