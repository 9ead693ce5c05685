"""TMP interface: the blocking relation's geometry: which objects each grasp of an object passes through.

For an object, every arm's grasps with IK (the other objects ignored, the table and the robot not)
give a densified approach (pre-grasp → grasp, hand allowed to touch the object) and lift (object
carried).  The table objects those configurations penetrate, and along a descending approach those
closer than the pick's ``DESCENT_CLEARANCE``, are the grasp's blocker set, the input of
``knowledge/blocking.py`` (the sweeps: ``grasp_sweeps.py``).  IK is the expensive part and depends
only on the object's pose, so the motions are cached per object pose; the sets also depend on where
the others stand, so they are cached per configuration of the table, and each motion's sweep is
carried over to a new configuration where no moved object can be in its way (``sweep_reuse.py``).
Collision queries only: nothing is planned or executed.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Sequence

from tmp_idan_cli.motion.path_check import densify
from tmp_idan_cli.motion.protocol import resolution_of
from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.tmp_interface.grasp_sweeps import GraspMotion, GraspSweeper, Table
from tmp_idan_cli.tmp_interface.grasps import PRESHAPE_CHECK_MARGIN, GraspAccess, finger_preshape, grasp_candidates
from tmp_idan_cli.tmp_interface.pick import DESCENT_CLEARANCE, GraspPlan, grasp_plans
from tmp_idan_cli.tmp_interface.motions import Config, MotionToolkit, joint_distance
from tmp_idan_cli.tmp_interface.sweep_reuse import Sweep

if TYPE_CHECKING:
    from tmp_idan_cli.world.transforms import Pose

GRASPS_PER_ARM = 12  # grasps per arm and object, nearest first: 8 left clutter-64's blockers cyclic
# IK dominates the cost: the straight moves get a waypoint every 3 cm (the pick's 1 cm, made for
# execution, is 3x the IK), joint-space densified between them; objects are >= 3 cm wide.
LINE_STEP = 0.03
LINE_MAX_JOINT_JUMP = 0.5  # rad between waypoints 3 cm apart: more means IK flipped branch


class GraspBlockerCache:
    """``blockers_of(object)``: per grasp of the object, the table objects in its way (cached)."""

    def __init__(self, toolkit: MotionToolkit, grasps_per_arm: int = GRASPS_PER_ARM):
        self.tk = toolkit
        self.grasps_per_arm = grasps_per_arm
        self._motions: dict[tuple[str, tuple[float, ...]], tuple[GraspMotion, ...]] = {}
        self._sets: dict[tuple[str, tuple[object, ...]], tuple[frozenset[str], ...]] = {}
        self._configuration: tuple[object, ...] = ()
        # (object, its rounded pose, motion index) -> the motion's last sweep
        self._sweeps: dict[tuple[str, tuple[float, ...], int], Sweep] = {}
        self.sweeper = GraspSweeper(toolkit)
        self.table = Table({}, frozenset(), {})  # as the last ``begin()`` read it
        # Per sweeping arm, whether one pass may check and sweep its motions (``apart_from_objects``),
        # and the sweeps such passes made this round, for ``_hits``: key as ``_sweeps``
        self._one_pass: dict[Arm, bool] = {}
        self._fresh: dict[tuple[str, tuple[float, ...], int], Sweep] = {}
        self.sweeps_reused = 0  # how many sweeps were carried over rather than swept again

    def begin(self) -> list[str]:
        """Read the current configuration (call before a round of queries); the objects on the table."""
        self.tk.refresh()
        objects = self.tk.kb.observation.objects
        self._configuration = tuple((oid, o.location.value, _rounded(o.position, o.yaw))
                                    for oid, o in sorted(objects.items()))
        if len(self._sets) > 4096:  # old configurations never come back often enough to keep
            self._sets.clear()
        on_table = [oid for oid, o in sorted(objects.items()) if o.location is Location.TABLE]
        self.table = Table({oid: (where, pose) for oid, where, pose in self._configuration},  # type: ignore[misc]
                           frozenset(on_table), self.sweeper.hand_states())
        self._one_pass = self.sweeper.apart_from_objects()
        self._fresh.clear()
        return on_table

    @property
    def configuration(self) -> tuple[object, ...]:
        """Where every object stood at the last ``begin()`` (rounded): the sets' cache key."""
        return self._configuration

    def blockers_of(self, object_id: str) -> tuple[frozenset[str], ...]:
        key = (object_id, self._configuration)
        if key not in self._sets:
            self._sets[key] = tuple(self._hits(object_id, i, m) for i, m in enumerate(self.motions(object_id)))
        return self._sets[key]

    def _hits(self, object_id: str, index: int, motion: GraspMotion) -> frozenset[str]:
        """The table objects in the motion's way: the last sweep carried over, or a new one."""
        o = self.tk.kb.obj(object_id)
        key = (object_id, _rounded(o.position, o.yaw), index)
        fresh = self._fresh.pop(key, None)
        if fresh is not None:  # swept with the check that kept the motion, on this very table
            self._sweeps[key] = fresh
            return fresh.hits
        last, table = self._sweeps.get(key), self.table
        plan = last.recheck(table.placements, table.on_table, table.hands[motion.arm], self.tk.world.object_box) \
            if last is not None else None
        if last is None or plan is None:
            sweep = self.sweeper.in_the_way(object_id, motion, table)
        else:
            found = self.sweeper.in_the_way(object_id, motion, table, plan.configurations).hits & plan.moved \
                if plan.configurations else frozenset()
            sweep = Sweep(plan.kept | found, table.placements, last.hand, last.boxes, last.owners)
            self.sweeps_reused += 1
        self._sweeps[key] = sweep
        return sweep.hits

    def query_cost(self, object_id: str) -> float:
        """What ``blockers_of`` would cost now, roughly in IK solves: 0 if cached, else about one
        collision sweep per known motion, or the IK of every grasp candidate (and its lines)."""
        if (object_id, self._configuration) in self._sets:
            return 0.0
        o = self.tk.kb.obj(object_id)
        motions = self._motions.get((object_id, _rounded(o.position, o.yaw)))
        if motions is not None:
            return 0.5 * len(motions)
        access = GraspAccess.of(self.tk.sim.scene)
        return float(sum(len(grasp_candidates(o.spec, o.position, o.yaw, arm, access)) for arm in Arm)) * 5

    # ----- geometry ------------------------------------------------------------------------------
    def motions(self, object_id: str) -> tuple[GraspMotion, ...]:
        o = self.tk.kb.obj(object_id)
        key = (object_id, _rounded(o.position, o.yaw))
        if key not in self._motions:
            self._motions[key] = tuple(self._grasp_motions(object_id))
        return self._motions[key]

    def _grasp_motions(self, object_id: str) -> list[GraspMotion]:
        tk, world = self.tk, self.tk.world
        others = world.object_bodies(o for o in tk.kb.observation.objects if o != object_id)
        o = tk.kb.obj(object_id)
        pose = _rounded(o.position, o.yaw)
        found = []
        for arm in Arm:
            step = resolution_of(world.space(arm))
            one_pass = self._one_pass.get(arm, False)
            # nearest the arm first whether level or descending (the pick tries level ones first, but
            # on a columns table the descending ones are those that pass: the relation must see them)
            plans = sorted(grasp_plans(tk, object_id, arm, ignored=others),
                           key=lambda gp: (gp.grasp.kind != "top", joint_distance(gp.q_pre, tk.kb.arm_joints(arm))))
            for gp in plans[: self.grasps_per_arm]:
                # The same straight Cartesian moves the pick skill makes (a joint-space line
                # between far configurations swings the hand through objects the pick never meets).
                approach = cartesian_line(tk, arm, gp.q_pre, gp.grasp.pre_pose, gp.grasp.pose)
                if approach is None:
                    continue
                lift = self._lift(arm, approach[-1], gp)
                if lift is None:
                    continue
                motion = GraspMotion(arm, gp.grasp.kind, tuple(densify(approach, step)), tuple(densify(lift, step)),
                                     DESCENT_CLEARANCE if gp.grasp.descent > 0.0 else 0.0,
                                     finger_preshape(arm, gp.grasp.width, PRESHAPE_CHECK_MARGIN))
                if one_pass:
                    # the lift first: where a grasp is dropped it is by its lift (into the other arm
                    # or the table; 165 of 743 grasps, 64-object columns table), its approach unswept
                    lifted = self.sweeper.checked_sweep(object_id, motion, others, self.table, lifting=True)
                    approached = self.sweeper.checked_sweep(object_id, motion, others, self.table, lifting=False) \
                        if lifted is not None else None
                    if lifted is None or approached is None:
                        continue
                    self._fresh[(object_id, pose, len(found))] = approached.joined(lifted)
                elif not self.sweeper.clear_but_for_objects(object_id, motion, others):
                    continue
                found.append(motion)
        return found

    def _lift(self, arm: Arm, grasped: Config, gp: GraspPlan) -> list[Config] | None:
        """The lift's IK waypoints from the grasp: straight up, or out from under a shelf first."""
        lift, here = [grasped], gp.grasp.pose
        for pose in gp.grasp.lift_waypoints:
            leg = cartesian_line(self.tk, arm, lift[-1], here, pose)
            if leg is None:
                return None
            lift.extend(leg[1:])
            here = pose
        return lift


def cartesian_line(tk: MotionToolkit, arm: Arm, start_q: Config, start: Pose, end: Pose) -> list[Config] | None:
    """IK waypoints moving the gripper straight from ``start`` to ``end`` (as ``MotionToolkit.line``,
    coarser), unchecked for collisions: the blocker sets are what those checks would find."""
    return tk.waypoints(arm, start_q, start, end, step=LINE_STEP, max_jump=LINE_MAX_JOINT_JUMP)


def _rounded(position: Sequence[float], yaw: float) -> tuple[float, ...]:
    return tuple(round(v, 3) for v in (*position, yaw))
