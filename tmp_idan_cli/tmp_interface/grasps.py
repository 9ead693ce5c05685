"""TMP interface: grasp candidates (top-down at several yaws, and from the side) for cylinders and boxes.

What a scene allows is a ``GraspAccess``: the scenario's grasp kinds, and a shelf board beneath
which top grasps are impossible and a carried object rises a little, slides out horizontally
from under the board, and only then lifts.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Literal

from tmp_idan_cli.robot.baxter import (
    FINGER_TRAVEL,
    GRIPPER_OPENING,
    PAD_BEYOND_TIP,
    PAD_CENTER_BACK,
    PAD_HALF_LENGTH,
    SHOULDER_XY,
)
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import SHELF_RISE, GraspKind, Scene, SceneObject, ShelfBoard
from tmp_idan_cli.world.transforms import Pose, Vec3, axis, quat_from_axes

# An object must fit the gripper's opening with some slack either side.
FIT_SLACK = 0.002
# Each finger travels FINGER_TRAVEL from closed to open, so a hand can be pre-shaped: opened only
# to the object's width and PRESHAPE_SLACK either side, as Baxter's position-controlled grippers allow.
# Fully open, the fingers stand 10-16 mm farther out than needed and a packed table has no room
# for them (measured on packed-20's last five objects).
PRESHAPE_SLACK = 0.005
# The planning copy checks the hand this much wider still on each side, so a pre-shaped finger
# never passes a neighbour closer than that: without it packed-20's picks, now squeezed between
# neighbours, knocked six objects off the table, the target among them.
PRESHAPE_CHECK_MARGIN = 0.004
TOP_DEPTH = 0.02  # the gripper frame sits this far below an object's top in a top-down grasp
PRE_GRASP_BACKOFF = 0.11  # pre-grasp: back along the approach (the brief's 10-12 cm)
# shorter backoffs tried when the full one has no IK: a low side grasp close to the body leaves
# the arm no room to fold back 11 cm (measured on the front row of a shelf at x = 0.64)
SHORT_BACKOFFS = (0.08, 0.05)
LIFT_HEIGHT = 0.20  # carried objects pass 6 cm above the tallest (0.14 m) object top, lag included
TOP_YAWS = 12  # finger-axis headings tried for symmetric objects, over half a turn
# Side approaches every 15 degrees within 75 of the shoulder's radial.  The wrist reaches a
# horizontal grasp only on one side of the radial for each roll of the hand about its approach
# (measured on a 2 cm cylinder, x 0.55..0.75: the left arm with its fingers' x axis down from 75
# degrees right of the radial to 5 right, with it up from 10 to 80 left; the right arm mirrored),
# so each heading gets the roll that reaches it.  Three headings around the radial (the former
# set) left dense rows with no reachable side grasp that passed between the neighbours.
NEAR_RADIAL = math.radians(20)  # near the radial either roll may be the one that reaches (measured)
SIDE_HEADINGS = tuple(math.radians(d) for d in (0, -15, 15, -30, 30, -45, 45, -60, 60, -75, 75))
# On an open table the same span is tried on the table's own 15-degree grid (0 = straight away from
# the robot) rather than around the radial: generated clutter stands in rows and columns along the
# table's axes, and only a hand lined up with them passes between neighbours (a cylinder's fingers,
# 11 cm long, sweep sideways by 11 cm x sin(offset): 15 degrees off the lane, 2.8 cm, into the next
# column).  Measured with the descending grasps on the 20-object columns table above: around the
# radial, stuck after 12 removals; on the table's grid, the target free after 4.
TABLE_HEADING_STEP = math.radians(15)
SIDE_SPAN = math.radians(75)
# A horizontal hand's wrist reaches about 6 cm below its axis: lower side grasps put it into the
# table (measured: 8 mm deep at 5.3 cm on a 9.6 cm box, clear at 6.5 cm).
LOWEST_SIDE_GRASP = 0.065
# Side grasps whose approach also descends this far below the horizontal, fingers still closing
# horizontally across the object: a horizontal hand holds its wrist (a 12 cm cylinder in the URDF)
# and gripper base (10 cm across the fingers) at the objects' height, 8-33 cm behind the grasp, so
# on a `columns` table (columns 6.3 cm apart) they run into the neighbouring columns, the forearm
# meets the table's front edge, and near the body (x <= 0.6) no horizontal hand has IK at all.
# Measured on a 20-object columns table (bench seed 1364294378), greedy removals on the planning
# world: horizontal only, stuck after 4 removals; descending 20 degrees, the target free after 11;
# 35 degrees, after 4 (the wrist then rides above the neighbours' tops).
PITCHED_SIDE_DESCENT = math.radians(35)
# a descending hand grips near the top, where its wrist is highest: the pads' centre this far below it
PITCHED_GRASP_BELOW_TOP = 0.03
SHELF_EXIT_MARGIN = 0.03  # a carried object leaves the board's footprint by this much before it lifts
# Out from under the board nothing stands in front of the shelf: a short lift frees the object from
# the shelf's edge, and the motion planner does the rest (a full LIFT_HEIGHT there put the left
# arm into the right hand, waiting at home, for objects right of the middle)
SHELF_OUT_LIFT = 0.05
# The way out from beneath the board: straight back along the approach first, then slanted.  A hand
# holding a back-row object at x 0.85 horizontally cannot back straight out past x 0.68 (no IK:
# the left wrist's w1 at its limit, measured on shelf-30's front row at y 0.08), but slanted
# toward either side it reaches the board's edge.
SHELF_EXIT_TURNS = (0.0, math.radians(35), math.radians(-35))


@dataclass(frozen=True)
class GraspAccess:
    """The grasp kinds a scene allows, and the shelf board (if any) the hand must stay beneath."""

    kinds: frozenset[str] = field(default_factory=lambda: frozenset(GraspKind))
    board: ShelfBoard | None = None

    @classmethod
    def of(cls, scene: Scene) -> GraspAccess:
        return cls(frozenset(scene.grasps), scene.shelf_board)

    @property
    def top(self) -> bool:
        return "top" in self.kinds and self.board is None

    @property
    def side(self) -> bool:
        return "side" in self.kinds


@dataclass(frozen=True)
class Grasp:
    kind: Literal["top", "side"]
    pose: Pose  # the gripper frame at the grasp (its +z is the approach)
    pre_pose: Pose
    lift_pose: Pose
    heading: float  # the finger axis (top) or the approach (side) heading, for the record
    lift_via: tuple[Pose, ...] = ()  # waypoints between the grasp and the lift (out from under a shelf)
    width: float | None = None  # the object's width across the fingers (None: open fully)
    descent: float = 0.0  # a side grasp's approach below the horizontal, radians (0: horizontal)
    offset: float = 0.0  # how far the pads are slid along the face from the object's centre (off_centre.py)

    def backed_off(self, distance: float) -> Grasp:
        """The same grasp with its pre-grasp ``distance`` back along the approach."""
        a, (x, y, z) = self.approach, self.pose[0]
        return replace(self, pre_pose=((x - a[0] * distance, y - a[1] * distance, z - a[2] * distance), self.pose[1]))

    @property
    def lift_waypoints(self) -> tuple[Pose, ...]:
        """The gripper poses the carried object passes through after the grasp, the lift last."""
        return (*self.lift_via, self.lift_pose)

    @property
    def approach(self) -> Vec3:
        return axis(self.pose[1], 2)


def _top_pose(center: Vec3, top_z: float, depth: float, finger_heading: float) -> Pose:
    fy = (math.cos(finger_heading), math.sin(finger_heading), 0.0)
    fz = (0.0, 0.0, -1.0)
    fx = (fy[1] * fz[2] - fy[2] * fz[1], fy[2] * fz[0] - fy[0] * fz[2], fy[0] * fz[1] - fy[1] * fz[0])
    return (center[0], center[1], top_z - depth), quat_from_axes(fx, fy, fz)


def _side_pose(center: Vec3, z: float, approach_heading: float, fingers_x_up: bool = False,
               descent: float = 0.0) -> Pose:
    fz = (math.cos(approach_heading) * math.cos(descent), math.sin(approach_heading) * math.cos(descent),
          -math.sin(descent))
    # fingers close horizontally, across the approach; the sign picks the hand's roll
    ch, sh = math.cos(approach_heading), math.sin(approach_heading)
    fy = (sh, -ch, 0.0) if fingers_x_up else (-sh, ch, 0.0)
    fx = (fy[1] * fz[2] - fy[2] * fz[1], fy[2] * fz[0] - fy[0] * fz[2], fy[0] * fz[1] - fy[1] * fz[0])
    # Put the object's axis between the pads, whose centre is a little behind the gripper frame.
    return ((center[0] + fz[0] * PAD_CENTER_BACK, center[1] + fz[1] * PAD_CENTER_BACK, z + fz[2] * PAD_CENTER_BACK),
            quat_from_axes(fx, fy, fz))


def finger_preshape(arm: Arm, width: float | None, margin: float = 0.0) -> tuple[float, float] | None:
    """Finger joint values that open the hand to ``width`` plus the slack (and ``margin``) either side.

    None for no width: the hand opens fully.
    """
    if width is None:
        return None
    closed_gap = GRIPPER_OPENING[arm] - 2 * FINGER_TRAVEL
    travel = min(FINGER_TRAVEL, max(0.0, (width + 2 * (PRESHAPE_SLACK + margin) - closed_gap) / 2))
    return (travel, -travel)  # the left finger opens toward +, the right toward - (URDF limits)


def _with_pre_and_lift(kind: Literal["top", "side"], pose: Pose, heading: float, width: float | None = None,
                       descent: float = 0.0) -> Grasp:
    a = axis(pose[1], 2)
    pre = ((pose[0][0] - a[0] * PRE_GRASP_BACKOFF, pose[0][1] - a[1] * PRE_GRASP_BACKOFF,
            pose[0][2] - a[2] * PRE_GRASP_BACKOFF), pose[1])
    lift = ((pose[0][0], pose[0][1], pose[0][2] + LIFT_HEIGHT), pose[1])
    return Grasp(kind, pose, pre, lift, heading, width=width, descent=descent)


def exit_distance(x: float, y: float, dx: float, dy: float, board: ShelfBoard, margin: float) -> float:
    """How far (x, y) must move along the unit (dx, dy) to leave the board's footprint grown by ``margin``."""
    out = math.inf
    for p, d, c, half in ((x, dx, board.center[0], board.size[0] / 2), (y, dy, board.center[1], board.size[1] / 2)):
        if abs(d) > 1e-9:
            edge = c + math.copysign(half + margin, d)
            out = min(out, max(0.0, (edge - p) / d))
    return out


def under_board(grasp: Grasp, spec: SceneObject, center: Vec3, board: ShelfBoard, exit_turn: float = 0.0) -> Grasp:
    """The side grasp beneath ``board``: its pre-grasp in front of the board, and the carry out.

    The carried object rises, retreats along the approach (turned by ``exit_turn`` about the
    vertical, the hand's heading kept) until clear of the board, then lifts a little.
    """
    (gx, gy, gz), orn = grasp.pose
    a = grasp.approach
    norm = math.hypot(a[0], a[1])
    c, s = math.cos(exit_turn), math.sin(exit_turn)
    # back along the approach: the way the hand came in is free
    bx, by = (-a[0] * c + a[1] * s) / norm, (-a[0] * s - a[1] * c) / norm
    retreat = exit_distance(center[0], center[1], bx, by, board, spec.footprint_radius + SHELF_EXIT_MARGIN)
    raised = ((gx, gy, gz + SHELF_RISE), orn)
    out = ((gx + bx * retreat, gy + by * retreat, gz + SHELF_RISE), orn)
    lift = ((out[0][0], out[0][1], gz + SHELF_RISE + SHELF_OUT_LIFT), orn)
    # The pre-grasp in front of the board, so the motion planner reaches open space and the
    # straight approach does the rest beneath the board (1 s of planning rarely threaded it).
    pre = max(PRE_GRASP_BACKOFF, exit_distance(gx, gy, bx, by, board, SHELF_EXIT_MARGIN))
    return Grasp(grasp.kind, grasp.pose, grasp.backed_off(pre).pre_pose, lift, grasp.heading, (raised, out),
                 grasp.width)


def widths(spec: SceneObject, yaw: float) -> list[tuple[float, float]]:
    """(finger heading, width across the fingers) pairs the object offers at its current yaw."""
    if spec.shape == "box" and spec.size:
        return [(yaw, spec.size[0]), (yaw + math.pi / 2, spec.size[1])]
    return [(math.pi * k / TOP_YAWS - math.pi / 2, 2 * spec.radius) for k in range(TOP_YAWS)]


def fits(arm: Arm, width: float) -> bool:
    return width <= GRIPPER_OPENING[arm] - 2 * FIT_SLACK


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi


def top_grasps(spec: SceneObject, center: Vec3, yaw: float, arm: Arm) -> list[Grasp]:
    height = spec.full_height
    top_z = center[2] + height / 2
    depth = top_depth(spec)
    out = []
    for heading, width in widths(spec, yaw):
        if not fits(arm, width):
            continue
        for h in (heading, heading + math.pi) if spec.shape == "box" else (heading,):
            out.append(_with_pre_and_lift("top", _top_pose(center, top_z, depth, _wrap(h)), _wrap(h), width))
    return out


def top_depth(spec: SceneObject) -> float:
    return min(TOP_DEPTH, 0.4 * spec.full_height)


def below_top_grasp_z(spec: SceneObject, center: Vec3, gap: float = 0.006) -> float:
    """The highest side-grasp height whose pads stay ``gap`` below another hand's top grasp."""
    top = center[2] + spec.full_height / 2
    return top - top_depth(spec) - PAD_BEYOND_TIP - gap - PAD_HALF_LENGTH


def _rolls(arm: Arm, offset: float) -> tuple[bool, ...]:
    """The hand rolls (fingers' x axis up?) that reach a heading ``offset`` from the radial (measured)."""
    toward_body = offset < 0 if arm is Arm.LEFT else offset > 0
    if abs(offset) < NEAR_RADIAL:
        return (False, True)
    return (False,) if toward_body else (True,)


def side_grasps(spec: SceneObject, center: Vec3, yaw: float, arm: Arm, shoulder_xy: tuple[float, float],
                height_fraction: float = 0.55, headings: tuple[float, ...] = SIDE_HEADINGS,
                grasp_z: float | None = None, descents: tuple[float, ...] = (0.0,),
                table_aligned: bool = False) -> list[Grasp]:
    """Approaches around the shoulder's direction, fingers closing horizontally across the object.

    ``headings`` are offsets from the shoulder's radial, or with ``table_aligned`` the table's
    15-degree grid within ``SIDE_SPAN`` of the radial; a box turns each to its nearest face.
    Each heading is approached horizontally and then descending by each of ``descents`` (radians
    below the horizontal), the descending ones gripping ``PITCHED_GRASP_BELOW_TOP`` below the top.
    """
    height = spec.full_height
    base_z = center[2] - height / 2
    # High enough for the wrist to clear the support; the pads (PAD_HALF_LENGTH either side) on the object.
    z = base_z + max(LOWEST_SIDE_GRASP, height_fraction * height) if grasp_z is None else grasp_z
    if z - PAD_HALF_LENGTH < base_z - 0.001:
        return []
    if z + PAD_HALF_LENGTH > base_z + height + 0.01:
        return []
    # a descending hand grips high (never below the horizontal one's height): its wrist is then highest
    heights = {d: z if d == 0.0 else max(z, base_z + height - PITCHED_GRASP_BELOW_TOP) for d in descents}
    radial = math.atan2(center[1] - shoulder_xy[1], center[0] - shoulder_xy[0])
    if table_aligned:
        # the grid's headings nearest the radial first, as the offsets are
        grid = (k * TABLE_HEADING_STEP for k in range(-12, 12))
        aligned = sorted((h for h in grid if abs(_wrap(h - radial)) <= SIDE_SPAN + 1e-9),
                         key=lambda h: (abs(_wrap(h - radial)), h))
        headings = tuple(_wrap(h - radial) for h in aligned)
    out = []
    seen: set[tuple[float, bool]] = set()
    for d in headings:
        heading = _wrap(radial + d)
        if spec.shape == "box" and spec.size:
            # Fingers must close across a face: the approach runs along one of the box's axes.
            rel = _wrap(heading - yaw)
            k = round(rel / (math.pi / 2))
            if abs(rel - k * math.pi / 2) > 0.3:
                continue
            heading = _wrap(yaw + k * math.pi / 2)
            width = spec.size[1] if k % 2 == 0 else spec.size[0]
        else:
            width = 2 * spec.radius
        if not fits(arm, width):
            continue
        for up in _rolls(arm, _wrap(heading - radial)):
            if (round(heading, 6), up) not in seen:
                seen.add((round(heading, 6), up))
                for d in descents:
                    out.append(_with_pre_and_lift("side", _side_pose(center, heights[d], heading, up, d), heading,
                                                  width, d))
    return out


def grasp_candidates(spec: SceneObject, center: Vec3, yaw: float, arm: Arm,
                     access: GraspAccess = GraspAccess()) -> list[Grasp]:
    """Top-down grasps first (they lift straight out of clutter), then side grasps, as ``access`` allows."""
    out = top_grasps(spec, center, yaw, arm) if access.top else []
    if access.side:
        board = access.board
        if board is None or not board.covers(center[0], center[1], spec.footprint_radius):
            out += side_grasps(spec, center, yaw, arm, SHOULDER_XY[arm], descents=(0.0, PITCHED_SIDE_DESCENT),
                               table_aligned=True)
        else:  # beneath the board the hand stays horizontal, and carries the object out before it lifts
            out += [under_board(g, spec, center, board, turn)
                    for g in side_grasps(spec, center, yaw, arm, SHOULDER_XY[arm]) for turn in SHELF_EXIT_TURNS]
    return out
