"""TMP interface: one grasp motion swept through the table: the objects in its way, and whether it
runs into the table or the robot itself.

A sweep stands the arm at each densified configuration of the motion, the hand emptied and opened
as the pick opens it, touching the grasped object along the approach and carrying it along the
lift.  Two questions are asked there: which table objects are hit (or, along a descending
approach, nearer than the pick's clearance), and whether anything else is (the table, the robot:
no removal frees such a grasp; asked with the other arm at home, where the skills leave it).
Asked apart they cost two collision queries a configuration; ``checked_sweep`` answers both from
one where the other arm is clear of every object both at home and as it stands
(``apart_from_objects``), so that its place changes neither answer: on a 20-object columns table
the first decision's collision queries fell from 46.5 k to 23.8 k, its sets and boxes unchanged
(its 4,865 IK calls, half its CPU, are what is left).
"""

from __future__ import annotations

from contextlib import contextmanager, nullcontext
from dataclasses import dataclass
from typing import Iterator, Mapping, Sequence

import numpy as np

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.tmp_interface.motions import Config, MotionToolkit
from tmp_idan_cli.tmp_interface.pick import DESCENT_CLEARANCE
from tmp_idan_cli.tmp_interface.sweep_reuse import Box, HandState, Placement, Sweep, grown, stacked, touching
from tmp_idan_cli.world import baxter_model as bm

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


@dataclass(frozen=True)
class Table:
    """The table a round of sweeps is made on: every object's placement, those on the table, and
    what each arm's sweeps depend on besides its joints."""

    placements: Mapping[str, Placement]
    on_table: frozenset[str]
    hands: Mapping[Arm, HandState]


class GraspSweeper:
    """The collision queries of a motion on the planning world (state restored after each)."""

    def __init__(self, toolkit: MotionToolkit):
        self.tk = toolkit

    def in_the_way(self, object_id: str, m: GraspMotion, table: Table, only: Sequence[int] | None = None) -> Sweep:
        """The motion swept through the table (``only``: at those configurations, indices along the
        approach then the lift; the sweep returned then covers only them)."""
        world = self.tk.world
        found: set[str] = set()
        boxes: list[Box] = []
        owners: list[int] = []
        wanted = None if only is None else set(only)
        with world.saved(), self._hand_emptied(m):
            for lifting in (False, True):
                with self._stage(object_id, m, lifting) as (configurations, start, clearance):
                    for i, q in enumerate(configurations, start=start):
                        if wanted is None or i in wanted:
                            _, hits, parts = self._at(object_id, m, q, clearance, None)
                            found |= hits
                            boxes.extend(parts)
                            owners.extend([i] * len(parts))
        return _sweep(object_id, m, table, found, boxes, owners)

    def checked_sweep(self, object_id: str, m: GraspMotion, others: frozenset[int], table: Table, *,
                      lifting: bool) -> Sweep | None:
        """The approach's (``lifting``: the lift's) sweep, or ``None`` if it runs into the table or
        the robot (``others``: the bodies of the objects, which may be in the way): ``in_the_way``
        and ``clear_but_for_objects`` from one collision query per configuration, the other arm at
        home.  Only while ``apart_from_objects`` holds for the arm are its objects the sweep's."""
        world = self.tk.world
        found: set[str] = set()
        boxes: list[Box] = []
        owners: list[int] = []
        with world.saved(), self._hand_emptied(m):
            world.set_arm(m.arm.other, bm.home(m.arm.other))
            with self._stage(object_id, m, lifting) as (configurations, start, clearance):
                for i, q in enumerate(configurations, start=start):
                    valid, hits, parts = self._at(object_id, m, q, clearance, others)
                    if not valid:
                        return None
                    found |= hits
                    boxes.extend(parts)
                    owners.extend([i] * len(parts))
        return _sweep(object_id, m, table, found, boxes, owners)

    def clear_but_for_objects(self, object_id: str, m: GraspMotion, others: frozenset[int]) -> bool:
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

    def apart_from_objects(self) -> dict[Arm, bool]:
        """Per sweeping arm, whether ``checked_sweep`` finds the sweep's objects: the other arm holds
        nothing (a load moves with it) and its boxes, grown by the clearance, meet no object's box
        with it at home nor as it stands, so it hits and nears no object in either place.  The arms
        start at home, away from the table: both hold at a run's first decision."""
        world = self.tk.world
        objects = [world.object_box(o) for o in sorted(self.tk.kb.observation.objects)]

        def clear_of_objects(arm: Arm, q: Sequence[float]) -> bool:
            world.set_arm(arm, q)
            parts = stacked([grown(box, DESCENT_CLEARANCE) for box in world.moving_boxes(arm)])
            return not any(touching(parts, box).any() for box in objects)

        with world.saved():
            return {arm: arm.other not in world.held
                    and all(clear_of_objects(arm.other, q) for q in (world.arm_config(arm.other), bm.home(arm.other)))
                    for arm in Arm}

    def hand_states(self) -> dict[Arm, HandState]:
        """What each arm's sweeps depend on besides its joints (``sweep_reuse.HandState``)."""
        world = self.tk.world
        with world.saved():
            touched = frozenset(world.colliding_objects(Arm.LEFT, world.arm_config(Arm.LEFT)))  # as it stands
        held = world.held
        return {arm: HandState(tuple(round(v, 3) for v in (world.open_finger_values(arm) if arm in held
                                                             else world.finger_config(arm))), touched)
                for arm in Arm}

    # ----- one configuration ---------------------------------------------------------------------
    @contextmanager
    def _stage(self, object_id: str, m: GraspMotion, lifting: bool) -> Iterator[tuple[tuple[Config, ...], int, float]]:
        """The approach (the hand may touch the object, kept ``m.clearance`` from the others) or the
        lift (the object carried from the grasp): its configurations, the first one's index, the
        clearance."""
        world = self.tk.world
        if lifting:
            world.set_arm(m.arm, m.lift[0])
            world.attach(m.arm, object_id)
        with nullcontext() if lifting else world.touching_allowed(m.arm, object_id):
            yield (m.lift, len(m.approach), 0.0) if lifting else (m.approach, 0, m.clearance)

    def _at(self, object_id: str, m: GraspMotion, q: Config, clearance: float,
            others: frozenset[int] | None) -> tuple[bool, set[str], list[Box]]:
        """At ``q``: whether nothing but the objects is hit (``others``: their bodies; None: not
        asked), the objects hit or nearer than ``clearance``, and the moving parts' boxes (grown by
        the clearance, so that an object moved to within it is checked again)."""
        world = self.tk.world
        if others is None:
            valid, hits = True, world.colliding_objects(m.arm, q)
        else:
            valid, hits = world.validity_and_colliding_objects(m.arm, q, others)
        parts = world.moving_boxes(m.arm)
        if clearance > 0.0:  # (the approach's: the hand is empty, the arm stands at q)
            hits |= world.objects_within(m.arm, q, clearance, (object_id,), link_boxes=parts)
            parts = [grown(box, clearance) for box in parts]
        return valid, hits, parts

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


def _sweep(object_id: str, m: GraspMotion, table: Table, found: set[str], boxes: list[Box], owners: list[int]) -> Sweep:
    return Sweep(frozenset((found - {object_id}) & table.on_table), table.placements, table.hands[m.arm],
                 stacked(boxes), np.array(owners, dtype=int))
