"""TMP interface: the handover skill: the giver brings the object in front, the taker grasps it from the side."""

from __future__ import annotations

import math
from dataclasses import dataclass

from tmp_idan_cli.robot.baxter import HANDOVER_POSITIONS, SHOULDER_XY
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.task_planner.protocol import Acknowledgement, AckStatus, Task
from tmp_idan_cli.tmp_interface.grasps import below_top_grasp_z, side_grasps, top_grasps
from tmp_idan_cli.tmp_interface.motions import Config, Episode, MotionToolkit, acknowledge
from tmp_idan_cli.tmp_interface.pick import LIFTED_MARGIN, GraspPlan
from tmp_idan_cli.tmp_interface.recovery import put_back, retreat_to_home, slipped
from tmp_idan_cli.world.scene_builder import yaw_of
from tmp_idan_cli.world.transforms import Pose, axis, compose, quat_mul, yaw_quat

# Quarter turns alone map a box onto itself: eighth turns give the taker other faces to grip.
GIVER_TURNS = (0.0, math.pi / 4, -math.pi / 4, math.pi / 2, -math.pi / 2, 3 * math.pi / 4, -3 * math.pi / 4, math.pi)
# The taker grips just below the giver's fingers, as high as they allow: a horizontal hand reaches
# far less when low, and the taker must later set the object down with that hand.
TAKER_HEADINGS = (math.pi / 4, math.pi / 8, 3 * math.pi / 8)  # the radial is awkward for the wrist


@dataclass(frozen=True)
class HandoverPlan:
    giver_pose: Pose
    q_giver: Config


def _taker_grasps(tk: MotionToolkit, taker: Arm, giver: Arm, oid: str, object_pose: Pose,
                  giver_pose: Pose) -> list[GraspPlan]:
    """Grasps on the part of the object the giver leaves free: below its top grasp, or the top."""
    spec = tk.kb.obj(oid).spec
    start = tk.kb.arm_joints(taker)
    out = []
    yaw = yaw_of(object_pose[1])
    if axis(giver_pose[1], 2)[2] < -0.7:  # the giver holds it from above
        # Headings are written for the right arm taking; the left arm takes mirrored.
        sign = 1.0 if taker is Arm.RIGHT else -1.0
        grasps = side_grasps(spec, object_pose[0], yaw, taker, SHOULDER_XY[taker],
                             headings=tuple(sign * h for h in TAKER_HEADINGS),
                             grasp_z=below_top_grasp_z(spec, object_pose[0]))
    else:  # held from the side (it came by a handover): its top is free
        grasps = top_grasps(spec, object_pose[0], yaw, taker)
    # Checked against the giver's hand as it will be once it lets go: opening, its fingers move
    # out along the object.  Checked against the closed hand, a top grasp of a side-held box put
    # the taker's fingers 2.5-3.2 mm into the giver's opened ones (side-only-64 on a deeper table,
    # obj08): every query of both arms then failed on its first check, and the taker kept the
    # object for the rest of the run.
    with tk.world.saved():
        tk.world.open_fingers(giver)
        for g in grasps:
            with tk.world.touching_allowed(taker, oid):
                q = tk.ik(taker, g.pose, start)
                if q is None or not tk.valid(taker, q):
                    continue
            q_pre = tk.ik(taker, g.pre_pose, q)
            if q_pre is None or not tk.valid(taker, q_pre):
                continue
            out.append(GraspPlan(g, q, q_pre))
    return out


def _giver_plans(tk: MotionToolkit, giver: Arm, taker: Arm, oid: str) -> list[HandoverPlan]:
    """Giver poses in front of the robot from which some side grasp by the taker has IK."""
    g_pos, g_orn = tk.world.gripper_pose(giver)
    g2o = tk.world.grip_to_object(giver)
    start = tk.kb.arm_joints(giver)
    out = []
    for pos in HANDOVER_POSITIONS:
        for turn in GIVER_TURNS:
            pose: Pose = (pos, quat_mul(yaw_quat(turn), g_orn))
            q = tk.ik(giver, pose, start)
            if q is None or not tk.valid(giver, q):
                continue
            with tk.world.saved():
                tk.world.set_arm(giver, q)
                if _taker_grasps(tk, taker, giver, oid, compose(pose, g2o), pose):
                    out.append(HandoverPlan(pose, q))
        if out:
            break
    return out


def handover(tk: MotionToolkit, task: Task) -> Acknowledgement:
    ep = Episode()
    giver, oid = task.arm, task.object_id
    taker = task.to if isinstance(task.to, Arm) else giver.other
    tk.refresh()
    if tk.kb.held_by(giver) != oid:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the {giver.value} arm does not hold {oid}")
    if tk.kb.held_by(taker) is not None:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the {taker.value} arm is not empty")
    plans = _giver_plans(tk, giver, taker, oid)
    if not plans:
        return acknowledge(AckStatus.NO_IK, task, ep, f"no handover pose for {oid}" + _kept_or_back(tk, ep, giver, oid))
    path = None
    for hp in plans[:2]:
        path = tk.plan(ep, giver, tk.kb.arm_joints(giver), hp.q_giver, f"carry {oid} to handover")
        if path is not None:
            break
    if path is None:
        return acknowledge(AckStatus.NO_MOTION_PLAN, task, ep, f"no path bringing {oid} to the handover pose"
                           + _kept_or_back(tk, ep, giver, oid))
    if not tk.carry(ep, giver, path):
        retreat_to_home(tk, ep, giver)
        return slipped(tk, ep, task)
    tk.refresh()
    # The taker's grasp comes from the object's perceived pose, not the nominal one.
    return _take(tk, ep, task, giver, taker, oid)


def _take(tk: MotionToolkit, ep: Episode, task: Task, giver: Arm, taker: Arm, oid: str) -> Acknowledgement:
    sim = tk.sim
    o = tk.kb.obj(oid)
    for gp in _taker_grasps(tk, taker, giver, oid, (o.position, o.orientation), tk.world.gripper_pose(giver))[:3]:
        with tk.world.touching_allowed(taker, oid):
            approach = tk.line(taker, gp.q_pre, gp.grasp.pre_pose, gp.grasp.pose)
        if approach is None:
            continue
        path = tk.plan(ep, taker, tk.kb.arm_joints(taker), gp.q_pre, f"handover pre-grasp {oid}")
        if path is None:
            continue
        if not tk.approach_and_close(ep, taker, path, approach, oid):
            retreat_to_home(tk, ep, taker)
            return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the {taker.value} fingers missed {oid}"
                               + _back_note(tk, ep, giver, oid))
        sim.release_constraint(giver)
        sim.attach(taker, oid)
        tk.timed(ep, lambda: sim.open_gripper(giver))
        tk.refresh()
        retreat_to_home(tk, ep, giver)
        o = tk.kb.obj(oid)
        base = o.position[2] - o.spec.full_height / 2
        if o.held_by is not taker or base < sim.scene.table.height + LIFTED_MARGIN:
            return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"{oid} did not pass to the {taker.value} arm")
        return acknowledge(AckStatus.SUCCESS, task, ep, f"handed {oid} from the {giver.value} to the {taker.value} arm")
    return acknowledge(AckStatus.NO_MOTION_PLAN, task, ep, f"the {taker.value} arm found no way to take {oid}"
                       + _back_note(tk, ep, giver, oid))


def _kept_or_back(tk: MotionToolkit, ep: Episode, giver: Arm, oid: str) -> str:
    """Nothing moved yet.  An object the left hand would hand over stays there, for the domain's
    alternative (the left arm's table buffer) or, failing that, the next graph's resume from the
    hand: putting it back would leave that alternative nothing to place.  The target has no
    alternative to its handover: kept, every next graph would resume into the same failure, so it
    goes back on the table, where the other arm may pick it (hidden-behind-tall: G4 does)."""
    if oid == tk.sim.scene.target:
        return _back_note(tk, ep, giver, oid)
    return f"; {oid} stays in the {giver.value} hand"


def _back_note(tk: MotionToolkit, ep: Episode, giver: Arm, oid: str) -> str:
    """Put the object back (or on any free table spot) and say where it is, for the acknowledgement."""
    if put_back(tk, ep, giver, oid):
        return ""
    return f"; {oid} is still in the {giver.value} hand" if tk.kb.held_by(giver) == oid else ""
