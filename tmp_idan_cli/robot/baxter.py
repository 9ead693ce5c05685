"""Robot description: Baxter's facts (arms, grippers, fingers, poses, reach), in its base frame.

Positions are in Baxter's base frame (x forward, y left, z up, metres); per-arm tables are keyed by
the arm's name, which ``schema.domain.Arm`` members index directly (a ``str`` enum).  Measured
values cite ``/work/shared/notes/baxter-pybullet-ompl.md`` or the URDF of example-robot-data.
"""

from __future__ import annotations

from typing import Mapping

# --- the description files (example-robot-data's baxter_description, BSD) -------------------------
DESCRIPTION_DISTRIBUTION = "example-robot-data"
DESCRIPTION_DIR = "cmeel.prefix/share/example-robot-data/robots/baxter_description"
DESCRIPTION_PACKAGE_PREFIX = "package://example-robot-data/robots/baxter_description/"
URDF_FILE = "urdf/baxter.urdf"  # inside the description folder
SRDF_FILE = "srdf/baxter_manipulation.srdf"  # its disabled collision pairs

# --- arms ---------------------------------------------------------------------------------------
ARM_JOINT_SUFFIXES = ("s0", "s1", "e0", "e1", "w0", "w1", "w2")
ARM_JOINTS: Mapping[str, tuple[str, ...]] = {arm: tuple(f"{arm}_{s}" for s in ARM_JOINT_SUFFIXES)
                                             for arm in ("left", "right")}
GRIPPER_LINK: Mapping[str, str] = {"left": "left_gripper", "right": "right_gripper"}  # +z: the approach
# pybullet ignores the URDF's ``mimic``: both fingers are commanded
FINGER_JOINTS: Mapping[str, tuple[str, str]] = {
    "left": ("l_gripper_l_finger_joint", "l_gripper_r_finger_joint"),
    "right": ("r_gripper_l_finger_joint", "r_gripper_r_finger_joint"),
}
FINGER_LINK_PREFIX: Mapping[str, str] = {"left": "l_gripper_", "right": "r_gripper_"}  # the hand's links
# The left arm's joint limits (s0 s1 e0 e1 w0 w1 w2), radians, from the URDF; the right's are equal.
ARM_LOWER = (-1.7016, -2.147, -3.0541, -0.05, -3.059, -1.5707, -3.059)
ARM_UPPER = (1.7016, 1.047, 3.0541, 2.618, 3.059, 2.094, 3.059)
# The untucked home pose from the measured notes: grippers at (0.58, +-0.18, 0.11), clear of the table.
# Mirroring across the xz-plane negates the joints whose axes lie in that plane's normal direction.
HOME: Mapping[str, tuple[float, ...]] = {
    "left": (-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.50),
    "right": (0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.50),
}
# Baxter's hands in the untucked home pose reach down to z = 0.106 over x 0.47..0.65, |y| 0.09..0.26
# (measured, link AABBs): a shelf board there would cut through them before anything moves.
HOME_HANDS_LOWEST_Z = 0.106
HOME_HANDS_AREA = ((0.47, 0.65), (0.09, 0.26))  # x range, |y| range
SHOULDER_XY: Mapping[str, tuple[float, float]] = {"left": (0.064, 0.259), "right": (0.064, -0.259)}
PAYLOAD_KG = 2.3  # rated payload per arm
FLOOR_Z = -0.93  # the floor in the base frame (the pedestal's height)

# --- grippers and fingers -----------------------------------------------------------------------
# Tip-to-tip opening measured on the URDF's fingers (left 57.7 mm, right 46.2 mm open).
GRIPPER_OPENING: Mapping[str, float] = {"left": 0.0577, "right": 0.0462}
# Each finger travels this far from closed to open (the URDF's prismatic limits).
FINGER_TRAVEL = 0.020833
PAD_HALF_LENGTH = 0.021  # the paddle tips' half-extent across the approach
# The finger tips' half-width across the closing direction, horizontal in a top grasp (the URDF's
# collision shapes: the left tips are 42 mm boxes, the right ones 16 mm wide meshes).
PAD_HALF_WIDTH: Mapping[str, float] = {"left": 0.021, "right": 0.008}
PAD_CENTER_BACK = 0.015  # the pads' centre lies this far behind the gripper frame along the approach
PAD_BEYOND_TIP = 0.0035  # the paddle tips reach this far past the gripper frame
# An object must be at most this wide across some horizontal grasp direction to be graspable by
# both hands (the right one, 46.2 mm, with slack either side: a cylinder of radius 2 cm fits).
MAX_GRASP_WIDTH = 0.040

# --- the head -----------------------------------------------------------------------------------
HEAD_PAN_JOINT = "head_pan"  # held at 0 (facing forward) by the simulation
HEAD_PAN_LINK = "head"  # the head_pan joint's child: the camera turns about its z axis
HEAD_CAMERA_LINK = "head_camera_link"  # the RGB-D camera's frame (optical axis +z)
# The wrist cameras' frames (the URDF's hand_camera_joint: on the cuff, 14 cm behind the gripper
# frame); their optical axis +z is the gripper's approach direction.
HAND_CAMERA_LINK: Mapping[str, str] = {"left": "left_hand_camera_link", "right": "right_hand_camera_link"}

# --- the workspace around it --------------------------------------------------------------------
# Storage beside the right arm, clear of the default table's footprint (x 0.275..0.635,
# y -0.89..-0.47), as in the paper's experiments: 42 slots 5.5 cm apart, all 42 reachable top-down
# by the right arm (measured: pre-place and place IK, collision-free), for the ~30 re-arrangements a
# 64-object table may need (the paper moved 29).  (center, size, top height)
STORAGE_BESIDE_RIGHT_ARM = ((0.455, -0.68), (0.36, 0.42), -0.10)
# The goal area for the target: beside the left arm, mirrored (x 0.45..0.65, y 0.48..0.68).
GOAL_BESIDE_LEFT_ARM = ((0.55, 0.58), (0.20, 0.20), -0.10)
# Where a giver holds an object for a handover: in front of the robot, between the arms, above the
# table's clutter; tried in this order.
HANDOVER_POSITIONS = ((0.70, 0.0, 0.20), (0.65, 0.03, 0.25), (0.75, -0.03, 0.15))
