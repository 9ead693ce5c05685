"""IK accuracy and the planning copy's collision model, on the real Baxter."""

from __future__ import annotations

import math

import pytest

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.world import baxter_model as bm
from tmp_idan_cli.world.ik import forward, solve_ik
from tmp_idan_cli.world.transforms import quat_from_axes

DOWN = quat_from_axes((1, 0, 0), (0, -1, 0), (0, 0, -1))  # gripper +z (approach) pointing down


def test_ik_reaches_a_table_point_within_5_mm(world) -> None:  # type: ignore[no-untyped-def]
    target = (0.62, 0.05, -0.02)
    for arm in Arm:
        q = solve_ik(world, arm, (target, DOWN), bm.home(arm))
        assert q is not None
        pos, _ = forward(world, arm, q)
        assert math.dist(pos, target) < 0.005
        lower, upper = world.arm_limits(arm)
        assert all(lo <= v <= hi for v, lo, hi in zip(q, lower, upper))


def test_ik_leaves_the_world_unchanged(world) -> None:  # type: ignore[no-untyped-def]
    before = world.arm_config(Arm.LEFT)
    solve_ik(world, Arm.LEFT, ((0.7, 0.1, 0.0), DOWN))
    assert world.arm_config(Arm.LEFT) == before


def test_ik_refuses_an_unreachable_point(world) -> None:  # type: ignore[no-untyped-def]
    assert solve_ik(world, Arm.LEFT, ((1.6, 0.0, 0.0), DOWN)) is None


def test_home_is_collision_free(world) -> None:  # type: ignore[no-untyped-def]
    for arm in Arm:
        assert world.is_valid(arm, bm.home(arm))


def test_gripper_inside_the_table_is_a_collision(world) -> None:  # type: ignore[no-untyped-def]
    q = solve_ik(world, Arm.LEFT, ((0.55, 0.30, -0.16), DOWN), bm.home(Arm.LEFT))
    assert q is not None
    assert not world.is_valid(Arm.LEFT, q)
    contacts = world.contacts_at(Arm.LEFT, q)
    assert any(world.bodies.table in (c[1], c[2]) for c in contacts)


def test_hand_through_an_object_is_reported(world) -> None:  # type: ignore[no-untyped-def]
    x, y, _ = world.object_pose("red")[0]
    q = solve_ik(world, Arm.LEFT, ((x, y, -0.06), DOWN), bm.home(Arm.LEFT))
    assert q is not None
    with world.saved():
        assert world.is_valid(Arm.LEFT, q)  # open fingers straddle the cylinder
        world.set_fingers(Arm.LEFT, (0.0, 0.0))  # closed fingers go through it
        assert world.colliding_objects(Arm.LEFT, q) == {"red"}
        assert not world.is_valid(Arm.LEFT, q)
        assert world.is_valid(Arm.LEFT, q, world.object_bodies(["red"]))


def _carrying_red(world):  # type: ignore[no-untyped-def]
    """The left hand at the red cylinder's top, holding it: the arm's joints."""
    x, y, z = world.object_pose("red")[0]
    q = solve_ik(world, Arm.LEFT, ((x, y, z + 0.035), DOWN), bm.home(Arm.LEFT))
    assert q is not None
    world.set_arm(Arm.LEFT, q)
    world.attach(Arm.LEFT, "red")
    return q


def test_a_carried_object_collides_with_the_table(world) -> None:  # type: ignore[no-untyped-def]
    with world.saved():
        x, y, z = world.object_pose("red")[0]
        q = _carrying_red(world)
        low = solve_ik(world, Arm.LEFT, ((x, y, z + 0.0), DOWN), q)
        assert low is not None
        assert not world.is_valid(Arm.LEFT, low)  # the carried cylinder is pushed into the table
        assert world.is_valid(Arm.LEFT, solve_ik(world, Arm.LEFT, ((x, y, z + 0.15), DOWN), q))
    assert world.held == {}
    assert math.dist(world.object_pose("red")[0], (x, y, z)) < 1e-9


def test_saved_restores_joints_and_poses(world) -> None:  # type: ignore[no-untyped-def]
    q0 = world.arm_config(Arm.RIGHT)
    pose0 = world.object_pose("g1")
    with world.saved():
        world.set_arm(Arm.RIGHT, [0.0] * 7)
        world.set_object_pose("g1", ((0.0, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0)))
    assert world.arm_config(Arm.RIGHT) == q0
    assert world.object_pose("g1") == pose0


def test_nested_saved_blocks_each_restore_what_they_began_with(world) -> None:  # type: ignore[no-untyped-def]
    q0, pose0, fingers0 = world.arm_config(Arm.RIGHT), world.object_pose("g1"), world.finger_config(Arm.LEFT)
    moved = ((0.1, 0.2, 0.5), (0.0, 0.0, 0.0, 1.0))
    with world.saved():
        with world.saved():
            world.set_arm(Arm.RIGHT, [0.1] * 7)
            world.set_object_pose("g1", moved)
            world.set_fingers(Arm.LEFT, (0.0, 0.0))
        assert world.arm_config(Arm.RIGHT) == q0 and world.object_pose("g1") == pose0
        assert world.finger_config(Arm.LEFT) == fingers0
        world.set_arm(Arm.RIGHT, [0.2] * 7)  # changed in the outer block only after the inner one ended
        with world.saved():
            world.set_arm(Arm.RIGHT, [0.3] * 7)
            world.set_object_pose("g1", moved)
        assert world.arm_config(Arm.RIGHT) == pytest.approx([0.2] * 7) and world.object_pose("g1") == pose0
    assert world.arm_config(Arm.RIGHT) == q0 and world.object_pose("g1") == pose0


def test_nested_probes_restore_what_each_one_moved(world) -> None:  # type: ignore[no-untyped-def]
    # saved() restores only the objects moved inside it: an inner probe's move, undone by the inner
    # probe, must not be mistaken by the outer one for where the object stood.
    pose0, red0 = world.object_pose("g1"), world.object_pose("red")
    away = ((0.0, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0))
    with world.saved():
        with world.saved():
            world.set_object_pose("g1", away)
        assert world.object_pose("g1") == pose0
        world.set_object_pose("red", away)
        with world.saved():
            world.set_object_pose("red", ((0.0, 0.5, 1.0), (0.0, 0.0, 0.0, 1.0)))
        assert world.object_pose("red")[0] == away[0]
    assert world.object_pose("g1") == pose0
    assert world.object_pose("red") == red0


def test_arm_space_implements_the_motion_protocol(world) -> None:  # type: ignore[no-untyped-def]
    from tmp_idan_cli.motion.protocol import ConfigurationSpace, dimension

    space = world.space(Arm.LEFT)
    assert isinstance(space, ConfigurationSpace)
    assert dimension(space) == 7
    assert space.is_valid(bm.home(Arm.LEFT))


def test_objects_within_a_clearance_of_the_arm_are_found(world) -> None:  # type: ignore[no-untyped-def]
    x, y, _ = world.object_pose("red")[0]  # a 12 cm cylinder, top at z = 0.02
    for gap, near in ((0.003, {"red"}), (0.02, set())):
        # the gripper frame (at the fingertips) above the cylinder's top, ``gap`` from it
        q = solve_ik(world, Arm.LEFT, ((x, y, 0.02 + 0.0035 + gap), DOWN), bm.home(Arm.LEFT))
        assert q is not None
        with world.saved():
            assert world.is_valid(Arm.LEFT, q)
            assert world.objects_within(Arm.LEFT, q, 0.01) == near
            assert world.objects_within(Arm.LEFT, q, 0.01, exclude=("red",)) == set()


def test_a_carried_object_can_be_kept_clear_of_the_others_by_a_distance(world) -> None:  # type: ignore[no-untyped-def]
    with world.saved():
        q = _carrying_red(world)
        bx, by, bz = world.object_pose("b1")[0]
        top = bz + 0.06  # b1 is 12 cm tall; the carried cylinder's base is 9.5 cm below the gripper

        def over_b1(gap: float):  # type: ignore[no-untyped-def]
            return solve_ik(world, Arm.LEFT, ((bx, by, top + gap + 0.095), DOWN), q)

        skimming, clear = over_b1(0.004), over_b1(0.03)
        assert skimming is not None and clear is not None
        space = world.space(Arm.LEFT)
        assert space.is_valid(skimming) and space.is_valid(clear)  # 4 mm above b1 is no collision
        space.keep_load_clear(0.01)
        assert not space.is_valid(skimming) and space.is_valid(clear)
        assert world.near_the_load(Arm.LEFT, skimming, 0.01) == world.object_bodies(["b1"])
        space.keep_load_clear(0.01, world.object_bodies(["b1"]))  # b1 exempted: it may be passed closely
        assert space.is_valid(skimming)
