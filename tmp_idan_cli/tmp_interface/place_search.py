"""TMP interface: the search for placements: spots with IK for pre-place and place, and a clear way down.

On open table the way down is a straight descent from above.  Beneath a shelf board it is the
pick's way out reversed: from in front of the board the carried object lowers a little, slides in
horizontally at the pick's rise above the surface, and only then comes down onto its spot.
"""

from __future__ import annotations

from dataclasses import dataclass

import math

from tmp_idan_cli.schema.domain import Arm, Place
from tmp_idan_cli.schema.scenario import SHELF_RISE
from tmp_idan_cli.tmp_interface.grasps import SHELF_EXIT_MARGIN, SHELF_OUT_LIFT, exit_distance
from tmp_idan_cli.tmp_interface.motions import Config, MotionToolkit, joint_distance
from tmp_idan_cli.tmp_interface.placements import (
    buffer_spots,
    free_slots,
    goal_positions,
    gripper_targets,
    object_place_pose,
)
from tmp_idan_cli.schema.scenario import ShelfBoard
from tmp_idan_cli.world.transforms import Pose, axis

MAX_CANDIDATES = 3  # placements kept for planning once found (IK is the cost of finding more)
HORIZONTAL = 0.7  # a hand whose approach has at least this horizontal part can pass beneath a board


@dataclass(frozen=True)
class PlacePlan:
    place_pose: Pose
    q_place: Config
    q_pre: Config
    lower: list[Config]


def spots_in(tk: MotionToolkit, oid: str, where: Place, arm: Arm = Arm.RIGHT) -> tuple[list[tuple[float, float]], float]:
    """Candidate (x, y) spots and the surface height: free storage slots, the goal's spots, or
    buffers on free table away from the target and its approach corridor (the arm's side first)."""
    scene = tk.sim.scene
    radius = tk.kb.obj(oid).spec.footprint_radius
    if where is Place.STORAGE:
        region = scene.storage
        occupied = [(s.position[0], s.position[1], s.spec.footprint_radius)
                    for s in tk.kb.observation.objects.values() if s.id != oid and region.contains(*s.position[:2], -0.05)]
        return free_slots(region, occupied, radius, beside=scene.table), region.height
    if where is Place.TABLE:
        occupied = [(s.position[0], s.position[1], s.spec.footprint_radius)
                    for s in tk.kb.observation.objects.values() if s.id != oid]
        # a target not seen yet, or gone from view, has no place to keep the buffers away from
        target = tk.kb.obj(scene.target).position[:2] if tk.kb.knows(scene.target) else None
        side = 1.0 if arm is Arm.LEFT else -1.0
        return (buffer_spots(scene.table, occupied, radius, target, side,
                             back_first=scene.shelf_board is not None), scene.table.height)
    return goal_positions(scene.goal), scene.goal.height


def place_plans(tk: MotionToolkit, arm: Arm, oid: str, spots: list[tuple[float, float]],
                surface_z: float, *, keep_order: bool = False) -> list[PlacePlan]:
    """Spots with IK for the pre-place and place poses and a clear straight descent.

    Nearest the arm first, unless ``keep_order`` (the spots are already in order of preference).
    """
    o = tk.kb.obj(oid)
    g2o = tk.world.grip_to_object(arm)
    start = tk.kb.arm_joints(arm)
    board = tk.sim.scene.shelf_board
    radius = o.spec.footprint_radius
    plans: list[PlacePlan] = []
    for xy in spots:
        target = object_place_pose(o.spec, xy, surface_z, o.orientation)
        beneath = board is not None and board.covers(xy[0], xy[1], radius)
        for grip, pre in gripper_targets(target, g2o):
            if beneath:
                assert board is not None
                pp = _beneath_board(tk, arm, xy, radius, grip, board, start)
                if pp is None:
                    continue
                plans.append(pp)
                break
            q_pre = tk.ik(arm, pre, start)
            if q_pre is None or not tk.valid(arm, q_pre):
                continue
            q_place = tk.ik(arm, grip, q_pre)
            if q_place is None or not tk.valid(arm, q_place):
                continue
            lower = tk.line(arm, q_pre, pre, grip)
            if lower is None:
                continue
            plans.append(PlacePlan(grip, q_place, q_pre, lower))
            break  # one hand turn per spot is enough; the next spot gives the planner variety
        if len(plans) >= MAX_CANDIDATES:
            break
    return plans if keep_order else sorted(plans, key=lambda pp: joint_distance(start, pp.q_pre))


def _beneath_board(tk: MotionToolkit, arm: Arm, xy: tuple[float, float], radius: float, grip: Pose,
                   board: ShelfBoard, start: Config) -> PlacePlan | None:
    """A placement beneath the board, reached the way a pick beneath it leaves (``grasps.under_board``).

    Only a hand holding the object from the side can do it: the pre-place is in front of the
    board, where the carried object is clear of it by ``SHELF_EXIT_MARGIN``.
    """
    a = axis(grip[1], 2)
    h = math.hypot(a[0], a[1])
    if h < HORIZONTAL:
        return None
    bx, by = -a[0] / h, -a[1] / h  # back along the approach, toward the board's open edge
    (gx, gy, gz), orn = grip
    out_d = exit_distance(xy[0], xy[1], bx, by, board, radius + SHELF_EXIT_MARGIN)
    raised: Pose = ((gx, gy, gz + SHELF_RISE), orn)
    out: Pose = ((gx + bx * out_d, gy + by * out_d, gz + SHELF_RISE), orn)
    pre: Pose = ((out[0][0], out[0][1], gz + SHELF_RISE + SHELF_OUT_LIFT), orn)
    q_pre = tk.ik(arm, pre, start)
    if q_pre is None or not tk.valid(arm, q_pre):
        return None
    q_place = tk.ik(arm, grip, q_pre)
    if q_place is None or not tk.valid(arm, q_place):
        return None
    way: list[Config] = [q_pre]
    here = pre
    for pose in (out, raised, grip):
        leg = tk.line(arm, way[-1], here, pose)
        if leg is None:
            return None
        way.extend(leg[1:])
        here = pose
    return PlacePlan(grip, q_place, q_pre, way)
