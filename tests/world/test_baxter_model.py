"""The Baxter description: generated URDF copy, joint names and counts, SRDF pairs."""

from __future__ import annotations

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.world import baxter_model as bm


def test_urdf_copy_has_absolute_mesh_paths() -> None:
    text = bm.urdf_path().read_text()
    assert "package://" not in text
    assert str(bm.description_dir()) in text


def test_urdf_loads_with_19_movable_joints(world) -> None:  # type: ignore[no-untyped-def]
    assert len(world.ix.movable) == 19
    for arm in Arm:
        assert len(world.ix.arm_joints(arm)) == 7
        assert len(world.ix.finger_joints(arm)) == 2


def test_srdf_pairs_are_read() -> None:
    pairs = bm.srdf_disabled_pairs()
    assert len(pairs) > 300
    assert ("collision_head_link_1", "collision_head_link_2") in pairs


def test_home_pose_puts_grippers_in_front(world) -> None:  # type: ignore[no-untyped-def]
    for arm, sign in ((Arm.LEFT, 1), (Arm.RIGHT, -1)):
        with world.saved():
            world.set_arm(arm, bm.home(arm))
            x, y, z = world.gripper_pose(arm)[0]
        assert abs(x - 0.58) < 0.01 and abs(y - sign * 0.18) < 0.01 and abs(z - 0.11) < 0.01
