"""World backend: the planning copy of the scene, a fast collision model the motion planner queries."""

from __future__ import annotations

import contextlib
from dataclasses import dataclass
from typing import Iterable, Iterator, Sequence

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.world import baxter_model as bm
from tmp_idan_cli.world.client_queries import ClientQueries
from tmp_idan_cli.world.quiet import import_pybullet, quiet
from tmp_idan_cli.world.scene_builder import SceneBodies, build_scene, create_object
from tmp_idan_cli.world.specs import ObjectSpec, SceneSpec

from tmp_idan_cli.world.transforms import Pose

PENETRATION_TOLERANCE = 1e-3  # contacts shallower than this are resting contacts, not collisions
HELD_MASS = 0.1  # two mass-0 bodies never report contacts: a carried object needs some mass


def _dimensions(spec: ObjectSpec) -> tuple[object, ...]:
    return (spec.shape, spec.radius, spec.height, spec.size)


@dataclass
class _Held:
    object_id: str
    body: int
    grip_to_object: Pose


class PlanningWorld(ClientQueries):
    """A DIRECT client with a self-colliding, visual-free Baxter and static copies of the objects.

    The state here (joint values, object poses, what is held) is a model synced from the knowledge
    base; what-if probes run inside ``saved()`` so they never leak into the next query.
    """

    def __init__(self, scene: SceneSpec):
        self.p = p = import_pybullet()
        with quiet():
            self.client = p.connect(p.DIRECT)
            self.robot = p.loadURDF(str(bm.urdf_path()), useFixedBase=True,
                                    flags=p.URDF_USE_SELF_COLLISION | p.URDF_IGNORE_VISUAL_SHAPES,
                                    physicsClientId=self.client)
        self.ix = bm.read_indices(p, self.client, self.robot)
        self.specs: dict[str, ObjectSpec] = {o.id: o for o in scene.objects}
        self.bodies: SceneBodies = build_scene(p, self.client, scene, dynamic_objects=False, visuals=False)
        self._object_of_body = {b: oid for oid, b in self.bodies.objects.items()}
        self._held: dict[Arm, _Held] = {}
        # Inside saved(): each object's pose before its first move there, restored on exit.  Reading
        # and resetting all 64 objects' poses in every probe (each IK solve is one) cost a third of
        # a blocker decision; a probe moves at most the carried object.
        self._moved: list[dict[str, Pose]] = []
        self._arm_joints = {arm: list(self.ix.arm_joints(arm)) for arm in Arm}
        for arm in Arm:
            self.set_arm(arm, bm.home(arm))
            self.open_fingers(arm)
        self._disable_never_colliding_pairs()

    # ----- setup -----------------------------------------------------------------------------------
    def _disable_never_colliding_pairs(self) -> None:
        """Switch off adjacent links, the SRDF's pairs, and whatever touches in the home pose."""
        p, c, r = self.p, self.client, self.robot
        pairs: set[tuple[int, int]] = set()
        for child, parent in self.ix.parent_link.items():
            pairs.add((child, parent))
        for name_a, name_b in bm.srdf_disabled_pairs():
            if name_a in self.ix.link_index and name_b in self.ix.link_index:
                pairs.add((self.ix.link_index[name_a], self.ix.link_index[name_b]))
        for a, b in pairs:
            p.setCollisionFilterPair(r, r, a, b, 0, physicsClientId=c)
        for contact in self._raw_contacts():
            _, body_a, body_b, link_a, link_b = contact[:5]
            if body_a == r and body_b == r:
                p.setCollisionFilterPair(r, r, link_a, link_b, 0, physicsClientId=c)
            elif r in (body_a, body_b):
                # The pedestal stands on the floor: robot-fixture touches at home are structural.
                other, link, other_link = (body_b, link_a, link_b) if body_a == r else (body_a, link_b, link_a)
                p.setCollisionFilterPair(r, other, link, other_link, 0, physicsClientId=c)

    def close(self) -> None:
        with contextlib.suppress(Exception):
            self.p.disconnect(physicsClientId=self.client)

    # ----- state -----------------------------------------------------------------------------------
    def arm_limits(self, arm: Arm) -> tuple[tuple[float, ...], tuple[float, ...]]:
        return self.ix.arm_limits(arm)

    def set_arm(self, arm: Arm, q: Sequence[float]) -> None:
        self.p.resetJointStatesMultiDof(self.robot, self._arm_joints[arm], [[float(v)] for v in q],
                                        physicsClientId=self.client)

    def set_fingers(self, arm: Arm, values: Sequence[float]) -> None:
        self.p.resetJointStatesMultiDof(self.robot, list(self.ix.finger_joints(arm)), [[float(v)] for v in values],
                                        physicsClientId=self.client)

    def open_fingers(self, arm: Arm) -> None:
        a, b = self.ix.finger_joints(arm)
        self.set_fingers(arm, (self.ix.upper[a], self.ix.lower[b]))

    def set_object_pose(self, object_id: str, pose: Pose) -> None:
        self._remember(object_id)
        self.p.resetBasePositionAndOrientation(self.bodies.objects[object_id], pose[0], pose[1],
                                               physicsClientId=self.client)

    def _remember(self, object_id: str) -> None:
        """Note the object's pose before it moves inside a probe, once per probe level."""
        if self._moved and object_id not in self._moved[-1] and object_id in self.bodies.objects:
            self._moved[-1][object_id] = self.object_pose(object_id)

    def sync_objects(self, poses: dict[str, Pose], specs: Iterable[ObjectSpec] = ()) -> None:
        """Put every known object at its perceived pose; objects not listed are parked far away."""
        held = {h.object_id for h in self._held.values()}
        for oid in self.bodies.objects:
            self._remember(oid)
        for spec in specs:
            known = self.specs.get(spec.id)
            resized = known is not None and _dimensions(known) != _dimensions(spec) and spec.id not in held
            if resized:  # a measured object's size estimate improved: rebuild its body
                body = self.bodies.objects.pop(spec.id)
                del self._object_of_body[body]
                self.p.removeBody(body, physicsClientId=self.client)
            if spec.id not in self.bodies.objects:
                body = create_object(self.p, self.client, spec, [0, 0, -20], (0, 0, 0, 1), mass=0.0, visuals=False)
                self.bodies.objects[spec.id] = body
                self._object_of_body[body] = spec.id
            if resized or known is None:
                self.specs[spec.id] = spec
        for oid, body in self.bodies.objects.items():
            pos, orn = poses.get(oid, ((0.0, 0.0, -20.0 - body), (0.0, 0.0, 0.0, 1.0)))
            self.p.resetBasePositionAndOrientation(body, pos, orn, physicsClientId=self.client)

    @property
    def held(self) -> dict[Arm, str]:
        return {arm: h.object_id for arm, h in self._held.items()}

    def attach(self, arm: Arm, object_id: str) -> None:
        """Carry the object with the gripper from now on, at the transform they have right now."""
        p, c = self.p, self.client
        self.detach(arm)
        body = self.bodies.objects[object_id]
        self._held[arm] = _Held(object_id, body, self.object_in_gripper_frame(arm, object_id))
        p.changeDynamics(body, -1, mass=HELD_MASS, physicsClientId=c)
        for link in self.ix.hand_links(arm):
            p.setCollisionFilterPair(self.robot, body, link, -1, 0, physicsClientId=c)

    def grip_to_object(self, arm: Arm) -> Pose:
        return self._held[arm].grip_to_object

    def detach(self, arm: Arm) -> None:
        held = self._held.pop(arm, None)
        if held is None:
            return
        self.p.changeDynamics(held.body, -1, mass=0.0, physicsClientId=self.client)
        for link in self.ix.hand_links(arm):
            self.p.setCollisionFilterPair(self.robot, held.body, link, -1, 1, physicsClientId=self.client)

    def _carry(self) -> None:
        p, c = self.p, self.client
        for arm, h in self._held.items():
            self._remember(h.object_id)
            g_pos, g_orn = self.gripper_pose(arm)
            pos, orn = p.multiplyTransforms(g_pos, g_orn, *h.grip_to_object)
            p.resetBasePositionAndOrientation(h.body, pos, orn, physicsClientId=c)

    @contextlib.contextmanager
    def saved(self) -> Iterator[None]:
        """Restore joints, object poses and attachments after a what-if probe (like a WorldSaver)."""
        arms = {arm: self.arm_config(arm) for arm in Arm}
        fingers = {arm: tuple(s[0] for s in self.p.getJointStates(self.robot, list(self.ix.finger_joints(arm)),
                                                                 physicsClientId=self.client)) for arm in Arm}
        held = dict(self._held)
        self._moved.append({})
        try:
            yield
        finally:
            poses = self._moved.pop()
            for arm in Arm:
                if arm in self._held and self._held[arm] is not held.get(arm):
                    self.detach(arm)
            for arm, h in held.items():
                if self._held.get(arm) is not h:
                    self.attach(arm, h.object_id)
                    self._held[arm] = h  # keep the original transform exactly
            for arm, q in arms.items():
                self.set_arm(arm, q)
                self.set_fingers(arm, fingers[arm])
            for oid, pose in poses.items():  # back where the enclosing probe (if any) found them
                if oid in self.bodies.objects:
                    self.p.resetBasePositionAndOrientation(self.bodies.objects[oid], pose[0], pose[1],
                                                           physicsClientId=self.client)

    @contextlib.contextmanager
    def touching_allowed(self, arm: Arm, object_id: str) -> Iterator[None]:
        """Let the arm's hand touch one object (a grasp closes around it) for the duration."""
        p, c, body = self.p, self.client, self.bodies.objects[object_id]
        links = self.ix.hand_links(arm)
        for link in links:
            p.setCollisionFilterPair(self.robot, body, link, -1, 0, physicsClientId=c)
        try:
            yield
        finally:
            held = self._held.get(arm)
            if held is None or held.body != body:
                for link in links:
                    p.setCollisionFilterPair(self.robot, body, link, -1, 1, physicsClientId=c)

    # ----- collision queries -------------------------------------------------------------------
    def _raw_contacts(self) -> list[tuple]:  # type: ignore[type-arg]
        self.p.performCollisionDetection(physicsClientId=self.client)
        return [cp for cp in self.p.getContactPoints(physicsClientId=self.client) if cp[8] < -PENETRATION_TOLERANCE]

    def contacts_at(self, arm: Arm, q: Sequence[float]) -> list[tuple]:  # type: ignore[type-arg]
        self.set_arm(arm, q)
        if self._held:
            self._carry()
        return self._raw_contacts()

    def is_valid(self, arm: Arm, q: Sequence[float], ignored: frozenset[int] = frozenset()) -> bool:
        """Whether the robot (and what it carries) is free of collisions with the arm at ``q``."""
        for cp in self.contacts_at(arm, q):
            if cp[1] not in ignored and cp[2] not in ignored:
                return False
        return True

    def colliding_objects(self, arm: Arm, q: Sequence[float]) -> set[str]:
        """Objects the robot or its load penetrates with the arm at ``q`` (for blocker analysis)."""
        found: set[str] = set()
        held_bodies = {h.body for h in self._held.values()}
        for cp in self.contacts_at(arm, q):
            a, b = cp[1], cp[2]
            for mine, other in ((a, b), (b, a)):
                if (mine == self.robot or mine in held_bodies) and other in self._object_of_body and other not in held_bodies:
                    found.add(self._object_of_body[other])
        return found

    def object_bodies(self, object_ids: Iterable[str]) -> frozenset[int]:
        return frozenset(self.bodies.objects[o] for o in object_ids if o in self.bodies.objects)

    def space(self, arm: Arm, ignored_objects: Iterable[str] = ()) -> "ArmSpace":
        return ArmSpace(self, arm, self.object_bodies(ignored_objects))


class ArmSpace:
    """The motion planner's ``ConfigurationSpace`` for one arm: 7 joints, their limits, validity."""

    def __init__(self, world: PlanningWorld, arm: Arm, ignored: frozenset[int] = frozenset()):
        self.world, self.arm, self.ignored = world, arm, ignored
        self.lower, self.upper = world.arm_limits(arm)
        self.checks = 0

    @property
    def dimension(self) -> int:
        return len(self.lower)

    def is_valid(self, q: Sequence[float]) -> bool:
        self.checks += 1
        return self.world.is_valid(self.arm, q, self.ignored)
