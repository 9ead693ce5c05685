"""World backend: builds the static scene (ground, table, storage and goal stands, a shelf board) and the objects."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from tmp_idan_cli.robot.baxter import FLOOR_Z
from tmp_idan_cli.schema.scenario import Region, Scene, SceneObject, ShelfBoard

TABLE_RGBA = (0.75, 0.6, 0.45, 1.0)
STORAGE_RGBA = (0.3, 0.3, 0.35, 1.0)
GOAL_RGBA = (0.2, 0.65, 0.3, 1.0)
SHELF_RGBA = (0.55, 0.45, 0.35, 0.6)  # see-through enough to watch the hands beneath it


@dataclass
class SceneBodies:
    """Body ids of one built scene in one physics client."""

    ground: int
    table: int
    storage: int
    goal: int
    objects: dict[str, int] = field(default_factory=dict)
    shelf: int | None = None  # the shelf board over the table, when the scenario has a ceiling

    @property
    def fixtures(self) -> tuple[int, ...]:
        stands = (self.ground, self.table, self.storage, self.goal)
        return stands if self.shelf is None else (*stands, self.shelf)


def _stand(p, client: int, region: Region, color: tuple[float, ...], visuals: bool) -> int:  # type: ignore[no-untyped-def]
    """A box from the floor up to the region's top height: tables and pads are solid stands."""
    hz = (region.height - FLOOR_Z) / 2
    half = [region.size[0] / 2, region.size[1] / 2, hz]
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=color, physicsClientId=client) if visuals else -1
    return p.createMultiBody(0, col, vis, [region.center[0], region.center[1], FLOOR_Z + hz], physicsClientId=client)


def _shelf(p, client: int, board: ShelfBoard, visuals: bool) -> int:  # type: ignore[no-untyped-def]
    """The board as a static box floating over the table (its posts would only block the arms)."""
    half = [board.size[0] / 2, board.size[1] / 2, board.thickness / 2]
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
    vis = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=SHELF_RGBA, physicsClientId=client) if visuals else -1
    return p.createMultiBody(0, col, vis, [board.center[0], board.center[1], board.bottom + board.thickness / 2],
                             physicsClientId=client)


def object_pose(spec: SceneObject, table_height: float) -> tuple[list[float], tuple[float, ...]]:
    """The spec's pose standing on the table: its centre half its height above the top."""
    z = table_height + spec.full_height / 2
    return [spec.position[0], spec.position[1], z], (0.0, 0.0, math.sin(spec.yaw / 2), math.cos(spec.yaw / 2))


def create_object(p, client: int, spec: SceneObject, position, orientation, *, mass: float | None = None,  # type: ignore[no-untyped-def]
                  visuals: bool = True) -> int:
    """One cylinder or box; ``mass=None`` uses the spec's mass, 0 makes it static (planning copies)."""
    if spec.shape == "box" and spec.size:
        half = [s / 2 for s in spec.size]
        col = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client)
        vis = (p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=spec.rgba, physicsClientId=client)
               if visuals else -1)
    else:
        col = p.createCollisionShape(p.GEOM_CYLINDER, radius=spec.radius, height=spec.height, physicsClientId=client)
        vis = (p.createVisualShape(p.GEOM_CYLINDER, radius=spec.radius, length=spec.height,
                                   rgbaColor=spec.rgba, physicsClientId=client) if visuals else -1)
    m = spec.mass if mass is None else mass
    body = p.createMultiBody(m, col, vis, position, orientation, physicsClientId=client)
    if m > 0:
        # Friction high enough for the fingers to hold it while the fixed attachment is created.
        p.changeDynamics(body, -1, lateralFriction=1.0, spinningFriction=0.002, rollingFriction=0.0005,
                         physicsClientId=client)
    return body


def build_scene(p, client: int, scene: Scene, *, dynamic_objects: bool, visuals: bool) -> SceneBodies:  # type: ignore[no-untyped-def]
    """Ground plane, stands and every object of ``scene`` at its initial pose."""
    plane = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client)
    ground = p.createMultiBody(0, plane, -1, [0, 0, FLOOR_Z], physicsClientId=client)
    bodies = SceneBodies(
        ground=ground,
        table=_stand(p, client, scene.table, TABLE_RGBA, visuals),
        storage=_stand(p, client, scene.storage, STORAGE_RGBA, visuals),
        goal=_stand(p, client, scene.goal, GOAL_RGBA, visuals),
    )
    if scene.shelf_board is not None:
        bodies.shelf = _shelf(p, client, scene.shelf_board, visuals)
    for fixture in bodies.fixtures:
        p.changeDynamics(fixture, -1, lateralFriction=1.0, physicsClientId=client)
    for spec in scene.objects:
        pos, orn = object_pose(spec, scene.table.height)
        bodies.objects[spec.id] = create_object(p, client, spec, pos, orn, mass=None if dynamic_objects else 0.0,
                                                visuals=visuals)
    return bodies


def yaw_of(quaternion: tuple[float, ...]) -> float:
    """Heading of a quaternion (x, y, z, w) about the world z axis."""
    x, y, z, w = quaternion
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
