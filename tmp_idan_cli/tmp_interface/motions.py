"""TMP interface: the motion toolkit skills share: IK, Cartesian lines, planner queries, execution."""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import Callable, Iterable, Sequence

from tmp_idan_cli.knowledge.knowledge_base import KnowledgeBase
from tmp_idan_cli.motion.path_check import densify, first_invalid
from tmp_idan_cli.motion.planner import plan_motion
from tmp_idan_cli.motion.protocol import resolution_of
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Limits
from tmp_idan_cli.task_planner.protocol import Acknowledgement, AckStatus, MotionAttempt, Task
from tmp_idan_cli.tmp_interface.faults import FaultInjector
from tmp_idan_cli.tmp_interface.grasp_memory import GraspFailureMemory
from tmp_idan_cli.tmp_interface.grasps import PRESHAPE_SLACK
from tmp_idan_cli.world.ik import solve_ik
from tmp_idan_cli.world.planning_world import PlanningWorld
from tmp_idan_cli.world.simulation import Simulation
from tmp_idan_cli.world.transforms import Pose

Config = tuple[float, ...]

LINE_STEP = 0.01  # metres between IK waypoints along a straight Cartesian move
LINE_MAX_JOINT_JUMP = 0.25  # rad between consecutive line waypoints: more means IK flipped branch
LINE_SPEED = 0.5  # rad/s: Cartesian moves near objects go slower than free motions
# A carried object's way keeps this far from every other object.  The arm tracks its path up to
# 0.01 rad behind (world/simulation.py), about a centimetre at the load, and a planned path may
# touch (resting contacts up to 1 mm are no collision): on shelf-30 the right hand's carries to
# storage grazed the stored objects' tops and threw them off the storage (three at once).
CARRY_CLEARANCE = 0.01
# A hand letting go opens each finger this far off the object's face: the slack a pre-shaped pick
# approaches with, so the way out is as clear as the way in was.
RELEASE_SLACK = PRESHAPE_SLACK
SEED_MODULUS = 2**32 - 2
# limits.idle_retries' other half: a query that failed before (same arm, same purpose) gets twice
# the budget of its last try, up to this many doublings, so a retried graph is not a mere repeat.
MAX_BUDGET_DOUBLINGS = 4
# A joint the simulator holds against its limit reads a hair beyond it (w1 at -1.5708 against the
# URDF's -1.5707963 after a side grasp beneath a shelf board): the planner would reject such a
# start as outside the limits, with no check made.  Values this close are clamped onto the limit.
LIMIT_TOLERANCE = 1e-3
# IK answers kept: the same solve is asked again and again with the arm where it stands (the reach
# test, the blocker analysis and the pick all solve each grasp of an object from the arm's joints);
# 50,000 answers are a few MB, more than a 64-object run asks between two moves.
IK_MEMORY = 50_000


@dataclass
class Episode:
    """What one skill invocation accumulates for its acknowledgement."""

    attempts: list[MotionAttempt] = field(default_factory=list)
    executions: int = 0
    execution_s: float = 0.0


class MotionToolkit:
    """What the skills share: the planning world, the simulation and the planner settings (borrowed,
    closed by the TMP interface), and the run's own memory of queries: their count (seeds), their
    failures (budgets), the injected faults and where each object was picked from."""

    def __init__(self, world: PlanningWorld, sim: Simulation, kb: KnowledgeBase, *, planner: str, limits: Limits,
                 seed: int, cancel: Callable[[], bool] | None = None):
        self.world, self.sim, self.kb = world, sim, kb
        self.planner, self.limits, self.seed, self.cancel = planner, limits, seed, cancel
        self.query_count = 0
        self.faults = FaultInjector(sim.scene.faults, sim.scene.fault_seed)
        self.failed: dict[tuple[Arm, str], int] = {}  # how often each query failed so far
        # Where each object stood when last picked (x, y, surface z): a failed place puts it back.
        self.picked_from: dict[str, tuple[float, float, float]] = {}
        self.grasp_failures = GraspFailureMemory(kb)  # picks with no collision-free grasp, and why
        # (arm, seed, pose) -> IK's answer: it depends on nothing else (the other arm and the
        # fingers are outside the chain; checked bit for bit), so a repeat is a look-up
        self._ik_answers: dict[tuple[object, ...], Config | None] = {}

    # ----- perception -> model --------------------------------------------------------------------
    def refresh(self) -> None:
        self.kb.refresh()
        self.kb.sync(self.world)

    # ----- geometry -------------------------------------------------------------------------------
    def ik(self, arm: Arm, pose: Pose, seed: Sequence[float] | None = None) -> Config | None:
        start = tuple(seed) if seed is not None else self.world.arm_config(arm)
        key = (arm, start, tuple(pose[0]), tuple(pose[1]))
        if key not in self._ik_answers:
            if len(self._ik_answers) >= IK_MEMORY:
                self._ik_answers.clear()
            self._ik_answers[key] = solve_ik(self.world, arm, pose, start)
        return self._ik_answers[key]

    def valid(self, arm: Arm, q: Sequence[float], ignored: frozenset[int] = frozenset()) -> bool:
        with self.world.saved():
            return self.world.is_valid(arm, q, ignored)

    def waypoints(self, arm: Arm, start_q: Sequence[float], start: Pose, end: Pose, *, step: float = LINE_STEP,
                  max_jump: float = LINE_MAX_JOINT_JUMP) -> list[Config] | None:
        """IK waypoints ``step`` apart moving the gripper straight from ``start`` to ``end``, unchecked
        for collisions; None if IK fails or jumps more than ``max_jump`` (it flipped branch)."""
        n = max(1, math.ceil(math.dist(start[0], end[0]) / step))
        path: list[Config] = [tuple(start_q)]
        for k in range(1, n + 1):
            t = k / n
            pos = tuple(a + (b - a) * t for a, b in zip(start[0], end[0]))
            q = self.ik(arm, (pos, end[1]), path[-1])  # type: ignore[arg-type]
            if q is None or max(abs(a - b) for a, b in zip(q, path[-1])) > max_jump:
                return None
            path.append(q)
        return path

    def line(self, arm: Arm, start_q: Sequence[float], start: Pose, end: Pose,
             ignored: frozenset[int] = frozenset(), obstacles: set[str] | None = None) -> list[Config] | None:
        """Joint waypoints moving the gripper straight from ``start`` to ``end``, checked densely.

        Given ``obstacles``, the objects the first colliding configuration runs into are added to it.
        """
        path = self.waypoints(arm, start_q, start, end)
        if path is None:
            return None
        space = self.world.space(arm)
        step = resolution_of(space)
        invalid: list[Sequence[float]] = []

        def valid(q: Sequence[float]) -> bool:
            if self.world.is_valid(arm, q, ignored):
                return True
            invalid.append(q)
            return False

        with self.world.saved():
            ok = first_invalid(valid, path, step) is None
            if not ok and obstacles is not None:
                obstacles.update(self.world.colliding_objects(arm, invalid[-1]))
        return path if ok else None

    def clear(self, arm: Arm, q: Sequence[float], ignored: frozenset[int] = frozenset(),
              obstacles: set[str] | None = None) -> bool:
        """``valid``, and given ``obstacles``, the objects a colliding ``q`` runs into are added to it."""
        if self.valid(arm, q, ignored):
            return True
        if obstacles is not None:
            with self.world.saved():
                obstacles.update(self.world.colliding_objects(arm, q))
        return False

    # ----- planning -------------------------------------------------------------------------------
    def next_seed(self) -> int:
        """Deterministic per query: the scenario seed and how many queries came before."""
        self.query_count += 1
        return (self.seed * 1_000_003 + self.query_count) % SEED_MODULUS

    def plan(self, episode: Episode, arm: Arm, start: Sequence[float], goal: Sequence[float], purpose: str,
             ignored_objects: Iterable[str] = ()) -> tuple[Config, ...] | None:
        space = self.world.space(arm, ignored_objects)
        start, goal = clamp_near_limits(start, space.lower, space.upper), clamp_near_limits(goal, space.lower, space.upper)
        if arm in self.world.held:
            # A carried object keeps its distance from the others on the way, except from those it
            # starts or ends beside (just lifted from between them, or set down among them).
            with self.world.saved():
                beside = self.world.near_the_load(arm, start, CARRY_CLEARANCE) | self.world.near_the_load(
                    arm, goal, CARRY_CLEARANCE)
            space.keep_load_clear(CARRY_CLEARANCE, beside)
        time_s, checks = self.budget(arm, purpose)
        with self.world.saved():
            result = plan_motion(space, start, goal, planner=self.planner, time_limit_s=time_s,
                                 max_checks=checks, seed=self.next_seed(), cancel=self.cancel)
        episode.attempts.append(MotionAttempt(planner=result.planner, arm=arm, purpose=purpose, solved=result.solved,
                                              time_s=result.time_s, validity_checks=result.validity_checks,
                                              path_length=result.path_length, cut_by_clock=result.hit_time_limit))
        if not result.solved:
            self.failed[(arm, purpose)] = self.failed.get((arm, purpose), 0) + 1
        return result.path if result.solved else None

    def budget(self, arm: Arm, purpose: str) -> tuple[float, int]:
        """(time bound, check budget) of a query: the limits' own, doubled for each earlier failure."""
        from tmp_idan_cli.motion.planner import default_max_checks

        scale = 2 ** min(self.failed.get((arm, purpose), 0), MAX_BUDGET_DOUBLINGS)
        checks = self.limits.motion_checks or default_max_checks(self.limits.motion_time_s)
        return self.limits.motion_time_s * scale, checks * scale

    # ----- execution ------------------------------------------------------------------------------
    def execute(self, episode: Episode, arm: Arm, path: Sequence[Sequence[float]], *, slow: bool = False) -> None:
        t0 = time.perf_counter()
        if slow:
            self.sim.execute_path(arm, path, speed=LINE_SPEED)
        else:
            self.sim.execute_path(arm, densify(path, 0.05))
        episode.executions += 1
        episode.execution_s += time.perf_counter() - t0

    def timed(self, episode: Episode, action: Callable[[], None]) -> None:
        t0 = time.perf_counter()
        action()
        episode.execution_s += time.perf_counter() - t0

    def carry(self, episode: Episode, arm: Arm, path: Sequence[Sequence[float]]) -> bool:
        """Execute a path carrying the held object; False if an injected slip dropped it half-way."""
        if not self.faults.strikes("slip"):
            self.execute(episode, arm, path)
            return True
        self.execute(episode, arm, path[: max(1, len(path) // 2)])
        self.timed(episode, lambda: self.sim.drop(arm))
        self.refresh()
        return False

    def approach_and_close(self, episode: Episode, arm: Arm, path: Sequence[Sequence[float]],
                           approach: Sequence[Sequence[float]], object_id: str,
                           fingers: tuple[float, float] | None = None,
                           still_clear: Callable[[], bool] | None = None) -> bool | None:
        """Go to the pre-grasp, approach slowly and close the fingers; whether they hold the object.

        ``fingers`` pre-shapes the hand (opened only as wide as the grasp needs) before it moves.
        ``still_clear`` is asked at the pre-grasp: if it says no, the hand goes no further (``None``).

        When they close on nothing the fingers are opened again and the knowledge base refreshed,
        so the caller only has to say what failed.
        """
        sim = self.sim
        if fingers is not None:
            self.timed(episode, lambda: sim.shape_gripper(arm, fingers))
        self.execute(episode, arm, path)
        if still_clear is not None and not still_clear():
            return None
        self.execute(episode, arm, approach, slow=True)
        self.timed(episode, lambda: sim.close_gripper(arm))
        if sim.fingers_touch(arm, object_id):
            return True
        # open only to the pre-shape the hand came in with: fully open, among neighbours, it knocks them
        self.timed(episode, lambda: sim.open_gripper(arm) if fingers is None else sim.shape_gripper(arm, fingers))
        self.refresh()
        return False

    def let_go(self, episode: Episode, arm: Arm) -> None:
        """Release the held object, each finger opening only ``RELEASE_SLACK`` off its face.

        Fully open from a side hold, a finger swings 10-16 mm beyond the object's face: on shelf-30
        it struck the box set down 55 mm away (centres) and threw it off the shelf.  The hand opens
        fully once it is home again (``recovery.retreat_to_home``).
        """
        self.timed(episode, lambda: self.sim.release(arm, RELEASE_SLACK))


def acknowledge(status: AckStatus, task: Task, episode: Episode, message: str = "",
                faults: tuple[str, ...] = ()) -> Acknowledgement:
    return Acknowledgement(status=status, task=task, message=message, attempts=tuple(episode.attempts),
                           executions=episode.executions, execution_s=episode.execution_s, faults=faults)


def clamp_near_limits(q: Sequence[float], lower: Sequence[float], upper: Sequence[float],
                      tolerance: float = LIMIT_TOLERANCE) -> Config:
    """``q`` with every value within ``tolerance`` outside its limit moved onto it; farther ones kept."""
    return tuple(lo if lo - tolerance <= v < lo else hi if hi < v <= hi + tolerance else v
                 for v, lo, hi in zip(q, lower, upper))


def joint_distance(a: Sequence[float], b: Sequence[float]) -> float:
    return math.dist(a, b)
