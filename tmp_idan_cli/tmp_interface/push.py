"""TMP interface: the push skill: the closed gripper slides one object a few centimetres across the table.

The paper's G0 has an obstructing object "removed or pushed".  A push needs no grasp, so it frees
objects boxed in so tightly that no finger fits between them.  The direction is chosen away from
the target and the corridor its grasp approaches through (the strip between the target and the
robot), onto free table; where the object ends up is not predicted but perceived afterwards: a
push that topples the object or barely moves it is an execution failure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Iterable

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import SceneObject
from tmp_idan_cli.task_planner.protocol import Acknowledgement, AckStatus, Task
from tmp_idan_cli.tmp_interface.motions import Config, Episode, MotionToolkit, acknowledge
from tmp_idan_cli.tmp_interface.recovery import retreat_to_home
from tmp_idan_cli.world.transforms import Pose, quat_from_axes

PUSH_DISTANCE = 0.06  # how far the object should travel: out of a finger's way (a 6 cm box's length)
# Where no 6 cm stroke is clear, a 3 cm one may still open the 25 mm a side grasp's finger needs.
PUSH_DISTANCES = (PUSH_DISTANCE, 0.03)
CONTACT_GAP = 0.005  # the closed paddles start this far from the object's surface
# How each closed hand meets the object, measured on the URDF's collision shapes: the left hand
# closing along the push (its paddles' 44 mm broad faces lead; the fingers reach up to 23 mm ahead
# of the gripper frame), the right hand closing across it (its paddles' ends lead, 11 mm ahead;
# closing along the push its fingers would reach 22 mm).
CLOSES_ALONG_PUSH = {Arm.LEFT: True, Arm.RIGHT: False}
PUSHER_HALF_DEPTH = {Arm.LEFT: 0.023, Arm.RIGHT: 0.012}
# The right hand's two paddle ends spin a box narrower than this across the push, and it topples
# (8 of 10 pushes of 2.5 cm boxes alone on the table; 3 cm and wider: none of 9; the left hand's
# broad paddle pushed every 2.5 cm box upright).
NARROWEST_FACE = {Arm.LEFT: 0.0, Arm.RIGHT: 0.03}
# The gripper frame above the table top; the fingertips reach 4 mm below it.  The table's friction
# (1.0) tips an object pushed higher above the table than about its half-width: pushed with the
# frame 3 cm up, 2.5-3.5 cm objects toppled in 11 of 18 pushes alone on the table, at 1.2 cm in 4
# of 24 (2.5 cm boxes; hence ``NARROWEST_FACE``).  So the low stroke comes first; the higher one
# only for an object wide enough along the push (``TIP_RATIO``): low, the hand above the
# fingertips meets the top of a 12 cm object, and beside it, a neighbour's (boxed-target).
PUSH_HEIGHTS = (0.012, 0.03)
TIP_DEPTH = 0.004  # the fingertips below the gripper frame: where they meet the object
# Pushed higher above the table than this times how far it reaches ahead of its centre along
# the push, an object may tip: at 2.6 cm 1.96-2 cm cylinders stayed upright (6 of 6, two of them
# on side-only-64) but 1.71-1.75 cm ones and 3.5 cm boxes (1.75 cm ahead) fell, so the higher
# stroke is kept for objects reaching 1.93 cm ahead or more.
TIP_RATIO = 1.35
# Upright first; then leaning 0.5 rad (29 degrees) toward the push: upright, the hand above the
# low fingertips meets the top of an object taller than about 11 cm (no 14 cm object could be
# pushed); leaning, the right hand pushed all four 14 cm ones it reached without a topple.
PUSH_PITCHES = (0.0, 0.5)
HOVER_HEIGHT = 0.18  # above every object top (0.14 m): the hand descends straight down from here
MIN_TRAVEL_SHARE = 0.5  # of its stroke: an object pushed less did not move out of anything's way
MIN_TRAVEL = MIN_TRAVEL_SHARE * PUSH_DISTANCE  # a full stroke's
CLEARANCE = 0.004  # kept between the pushed object's outline and any other along the push
SWEEP_STEP = 0.005  # the push's sweep is checked at this spacing
CORRIDOR_HALF_WIDTH = 0.05  # the strip from the target toward the robot its grasps come through
HEADINGS = 16  # directions considered for a cylinder, every 22.5 degrees
MAX_PLANNED = 3  # directions planned before giving up
CLOSED_FINGERS = (0.0, 0.0)  # both finger joints at zero: the simulator's closed gripper


@dataclass(frozen=True)
class PushPlan:
    direction: tuple[float, float]
    q_hover: Config
    descend: list[Config]
    stroke: list[Config]
    distance: float = PUSH_DISTANCE


@dataclass(frozen=True)
class Footprint:
    """The pushed object's outline on the table: a circle, or a rectangle at a heading (a box).

    A box sliding along its length passes a neighbour its circumscribed circle would hit, so the
    sweep is checked against the rectangle itself.
    """

    radius: float  # the circumscribed circle's (table edges, and the object seen by others)
    half: tuple[float, float] | None = None  # a box's half sizes along its own x and y
    yaw: float = 0.0

    def distance(self, center: tuple[float, float], p: tuple[float, float]) -> float:
        """From ``p`` to the outline placed at ``center`` (0 inside)."""
        dx, dy = p[0] - center[0], p[1] - center[1]
        if self.half is None:
            return max(0.0, math.hypot(dx, dy) - self.radius)
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        u, v = abs(c * dx + s * dy) - self.half[0], abs(-s * dx + c * dy) - self.half[1]
        return math.hypot(max(u, 0.0), max(v, 0.0))

    def corners(self, center: tuple[float, float]) -> list[tuple[float, float]]:
        assert self.half is not None
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return [(center[0] + c * a - s * b, center[1] + s * a + c * b)
                for a in (-self.half[0], self.half[0]) for b in (-self.half[1], self.half[1])]

    def gap(self, center: tuple[float, float], other: Footprint, other_center: tuple[float, float]) -> float:
        """The distance between this outline at ``center`` and ``other`` at ``other_center`` (0: touching).

        Two separate convex outlines are closest at a corner of one of them, so two rectangles
        need only each one's corners against the other.
        """
        if other.half is None:
            return max(0.0, self.distance(center, other_center) - other.radius)
        if self.half is None:
            return max(0.0, other.distance(other_center, center) - self.radius)
        return min(min(other.distance(other_center, p) for p in self.corners(center)),
                   min(self.distance(center, p) for p in other.corners(other_center)))


def footprint_of(spec: SceneObject, yaw: float) -> Footprint:
    if spec.shape == "box" and spec.size:
        return Footprint(spec.footprint_radius, (spec.size[0] / 2, spec.size[1] / 2), yaw)
    return Footprint(spec.radius)


def push_directions(fp: Footprint, obj_xy: tuple[float, float], target_xy: tuple[float, float] | None,
                    others: Iterable[tuple[Footprint, tuple[float, float]]], table_x: tuple[float, float],
                    table_y: tuple[float, float], distance: float = PUSH_DISTANCE) -> list[tuple[float, float]]:
    """Unit directions that leave the object on free table, best first.

    Best: the destination farthest from the target's approach corridor and from the target.  A
    direction is dropped when the destination leaves the table, or when the object's outline,
    swept along the push, comes closer than ``CLEARANCE`` to another object's outline it was not
    already closer to.  Where the hand itself fits is left to the planning copy.
    """
    ox, oy = obj_xy
    occ = [(other, at) for other, at in others if within_push_reach(fp, obj_xy, other, at)]
    steps = max(2, math.ceil(distance / SWEEP_STEP))
    scored = []
    for k, a in enumerate(_headings(fp)):
        d = (math.cos(a), math.sin(a))
        dest = (ox + d[0] * distance, oy + d[1] * distance)
        m = fp.radius + 0.01
        if not (table_x[0] + m <= dest[0] <= table_x[1] - m and table_y[0] + m <= dest[1] <= table_y[1] - m):
            continue
        if not all(_clear_sweep(fp, obj_xy, d, distance, steps, other, at) for other, at in occ):
            continue
        scored.append((_away_score(dest, target_xy) - _away_score(obj_xy, target_xy), k, d))
    scored.sort(key=lambda s: (-round(s[0], 6), s[1]))
    return [d for score, _, d in scored if score > 0 or target_xy is None]


def _headings(fp: Footprint) -> list[float]:
    """A box is pushed square to one of its faces only: pushed across a corner it spins on it and
    topples (4 of 6 such pushes of 2.5 cm boxes, none of 6 square to a face)."""
    if fp.half is None:
        return [2 * math.pi * k / HEADINGS for k in range(HEADINGS)]
    return [(fp.yaw + k * math.pi / 2) % (2 * math.pi) for k in range(4)]


def face_across(fp: Footprint, d: tuple[float, float]) -> float:
    """How wide the object is across the push direction ``d`` (a box pushed square to a face)."""
    if fp.half is None:
        return 2 * fp.radius
    c, s = math.cos(fp.yaw), math.sin(fp.yaw)
    return 2 * (abs(-s * d[0] + c * d[1]) * fp.half[0] + abs(c * d[0] + s * d[1]) * fp.half[1])


def within_push_reach(fp: Footprint, obj_xy: tuple[float, float], other: Footprint, at: tuple[float, float]) -> bool:
    """Whether ``other`` could come within CLEARANCE of the outline pushed from ``obj_xy``.

    Outlines whose circumscribed circles stay farther apart over the whole push cannot stop it:
    only the near ones are swept against (at 64 objects, a tenth of them).
    """
    return math.dist(obj_xy, at) - other.radius <= PUSH_DISTANCE + fp.radius + CLEARANCE


def _clear_sweep(fp: Footprint, start: tuple[float, float], d: tuple[float, float], distance: float, steps: int,
                 other: Footprint, at: tuple[float, float]) -> bool:
    """Neighbours already closer than CLEARANCE may stay so, but the push must not close in on them."""
    allowed = min(CLEARANCE, fp.gap(start, other, at)) - 1e-4
    for i in range(1, steps + 1):
        t = distance * i / steps
        if fp.gap((start[0] + d[0] * t, start[1] + d[1] * t), other, at) < allowed:
            return False
    return True


def _reach_back(fp: Footprint, d: tuple[float, float]) -> float:
    """How far the outline extends behind its centre against the push direction ``d``."""
    if fp.half is None:
        return fp.radius
    c, s = math.cos(fp.yaw), math.sin(fp.yaw)
    return abs(c * d[0] + s * d[1]) * fp.half[0] + abs(-s * d[0] + c * d[1]) * fp.half[1]


def _away_score(xy: tuple[float, float], target_xy: tuple[float, float] | None) -> float:
    """Larger is farther from the target and out of its approach corridor (toward the robot, -x)."""
    if target_xy is None:
        return 0.0
    tx, ty = target_xy
    lateral = abs(xy[1] - ty)
    in_corridor = xy[0] < tx + 0.02 and lateral < CORRIDOR_HALF_WIDTH
    return math.dist(xy, target_xy) + (lateral if in_corridor else CORRIDOR_HALF_WIDTH)


def _pusher_pose(xy: tuple[float, float], z: float, direction: tuple[float, float], arm: Arm,
                 pitch: float = 0.0) -> Pose:
    """Gripper pointing down, its fingers closing along the push or across it (``CLOSES_ALONG_PUSH``),
    its approach axis leaning ``pitch`` radians toward the push: the fingertips lead low while the
    hand above them leans back, clear of a tall object's top."""
    d = (direction[0], direction[1], 0.0)
    fz = (d[0] * math.sin(pitch), d[1] * math.sin(pitch), -math.cos(pitch))
    # closing along the push, the fingers' axis turns with the lean, staying square to the approach
    fy = (d[0] * math.cos(pitch), d[1] * math.cos(pitch), math.sin(pitch)) if CLOSES_ALONG_PUSH[arm] \
        else (-direction[1], direction[0], 0.0)
    fx = (fy[1] * fz[2] - fy[2] * fz[1], fy[2] * fz[0] - fy[0] * fz[2], fy[0] * fz[1] - fy[1] * fz[0])
    return (xy[0], xy[1], z), quat_from_axes(fx, fy, fz)


def _push_plans(tk: MotionToolkit, arm: Arm, oid: str, obstacles: set[str]) -> list[PushPlan]:
    """The push's plans, best direction first; ``obstacles`` gets what decided there are none:
    the target, the neighbours that could rule out directions and the objects the checks ran into."""
    scene = tk.sim.scene
    o = tk.kb.obj(oid)
    fp = footprint_of(o.spec, o.yaw)
    obj_xy = (o.position[0], o.position[1])
    on_table = [s for s in tk.kb.observation.objects.values() if s.id != oid and s.location is Location.TABLE]
    others = [(footprint_of(s.spec, s.yaw), (s.position[0], s.position[1])) for s in on_table]
    obstacles.update(s.id for s, (other, at) in zip(on_table, others) if within_push_reach(fp, obj_xy, other, at))
    target_xy = None  # the target unseen yet (camera) or off the table: any way onto free table
    if tk.kb.knows(scene.target):
        obstacles.add(scene.target)
    if oid != scene.target and tk.kb.knows(scene.target):
        target = tk.kb.obj(scene.target)
        if target.location is Location.TABLE:
            target_xy = (target.position[0], target.position[1])
    table = scene.table
    xs = (table.center[0] - table.size[0] / 2, table.center[0] + table.size[0] / 2)
    ys = (table.center[1] - table.size[1] / 2, table.center[1] + table.size[1] / 2)
    start_q = tk.kb.arm_joints(arm)
    plans: list[PushPlan] = []
    for distance in PUSH_DISTANCES:
        for d in push_directions(fp, obj_xy, target_xy, others, xs, ys, distance):
            if face_across(fp, d) < NARROWEST_FACE[arm]:
                continue
            # the hand starts behind the outline: for a box, where its far side meets the push line
            ahead = _reach_back(fp, d)
            back = ahead + CONTACT_GAP + PUSHER_HALF_DEPTH[arm]
            start_xy = (obj_xy[0] - d[0] * back, obj_xy[1] - d[1] * back)
            end_xy = (start_xy[0] + d[0] * (CONTACT_GAP + distance), start_xy[1] + d[1] * (CONTACT_GAP + distance))
            plan = _first_stroke(tk, arm, oid, d, start_xy, end_xy, ahead, start_q, obstacles)
            if plan is not None:
                plans.append(replace(plan, distance=distance))
            if len(plans) >= MAX_PLANNED:
                return plans
        if plans:  # a longer stroke is planned: the shorter ones are not needed
            return plans
    return plans


def _first_stroke(tk: MotionToolkit, arm: Arm, oid: str, d: tuple[float, float], start_xy: tuple[float, float],
                  end_xy: tuple[float, float], ahead: float, start_q: Config, obstacles: set[str]) -> PushPlan | None:
    """The lowest stroke the hand finds room for, upright before leaning; none that would tip the
    object (``ahead``: how far it reaches ahead of its centre along the push)."""
    for height in PUSH_HEIGHTS:
        if height - TIP_DEPTH > TIP_RATIO * ahead:
            break
        for pitch in PUSH_PITCHES:
            plan = _stroke_plan(tk, arm, oid, d, start_xy, end_xy, height, pitch, start_q, obstacles)
            if plan is not None:
                return plan
    return None


def _stroke_plan(tk: MotionToolkit, arm: Arm, oid: str, d: tuple[float, float], start_xy: tuple[float, float],
                 end_xy: tuple[float, float], height: float, pitch: float, start_q: Config,
                 obstacles: set[str]) -> PushPlan | None:
    """The hover, the straight descent behind the object and the stroke ``height`` above the table,
    with the hand leaning ``pitch``."""
    table = tk.sim.scene.table
    z_push = table.height + height
    hover = _pusher_pose(start_xy, table.height + HOVER_HEIGHT, d, arm, pitch)
    low = _pusher_pose(start_xy, z_push, d, arm, pitch)
    end = _pusher_pose(end_xy, z_push, d, arm, pitch)
    q_hover = tk.ik(arm, hover, start_q)
    if q_hover is None or not tk.clear(arm, q_hover, obstacles=obstacles):
        return None
    descend = tk.line(arm, q_hover, hover, low, obstacles=obstacles)
    if descend is None:
        return None
    with tk.world.touching_allowed(arm, oid):
        stroke = tk.line(arm, descend[-1], low, end, obstacles=obstacles)
    return None if stroke is None else PushPlan(d, q_hover, descend, stroke)


def push(tk: MotionToolkit, task: Task) -> Acknowledgement:
    ep = Episode()
    arm, oid, sim = task.arm, task.object_id, tk.sim
    tk.refresh()
    if tk.kb.held_by(arm) is not None:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the {arm.value} arm already holds {tk.kb.held_by(arm)}")
    if tk.kb.location(oid) is not Location.TABLE:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"{oid} is {tk.kb.location(oid).value}, not on the table")
    # Unchanged since the last push of it found no clear way: none again (grasp_memory.py).
    if tk.grasp_failures.blocked(oid, arm, "push"):
        return acknowledge(AckStatus.NO_IK, task, ep, f"no clear push of {oid} for the {arm.value} arm")
    path, chosen = None, None
    obstacles: set[str] = set()
    with tk.world.saved():
        tk.world.set_fingers(arm, CLOSED_FINGERS)  # the closed hand is what sweeps the table
        plans = _push_plans(tk, arm, oid, obstacles)
        start = tk.kb.arm_joints(arm)
        for pp in plans:
            path = tk.plan(ep, arm, start, pp.q_hover, f"above the push of {oid}")
            if path is not None:
                chosen = pp
                break
    if not plans:
        tk.grasp_failures.remember(oid, arm, "push", obstacles)
        return acknowledge(AckStatus.NO_IK, task, ep, f"no clear push of {oid} for the {arm.value} arm")
    if chosen is None:
        return acknowledge(AckStatus.NO_MOTION_PLAN, task, ep, f"no path to a push of {oid}")
    tk.timed(ep, lambda: sim.close_gripper(arm))
    return _execute(tk, ep, task, chosen, path)


def _execute(tk: MotionToolkit, ep: Episode, task: Task, pp: PushPlan, path) -> Acknowledgement:  # type: ignore[no-untyped-def]
    arm, oid, sim = task.arm, task.object_id, tk.sim
    before = tk.kb.obj(oid).position
    tk.execute(ep, arm, path)
    tk.execute(ep, arm, pp.descend, slow=True)
    tk.execute(ep, arm, pp.stroke, slow=True)
    sim.step(60)  # let the object come to rest before it is perceived
    tk.refresh()
    retreat_to_home(tk, ep, arm)
    tk.timed(ep, lambda: sim.open_gripper(arm))
    tk.refresh()
    o = tk.kb.obj(oid)
    travel = math.dist(before[:2], o.position[:2])
    if o.location is not Location.TABLE:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the push left {oid} {o.location.value}")
    if travel < MIN_TRAVEL_SHARE * pp.distance:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the push moved {oid} only {100 * travel:.1f} cm")
    heading = math.degrees(math.atan2(pp.direction[1], pp.direction[0]))
    return acknowledge(AckStatus.SUCCESS, task, ep, f"pushed {oid} {100 * travel:.1f} cm toward {heading:.0f} deg")
