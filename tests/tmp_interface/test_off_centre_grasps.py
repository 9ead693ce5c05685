"""Off-centre top grasps: the pads slid along a box's faces past a neighbour (Baxter in PyBullet)."""

from __future__ import annotations

import math

import pytest

from scene_objects import box, cylinder

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.robot.baxter import PAD_HALF_WIDTH
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Limits, Scene
from tmp_idan_cli.task_planner.protocol import Task
from tmp_idan_cli.tmp_interface.grasps import GraspAccess, grasp_candidates
from tmp_idan_cli.tmp_interface.interface import TmpInterface
from tmp_idan_cli.tmp_interface.off_centre import MIN_FACE_HOLD, face_hold, off_centre_top_grasps
from tmp_idan_cli.tmp_interface.pick import grasp_plans, preshaped
from tmp_idan_cli.world.transforms import axis

# packed-20's last three objects around its target, as its run of 2026-12-21 left them: the
# target (a 2.7 x 2.5 x 13.5 cm box) has a box 11 mm in front of it and a cylinder at the front
# end of its side faces; behind it and on its left the table is free.
TARGET = box("t", (0.65, 0.0), size=(0.0267, 0.0253, 0.1353), yaw=2.872, color="red")
FRONT = box("front", (0.613, -0.0006), size=(0.0258, 0.0256, 0.1274), yaw=0.016)
CORNER = cylinder("corner", (0.6277, -0.0356), radius=0.0154, height=0.1344)
SCENE = Scene(objects=(TARGET, FRONT, CORNER), target="t", grasps=("top", "side"),
              limits=Limits(depth=4, motion_time_s=1.0, motion_checks=8000), seed=1)


def test_the_face_held_shrinks_as_the_pads_slide_past_its_end() -> None:
    assert face_hold(0.025, 0.021, 0.0) == pytest.approx(0.025)  # the left paddle covers the whole face
    assert face_hold(0.025, 0.008, 0.0) == pytest.approx(0.016)  # the right pad is narrower than it
    assert face_hold(0.0267, 0.021, 0.02) == pytest.approx(0.01435)  # the README's estimate: 1.4 cm
    assert face_hold(0.025, 0.008, 0.03) == 0.0


def test_off_centre_grasps_slide_along_the_faces_and_keep_enough_of_them_between_the_pads() -> None:
    center = (0.65, 0.0, -0.03)
    for arm in Arm:
        grasps = off_centre_top_grasps(TARGET, center, TARGET.yaw, arm)
        assert grasps and all(g.kind == "top" and g.offset != 0.0 for g in grasps)
        for g in grasps:
            dx, dy = g.pose[0][0] - center[0], g.pose[0][1] - center[1]
            assert math.hypot(dx, dy) == pytest.approx(abs(g.offset), abs=1e-9)
            fingers = axis(g.pose[1], 1)  # the closing direction: the shift runs across it
            assert abs(dx * fingers[0] + dy * fingers[1]) < 1e-9
            face = TARGET.size[1] if abs(math.cos(g.heading - TARGET.yaw)) > 0.5 else TARGET.size[0]
            assert face_hold(face, PAD_HALF_WIDTH[arm], abs(g.offset)) >= MIN_FACE_HOLD
            assert g.lift_pose[0][2] > g.pose[0][2] and g.pre_pose[0][2] > g.pose[0][2]
    # the right hand's 16 mm pads slide less far than the left's 42 mm paddles
    biggest = {arm: max(abs(g.offset) for g in off_centre_top_grasps(TARGET, center, TARGET.yaw, arm)) for arm in Arm}
    assert biggest[Arm.RIGHT] < biggest[Arm.LEFT]
    assert off_centre_top_grasps(CORNER, center, 0.0, Arm.LEFT) == []  # flat pads meet a cylinder on its axis line


@pytest.mark.parametrize("arm", list(Arm), ids=lambda a: a.value)
def test_a_centred_hand_meets_a_neighbour_and_the_off_centre_one_lifts_the_box_without_moving_it(arm: Arm) -> None:
    with TmpInterface(SCENE) as tmpi:
        tk = tmpi.toolkit
        tk.refresh()
        o, start = tk.kb.obj("t"), tk.kb.arm_joints(arm)
        for g in grasp_candidates(o.spec, o.position, o.yaw, arm, GraspAccess.of(SCENE)):
            q = tk.ik(arm, g.pose, start)
            if q is None:
                continue
            with preshaped(tk, arm, g), tk.world.touching_allowed(arm, "t"):
                assert not tk.valid(arm, q), f"a centred {g.kind} grasp fits at {math.degrees(g.heading):.0f} deg"
        plans = grasp_plans(tk, "t", arm)
        assert plans and all(gp.grasp.offset != 0.0 for gp in plans)

        ack = tmpi.execute(Task("pick", "t", arm))
        assert ack.ok and "off its centre" in ack.message, ack.message
        tk.refresh()
        assert tk.kb.location("t") is Location.HELD and tk.sim.holding(arm) == "t"
        assert tk.sim.object_pose("t")[0][2] > SCENE.table.height + 0.1  # lifted, in the simulator
        # The simulator holds the box off the hand's centre, as slid: not a centred grasp after all.
        in_hand = tk.sim.object_in_gripper_frame(arm, "t")[0]
        assert math.hypot(in_hand[0], in_hand[1]) > 0.005
        for spec in (FRONT, CORNER):  # the fingers came down past the neighbours without moving them
            pose = tk.sim.object_pose(spec.id)
            assert math.dist(pose[0][:2], spec.position) < 0.002
            assert axis(pose[1], 2)[2] > 0.99  # still upright
