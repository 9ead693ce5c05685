"""World backend: inverse kinematics for one Baxter arm, verified by forward kinematics."""

from __future__ import annotations

import math
from typing import Sequence

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.world.planning_world import PlanningWorld, Pose

POSITION_TOLERANCE = 0.005  # metres between the asked and the reached gripper position
ORIENTATION_TOLERANCE = 0.08  # radians; fingers a few degrees off still close on the object
MAX_ITERATIONS = 100
RESIDUAL = 1e-5
RESEEDS = 3


def _angle_between(q1: Sequence[float], q2: Sequence[float]) -> float:
    dot = abs(sum(a * b for a, b in zip(q1, q2)))
    return 2 * math.acos(min(1.0, dot))


def solve_ik(world: PlanningWorld, arm: Arm, pose: Pose, seed: Sequence[float] | None = None,
             *, orientation_tolerance: float = ORIENTATION_TOLERANCE) -> tuple[float, ...] | None:
    """Arm joints placing the gripper frame at ``pose``, or None if not reached within tolerance.

    pybullet's IK at its default 20 iterations misses by centimetres; 100 iterations, a tight
    residual and up to three re-seeds from the clamped result reach 0.7 mm median.  Collisions are
    ignored here: the caller checks the solution.  The world's state is restored afterwards.
    """
    p, c, r = world.p, world.client, world.robot
    ix = world.ix
    joints = ix.arm_joints(arm)
    lower, upper = ix.arm_limits(arm)
    # calculateInverseKinematics returns one value per movable joint, in index order.
    slot = [ix.movable.index(j) for j in joints]
    target_pos, target_orn = pose
    with world.saved():
        if seed is not None:
            world.set_arm(arm, seed)
        for _ in range(1 + RESEEDS):
            full = p.calculateInverseKinematics(r, ix.gripper_link(arm), target_pos, target_orn,
                                                maxNumIterations=MAX_ITERATIONS, residualThreshold=RESIDUAL,
                                                physicsClientId=c)
            q = tuple(min(max(full[s], lo), hi) for s, lo, hi in zip(slot, lower, upper))
            world.set_arm(arm, q)
            pos, orn = world.gripper_pose(arm)
            err = math.dist(pos, target_pos)
            if err < POSITION_TOLERANCE and _angle_between(orn, target_orn) < orientation_tolerance:
                return q
            # The next round starts from this clamped result: the re-seed that converges.
    return None


def forward(world: PlanningWorld, arm: Arm, q: Sequence[float]) -> Pose:
    """Gripper pose at ``q`` (the world's state is restored)."""
    with world.saved():
        world.set_arm(arm, q)
        return world.gripper_pose(arm)
