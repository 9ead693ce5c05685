"""TMP interface: ``TmpInterface``, the engine's ``TaskExecutor`` over the PyBullet world and OMPL."""

from __future__ import annotations

import time
from dataclasses import replace
from typing import Any, Callable, Sequence

from tmp_idan_cli.knowledge.knowledge_base import KnowledgeBase
from tmp_idan_cli.motion.path_check import densify
from tmp_idan_cli.motion.planners import DEFAULT_PLANNER
from tmp_idan_cli.motion.protocol import resolution_of
from tmp_idan_cli.perception.protocol import FirstSeen, PerceptionSettings, make_perception
from tmp_idan_cli.perception.scene_perception import ObjectObservation, ScenePerception
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Scene
from tmp_idan_cli.task_planner.protocol import Acknowledgement, AckStatus, Task
from tmp_idan_cli.knowledge.blocking import BlockingRelation, complete, exhaustive_minimum, explore, fewest_removal
from tmp_idan_cli.tmp_interface.grasp_blockers import GraspBlockerCache
from tmp_idan_cli.tmp_interface.grasps import PRESHAPE_CHECK_MARGIN, GraspAccess, finger_preshape, grasp_candidates
from tmp_idan_cli.tmp_interface.motions import Episode, MotionToolkit, acknowledge, joint_distance
from tmp_idan_cli.tmp_interface.look import HandLook
from tmp_idan_cli.tmp_interface.pick import GraspPlan, grasp_plans
from tmp_idan_cli.tmp_interface.skills import SKILLS
from tmp_idan_cli.world.ik import solve_ik
from tmp_idan_cli.world.planning_world import PlanningWorld
from tmp_idan_cli.world.simulation import Simulation


BLOCKER_GRASPS_PER_ARM = 8  # grasps scored per arm when looking for what obstructs the target
# objects the fewest search may ask the geometry about once it has a first sequence: each costs the
# IK of all its grasps (0.3 s CPU at load), and the shorter branches of a 64-object columns table
# pass through dozens of them (the exact search at small counts is the exhaustive reference)
FEWEST_EXTRA_ASKS = 4


def _gui_window() -> Callable[[Simulation], Any]:
    from tmp_idan_cli.visual.gui import GuiMirror  # lazily: only --gui loads the window's code

    return GuiMirror


class TmpInterface:
    """Owns the simulation, the planning copy, perception, the knowledge base and the planner choice.

    Build it from a ``Scene`` (a loaded ``Scenario`` is one); ``knowledge`` is the engine's ``SceneView``
    and ``execute`` its ``TaskExecutor``.  Close it (or use ``with``) to free both physics clients.
    """

    def __init__(self, scenario: Scene, *, planner: str = DEFAULT_PLANNER, gui: bool = False,
                 cancel: Callable[[], bool] | None = None, perception: PerceptionSettings = PerceptionSettings(),
                 on_first_seen: FirstSeen | None = None):
        self.scene: Scene = scenario
        self.sim = Simulation(self.scene, window=_gui_window() if gui else None)
        self.perception: Any = None
        self._hand_look: HandLook | None = None  # the wrist cameras' looks, under a shelf board
        try:
            # The planning copy holds only what perception reports: with the camera, nothing yet.
            measured = perception.mode != "truth"
            self.world = PlanningWorld(self.scene.model_copy(update={"objects": ()}) if measured else self.scene)
        except BaseException:
            self.sim.close()  # a failed set-up must not leave a physics client behind
            raise
        try:
            self.truth = ScenePerception(self.sim, self.scene)  # the simulator's view, for the final scene
            self.perception = make_perception(self.sim, self.scene, perception, on_first_seen)
            self.knowledge = KnowledgeBase(self.perception, self.scene.target, reach_test=self._reach_test)
            self.toolkit = MotionToolkit(self.world, self.sim, self.knowledge, planner=planner,
                                         limits=self.scene.limits, seed=self.scene.seed, cancel=cancel)
            if getattr(self.perception, "under_board", False):
                # Under a shelf board perception looks with the wrist cameras: the arms must move.
                look = self._hand_look = HandLook(self.toolkit)
                self.perception.use_hand_look(look, lambda: list(look.why.values()))
                self.knowledge.refresh()
            self.knowledge.sync(self.world)
        except BaseException:
            self.close()
            raise
        self._blockers_cache: tuple[tuple[object, ...], list[str]] | None = None
        self.grasp_blockers = GraspBlockerCache(self.toolkit)
        # Each fewest decision's time, for the bench: one per configuration of the table (the engine
        # asks again before every choice; on an unchanged table that is a look-up, not a decision).
        self.decisions_s: list[float] = []
        self.decisions_cpu_s: list[float] = []  # the same decisions' CPU time, which load does not inflate
        self._fewest_cache: tuple[tuple[object, ...], list[str]] | None = None

    def __enter__(self) -> TmpInterface:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        try:
            if self.perception is not None:
                self.perception.close()
            self.world.close()
        finally:
            self.sim.close()

    # ----- TaskExecutor ------------------------------------------------------------------------------
    def execute(self, task: Task) -> Acknowledgement:
        skill = SKILLS.get(task.skill)
        if skill is None:
            return acknowledge(AckStatus.EXECUTION_FAILED, task, Episode(), f"unknown skill {task.skill!r}")
        if self._hand_look is None:
            return self._execute(skill, task)
        # The wrist cameras look after the action, not between its steps (an arm swung away from
        # a just-released object knocked it over); the look sees what the action changed.
        with self.perception.looks_paused():
            ack = self._execute(skill, task)
        if ack.executions:
            self.toolkit.refresh()
        return ack

    def _execute(self, skill: Any, task: Task) -> Acknowledgement:
        ack = skill(self.toolkit, task)
        # limits.execution_retries: a failed execution (a slipped grasp) is tried again from the
        # new configuration; the acknowledgement then counts every attempt made.
        for _ in range(self.scene.limits.execution_retries):
            if ack.status is not AckStatus.EXECUTION_FAILED:
                break
            again = skill(self.toolkit, task)
            ack = replace(again, attempts=ack.attempts + again.attempts, executions=ack.executions + again.executions,
                          execution_s=ack.execution_s + again.execution_s, faults=ack.faults + again.faults)
        return ack

    # ----- queries for the engine ---------------------------------------------------------------------
    def _reach_test(self, o: ObjectObservation, arm: Arm) -> bool:
        """Some grasp the scene allows has an IK solution, obstacles ignored."""
        seed = self.knowledge.arm_joints(arm)
        return any(self.toolkit.ik(arm, g.pose, seed) is not None
                   for g in grasp_candidates(o.spec, o.position, o.yaw, arm, GraspAccess.of(self.scene)))

    def blockers(self) -> list[str]:
        """The engine's ``BlockerSource``: what obstructs the target now (cached per configuration)."""
        from tmp_idan_cli.perception.scene_perception import Location

        kb = self.knowledge
        kb.refresh()
        if not kb.knows(self.scene.target) or kb.location(self.scene.target) is not Location.TABLE:
            return []
        key = tuple((oid, o.location, tuple(round(v, 3) for v in o.position)) for oid, o in kb.observation.objects.items())
        if self._blockers_cache is None or self._blockers_cache[0] != key:
            self._blockers_cache = (key, self.blocking_objects(self.scene.target))
        return list(self._blockers_cache[1])

    def fewest_order(self) -> list[str]:
        """The ``fewest`` selection's source: the objects to move, in order, on a shortest sequence
        that frees the target, then the target; empty when the target is not on the table or when
        nothing known frees it (the domain's costs decide then)."""
        started, started_cpu = time.perf_counter(), time.process_time()
        target, cache = self.scene.target, self.grasp_blockers
        on_table = cache.begin()
        if self._fewest_cache is not None and self._fewest_cache[0] == cache.configuration:
            return list(self._fewest_cache[1])  # asked again on the same scene: not a decision
        order = fewest_removal(target, cache.blockers_of, on_table, cost_of=cache.query_cost,
                               extra_asks=FEWEST_EXTRA_ASKS) if target in on_table else None
        answer = [] if order is None else [*order, target]
        self._fewest_cache = (cache.configuration, answer)
        self.decisions_s.append(time.perf_counter() - started)
        self.decisions_cpu_s.append(time.process_time() - started_cpu)
        return list(answer)

    def fewest_objects(self) -> int | None:
        """The exhaustive minimum number of objects to move before the target can be taken (None:
        no set does it by picks); for small scenes only (``knowledge/blocking.py``)."""
        relation = self.blocking_relation(self.scene.target, every_object=True)
        if relation is None:
            return None
        minimum = exhaustive_minimum(relation)
        return None if minimum is None else len(minimum)

    def blocking_relation(self, target: str, *, every_object: bool = False) -> BlockingRelation | None:
        """Which objects block which grasp: the target and what is transitively in its way (or, with
        ``every_object``, all objects on the table); ``None`` if the target is not on the table."""
        on_table = self.grasp_blockers.begin()
        if target not in on_table:
            return None
        build = complete if every_object else explore
        return build(target, self.grasp_blockers.blockers_of, on_table)

    def blocking_objects(self, target: str) -> list[str]:
        """Objects in the way of the target's least obstructed grasp, nearest along the motion first.

        Every grasp with IK (others ignored) is scored by the objects its approach, grasp and lift
        pass through; the least obstructed one is kept.  If it is clear and a collision-free
        motion to it exists, nothing blocks the target.  Otherwise the motion to it is planned with
        the other objects ignored and the densified motion is checked against each object.
        """
        tk, world = self.toolkit, self.world
        tk.refresh()
        others = [o for o in self.knowledge.observation.objects if o != target]
        ignored = world.object_bodies(others)
        scored = []
        for arm in Arm:
            start = self.knowledge.arm_joints(arm)
            for gp in grasp_plans(tk, target, arm, ignored=ignored)[:BLOCKER_GRASPS_PER_ARM]:
                local = self._collisions(arm, target, [gp.q_pre, gp.q_grasp], grasp=gp)
                scored.append(((len(local), gp.grasp.kind != "top", joint_distance(start, gp.q_pre)), arm, gp, local))
        if not scored:
            return []
        _, arm, gp, local = min(scored, key=lambda s: s[0])
        start = self.knowledge.arm_joints(arm)
        if not local and tk.plan(Episode(), arm, start, gp.q_pre, f"blockers of {target}") is not None:
            return []
        path = tk.plan(Episode(), arm, start, gp.q_pre, f"blockers of {target} (others ignored)", others)
        transit = self._collisions(arm, target, list(path)) if path is not None else []
        return list(dict.fromkeys([*transit, *local]))

    def _collisions(self, arm: Arm, target: str, path: Sequence[Sequence[float]],
                    grasp: GraspPlan | None = None) -> list[str]:
        """Objects the densified joint path (and, given a grasp plan, its lift) passes through."""
        world = self.world
        motion = densify(path, resolution_of(world.space(arm)))
        found: list[str] = []
        with world.saved():
            fingers = finger_preshape(arm, grasp.grasp.width, PRESHAPE_CHECK_MARGIN) if grasp is not None else None
            if fingers is not None:  # the hand as the pick will shape it
                world.set_fingers(arm, fingers)
            with world.touching_allowed(arm, target):
                for q in motion:
                    found.extend(o for o in sorted(world.colliding_objects(arm, q)) if o != target)
            if grasp is not None:
                lift = [grasp.q_grasp]
                for pose in grasp.grasp.lift_waypoints:  # straight up, or out from under a shelf first
                    q_next = solve_ik(world, arm, pose, lift[-1])
                    if q_next is None:
                        break
                    lift.append(q_next)
                if len(lift) > 1:
                    world.set_arm(arm, grasp.q_grasp)
                    world.attach(arm, target)
                    for q in densify(lift, resolution_of(world.space(arm))):
                        found.extend(o for o in sorted(world.colliding_objects(arm, q)) if o != target)
        return list(dict.fromkeys(found))
