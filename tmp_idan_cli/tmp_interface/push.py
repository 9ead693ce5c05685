"""TMP interface: the push skill: the closed gripper slides one object a few centimetres across the table.

The paper's G0 has an obstructing object "removed or pushed".  A push needs no grasp, so it frees
objects boxed in so tightly that no finger fits between them.  The direction is chosen away from
the target and the corridor its grasp approaches through (the strip between the target and the
robot), onto free table; where the object ends up is not predicted but perceived afterwards: a
push that topples the object or barely moves it is an execution failure.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.task_planner.protocol import Acknowledgement, AckStatus, Task
from tmp_idan_cli.tmp_interface.motions import Config, Episode, MotionToolkit, acknowledge
from tmp_idan_cli.tmp_interface.recovery import retreat_to_home
from tmp_idan_cli.world.transforms import Pose, quat_from_axes

PUSH_DISTANCE = 0.05  # how far the object should travel: enough to open a finger's gap
CONTACT_GAP = 0.005  # the closed paddles start this far from the object's surface
# The closed hand's reach along the push from the gripper frame (measured on the URDF: left 15.5 mm,
# right 22.3 mm): the paddles are 44 mm (left) and 22 mm (right) wide across it.
PUSHER_HALF_DEPTH = 0.023
PUSH_HEIGHT = 0.03  # the gripper frame above the table top: the pads meet the object low, it slides
HOVER_HEIGHT = 0.18  # above every object top (0.14 m): the hand descends straight down from here
MIN_TRAVEL = 0.5 * PUSH_DISTANCE  # less than this and the push did not free anything
CLEARANCE = 0.006  # between the pushed object's footprint at its destination and any other
CORRIDOR_HALF_WIDTH = 0.05  # the strip from the target toward the robot its grasps come through
HEADINGS = 16  # directions considered, every 22.5 degrees
MAX_PLANNED = 3  # directions planned before giving up


@dataclass(frozen=True)
class PushPlan:
    direction: tuple[float, float]
    q_hover: Config
    descend: list[Config]
    stroke: list[Config]


def push_directions(obj_xy: tuple[float, float], radius: float, target_xy: tuple[float, float] | None,
                    others: Iterable[tuple[float, float, float]], table_x: tuple[float, float],
                    table_y: tuple[float, float]) -> list[tuple[float, float]]:
    """Unit directions that leave the object on free table, best first.

    Best: the destination farthest from the target's approach corridor and from the target.  A
    direction is dropped when the destination leaves the table (less its radius), overlaps another
    object, or when the pusher's start spot (behind the object) is taken.
    """
    occ = list(others)
    ox, oy = obj_xy
    scored = []
    for k in range(HEADINGS):
        a = 2 * math.pi * k / HEADINGS
        d = (math.cos(a), math.sin(a))
        dest = (ox + d[0] * PUSH_DISTANCE, oy + d[1] * PUSH_DISTANCE)
        if not (table_x[0] + radius + 0.01 <= dest[0] <= table_x[1] - radius - 0.01
                and table_y[0] + radius + 0.01 <= dest[1] <= table_y[1] - radius - 0.01):
            continue
        # Neighbours already closer than CLEARANCE may stay so, but the push must not close in on them.
        if any(_segment_distance((x, y), obj_xy, dest) < min(r + radius + CLEARANCE, math.dist((x, y), obj_xy)) - 1e-4
               or math.dist((x, y), dest) < r + radius + CLEARANCE for x, y, r in occ):
            continue
        back = radius + CONTACT_GAP + PUSHER_HALF_DEPTH  # the fingers' centre behind the object
        start = (ox - d[0] * back, oy - d[1] * back)
        if any(math.dist(start, (x, y)) < r + PUSHER_HALF_DEPTH for x, y, r in occ):
            continue  # a quick screen: the planning copy checks the closed hand itself
        scored.append((_away_score(dest, target_xy) - _away_score(obj_xy, target_xy), k, d))
    scored.sort(key=lambda s: (-round(s[0], 6), s[1]))
    return [d for score, _, d in scored if score > 0 or target_xy is None]


def _away_score(xy: tuple[float, float], target_xy: tuple[float, float] | None) -> float:
    """Larger is farther from the target and out of its approach corridor (toward the robot, -x)."""
    if target_xy is None:
        return 0.0
    tx, ty = target_xy
    lateral = abs(xy[1] - ty)
    in_corridor = xy[0] < tx + 0.02 and lateral < CORRIDOR_HALF_WIDTH
    return math.dist(xy, target_xy) + (lateral if in_corridor else CORRIDOR_HALF_WIDTH)


def _segment_distance(p: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    ax, ay = a
    dx, dy = b[0] - ax, b[1] - ay
    t = max(0.0, min(1.0, ((p[0] - ax) * dx + (p[1] - ay) * dy) / (dx * dx + dy * dy)))
    return math.dist(p, (ax + t * dx, ay + t * dy))


def _pusher_pose(xy: tuple[float, float], z: float, direction: tuple[float, float]) -> Pose:
    """Gripper pointing down, closing along the push: the leading paddle's broad face meets the object."""
    fy = (direction[0], direction[1], 0.0)
    fz = (0.0, 0.0, -1.0)
    fx = (fy[1] * fz[2] - fy[2] * fz[1], fy[2] * fz[0] - fy[0] * fz[2], fy[0] * fz[1] - fy[1] * fz[0])
    return (xy[0], xy[1], z), quat_from_axes(fx, fy, fz)


def _push_plans(tk: MotionToolkit, arm: Arm, oid: str) -> list[PushPlan]:
    scene = tk.sim.scene
    o = tk.kb.obj(oid)
    radius = o.spec.footprint_radius
    others = [(s.position[0], s.position[1], s.spec.footprint_radius) for s in tk.kb.observation.objects.values()
              if s.id != oid and s.location is Location.TABLE]
    target = tk.kb.obj(scene.target)
    target_xy = (target.position[0], target.position[1]) if target.location is Location.TABLE and oid != scene.target else None
    table = scene.table
    xs = (table.center[0] - table.size[0] / 2, table.center[0] + table.size[0] / 2)
    ys = (table.center[1] - table.size[1] / 2, table.center[1] + table.size[1] / 2)
    start_q = tk.kb.arm_joints(arm)
    z_push = table.height + PUSH_HEIGHT
    plans = []
    for d in push_directions((o.position[0], o.position[1]), radius, target_xy, others, xs, ys):
        back = radius + CONTACT_GAP + PUSHER_HALF_DEPTH
        start_xy = (o.position[0] - d[0] * back, o.position[1] - d[1] * back)
        end_xy = (start_xy[0] + d[0] * (CONTACT_GAP + PUSH_DISTANCE), start_xy[1] + d[1] * (CONTACT_GAP + PUSH_DISTANCE))
        hover = _pusher_pose(start_xy, table.height + HOVER_HEIGHT, d)
        low = _pusher_pose(start_xy, z_push, d)
        end = _pusher_pose(end_xy, z_push, d)
        q_hover = tk.ik(arm, hover, start_q)
        if q_hover is None or not tk.valid(arm, q_hover):
            continue
        descend = tk.line(arm, q_hover, hover, low)
        if descend is None:
            continue
        with tk.world.touching_allowed(arm, oid):
            stroke = tk.line(arm, descend[-1], low, end)
        if stroke is None:
            continue
        plans.append(PushPlan(d, q_hover, descend, stroke))
        if len(plans) >= MAX_PLANNED:
            break
    return plans


def push(tk: MotionToolkit, task: Task) -> Acknowledgement:
    ep = Episode()
    arm, oid, sim = task.arm, task.object_id, tk.sim
    tk.refresh()
    if tk.kb.held_by(arm) is not None:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the {arm.value} arm already holds {tk.kb.held_by(arm)}")
    if tk.kb.location(oid) is not Location.TABLE:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"{oid} is {tk.kb.location(oid).value}, not on the table")
    # The planning copy takes the fingers from the simulator: closed, they are what sweeps the table.
    tk.timed(ep, lambda: sim.close_gripper(arm))
    tk.refresh()
    plans = _push_plans(tk, arm, oid)
    if not plans:
        tk.timed(ep, lambda: sim.open_gripper(arm))
        tk.refresh()
        return acknowledge(AckStatus.NO_IK, task, ep, f"no clear push of {oid} for the {arm.value} arm")
    start = tk.kb.arm_joints(arm)
    for pp in plans:
        path = tk.plan(ep, arm, start, pp.q_hover, f"above the push of {oid}")
        if path is not None:
            return _execute(tk, ep, task, pp, path)
    tk.timed(ep, lambda: sim.open_gripper(arm))
    tk.refresh()
    return acknowledge(AckStatus.NO_MOTION_PLAN, task, ep, f"no path to a push of {oid}")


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
    if travel < MIN_TRAVEL:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the push moved {oid} only {100 * travel:.1f} cm")
    heading = math.degrees(math.atan2(pp.direction[1], pp.direction[0]))
    return acknowledge(AckStatus.SUCCESS, task, ep, f"pushed {oid} {100 * travel:.1f} cm toward {heading:.0f} deg")
