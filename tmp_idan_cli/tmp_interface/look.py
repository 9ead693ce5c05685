"""TMP interface: moving a hand camera to its look pose in front of a shelf, and back, for perception.

Under a shelf board the head camera sees nothing; perception then asks for each arm in turn to
hold its wrist camera at ``hand_views.look_pose``.  The look is a motion like any other: an IK
solution for the gripper that puts the camera link there, checked for collisions, and a motion
planned by OMPL from where the arm is and executed in the simulation; after the picture the arm
goes back the same way to where it was.  The planning copy is brought to the arms' true joints
first (perception runs between a skill's steps, before the knowledge base has caught up).
"""

from __future__ import annotations

import contextlib
import math
from typing import TYPE_CHECKING, Iterator

from tmp_idan_cli.perception.hand_views import camera_frame, look_pose
from tmp_idan_cli.robot import baxter
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.tmp_interface.motions import Episode
from tmp_idan_cli.world.ik import solve_ik
from tmp_idan_cli.world.transforms import compose, invert, quat_from_axes

if TYPE_CHECKING:
    from tmp_idan_cli.tmp_interface.motions import MotionToolkit

# Rolls of the camera about its axis tried for IK, the upright picture first.
ROLLS = (0.0, math.pi, math.pi / 2, -math.pi / 2)
RETURN_TOLERANCE = 0.02  # rad: the arm is back where it was (the simulation's tracking error)


class HandLook:
    """``with look(arm) as at_pose:`` the arm holds its hand camera at the look pose (``at_pose``
    False, with ``why`` set, when the pose or the motion to it is out of reach), then returns."""

    def __init__(self, toolkit: MotionToolkit):
        self.toolkit = toolkit
        self.why: dict[Arm, str] = {}  # the last failure per arm, for the run status
        self.motions = 0

    def _camera_to_gripper(self, arm: Arm) -> tuple:  # type: ignore[type-arg]
        world = self.toolkit.world
        camera = world.link_pose(baxter.HAND_CAMERA_LINK[arm.value])
        return compose(invert(camera), world.gripper_pose(arm))  # fixed by the URDF: any joints do

    def _goal(self, arm: Arm, start: tuple[float, ...]) -> tuple[float, ...] | None:
        tk = self.toolkit
        eye, aim = look_pose(tk.sim.scene, arm)
        to_gripper = self._camera_to_gripper(arm)
        for roll in ROLLS:
            x, y, z = camera_frame(eye, aim, roll)
            gripper = compose((eye, quat_from_axes(x, y, z)), to_gripper)
            q = solve_ik(tk.world, arm, gripper, start)
            if q is not None and tk.valid(arm, q):
                return q
        return None

    @contextlib.contextmanager
    def __call__(self, arm: Arm) -> Iterator[bool]:
        tk, sim, world = self.toolkit, self.toolkit.sim, self.toolkit.world
        if sim.holding(arm) is not None:
            self.why[arm] = f"the {arm.value} hand holds {sim.holding(arm)}"
            yield False
            return
        start = sim.arm_config(arm)
        with world.saved():
            for a in Arm:  # the planning copy as the robot stands now
                world.set_arm(a, sim.arm_config(a))
                if sim.holding(a) is None:
                    world.detach(a)
            goal = self._goal(arm, start)
            path = tk.plan(Episode(), arm, start, goal, "look") if goal is not None else None
        if path is None:
            self.why[arm] = (f"the {arm.value} hand camera's look pose in front of the shelf is "
                             + ("out of reach (no collision-free IK)" if goal is None else "unreachable (no motion to it)"))
            yield False
            return
        self.why.pop(arm, None)
        tk.execute(Episode(), arm, path)
        self.motions += 1
        try:
            yield True
        finally:
            back = list(reversed(path))
            back[0] = sim.arm_config(arm)  # from where the arm actually stopped
            tk.execute(Episode(), arm, back)
            self.motions += 1
