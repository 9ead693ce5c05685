"""TMP interface: the blocking relation's geometry: which objects each grasp of an object passes through.

For an object, every arm's grasps with IK (the other objects ignored, the table and the robot not)
give a densified approach (pre-grasp → grasp, hand allowed to touch the object) and lift (object
carried).  The objects those configurations penetrate are the grasp's blocker set, the input of
``knowledge/blocking.py``.  IK is the expensive part and depends only on the object's pose, so the
motions are cached per object pose; the sets also depend on where the others stand, so they are
cached per configuration of the table.  Collision queries only: nothing is planned or executed.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Sequence

from tmp_idan_cli.motion.path_check import densify
from tmp_idan_cli.motion.protocol import resolution_of
from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.tmp_interface.grasps import GraspAccess, grasp_candidates
from tmp_idan_cli.tmp_interface.pick import grasp_plans
from tmp_idan_cli.tmp_interface.motions import Config, MotionToolkit, joint_distance

if TYPE_CHECKING:
    from tmp_idan_cli.world.transforms import Pose

GRASPS_PER_ARM = 12  # grasps per arm and object, nearest first: 8 left clutter-64's blockers cyclic
# IK dominates the cost: the straight moves get a waypoint every 3 cm (the pick's 1 cm, made for
# execution, is 3x the IK), joint-space densified between them; objects are >= 3 cm wide.
LINE_STEP = 0.03
LINE_MAX_JOINT_JUMP = 0.5  # rad between waypoints 3 cm apart: more means IK flipped branch


@dataclass(frozen=True)
class GraspMotion:
    """One way to take an object: the densified approach and lift of one arm's grasp."""

    arm: Arm
    kind: str
    approach: tuple[Config, ...]
    lift: tuple[Config, ...]


class GraspBlockerCache:
    """``blockers_of(object)``: per grasp of the object, the table objects in its way (cached)."""

    def __init__(self, toolkit: MotionToolkit, grasps_per_arm: int = GRASPS_PER_ARM):
        self.tk = toolkit
        self.grasps_per_arm = grasps_per_arm
        self._motions: dict[tuple[str, tuple[float, ...]], tuple[GraspMotion, ...]] = {}
        self._sets: dict[tuple[str, tuple[object, ...]], tuple[frozenset[str], ...]] = {}
        self._configuration: tuple[object, ...] = ()

    def begin(self) -> list[str]:
        """Read the current configuration (call before a round of queries); the objects on the table."""
        self.tk.refresh()
        objects = self.tk.kb.observation.objects
        self._configuration = tuple((oid, o.location.value, _rounded(o.position, o.yaw))
                                    for oid, o in sorted(objects.items()))
        if len(self._sets) > 4096:  # old configurations never come back often enough to keep
            self._sets.clear()
        return [oid for oid, o in sorted(objects.items()) if o.location is Location.TABLE]

    @property
    def configuration(self) -> tuple[object, ...]:
        """Where every object stood at the last ``begin()`` (rounded): the sets' cache key."""
        return self._configuration

    def blockers_of(self, object_id: str) -> tuple[frozenset[str], ...]:
        key = (object_id, self._configuration)
        if key not in self._sets:
            self._sets[key] = tuple(self._in_the_way(object_id, m) for m in self.motions(object_id))
        return self._sets[key]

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
                    found.append(GraspMotion(arm, gp.grasp.kind, tuple(densify(approach, step)),
                                             tuple(densify(lift, step))))
        return found

    def _in_the_way(self, object_id: str, m: GraspMotion) -> frozenset[str]:
        world = self.tk.world
        found: set[str] = set()
        with world.saved():
            with world.touching_allowed(m.arm, object_id):
                for q in m.approach:
                    found |= world.colliding_objects(m.arm, q)
            if m.arm not in world.held:
                world.set_arm(m.arm, m.lift[0])
                world.attach(m.arm, object_id)
                for q in m.lift:
                    found |= world.colliding_objects(m.arm, q)
        found.discard(object_id)
        return frozenset(found)


def cartesian_line(tk: MotionToolkit, arm: Arm, start_q: Config, start: Pose, end: Pose) -> list[Config] | None:
    """IK waypoints moving the gripper straight from ``start`` to ``end`` (as ``MotionToolkit.line``,
    coarser), unchecked for collisions: the blocker sets are what those checks would find."""
    return tk.waypoints(arm, start_q, start, end, step=LINE_STEP, max_jump=LINE_MAX_JOINT_JUMP)


def _rounded(position: Sequence[float], yaw: float) -> tuple[float, ...]:
    return tuple(round(v, 3) for v in (*position, yaw))
