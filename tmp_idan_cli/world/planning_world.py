"""World backend: the planning copy of the scene, a fast collision model the motion planner queries."""

from __future__ import annotations

import contextlib
from dataclasses import dataclass
from typing import Callable, Iterable, Iterator, Sequence

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Box, Scene, SceneObject
from tmp_idan_cli.world import baxter_model as bm
from tmp_idan_cli.world.client_queries import ClientQueries
from tmp_idan_cli.world.quiet import import_pybullet, quiet
from tmp_idan_cli.world.scene_builder import SceneBodies, build_scene, create_object

from tmp_idan_cli.world.transforms import Pose

PENETRATION_TOLERANCE = 1e-3  # contacts shallower than this are resting contacts, not collisions
HELD_MASS = 0.1  # two mass-0 bodies never report contacts: a carried object needs some mass


def _dimensions(spec: SceneObject) -> tuple[object, ...]:
    return (spec.shape, spec.size) if isinstance(spec, Box) else (spec.shape, spec.radius, spec.height)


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

    def __init__(self, scene: Scene):
        self.p = p = import_pybullet()
        with quiet():
            self.client = p.connect(p.DIRECT)
            self.robot = p.loadURDF(str(bm.urdf_path()), useFixedBase=True,
                                    flags=p.URDF_USE_SELF_COLLISION | p.URDF_IGNORE_VISUAL_SHAPES,
                                    physicsClientId=self.client)
        self.ix = bm.read_indices(p, self.client, self.robot)
        self.specs: dict[str, SceneObject] = {o.id: o for o in scene.objects}
        self.bodies: SceneBodies = build_scene(p, self.client, scene, dynamic_objects=False, visuals=False)
        self._object_of_body = {b: oid for oid, b in self.bodies.objects.items()}
        self._held: dict[Arm, _Held] = {}
        self._arm_joints = {arm: list(self.ix.arm_joints(arm)) for arm in Arm}
        # One record per open ``saved()`` block: what it must restore, read just before the block
        # first changes it (joints, object poses).  A probe moves one arm and a few objects of 64,
        # and reading and restoring all of them on every probe cost 9 % of a dense run.
        self._saves: list[dict[object, object]] = []
        self._shaped_links_of: dict[Arm, tuple[int, ...]] = {}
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

    def _changing(self, key: tuple[str, object], read: Callable[[], object]) -> None:
        """Record ``key``'s current value in every open ``saved()`` block that has not yet got it."""
        for record in self._saves:
            if key not in record:
                record[key] = read()

    def set_arm(self, arm: Arm, q: Sequence[float]) -> None:
        if self._saves:
            self._changing(("arm", arm), lambda: self.arm_config(arm))
        self.p.resetJointStatesMultiDof(self.robot, self._arm_joints[arm], [[float(v)] for v in q],
                                        physicsClientId=self.client)

    def set_fingers(self, arm: Arm, values: Sequence[float]) -> None:
        if self._saves:
            self._changing(("fingers", arm), lambda: self.finger_config(arm))
        self.p.resetJointStatesMultiDof(self.robot, list(self.ix.finger_joints(arm)), [[float(v)] for v in values],
                                        physicsClientId=self.client)

    def open_fingers(self, arm: Arm) -> None:
        self.set_fingers(arm, self.open_finger_values(arm))

    def open_finger_values(self, arm: Arm) -> tuple[float, float]:
        a, b = self.ix.finger_joints(arm)
        return (self.ix.upper[a], self.ix.lower[b])

    def finger_config(self, arm: Arm) -> tuple[float, ...]:
        states = self.p.getJointStates(self.robot, list(self.ix.finger_joints(arm)), physicsClientId=self.client)
        return tuple(s[0] for s in states)

    def set_object_pose(self, object_id: str, pose: Pose) -> None:
        if self._saves:
            self._changing(("object", object_id), lambda: self.object_pose(object_id))
        self.p.resetBasePositionAndOrientation(self.bodies.objects[object_id], pose[0], pose[1],
                                               physicsClientId=self.client)

    def sync_objects(self, poses: dict[str, Pose], specs: Iterable[SceneObject] = ()) -> None:
        """Put every known object at its perceived pose; objects not listed are parked far away."""
        held = {h.object_id for h in self._held.values()}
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
            self.set_object_pose(oid, poses.get(oid, ((0.0, 0.0, -20.0 - body), (0.0, 0.0, 0.0, 1.0))))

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
            g_pos, g_orn = self.gripper_pose(arm)
            pos, orn = p.multiplyTransforms(g_pos, g_orn, *h.grip_to_object)
            if self._saves:
                self._changing(("object", h.object_id), lambda: self.object_pose(h.object_id))
            p.resetBasePositionAndOrientation(h.body, pos, orn, physicsClientId=c)

    @contextlib.contextmanager
    def saved(self) -> Iterator[None]:
        """Restore joints, object poses and attachments after a what-if probe (like a WorldSaver).

        Only what the probe changed is restored: each value is recorded as the probe first changes it.
        """
        record: dict[object, object] = {}
        held = dict(self._held)
        self._saves.append(record)
        try:
            yield
        finally:
            self._saves.pop()  # blocks nest, so this one is the innermost
            for arm in Arm:
                if arm in self._held and self._held[arm] is not held.get(arm):
                    self.detach(arm)
            for arm, h in held.items():
                if self._held.get(arm) is not h:
                    self.attach(arm, h.object_id)
                    self._held[arm] = h  # keep the original transform exactly
            # Written directly, not through the setters: an enclosing block either recorded the
            # value already or, not having seen it change, holds it as it is restored to here.
            p, c = self.p, self.client
            for (kind, which), value in record.items():
                if kind == "arm":
                    p.resetJointStatesMultiDof(self.robot, self._arm_joints[which], [[float(v)] for v in value],
                                               physicsClientId=c)
                elif kind == "fingers":
                    p.resetJointStatesMultiDof(self.robot, list(self.ix.finger_joints(which)),
                                               [[float(v)] for v in value], physicsClientId=c)
                elif which in self.bodies.objects:
                    p.resetBasePositionAndOrientation(self.bodies.objects[which], value[0], value[1],
                                                      physicsClientId=c)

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
        return _only_ignored(self.contacts_at(arm, q), ignored)

    def colliding_objects(self, arm: Arm, q: Sequence[float]) -> set[str]:
        """Objects the robot or its load penetrates with the arm at ``q`` (for blocker analysis)."""
        return self._objects_in(self.contacts_at(arm, q))

    def validity_and_colliding_objects(self, arm: Arm, q: Sequence[float],
                                       ignored: frozenset[int] = frozenset()) -> tuple[bool, set[str]]:
        """``is_valid(arm, q, ignored)`` and ``colliding_objects(arm, q)`` from one collision query."""
        contacts = self.contacts_at(arm, q)
        return _only_ignored(contacts, ignored), self._objects_in(contacts)

    def _objects_in(self, contacts: list[tuple]) -> set[str]:  # type: ignore[type-arg]
        found: set[str] = set()
        held_bodies = {h.body for h in self._held.values()}
        for cp in contacts:
            a, b = cp[1], cp[2]
            for mine, other in ((a, b), (b, a)):
                if (mine == self.robot or mine in held_bodies) and other in self._object_of_body and other not in held_bodies:
                    found.add(self._object_of_body[other])
        return found

    def moving_boxes(self, arm: Arm) -> list[tuple[Sequence[float], Sequence[float]]]:
        """The boxes of the arm's links and of what it carries, as they stand (for sweep reuse)."""
        p, c = self.p, self.client
        boxes = [p.getAABB(self.robot, link, physicsClientId=c) for link in self._shaped_links(arm)]
        held = self._held.get(arm)
        if held is not None:
            boxes.append(p.getAABB(held.body, physicsClientId=c))
        return boxes

    def object_box(self, object_id: str) -> tuple[Sequence[float], Sequence[float]]:
        return self.p.getAABB(self.bodies.objects[object_id], physicsClientId=self.client)

    def _shaped_links(self, arm: Arm) -> tuple[int, ...]:
        """The links the arm's joints move that have a collision shape (read once)."""
        if arm not in self._shaped_links_of:
            moved = {self.ix.arm_joints(arm)[0]}
            for link in sorted(self.ix.parent_link):  # a child's index is above its parent's
                if self.ix.parent_link[link] in moved:
                    moved.add(link)
            self._shaped_links_of[arm] = tuple(
                link for link in sorted(moved)
                if self.p.getCollisionShapeData(self.robot, link, physicsClientId=self.client))
        return self._shaped_links_of[arm]

    def touched_by_hand(self, arm: Arm, q: Sequence[float]) -> set[str] | None:
        """The objects only the arm's hand (gripper and fingers) penetrates at ``q``; None if any
        other part of the robot, or a carried object, collides there (no allowance would free it)."""
        hand = self.ix.hand_links(arm)
        touched: set[str] = set()
        for cp in self.contacts_at(arm, q):
            a, b, link_a, link_b = cp[1], cp[2], cp[3], cp[4]
            mine, link, other = (a, link_a, b) if a == self.robot else (b, link_b, a)
            if mine != self.robot or link not in hand or other not in self._object_of_body:
                return None
            touched.add(self._object_of_body[other])
        return touched

    def objects_within(self, arm: Arm, q: Sequence[float], distance: float, exclude: Iterable[str] = (),
                       *, link_boxes: Sequence[tuple[Sequence[float], Sequence[float]]] | None = None) -> set[str]:
        """Objects the arm comes closer to than ``distance`` at ``q`` (a clearance check).

        ``getClosestPoints`` costs about a millisecond an object, so only the objects whose bounding
        boxes overlap the arm's links' (grown by ``distance``) are asked.  ``link_boxes``: those
        boxes read already (``moving_boxes`` of an empty hand) with the arm standing at ``q``.
        """
        p, c = self.p, self.client
        if link_boxes is None:
            self.set_arm(arm, q)
            link_boxes = [p.getAABB(self.robot, link, physicsClientId=c) for link in self._shaped_links(arm)]
        skip = self.object_bodies(exclude)
        candidates: set[int] = set()
        for box in link_boxes:
            candidates |= self._objects_near_box(box, distance, skip)
        return {self._object_of_body[b] for b in candidates
                if p.getClosestPoints(self.robot, b, distance, physicsClientId=c)}

    def near_the_load(self, arm: Arm, q: Sequence[float], distance: float) -> frozenset[int]:
        """Bodies of the objects closer than ``distance`` to what the arm carries at ``q`` (none if
        it carries nothing); as ``objects_within``, only those whose bounding boxes come that near are asked."""
        if arm not in self._held:
            return frozenset()
        self.set_arm(arm, q)
        self._carry()
        return self.near_the_load_as_it_stands(arm, distance)

    def near_the_load_as_it_stands(self, arm: Arm, distance: float) -> frozenset[int]:
        """``near_the_load`` with the arm and its load where they already are (after ``is_valid``
        at the same configuration: a motion's checks do not move the arm twice)."""
        held = self._held.get(arm)
        if held is None:
            return frozenset()
        p, c = self.p, self.client
        loads = frozenset(h.body for h in self._held.values())
        candidates = self._objects_near_box(p.getAABB(held.body, physicsClientId=c), distance, loads)
        return frozenset(b for b in candidates if p.getClosestPoints(held.body, b, distance, physicsClientId=c))

    def _objects_near_box(self, box: tuple[Sequence[float], Sequence[float]], distance: float,
                          skip: frozenset[int]) -> set[int]:
        """Bodies of the objects (but ``skip``) whose bounding boxes come within ``distance`` of ``box``."""
        lo, hi = box
        grown = ([v - distance for v in lo], [v + distance for v in hi])
        return {body for body, _ in self.p.getOverlappingObjects(*grown, physicsClientId=self.client) or ()
                if body in self._object_of_body and body not in skip}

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
        self.load_clearance = 0.0  # what the arm carries keeps this far from other objects (0: touching is enough)
        self._load_may_near: frozenset[int] = frozenset()

    def keep_load_clear(self, distance: float, except_bodies: frozenset[int] = frozenset()) -> None:
        """Valid states keep the carried object ``distance`` from every object but ``except_bodies``."""
        self.load_clearance, self._load_may_near = distance, except_bodies | self.ignored

    @property
    def dimension(self) -> int:
        return len(self.lower)

    def is_valid(self, q: Sequence[float]) -> bool:
        self.checks += 1
        if not self.world.is_valid(self.arm, q, self.ignored):
            return False
        # is_valid left the arm at q and its load carried there
        return (not self.load_clearance
                or self.world.near_the_load_as_it_stands(self.arm, self.load_clearance) <= self._load_may_near)


def _only_ignored(contacts: list[tuple], ignored: frozenset[int]) -> bool:  # type: ignore[type-arg]
    """Whether every contact involves an ignored body: what "valid" means for a configuration."""
    return all(cp[1] in ignored or cp[2] in ignored for cp in contacts)
