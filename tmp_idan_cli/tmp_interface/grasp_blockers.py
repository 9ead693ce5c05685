"""TMP interface: the blocking relation's geometry: which objects each grasp of an object passes through.

For an object, every arm's grasps with IK (the other objects ignored, the table and the robot not)
give a densified approach (pre-grasp → grasp, hand allowed to touch the object) and lift (object
carried).  The table objects those configurations penetrate, and along a descending approach those
closer than the pick's ``DESCENT_CLEARANCE``, are the grasp's blocker set, the input of
``knowledge/blocking.py``.  IK is the expensive part and depends only on the object's pose, so
the motions are cached per object pose; the sets also depend on where the others stand, so they
are cached per configuration of the table, and each motion's sweep is carried over to a new
configuration where no moved object can be in its way (``sweep_reuse.py``).  Collision queries
only: nothing is planned or executed.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass
from typing import TYPE_CHECKING, Iterator, Sequence

import numpy as np

from tmp_idan_cli.motion.path_check import densify
from tmp_idan_cli.motion.protocol import resolution_of
from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.tmp_interface.grasps import PRESHAPE_CHECK_MARGIN, GraspAccess, finger_preshape, grasp_candidates
from tmp_idan_cli.tmp_interface.pick import DESCENT_CLEARANCE, grasp_plans
from tmp_idan_cli.tmp_interface.motions import Config, MotionToolkit, joint_distance
from tmp_idan_cli.tmp_interface.sweep_reuse import HandState, Placement, Sweep, stacked
from tmp_idan_cli.world import baxter_model as bm

if TYPE_CHECKING:
    from tmp_idan_cli.world.transforms import Pose

GRASPS_PER_ARM = 12  # grasps per arm and object, nearest first: 8 left clutter-64's blockers cyclic
# IK dominates the cost: the straight moves get a waypoint every 3 cm (the pick's 1 cm, made for
# execution, is 3x the IK), joint-space densified between them; objects are >= 3 cm wide.
LINE_STEP = 0.03
LINE_MAX_JOINT_JUMP = 0.5  # rad between waypoints 3 cm apart: more means IK flipped branch
PARKED = ((0.0, 0.0, -20.0), (0.0, 0.0, 0.0, 1.0))  # far below the floor, where nothing is


@dataclass(frozen=True)
class GraspMotion:
    """One way to take an object: the densified approach and lift of one arm's grasp."""

    arm: Arm
    kind: str
    approach: tuple[Config, ...]
    lift: tuple[Config, ...]
    # How far the approach keeps from every other object (the pick's test for a descending hand;
    # 0: penetration only).  Without it the relation called a grasp clear that the pick refused
    # ("every straight approach collides", 20-object columns table): fewest followed the relation
    # to an object it could not take and the domain's costs chose instead, as for ``paper``.
    clearance: float = 0.0
    # The hand opened as the pick opens it for this grasp (None: as it stands); fully open, it
    # hit neighbours the pick's hand passes (a 20-object columns table: no order of picks freed
    # the target by the relation, where paper's picks retrieved it)
    fingers: tuple[float, float] | None = None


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
        self._placements: dict[str, Placement] = {}
        self._on_table: frozenset[str] = frozenset()
        self._hands: dict[Arm, HandState] = {}
        self.sweeps_reused = 0  # how many sweeps were carried over rather than swept again

    def begin(self) -> list[str]:
        """Read the current configuration (call before a round of queries); the objects on the table."""
        self.tk.refresh()
        objects = self.tk.kb.observation.objects
        self._configuration = tuple((oid, o.location.value, _rounded(o.position, o.yaw))
                                    for oid, o in sorted(objects.items()))
        if len(self._sets) > 4096:  # old configurations never come back often enough to keep
            self._sets.clear()
        self._placements = {oid: (where, pose) for oid, where, pose in self._configuration}  # type: ignore[misc]
        on_table = [oid for oid, o in sorted(objects.items()) if o.location is Location.TABLE]
        self._on_table = frozenset(on_table)
        self._hands = self._hand_states()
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
        last = self._sweeps.get(key)
        plan = last.recheck(self._placements, self._on_table, self._hands[motion.arm], self.tk.world.object_box) \
            if last is not None else None
        if last is None or plan is None:
            sweep = self._in_the_way(object_id, motion)
        else:
            found = self._in_the_way(object_id, motion, plan.configurations).hits & plan.moved \
                if plan.configurations else frozenset()
            sweep = Sweep(plan.kept | found, self._placements, last.hand, last.boxes, last.owners)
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
        found = []
        for arm in Arm:
            step = resolution_of(world.space(arm))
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
                lift, here = [approach[-1]], gp.grasp.pose
                for pose in gp.grasp.lift_waypoints:  # straight up, or out from under a shelf first
                    leg = cartesian_line(tk, arm, lift[-1], here, pose)
                    if leg is None:
                        break
                    lift.extend(leg[1:])
                    here = pose
                else:
                    motion = GraspMotion(arm, gp.grasp.kind, tuple(densify(approach, step)), tuple(densify(lift, step)),
                                         DESCENT_CLEARANCE if gp.grasp.descent > 0.0 else 0.0,
                                         finger_preshape(arm, gp.grasp.width, PRESHAPE_CHECK_MARGIN))
                    if self._clear_but_for_objects(object_id, motion, others):
                        found.append(motion)
        return found

    def _clear_but_for_objects(self, object_id: str, m: GraspMotion, others: frozenset[int]) -> bool:
        """Whether the motion is free of the table and of the robot itself (the objects ignored): a
        lift through the other arm is refused by the pick however many objects are moved, so such a
        grasp frees nothing (left lifts on a 20-object columns table: the relation called an object
        free that no pick could take, and the domain's costs chose instead).  The other arm stands
        at home, where the skills leave it: the motions are cached per object pose, so they must
        not depend on where the other arm happened to be when first asked."""
        world = self.tk.world
        with world.saved(), self._hand_emptied(m):
            world.set_arm(m.arm.other, bm.home(m.arm.other))
            with world.touching_allowed(m.arm, object_id):
                if not all(world.is_valid(m.arm, q, others) for q in m.approach):
                    return False
            world.set_arm(m.arm, m.lift[0])
            world.attach(m.arm, object_id)
            return all(world.is_valid(m.arm, q, others) for q in m.lift)

    @contextmanager
    def _hand_emptied(self, m: GraspMotion) -> Iterator[None]:
        """The sweeping hand empty and opened as the pick opens it (inside ``world.saved()``).

        A full hand empties before it picks again: swept empty, not carrying its load into the table
        (which made the sets, and the order, change with every object held, and no sweep could be
        carried over while a hand was full)."""
        world = self.tk.world
        load = world.held.get(m.arm)
        if load is not None:
            world.detach(m.arm)
            world.set_object_pose(load, PARKED)
            world.open_fingers(m.arm)
        if m.fingers is not None:
            world.set_fingers(m.arm, m.fingers)
        yield

    def _in_the_way(self, object_id: str, m: GraspMotion, only: Sequence[int] | None = None) -> Sweep:
        """The motion swept through the table (``only``: at those configurations, indices along the
        approach then the lift; the sweep returned then covers only them)."""
        world = self.tk.world
        found: set[str] = set()
        boxes: list[tuple[Sequence[float], Sequence[float]]] = []
        owners: list[int] = []
        wanted = None if only is None else set(only)

        def check(i: int, q: Config, clearance: float = 0.0) -> None:
            nonlocal found
            if wanted is None or i in wanted:
                found |= world.colliding_objects(m.arm, q)
                parts = world.moving_boxes(m.arm)
                if clearance > 0.0:
                    found |= world.objects_within(m.arm, q, clearance, (object_id,))
                    # grown, so that an object moved to within the clearance is checked again
                    parts = [([v - clearance for v in lo], [v + clearance for v in hi]) for lo, hi in parts]
                boxes.extend(parts)
                owners.extend([i] * len(parts))

        with world.saved(), self._hand_emptied(m):
            with world.touching_allowed(m.arm, object_id):
                for i, q in enumerate(m.approach):
                    check(i, q, m.clearance)
            world.set_arm(m.arm, m.lift[0])
            world.attach(m.arm, object_id)
            for i, q in enumerate(m.lift, start=len(m.approach)):
                check(i, q)
        found.discard(object_id)
        return Sweep(frozenset(found & self._on_table), self._placements, self._hands[m.arm], stacked(boxes),
                     np.array(owners, dtype=int))

    def _hand_states(self) -> dict[Arm, HandState]:
        """What each arm's sweeps depend on besides its joints (``sweep_reuse.HandState``)."""
        world = self.tk.world
        with world.saved():
            touching = frozenset(world.colliding_objects(Arm.LEFT, world.arm_config(Arm.LEFT)))  # as it stands
        held = world.held
        return {arm: HandState(tuple(round(v, 3) for v in (world.open_finger_values(arm) if arm in held
                                                             else world.finger_config(arm))), touching)
                for arm in Arm}


def cartesian_line(tk: MotionToolkit, arm: Arm, start_q: Config, start: Pose, end: Pose) -> list[Config] | None:
    """IK waypoints moving the gripper straight from ``start`` to ``end`` (as ``MotionToolkit.line``,
    coarser), unchecked for collisions: the blocker sets are what those checks would find."""
    return tk.waypoints(arm, start_q, start, end, step=LINE_STEP, max_jump=LINE_MAX_JOINT_JUMP)


def _rounded(position: Sequence[float], yaw: float) -> tuple[float, ...]:
    return tuple(round(v, 3) for v in (*position, yaw))
