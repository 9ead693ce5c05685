"""Pushes that leave tall objects standing, read back from the simulator (issue 7: pushes toppled neighbours)."""

from __future__ import annotations

import math

from interface_scenes import LIMITS
from scene_objects import box, cylinder

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Box, Scene
from tmp_idan_cli.task_planner.protocol import AckStatus, Task
from tmp_idan_cli.tmp_interface.interface import TmpInterface
from tmp_idan_cli.tmp_interface.push import MIN_TRAVEL, PUSH_DISTANCES, footprint_of, push_directions


def _alone(obj: Box) -> Scene:
    return Scene(objects=(cylinder("red", (0.66, 0.0), color="red"), obj), target="red", limits=LIMITS, seed=3)


def _upright_travel(tmpi: TmpInterface, oid: str, before: tuple[float, float]) -> tuple[float, float]:
    (x, y, _), q = tmpi.sim.object_pose(oid)
    tilt = math.degrees(math.acos(max(-1.0, min(1.0, 1 - 2 * (q[0] ** 2 + q[1] ** 2)))))
    return tilt, math.dist(before, (x, y))


def test_a_box_is_pushed_square_to_one_of_its_faces() -> None:
    spec = box("b", (0.70, -0.10), size=(0.03, 0.03, 0.12), yaw=0.4)
    table = ((0.45, 0.80), (-0.45, 0.45))
    directions = push_directions(footprint_of(spec, 0.4), (0.70, -0.10), (0.66, 0.0), [], *table)
    assert directions
    for d in directions:  # along one of the box's own axes: its x axis is at 0.4 rad
        off = (math.atan2(d[1], d[0]) - 0.4) % (math.pi / 2)
        assert min(off, math.pi / 2 - off) < 1e-9


def test_a_14_cm_box_is_pushed_by_the_leaning_hand_and_stays_upright() -> None:
    # Upright, the hand above the low fingertips meets the top of an object this tall.
    with TmpInterface(_alone(box("tall", (0.70, -0.10), size=(0.035, 0.035, 0.14)))) as tmpi:
        ack = tmpi.execute(Task("push", "tall", Arm.RIGHT))
        assert ack.status is AckStatus.SUCCESS, ack.message
        tilt, travel = _upright_travel(tmpi, "tall", (0.70, -0.10))
        assert tilt < 5 and travel >= MIN_TRAVEL
        assert tmpi.knowledge.location("tall") is Location.TABLE


def test_the_right_hand_refuses_a_narrow_box_the_left_hand_pushes_upright() -> None:
    narrow = box("thin", (0.70, 0.10), size=(0.025, 0.025, 0.10))
    with TmpInterface(_alone(narrow)) as tmpi:
        refused = tmpi.execute(Task("push", "thin", Arm.RIGHT))
        assert refused.status is AckStatus.NO_IK and refused.executions == 0
        pushed = tmpi.execute(Task("push", "thin", Arm.LEFT))
        assert pushed.status is AckStatus.SUCCESS, pushed.message
        tilt, travel = _upright_travel(tmpi, "thin", (0.70, 0.10))
        assert tilt < 5 and travel >= MIN_TRAVEL


def test_a_ring_too_close_for_a_6_cm_stroke_leaves_a_3_cm_one() -> None:
    # Eight neighbours 3.5 cm from the object's surface: every 6 cm sweep meets one, a 3 cm sweep
    # stays 5 mm clear of them (more than push.CLEARANCE).
    centre, table = (0.65, -0.15), ((0.45, 0.80), (-0.45, 0.45))
    fp = footprint_of(cylinder("o", centre), 0.0)
    ring = [(footprint_of(cylinder(f"n{k}", centre), 0.0),
             (centre[0] + 0.075 * math.cos(k * math.pi / 4), centre[1] + 0.075 * math.sin(k * math.pi / 4)))
            for k in range(8)]
    assert push_directions(fp, centre, (0.66, 0.0), ring, *table, distance=PUSH_DISTANCES[0]) == []
    assert push_directions(fp, centre, (0.66, 0.0), ring, *table, distance=PUSH_DISTANCES[1])
