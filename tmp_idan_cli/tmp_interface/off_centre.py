"""TMP interface: off-centre top grasps, the pads slid along a box's faces toward a free end.

In a packed lattice a box may have a neighbour at one end of the faces a finger pair could close
on, and free table at the other: the centred hand's finger meets the neighbour, the same hand
slid along the faces does not.  packed-20's target (2.7 x 2.5 cm, a cylinder at the front end of
its side faces) is picked this way once its front and side neighbours stand 6-11 mm away.  These
grasps hold less of the face than a centred one, so they are tried only when no centred grasp is
clear (``pick.grasp_plans``).
"""

from __future__ import annotations

import math
from dataclasses import replace

from tmp_idan_cli.robot.baxter import PAD_HALF_WIDTH
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import SceneObject
from tmp_idan_cli.tmp_interface.grasps import Grasp, top_grasps
from tmp_idan_cli.world.transforms import Pose, Vec3, axis

# How far the pads' centre is slid from the object's centre: 5 mm steps (packed-20's target is
# picked by the right hand slid 10 mm), up to 25 mm, where the left paddles still hold 1.1 cm of a
# 3 cm face (30 mm would leave 6 mm).  Each step is up to 8 more IK solves per arm and box.
SHIFT_STEP = 0.005
MAX_SHIFT = 0.025
# The pads must still cover this much of the face.  Measured on a 2.7 x 2.5 x 13.5 cm box (0.2 kg)
# alone on the table, the fingers closing on its 2.5 cm faces: the right hand's 1.6 cm pads lifted
# it cleanly with 10.7 mm of the face between them (shift 1 cm) and toppled it with 5.7 mm (1.5 cm);
# the left hand's 4.2 cm paddles lifted it down to 3.7 mm (3 cm).  A grasp is a fixed constraint
# once both fingers touch, so physics cannot tell how little a real pad would hold: the margin
# asks for the right hand's measured clean hold everywhere.
MIN_FACE_HOLD = 0.010


def face_hold(face: float, pad_half_width: float, shift: float) -> float:
    """How much of a ``face`` long face lies between pads ``2 * pad_half_width`` wide slid ``shift`` along it."""
    return max(0.0, min(face / 2, shift + pad_half_width) - max(-face / 2, shift - pad_half_width))


def off_centre_top_grasps(spec: SceneObject, center: Vec3, yaw: float, arm: Arm) -> list[Grasp]:
    """Every top grasp of a box slid along its faces both ways, the least slid first (the pick then
    orders its plans by how far the arm moves, as for centred grasps).

    Only shifts that keep ``MIN_FACE_HOLD`` of the face between the arm's pads; none for cylinders
    (their flat pads touch them along one line, through the centre).
    """
    if spec.shape != "box" or not spec.size:
        return []
    centred = top_grasps(spec, center, yaw, arm)
    out = []
    steps = round(MAX_SHIFT / SHIFT_STEP)
    for k in range(1, steps + 1):
        shift = k * SHIFT_STEP
        for g in centred:
            # The fingers close along the hand's y axis; the faces they close on run along its x axis.
            along = axis(g.pose[1], 0)
            face = spec.size[1] if _closes_across_x(g, yaw) else spec.size[0]
            if face_hold(face, PAD_HALF_WIDTH[arm], shift) < MIN_FACE_HOLD:
                continue
            for sign in (1.0, -1.0):
                out.append(_shifted(g, (sign * shift * along[0], sign * shift * along[1]), sign * shift))
    return out


def _closes_across_x(grasp: Grasp, yaw: float) -> bool:
    """Whether the fingers close along the box's own x axis (so on its two faces across x)."""
    return abs(math.cos(grasp.heading - yaw)) > 0.5


def _moved(pose: Pose, d: tuple[float, float]) -> Pose:
    (x, y, z), orn = pose
    return (x + d[0], y + d[1], z), orn


def _shifted(grasp: Grasp, d: tuple[float, float], offset: float) -> Grasp:
    return replace(grasp, pose=_moved(grasp.pose, d), pre_pose=_moved(grasp.pre_pose, d),
                   lift_pose=_moved(grasp.lift_pose, d), lift_via=tuple(_moved(p, d) for p in grasp.lift_via),
                   offset=offset)
