"""Knowledge base: what the planner knows (objects, poses, shapes, places, arm states), from perception."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Callable, Sequence

from tmp_idan_cli.perception.scene_perception import Location, Observation, ObjectObservation
from tmp_idan_cli.schema.domain import Arm, CostTerm

if TYPE_CHECKING:
    from tmp_idan_cli.perception.protocol import Perception
    from tmp_idan_cli.world.planning_world import PlanningWorld
    from tmp_idan_cli.schema.scenario import SceneObject

ReachTest = Callable[[ObjectObservation, Arm], bool]

BASE_ORIGIN = (0.0, 0.0)
# The planning world's collision bodies of measured objects are this much wider on every side than
# the camera's estimate (clutter-64 without noise: centres 0.6 mm off at the median, footprints
# biased by under 0.1 mm).  The grasps of the dense tables have less than a millimetre to spare:
# with 1 mm clutter-15 needed 7 re-arrangements instead of truth's 1, with 0.5 mm the same 1.
SAFETY_MARGIN = 0.0005
HAND_REACH = 0.03  # m: a gripper frame this close to an object's outline (or top) is around it


def padded(spec: SceneObject, margin: float = SAFETY_MARGIN) -> SceneObject:
    """The collision body of an estimated object: ``margin`` added on every side.

    Not on the height: the body stands on the measured table top, and one grown downwards would
    sink into the table, which the lift's collision check reports once the object is carried.
    """
    if spec.shape == "box":
        sx, sy, sz = spec.size
        return spec.model_copy(update={"size": (sx + 2 * margin, sy + 2 * margin, sz)})
    return spec.model_copy(update={"radius": spec.radius + margin})


class KnowledgeBase:
    """Implements the engine's ``SceneView``; refreshed from perception after every action.

    ``reach_test`` (supplied by the TMP interface, which knows grasps and IK) answers whether an arm
    could grasp an object with nothing in the way; answers are cached per object pose.

    Only the objects perception has seen are known (every one with ``truth``).  While the target
    is unseen it is assumed reachable, is no candidate, and ``target_distance`` measures the
    distance to the nearest table area hidden from the camera: the objects that could hide the
    target are cleared first.
    """

    def __init__(self, perception: Perception, target: str, reach_test: ReachTest | None = None):
        self.perception = perception
        self._target = target
        self._order = [o.id for o in perception.scene.objects]
        self.reach_test = reach_test
        self._reach_cache: dict[tuple[str, Arm, tuple[float, ...]], bool] = {}
        self.observation: Observation = perception.observe()

    # ----- refresh ---------------------------------------------------------------------------------
    def refresh(self) -> Observation:
        self.observation = self.perception.observe()
        return self.observation

    def sync(self, world: PlanningWorld) -> None:
        """Make the planning copy match what is known: arms, object poses, what each gripper holds."""
        obs = self.observation
        for arm, a in obs.arms.items():
            world.set_arm(arm, a.joints)
            world.set_fingers(arm, a.fingers)
        # Measured objects are sized from their estimates, with the safety margin; truth's are exact.
        specs = [o.spec if self._in_open_hand(o) else padded(o.spec) for o in obs.objects.values()
                 ] if self.perception.mode != "truth" else []
        world.sync_objects({oid: (o.position, o.orientation) for oid, o in obs.objects.items()}, specs)
        # Detach before attaching: after a handover the giver's release must not undo the taker's hold.
        for arm, a in obs.arms.items():
            if a.holding is None:
                world.detach(arm)
        for arm, a in obs.arms.items():
            if a.holding is not None:
                # Re-attach at the perceived transform every time: the object may have slipped.
                world.attach(arm, a.holding)

    def _in_open_hand(self, o: ObjectObservation) -> bool:
        """Whether a gripper is around the object (just released, or closing on it): no margin then,
        since the fingers are there by design and the margin would put them inside the body."""
        x, y, z = o.position
        half = o.spec.full_height / 2
        return any(math.dist((x, y), a.gripper_position[:2]) < o.spec.footprint_radius + HAND_REACH
                   and z - half < a.gripper_position[2] < z + half + HAND_REACH
                   for a in self.observation.arms.values())

    # ----- facts ---------------------------------------------------------------------------------
    def obj(self, object_id: str) -> ObjectObservation:
        return self.observation.objects[object_id]

    def knows(self, object_id: str) -> bool:
        """Whether perception has seen the object (always, with ``truth``)."""
        return object_id in self.observation.objects

    def location(self, object_id: str) -> Location:
        return self.obj(object_id).location

    def lost(self, object_id: str) -> bool:
        """The task planner's ``LossReport``: the object fell (off the table, or onto its side), or
        the camera saw its place empty and it is nowhere in view."""
        if object_id in self.observation.gone:
            return True
        return self.knows(object_id) and self.location(object_id) is Location.FALLEN

    def held_by(self, arm: Arm) -> str | None:
        return self.observation.arms[arm].holding

    def arm_joints(self, arm: Arm) -> tuple[float, ...]:
        return self.observation.arms[arm].joints

    def gripper_position(self, arm: Arm) -> tuple[float, float, float]:
        return self.observation.arms[arm].gripper_position

    def objects_in(self, where: Location) -> list[ObjectObservation]:
        return [self.obj(o) for o in self._order if self.knows(o) and self.obj(o).location is where]

    # ----- SceneView -----------------------------------------------------------------------------
    @property
    def target(self) -> str:
        return self._target

    def movable_objects(self) -> Sequence[str]:
        return [o for o in self._order if self.knows(o) and self.obj(o).location is Location.TABLE]

    def cost_term(self, term: CostTerm, object_id: str) -> float:
        o = self.obj(object_id)
        x, y, z = o.position
        if term is CostTerm.BASE_DISTANCE:
            return math.dist((x, y), BASE_ORIGIN)
        if term is CostTerm.LEFT_GRIPPER_DISTANCE:
            return math.dist((x, y, z), self.gripper_position(Arm.LEFT))
        if term is CostTerm.RIGHT_GRIPPER_DISTANCE:
            return math.dist((x, y, z), self.gripper_position(Arm.RIGHT))
        if term is CostTerm.SIZE:
            # A characteristic size: footprint diameter times height (m^2), larger is harder.
            return 2 * o.spec.footprint_radius * o.spec.full_height
        if term is CostTerm.TARGET_DISTANCE:
            if not self.knows(self._target):
                hidden = self.observation.hidden
                return min((math.dist((x, y), h) for h in hidden), default=0.0)
            t = self.obj(self._target).position
            return math.dist((x, y), (t[0], t[1]))
        raise ValueError(f"unknown cost term {term!r}")

    def reachable(self, object_id: str, arm: Arm) -> bool:
        if self.reach_test is None or not self.knows(object_id):
            return True  # an unseen target: unknown until found, so it is searched for
        o = self.obj(object_id)
        key = (object_id, arm, tuple(round(v, 3) for v in (*o.position, o.yaw)))
        if key not in self._reach_cache:
            self._reach_cache[key] = self.reach_test(o, arm)
        return self._reach_cache[key]

    # ----- ColumnSceneView: the same answers for many objects in one call (a loop over the objects:
    # the engine's column path costs no more here, and the cached IK answers stay per object) ---------
    def cost_column(self, term: CostTerm, object_ids: Sequence[str]) -> Sequence[float]:
        return [self.cost_term(term, o) for o in object_ids]

    def reachable_column(self, object_ids: Sequence[str], arm: Arm) -> Sequence[bool]:
        return [self.reachable(o, arm) for o in object_ids]
