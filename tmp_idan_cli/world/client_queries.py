"""World backend: the read-only queries both PyBullet clients answer alike (simulation and planning copy)."""

from __future__ import annotations

from typing import Any

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.world.transforms import Pose


class ClientQueries:
    """Mixed into ``Simulation`` and ``PlanningWorld``: each has its own client, robot and bodies."""

    p: Any  # the pybullet module
    client: int
    robot: int
    ix: Any  # baxter_model.BaxterIndex
    bodies: Any  # scene_builder.SceneBodies

    def arm_config(self, arm: Arm) -> tuple[float, ...]:
        states = self.p.getJointStates(self.robot, self.ix.arm_joints(arm), physicsClientId=self.client)
        return tuple(s[0] for s in states)

    def gripper_pose(self, arm: Arm) -> Pose:
        s = self.p.getLinkState(self.robot, self.ix.gripper_link(arm), computeForwardKinematics=True,
                                physicsClientId=self.client)
        return tuple(s[4]), tuple(s[5])  # type: ignore[return-value]

    def link_pose(self, link_name: str) -> Pose:
        """A robot link's frame in the base frame (forward kinematics of the joints as they are)."""
        s = self.p.getLinkState(self.robot, self.ix.link_index[link_name], computeForwardKinematics=True,
                                physicsClientId=self.client)
        return tuple(s[4]), tuple(s[5])  # type: ignore[return-value]

    def object_pose(self, object_id: str) -> Pose:
        pos, orn = self.p.getBasePositionAndOrientation(self.bodies.objects[object_id], physicsClientId=self.client)
        return tuple(pos), tuple(orn)  # type: ignore[return-value]

    def object_in_gripper_frame(self, arm: Arm, object_id: str) -> Pose:
        """The object's pose in the gripper frame as things stand (what a grasp holds fixed)."""
        g_pos, g_orn = self.gripper_pose(arm)
        inv = self.p.invertTransform(g_pos, g_orn)
        rel = self.p.multiplyTransforms(inv[0], inv[1], *self.object_pose(object_id))
        return tuple(rel[0]), tuple(rel[1])  # type: ignore[return-value]
