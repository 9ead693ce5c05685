"""Setting objects down beneath a shelf board (the pick's way out reversed), on the real robot model.

Beneath the board no hand can come down from above: the left arm's table buffer and the put-back
after a failed place both slide the object in horizontally from in front of the board.  Where the
object and the hand end up is read back from the simulator.
"""

from __future__ import annotations

import math

from scene_objects import box, cylinder

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm, Place
from tmp_idan_cli.schema.scenario import Limits, Scene, Table
from tmp_idan_cli.task_planner.protocol import AckStatus, Task
from tmp_idan_cli.tmp_interface.interface import TmpInterface
from tmp_idan_cli.tmp_interface.motions import Episode, clamp_near_limits
from tmp_idan_cli.tmp_interface.recovery import put_back

LIMITS = Limits(depth=10, motion_time_s=1.0, motion_checks=8000)  # as the other TMP-interface scenes
SHELF = Scene(
    objects=(
        cylinder("red", (0.85, 0.05), radius=0.018, height=0.10, color="red"),
        cylinder("front", (0.77, 0.05), radius=0.018, height=0.10, color="blue"),
        cylinder("side", (0.78, 0.22), radius=0.016, height=0.12, color="green"),
    ),
    target="red",
    table=Table(center=(0.785, 0.0), size=(0.25, 0.90), height=-0.10, ceiling=0.18),
    grasps=("side",),
    limits=LIMITS,
    seed=3,
)


def _under_board(tmpi: TmpInterface, xy: tuple[float, float]) -> bool:
    board = tmpi.sim.scene.shelf_board
    assert board is not None
    return board.covers(xy[0], xy[1])


def test_the_left_arm_buffers_its_object_beneath_the_board_and_backs_out() -> None:
    with TmpInterface(SHELF) as tmpi:
        assert tmpi.execute(Task("pick", "side", Arm.LEFT)).ok
        ack = tmpi.execute(Task("place", "side", Arm.LEFT, Place.TABLE))
        assert ack.status is AckStatus.SUCCESS, ack.message
        (x, y, _), _ = tmpi.sim.object_pose("side")
        assert tmpi.knowledge.location("side") is Location.TABLE  # upright on the shelf
        assert _under_board(tmpi, (x, y)) and math.dist((x, y), (0.85, 0.05)) >= 0.15  # out of the target's way
        assert tmpi.sim.holding(Arm.LEFT) is None
        (gx, gy, _), _ = tmpi.toolkit.world.gripper_pose(Arm.LEFT)
        assert not _under_board(tmpi, (gx, gy))  # the hand left the board's footprint
        for oid in ("red", "front"):  # nothing else was disturbed
            assert tmpi.knowledge.location(oid) is Location.TABLE


def test_a_failed_place_puts_the_object_back_beneath_the_board(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    with TmpInterface(SHELF) as tmpi:
        tk = tmpi.toolkit
        assert tmpi.execute(Task("pick", "front", Arm.RIGHT)).ok
        real_plan = tk.plan

        def no_way_to_storage(episode, arm, start, goal, purpose, *rest):  # type: ignore[no-untyped-def]
            return None if purpose == "carry front to storage" else real_plan(episode, arm, start, goal, purpose, *rest)

        monkeypatch.setattr(tk, "plan", no_way_to_storage)
        ack = tmpi.execute(Task("place", "front", Arm.RIGHT, Place.STORAGE))
        assert ack.status is AckStatus.NO_MOTION_PLAN and ack.message.endswith("; put back where it was picked")
        (x, y, _), _ = tmpi.sim.object_pose("front")
        assert tmpi.knowledge.location("front") is Location.TABLE and _under_board(tmpi, (x, y))
        assert math.dist((x, y), (0.77, 0.05)) < 0.13  # its own spot or one of the rings around it
        assert tmpi.sim.holding(Arm.RIGHT) is None


# shelf-30 (seed 330) in its G7: the left hand carries a cylinder from the back row to a buffer
# spot whose neighbour, a box, stands 55 mm away (centres) across the hand's approach.  Fully
# opened there, a finger struck the box and threw it off the shelf (and onto the floor here).
NEIGHBOURS = Scene(
    objects=(
        cylinder("red", (0.85, -0.10), radius=0.018, height=0.13, color="red"),
        cylinder("held", (0.8933, 0.0327), radius=0.0162, height=0.1354),
        box("beside", (0.741, 0.381), size=(0.0297, 0.0299, 0.1446)),
    ),
    target="red",
    table=Table(center=(0.785, 0.0), size=(0.25, 0.90), height=-0.10, ceiling=0.18),
    grasps=("side",),
    limits=LIMITS,
    seed=3,
)
SPOT = (0.736, 0.326)  # the buffer spot of that run


def test_a_hand_letting_go_beneath_the_board_leaves_the_neighbour_across_its_fingers_standing() -> None:
    with TmpInterface(NEIGHBOURS) as tmpi:
        sim, tk = tmpi.sim, tmpi.toolkit
        beside_before, _ = sim.object_pose("beside")
        assert tmpi.execute(Task("pick", "held", Arm.LEFT)).ok
        tk.picked_from["held"] = (*SPOT, NEIGHBOURS.table.height)  # so that putting it back sets it down there
        assert put_back(tk, Episode(), Arm.LEFT, "held")
        assert math.dist(sim.object_pose("held")[0][:2], SPOT) < 0.005
        beside_after, _ = sim.object_pose("beside")
        assert math.dist(beside_after, beside_before) < 0.002  # not pushed, let alone thrown off
        tmpi.knowledge.refresh()
        assert tmpi.knowledge.location("beside") is Location.TABLE
        assert sim.fingers_open(Arm.LEFT)  # opened fully once home


def test_a_joint_a_hair_beyond_its_limit_is_clamped_onto_it_for_the_planner() -> None:
    lower, upper = (-1.5707963, -1.0), (2.0, 1.0)
    assert clamp_near_limits((-1.5708, 0.5), lower, upper) == (-1.5707963, 0.5)
    assert clamp_near_limits((0.0, 1.0004), lower, upper) == (0.0, 1.0)
    assert clamp_near_limits((-1.7, 1.2), lower, upper) == (-1.7, 1.2)  # farther out: left for the planner to refuse


def test_a_carry_is_planned_keeping_its_load_clear_of_the_objects_it_passes(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    import tmp_idan_cli.tmp_interface.motions as motions

    spaces = []
    real_plan_motion = motions.plan_motion

    def recorded(space, *args, **kwargs):  # type: ignore[no-untyped-def]
        spaces.append(space.load_clearance)
        return real_plan_motion(space, *args, **kwargs)

    monkeypatch.setattr(motions, "plan_motion", recorded)
    with TmpInterface(NEIGHBOURS) as tmpi:
        assert tmpi.execute(Task("pick", "held", Arm.LEFT)).ok
        assert spaces and all(clearance == 0.0 for clearance in spaces)  # an empty hand may pass close
        spaces.clear()
        tmpi.execute(Task("place", "held", Arm.LEFT, Place.TABLE))
        assert spaces and spaces[0] == motions.CARRY_CLEARANCE  # the carry to the buffer spot
