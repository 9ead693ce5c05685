"""TMP interface: the search for placements: spots with IK for pre-place and place, and a clear descent."""

from __future__ import annotations

from dataclasses import dataclass

from tmp_idan_cli.schema.domain import Arm, Place
from tmp_idan_cli.tmp_interface.motions import Config, MotionToolkit, joint_distance
from tmp_idan_cli.tmp_interface.placements import (
    buffer_spots,
    free_slots,
    goal_positions,
    gripper_targets,
    object_place_pose,
)
from tmp_idan_cli.world.transforms import Pose

MAX_CANDIDATES = 3  # placements kept for planning once found (IK is the cost of finding more)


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
        return free_slots(region, occupied, radius), region.height
    if where is Place.TABLE:
        occupied = [(s.position[0], s.position[1], s.spec.footprint_radius)
                    for s in tk.kb.observation.objects.values() if s.id != oid]
        target = tk.kb.obj(scene.target).position
        side = 1.0 if arm is Arm.LEFT else -1.0
        return buffer_spots(scene.table, occupied, radius, (target[0], target[1]), side), scene.table.height
    return goal_positions(scene.goal), scene.goal.height


def place_plans(tk: MotionToolkit, arm: Arm, oid: str, spots: list[tuple[float, float]],
                surface_z: float, *, keep_order: bool = False) -> list[PlacePlan]:
    """Spots with IK for the pre-place and place poses and a clear straight descent.

    Nearest the arm first, unless ``keep_order`` (the spots are already in order of preference).
    """
    o = tk.kb.obj(oid)
    g2o = tk.world.grip_to_object(arm)
    start = tk.kb.arm_joints(arm)
    plans: list[PlacePlan] = []
    for xy in spots:
        target = object_place_pose(o.spec, xy, surface_z, o.orientation)
        for grip, pre in gripper_targets(target, g2o):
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
