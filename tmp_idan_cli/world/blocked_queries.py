"""World backend: motion queries of the kinds a run makes whose straight joint-space line collides.

Each query is drawn on a real planning world (exact PyBullet checks) from its own seed: home to a
pre-grasp, pre-grasp to a grasp at another finger heading (the wrist turns among neighbours),
carrying a held object out of the clutter to the storage or goal pad (out from under the board in
the shelf scene) and carrying it to a handover point. Only queries whose ends are valid and whose
straight line is not are kept.
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
import random
from dataclasses import dataclass
from typing import Iterator, Sequence

from tmp_idan_cli.motion.path_check import motion_is_valid
from tmp_idan_cli.motion.protocol import resolution_of
from tmp_idan_cli.robot.baxter import HANDOVER_POSITIONS, PAD_CENTER_BACK
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import DEFAULT_GOAL, DEFAULT_STORAGE, SceneObject
from tmp_idan_cli.world import baxter_model as bm
from tmp_idan_cli.world.ik import forward, solve_ik
from tmp_idan_cli.world.planning_world import PlanningWorld
from tmp_idan_cli.world.transforms import Pose, quat_from_axes

QUERY_KINDS = ("reach", "grasp", "carry", "handover")
KIND_TITLES = {
    "reach": "home -> pre-grasp",
    "grasp": "pre-grasp -> grasp",
    "carry": "carry out of the clutter (shelf: from under the board)",
    "handover": "carry to the handover point",
}
PRE_GRASP_BACKOFF = 0.11
TOP_DEPTH = 0.02
# the shoulders' y, for side approaches along the radial: a rounded radial centre, not the shoulder
# itself (robot/baxter.py's SHOULDER_XY), which the queries drawn so far were not drawn around
SHOULDER_Y = 0.26
HANDOVER_POINT = HANDOVER_POSITIONS[0]
HANDOVER_POINT_UNDER_SHELF = (0.36, 0.0, 0.12)  # in front of the table: the board spans it
ATTEMPTS_PER_QUERY = 30
MAX_FAILED_DRAWS = 300  # a kind the scene hardly offers (handover under the board) gives up
DRAW_ROUNDS = 8  # draws per wanted query of a kind before settling for fewer
IK_RESEEDS = 3
SHELF_REST = (0.40, 0.30, 0.05)  # gripper in front of the table, below the board's height

Config = tuple[float, ...]


@dataclass(frozen=True)
class BlockedQuery:
    """One query: plan ``arm`` from ``start`` to ``goal`` with the world set up as described.

    ``held`` is carried from the moment the arm stood at ``attach_q``; ``ignored`` objects may be
    touched (the grasped one, on the way down).
    """

    scene: str
    kind: str
    arm: Arm
    start: Config
    goal: Config
    seed: int
    held: str | None = None
    attach_q: Config | None = None
    ignored: tuple[str, ...] = ()
    other: Config | None = None  # the other arm's configuration (home when None)


@contextlib.contextmanager
def query_state(world: PlanningWorld, query: BlockedQuery) -> Iterator[None]:
    """The world as the query needs it (the object in hand), restored afterwards."""
    with world.saved():
        other = query.arm.other
        world.set_arm(other, query.other if query.other is not None else bm.home(other))
        if query.held is not None and query.attach_q is not None:
            world.set_arm(query.arm, query.attach_q)
            world.attach(query.arm, query.held)
        world.set_arm(query.arm, query.start)
        yield


def _top_pose(x: float, y: float, z: float, heading: float) -> Pose:
    fy = (math.cos(heading), math.sin(heading), 0.0)
    fz = (0.0, 0.0, -1.0)
    fx = (fy[1] * fz[2] - fy[2] * fz[1], fy[2] * fz[0] - fy[0] * fz[2], fy[0] * fz[1] - fy[1] * fz[0])
    return (x, y, z), quat_from_axes(fx, fy, fz)


def _side_pose(x: float, y: float, z: float, heading: float) -> Pose:
    fz = (math.cos(heading), math.sin(heading), 0.0)
    fy = (-fz[1], fz[0], 0.0)
    fx = (fy[1] * fz[2] - fy[2] * fz[1], fy[2] * fz[0] - fy[0] * fz[2], fy[0] * fz[1] - fy[1] * fz[0])
    return (x, y, z), quat_from_axes(fx, fy, fz)


def _back(pose: Pose, d: float) -> Pose:
    """The pose moved ``d`` back along its approach axis (+z of the gripper frame)."""
    (x, y, z), q = pose
    qx, qy, qz, qw = q
    ax = (2 * (qx * qz + qw * qy), 2 * (qy * qz - qw * qx), 1 - 2 * (qx * qx + qy * qy))
    return (x - ax[0] * d, y - ax[1] * d, z - ax[2] * d), q


class QueryDrawer:
    """Draws blocked queries of one kind at a time in one scene's planning world."""

    def __init__(self, world: PlanningWorld, scene: str, table_height: float, shelf: bool):
        self.world, self.scene, self.table_height, self.shelf = world, scene, table_height, shelf
        self.rest = {arm: bm.home(arm) for arm in Arm}
        self.candidates = self._candidates(list(world.specs.values()))
        if shelf:  # home puts the elbows through the board: both arms wait in front of the table
            for arm in Arm:
                home_orn = forward(world, arm, bm.home(arm))[1]
                y = SHELF_REST[1] if arm is Arm.LEFT else -SHELF_REST[1]
                q = solve_ik(world, arm, ((SHELF_REST[0], y, SHELF_REST[2]), home_orn), bm.home(arm))
                if q is None:
                    raise RuntimeError(f"no IK solution for the {arm.value} arm's rest pose under the shelf")
                self.rest[arm] = q
            for arm in Arm:
                world.set_arm(arm, self.rest[arm])

    @staticmethod
    def _candidates(specs: list[SceneObject]) -> list[SceneObject]:
        """Objects to draw from: the less surrounded half (a packed lattice's inner objects leave
        no room for the fingers, so grasping them is never asked)."""
        crowd = {o.id: sum(math.dist(o.position, b.position) < 0.07 for b in specs) for o in specs}
        ranked = sorted(specs, key=lambda o: (crowd[o.id], o.id))
        return ranked[: max(1, (len(ranked) + 1) // 2)]

    def _ik(self, arm: Arm, pose: Pose, seed: Sequence[float], rng: random.Random) -> Config | None:
        """IK from ``seed``, then from a few random seeds (side poses are rarely found from home)."""
        q = solve_ik(self.world, arm, pose, seed)
        lower, upper = self.world.arm_limits(arm)
        for _ in range(IK_RESEEDS if q is None else 0):
            q = solve_ik(self.world, arm, pose, [rng.uniform(lo, hi) for lo, hi in zip(lower, upper)])
            if q is not None:
                break
        return q

    def grasp_pose(self, spec: SceneObject, arm: Arm, heading: float) -> Pose:
        x, y = spec.position
        if self.shelf:  # from the side, under the board: the approach turns around the radial
            sy = SHOULDER_Y if arm is Arm.LEFT else -SHOULDER_Y
            a = math.atan2(y - sy, x) + heading
            z = self.table_height + 0.55 * spec.full_height
            return _side_pose(x + PAD_CENTER_BACK * math.cos(a), y + PAD_CENTER_BACK * math.sin(a), z, a)
        return _top_pose(x, y, self.table_height + spec.full_height - TOP_DEPTH, heading)

    def _valid(self, arm: Arm, q: Sequence[float], ignored: frozenset[int]) -> bool:
        return self.world.is_valid(arm, q, ignored)

    def _blocked(self, arm: Arm, a: Config, b: Config, ignored: frozenset[int]) -> bool:
        step = resolution_of(self.world.space(arm))
        return not motion_is_valid(lambda q: self.world.is_valid(arm, q, ignored), a, b, step)

    def draw(self, kind: str, rng: random.Random, seed: int) -> BlockedQuery | None:
        """One attempt at a blocked query of ``kind``; None when this draw does not give one."""
        spec = rng.choice(self.candidates)
        arm = Arm.LEFT if spec.position[1] > 0 else Arm.RIGHT
        if abs(spec.position[1]) < 0.12 and rng.random() < 0.5:
            arm = arm.other
        if self.shelf:
            heading = rng.uniform(-0.4, 0.4)
        elif self.scene == "packed":  # fingers into the lattice's holes, which lie at 0, 60 and 120 degrees
            heading = rng.choice((0.0, math.pi / 3, -math.pi / 3)) + rng.uniform(-0.05, 0.05)
        else:
            heading = rng.uniform(-math.pi / 2, math.pi / 2)
        with self.world.saved():
            grasp_pose = self.grasp_pose(spec, arm, heading)
            pre = self._ik(arm, _back(grasp_pose, PRE_GRASP_BACKOFF), self.rest[arm], rng)
            if pre is None or not self._valid(arm, pre, frozenset()):
                return None
            if kind == "reach":
                return self._reach(arm, heading, grasp_pose, pre, rng, seed)
            return self._from_grasp(kind, spec, arm, heading, grasp_pose, pre, rng, seed)

    def _reach(self, arm: Arm, heading: float, grasp_pose: Pose, pre: Config, rng: random.Random,
               seed: int) -> BlockedQuery | None:
        """To the pre-grasp from where a run leaves the arm: at rest, above its pad after a place,
        or at the grasp of another object it let go of."""
        w = self.world
        start: Config | None = self.rest[arm]
        touched: tuple[str, ...] = ()
        source = rng.random()
        if source < 0.3 and not self.shelf:
            start = self._ik(arm, self._pad_pose(arm, 0.12, grasp_pose, rng), self.rest[arm], rng)
        elif source < 0.8:
            other = rng.choice(list(w.specs.values()))
            start = self._ik(arm, self.grasp_pose(other, arm, heading), self.rest[arm], rng)
            touched = (other.id,)
        allowed = w.object_bodies(touched)
        if start is None or not self._valid(arm, start, allowed) or not self._blocked(arm, start, pre, allowed):
            return None
        return BlockedQuery(self.scene, "reach", arm, start, pre, seed, ignored=touched)

    def _from_grasp(self, kind: str, spec: SceneObject, arm: Arm, heading: float, grasp_pose: Pose, pre: Config,
                    rng: random.Random, seed: int) -> BlockedQuery | None:
        """``grasp``: down to the grasp from a pre-grasp turned 60-90 degrees (30 under the shelf);
        ``carry`` and ``handover``: from the grasp, the object in hand, to a pad or the handover point."""
        w = self.world
        target = w.object_bodies([spec.id])
        turn = rng.choice((-1, 1)) * rng.uniform(math.pi / 3, math.pi / 2) if not self.shelf else rng.uniform(-0.5, 0.5)
        if self.scene == "packed":
            turn = rng.choice((-1, 1)) * math.pi / 3
        grasp = self._ik(arm, grasp_pose, pre, rng)
        if grasp is None or not self._valid(arm, grasp, target):
            return None
        if kind == "grasp":
            turned = self._ik(arm, _back(self.grasp_pose(spec, arm, heading + turn), PRE_GRASP_BACKOFF), pre, rng)
            if turned is None or not self._valid(arm, turned, frozenset()) or not self._blocked(arm, turned, grasp, target):
                return None
            return BlockedQuery(self.scene, kind, arm, turned, grasp, seed, ignored=(spec.id,))
        w.set_arm(arm, grasp)
        w.attach(arm, spec.id)
        goal = self._ik(arm, self._carry_pose(kind, arm, grasp_pose, rng), grasp, rng)
        none: frozenset[int] = frozenset()
        if goal is None or not (self._valid(arm, goal, none) and self._valid(arm, grasp, none)
                                and self._blocked(arm, grasp, goal, none)):
            return None
        return BlockedQuery(self.scene, kind, arm, grasp, goal, seed, held=spec.id, attach_q=grasp)

    def _carry_pose(self, kind: str, arm: Arm, grasp_pose: Pose, rng: random.Random) -> Pose:
        if kind == "handover":
            point = HANDOVER_POINT_UNDER_SHELF if self.shelf else HANDOVER_POINT
            return (point[0], point[1] + rng.uniform(-0.05, 0.05), point[2]), grasp_pose[1]
        return self._pad_pose(arm, 0.25, grasp_pose, rng)

    def _pad_pose(self, arm: Arm, height: float, grasp_pose: Pose, rng: random.Random) -> Pose:
        """Above the arm's pad (goal on the left, storage on the right), in the grasp's orientation."""
        pad = DEFAULT_GOAL if arm is Arm.LEFT else DEFAULT_STORAGE
        x = pad.center[0] + rng.uniform(-0.05, 0.05)
        y = pad.center[1] + rng.uniform(-0.05, 0.05)
        return (x, y, pad.height + height), grasp_pose[1]


def draw_queries(world: PlanningWorld, scene: str, table_height: float, *, shelf: bool, per_kind: int,
                 first_seed: int) -> list[BlockedQuery]:
    """``per_kind`` blocked queries of every kind (fewer if the attempts run out), seeds in order.

    The draw of query k depends only on (scene, kind, k): changing ``per_kind`` keeps earlier ones.
    """
    drawer = QueryDrawer(world, scene, table_height, shelf)
    out: list[BlockedQuery] = []
    for kind in QUERY_KINDS:
        found = failed = 0
        for k in range(DRAW_ROUNDS * per_kind):  # draw k's attempts depend on (scene, kind, k) only
            if found == per_kind or failed >= MAX_FAILED_DRAWS:
                break
            rng = random.Random(f"{scene}:{kind}:{k}")
            for _ in range(ATTEMPTS_PER_QUERY):
                query = drawer.draw(kind, rng, first_seed + len(out))
                if query is not None:
                    other = query.arm.other
                    query = dataclasses.replace(query, other=drawer.rest[other])
                    out.append(query)
                    found += 1
                    break
                failed += 1
    return out
