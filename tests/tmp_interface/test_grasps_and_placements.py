"""Grasp candidates and storage slots: pure geometry, no simulator."""

from __future__ import annotations

import math

import pytest

from scene_objects import box, cylinder, region

from tmp_idan_cli.robot.baxter import SHOULDER_XY
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import SHELF_RISE
from tmp_idan_cli.tmp_interface.grasps import (
    LIFT_HEIGHT,
    PITCHED_GRASP_BELOW_TOP,
    PITCHED_SIDE_DESCENT,
    PRE_GRASP_BACKOFF,
    SHELF_EXIT_TURNS,
    SIDE_HEADINGS,
    SIDE_SPAN,
    TABLE_HEADING_STEP,
    TOP_DEPTH,
    GraspAccess,
    grasp_candidates,
    side_grasps,
    top_grasps,
)
from tmp_idan_cli.tmp_interface.placements import (
    PRE_PLACE_HEIGHT,
    SLOT_PITCH,
    free_slots,
    gripper_targets,
    storage_slots,
)
from tmp_idan_cli.schema.scenario import ShelfBoard
from tmp_idan_cli.world.transforms import axis, compose, invert

CYL = cylinder("c", (0.6, 0.0), radius=0.02, height=0.12)
CENTER = (0.6, 0.0, -0.04)


def test_cylinder_gets_top_grasps_at_several_yaws_and_side_grasps() -> None:
    grasps = grasp_candidates(CYL, CENTER, 0.0, Arm.LEFT)
    tops = [g for g in grasps if g.kind == "top"]
    sides = [g for g in grasps if g.kind == "side"]
    assert len(tops) >= 4 and len({round(g.heading, 3) for g in tops}) == len(tops)
    assert sides
    for g in tops:
        assert axis(g.pose[1], 2)[2] < -0.999  # approach straight down
        assert abs(g.pose[0][2] - (CENTER[2] + 0.06 - TOP_DEPTH)) < 1e-9
    for g in grasps:
        back = math.dist(g.pre_pose[0], g.pose[0])
        assert abs(back - PRE_GRASP_BACKOFF) < 1e-9
        assert abs(g.lift_pose[0][2] - g.pose[0][2] - LIFT_HEIGHT) < 1e-9


def test_side_grasps_close_horizontally_approaching_level_or_descending() -> None:
    sides = [g for g in grasp_candidates(CYL, CENTER, 0.0, Arm.RIGHT) if g.kind == "side"]
    level = [g for g in sides if g.descent == 0.0]
    descending = [g for g in sides if g.descent > 0.0]
    assert level and len(descending) == len(level)
    for g in sides:
        assert abs(axis(g.pose[1], 1)[2]) < 1e-9  # the fingers close horizontally, across the object
        assert abs(axis(g.pose[1], 2)[2] + math.sin(g.descent)) < 1e-9
        a = axis(g.pose[1], 2)
        assert abs(math.atan2(a[1], a[0]) - g.heading) < 1e-9
    top = CENTER[2] + CYL.height / 2
    for g in descending:
        assert g.descent == PITCHED_SIDE_DESCENT
        # the pads' centre (behind the gripper frame along the approach) is on the object's axis, high on it
        a = g.approach
        pads = tuple(p - a[i] * 0.015 for i, p in enumerate(g.pose[0]))
        assert math.dist(pads[:2], CENTER[:2]) < 1e-9 and abs(pads[2] - (top - PITCHED_GRASP_BELOW_TOP)) < 1e-9
        assert g.pre_pose[0][2] > g.pose[0][2] + 0.05  # backed off up the approach, above the neighbours


def test_open_table_side_headings_lie_on_the_tables_grid_around_the_radial() -> None:
    for arm, y in ((Arm.LEFT, -0.1), (Arm.RIGHT, 0.05)):
        sides = [g for g in grasp_candidates(cylinder("c", (0.7, y)), (0.7, y, -0.04), 0.0, arm) if g.kind == "side"]
        headings = {round(g.heading, 9) for g in sides}
        sx, sy = (0.064, 0.259) if arm is Arm.LEFT else (0.064, -0.259)
        radial = math.atan2(y - sy, 0.7 - sx)
        assert 0.0 in headings  # straight along the table's depth, down a lane between columns
        for h in headings:
            assert abs(h / TABLE_HEADING_STEP - round(h / TABLE_HEADING_STEP)) < 1e-6
            assert abs(h - radial) <= SIDE_SPAN + 1e-9
        assert len(headings) == 10  # 150 degrees of span on a 15-degree grid


def test_a_box_too_wide_for_the_right_gripper_is_only_taken_across_its_narrow_side() -> None:
    flat = box("b", (0.6, 0.0), size=(0.03, 0.05, 0.10), yaw=0.0)
    left = top_grasps(flat, CENTER, 0.0, Arm.LEFT)
    right = top_grasps(flat, CENTER, 0.0, Arm.RIGHT)
    assert len(left) == 4 and len(right) == 2
    assert all(abs(math.sin(g.heading)) < 1e-9 for g in right)  # fingers close along the 3 cm side


def test_storage_slots_are_deterministic_and_skip_occupied_ones() -> None:
    pad = region((0.55, -0.58), (0.24, 0.20), -0.10)
    slots = storage_slots(pad)
    assert slots == storage_slots(pad) and len(slots) >= 4
    assert all(pad.contains(x, y) for x, y in slots)
    stored = [(slots[0][0], slots[0][1], 0.02)]
    table_beside = region((0.625, 0.0), (0.35, 0.90), -0.10)  # x 0.45..0.80: overlaps the pad's x
    free = free_slots(pad, stored, 0.02, beside=table_beside)
    # the neighbours, one pitch away, stay free for a 2 cm cylinder
    assert sorted(free) == sorted(slots[1:])
    # the line beside the table (least |y|) comes last; before it, the neighbours after the others
    inner = min(abs(y) for _, y in slots)
    outer = [s for s in free if abs(s[1]) > inner + 1e-9]
    assert outer and free[:len(outer)] == outer
    assert all(abs(y) < inner + 1e-9 for _, y in free[len(outer):])
    crowded = [s for s in outer if math.dist(s, slots[0]) < 1.5 * SLOT_PITCH]
    assert crowded and outer[-len(crowded):] == crowded
    # a table that begins beyond the pad (a shelf at x 0.70..0.95): crowding alone orders the slots,
    # so an uncrowded slot of the inner line comes before the crowded ones
    shelf = region((0.825, 0.0), (0.25, 0.90), -0.10)
    beyond = free_slots(pad, stored, 0.02, beside=shelf)
    assert beyond == free_slots(pad, stored, 0.02) and sorted(beyond) == sorted(free)
    first_crowded = min(beyond.index(s) for s in crowded)
    assert any(abs(s[1]) < inner + 1e-9 and s not in crowded for s in beyond[:first_crowded])


def test_gripper_targets_put_the_object_where_asked() -> None:
    grip_to_object = ((0.0, 0.0, 0.035), (1.0, 0.0, 0.0, 0.0))
    target = ((0.5, -0.55, -0.036), (0.0, 0.0, 0.0, 1.0))
    targets = gripper_targets(target, grip_to_object)
    assert len({t[0][1] for t in targets}) == len(targets) > 1  # several hand turns: several IK chances
    for grip, pre in targets:
        placed = compose(grip, grip_to_object)
        assert math.dist(placed[0], target[0]) < 1e-9
        assert abs(axis(placed[1], 2)[2] - 1.0) < 1e-9  # the object stays upright
        assert abs(pre[0][2] - grip[0][2] - PRE_PLACE_HEIGHT) < 1e-9 and pre[1] == grip[1]


def test_a_pose_composed_with_its_inverse_is_the_identity() -> None:
    pose = ((0.5, -0.55, -0.036), (0.0, 0.3826834, 0.0, 0.9238795))
    position, orientation = compose(invert(pose), pose)
    assert math.dist(position, (0, 0, 0)) < 1e-9
    assert math.dist(orientation, (0, 0, 0, 1)) < 1e-6 or math.dist(orientation, (0, 0, 0, -1)) < 1e-6


# --- grasp access: the scenario's kinds and a shelf board ---------------------------------------

BOARD = ShelfBoard(center=(0.625, 0.0), size=(0.35, 0.90), bottom=0.08)


def test_side_only_access_offers_no_top_grasp() -> None:
    for arm in Arm:
        grasps = grasp_candidates(CYL, CENTER, 0.0, arm, GraspAccess(frozenset({"side"})))
        assert grasps and {g.kind for g in grasps} == {"side"}
        assert {g.kind for g in grasp_candidates(CYL, CENTER, 0.0, arm, GraspAccess(frozenset({"top"})))} == {"top"}


def test_side_headings_span_the_radial_with_a_roll_for_each() -> None:
    sides = side_grasps(CYL, CENTER, 0.0, Arm.LEFT, SHOULDER_XY[Arm.LEFT])  # around the radial: shelves, handovers
    headings = sorted({round(g.heading, 6) for g in sides})
    assert len(headings) == len(SIDE_HEADINGS)
    assert max(headings) - min(headings) > math.radians(140)
    # both rolls of the hand about its approach appear: the fingers' x axis down and up
    assert {round(axis(g.pose[1], 0)[2]) for g in sides} == {-1, 1}


def test_beneath_a_board_grasps_are_side_ones_carried_out_before_the_lift() -> None:
    for arm in Arm:
        grasps = grasp_candidates(CYL, CENTER, 0.0, arm, GraspAccess(board=BOARD))
        assert grasps and all(g.kind == "side" and g.descent == 0.0 for g in grasps)  # level beneath it
        for g in grasps:
            raised, out, lift = g.lift_waypoints
            assert abs(raised[0][2] - g.pose[0][2] - SHELF_RISE) < 1e-9  # a small rise first
            assert abs(out[0][2] - raised[0][2]) < 1e-9  # then straight out, horizontally
            # the object (1.5 cm behind the gripper frame) has left the board's footprint
            a = g.approach
            obj_x, obj_y = out[0][0] - a[0] * 0.015, out[0][1] - a[1] * 0.015
            assert not BOARD.covers(obj_x, obj_y, CYL.footprint_radius)
            assert lift[0][:2] == out[0][:2] and lift[0][2] > out[0][2]
            # and nothing on the way rises to the board
            assert all(p[0][2] + CYL.height / 2 < BOARD.bottom for p in g.lift_waypoints[:2])
        # each grasp leaves straight back along its approach first, then slanted to either side
        # (a hand near the body may not back straight out: no IK past x 0.68 on shelf-30)
        level = side_grasps(CYL, CENTER, 0.0, arm, SHOULDER_XY[arm])
        assert len(grasps) == len(SHELF_EXIT_TURNS) * len(level)
        for i, g in enumerate(grasps):
            raised, out, _ = g.lift_waypoints
            way = math.atan2(out[0][1] - raised[0][1], out[0][0] - raised[0][0])
            back = math.atan2(-g.approach[1], -g.approach[0])
            turn = math.remainder(way - back, math.tau)
            assert turn == pytest.approx(SHELF_EXIT_TURNS[i % len(SHELF_EXIT_TURNS)], abs=1e-6)


def test_objects_off_the_board_lift_straight_up() -> None:
    away = cylinder("far", (0.3, 0.7), radius=0.02, height=0.12)
    grasps = grasp_candidates(away, (0.3, 0.7, -0.04), 0.0, Arm.LEFT, GraspAccess(board=BOARD))
    assert grasps and all(g.lift_via == () for g in grasps)


def test_a_shorter_backoff_keeps_the_grasp_and_moves_only_the_pre_grasp() -> None:
    g = grasp_candidates(CYL, CENTER, 0.0, Arm.RIGHT)[0]
    short = g.backed_off(0.05)
    assert short.pose == g.pose and short.lift_pose == g.lift_pose
    assert abs(math.dist(short.pre_pose[0], g.pose[0]) - 0.05) < 1e-9
def test_the_default_storage_holds_at_least_forty_objects() -> None:
    from tmp_idan_cli.schema.scenario import DEFAULT_STORAGE, DEFAULT_TABLE

    slots = storage_slots(DEFAULT_STORAGE)
    assert len(slots) >= 40
    assert all(not DEFAULT_TABLE.contains(x, y, -0.03) for x, y in slots)  # off the table, 3 cm clear
    # neighbours 5.5 cm apart: two 2 cm cylinders fit side by side
    assert len(free_slots(DEFAULT_STORAGE, [(slots[0][0], slots[0][1], 0.02)], 0.02)) == len(slots) - 1


def test_table_buffers_keep_out_of_the_targets_way() -> None:
    from tmp_idan_cli.tmp_interface.placements import buffer_spots
    from tmp_idan_cli.schema.scenario import DEFAULT_TABLE

    target = (0.70, 0.0)
    spots = buffer_spots(DEFAULT_TABLE, [(0.70, 0.0, 0.02), (0.70, 0.3, 0.02)], 0.02, target, side=-1.0)
    assert spots and all(math.dist(s, target) >= 0.15 for s in spots)
    assert not any(s[0] < 0.72 and abs(s[1]) < 0.08 for s in spots)  # not between the target and the robot
    assert all(math.dist(s, (0.70, 0.3)) > 0.04 for s in spots)
    assert spots[0][1] < 0  # the right arm's edge first
    # nearest the robot first on open table; beneath a shelf board, whose hands all come in from
    # the front, the back first, so that the buffered object stands in no later approach's way
    column = [s for s in spots if s[1] == spots[0][1]]
    assert len(column) > 1 and column == sorted(column)
    shelf = buffer_spots(DEFAULT_TABLE, [(0.70, 0.0, 0.02), (0.70, 0.3, 0.02)], 0.02, target, side=-1.0, back_first=True)
    assert sorted(shelf) == sorted(spots) and shelf[0] == max(column)


def test_a_motion_query_that_failed_before_gets_a_doubled_budget() -> None:
    from types import SimpleNamespace

    from tmp_idan_cli.tmp_interface.motions import MAX_BUDGET_DOUBLINGS, MotionToolkit
    from tmp_idan_cli.schema.scenario import Limits, Scene

    sim = SimpleNamespace(scene=Scene(objects=(), target="t"))
    tk = MotionToolkit(None, sim, None, planner="RRTConnect", limits=Limits(motion_time_s=0.5, motion_checks=1000),  # type: ignore[arg-type]
                       seed=0)
    assert tk.budget(Arm.LEFT, "pre-grasp a") == (0.5, 1000)
    tk.failed[(Arm.LEFT, "pre-grasp a")] = 2
    assert tk.budget(Arm.LEFT, "pre-grasp a") == (2.0, 4000)
    assert tk.budget(Arm.RIGHT, "pre-grasp a") == (0.5, 1000)  # another query keeps its own budget
    tk.failed[(Arm.LEFT, "pre-grasp a")] = 99
    assert tk.budget(Arm.LEFT, "pre-grasp a")[1] == 1000 * 2**MAX_BUDGET_DOUBLINGS
