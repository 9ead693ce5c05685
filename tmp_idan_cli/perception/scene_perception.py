"""Scene perception: reads object identities, poses, shapes, locations and the arms' state from the simulator."""

from __future__ import annotations

import math
from dataclasses import dataclass
from enum import Enum
from typing import TYPE_CHECKING

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Region, Scene, SceneObject
from tmp_idan_cli.world.scene_builder import yaw_of

if TYPE_CHECKING:
    from tmp_idan_cli.world.simulation import Simulation

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]

UPRIGHT_TOLERANCE = 0.35  # rad of tilt before an object counts as knocked over
SUPPORT_TOLERANCE = 0.015  # m between an object's base and its supporting surface


class Location(str, Enum):
    TABLE = "table"
    STORAGE = "storage"
    GOAL = "goal"
    HELD = "held"
    FALLEN = "fallen"  # below the table top, or lying on its side
    ELSEWHERE = "elsewhere"  # resting somewhere unexpected (on another object, off a region's edge)


@dataclass(frozen=True)
class ObjectObservation:
    spec: SceneObject  # id, shape and dimensions (perception recognises the object by its id)
    position: Vec3
    orientation: Quat
    yaw: float
    tilt: float  # angle between the object's axis and the vertical
    location: Location
    held_by: Arm | None = None

    @property
    def id(self) -> str:
        return self.spec.id


@dataclass(frozen=True)
class ArmObservation:
    joints: tuple[float, ...]
    gripper_position: Vec3
    gripper_orientation: Quat
    fingers: tuple[float, float]
    holding: str | None


@dataclass(frozen=True)
class Observation:
    objects: dict[str, ObjectObservation]  # the objects known: every one for truth, those seen for the camera
    arms: dict[Arm, ArmObservation]
    # Table points (x, y) hidden from the camera where an unseen object could stand (camera only).
    hidden: tuple[tuple[float, float], ...] = ()
    # Objects seen before whose places the camera has since seen empty: where they are is unknown
    # (camera only; the truth knows where every object is).
    gone: frozenset[str] = frozenset()


def _tilt(q: Quat) -> float:
    x, y, _, _ = q
    # z-axis of the rotation: its z component is 1 - 2(x^2 + y^2).
    return math.acos(max(-1.0, min(1.0, 1 - 2 * (x * x + y * y))))


def _rests_on(region: Region, spec: SceneObject, pos: Vec3) -> bool:
    base = pos[2] - spec.full_height / 2
    return region.contains(pos[0], pos[1]) and abs(base - region.height) < SUPPORT_TOLERANCE


class ScenePerception:
    """Answers what the simulator shows whenever asked: no state is kept between calls.

    The ``truth`` perception (the default): ids, shapes, sizes and poses straight from the
    simulator and the scenario, every object known from the start, hidden or not.
    """

    mode = "truth"

    def __init__(self, sim: Simulation, scene: Scene):
        self.sim = sim
        self.scene = scene
        self.specs = {o.id: o for o in scene.objects}

    def classify(self, spec: SceneObject, pos: Vec3, orn: Quat, held_by: Arm | None) -> Location:
        if held_by is not None:
            return Location.HELD
        scene = self.scene
        if pos[2] < scene.table.height - 0.005 or _tilt(orn) > UPRIGHT_TOLERANCE:
            return Location.FALLEN
        # Storage and goal first: a region may overlap the table's footprint.
        for region, where in ((scene.goal, Location.GOAL), (scene.storage, Location.STORAGE),
                              (scene.table, Location.TABLE)):
            if _rests_on(region, spec, pos):
                return where
        return Location.ELSEWHERE

    def observe_object(self, object_id: str) -> ObjectObservation:
        spec = self.specs[object_id]
        pos, orn = self.sim.object_pose(object_id)
        held_by = next((arm for arm in Arm if self.sim.holding(arm) == object_id), None)
        return ObjectObservation(spec, pos, orn, yaw_of(orn), _tilt(orn), self.classify(spec, pos, orn, held_by),
                                 held_by)

    def observe_arm(self, arm: Arm) -> ArmObservation:
        pos, orn = self.sim.gripper_pose(arm)
        return ArmObservation(self.sim.arm_config(arm), pos, orn, self.sim.finger_positions(arm), self.sim.holding(arm))

    def quality(self) -> dict[str, object]:
        return {"mode": self.mode}

    def close(self) -> None:
        pass

    def observe(self) -> Observation:
        return Observation(
            objects={oid: self.observe_object(oid) for oid in self.specs},
            arms={arm: self.observe_arm(arm) for arm in Arm},
        )
