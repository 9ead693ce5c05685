"""TMP interface: where a held object may go: free storage slots on a fixed grid, the goal pose, and
buffer spots on free table away from the target."""

from __future__ import annotations

import math
from typing import Iterable

from tmp_idan_cli.schema.scenario import Region, SceneObject
from tmp_idan_cli.world.transforms import Pose, Quat, Vec3, compose, invert, quat_mul, yaw_quat

SLOT_PITCH = 0.055  # centre-to-centre spacing of storage slots: 42 in the default storage
SLOT_CLEARANCE = 0.004  # between footprints in neighbouring slots (two 3.5 cm boxes fit side by side)
DROP_CLEARANCE = 0.004  # the object is released this far above the surface
PRE_PLACE_HEIGHT = 0.18  # descend straight down from above every object top (0.14 m) nearby
EDGE_MARGIN = 0.03
# Turning the hand about the vertical keeps an upright object upright: try these turns in order.
PLACE_TURNS = (0.0, math.pi / 4, -math.pi / 4, math.pi / 2, -math.pi / 2, 3 * math.pi / 4, -3 * math.pi / 4, math.pi)


def storage_slots(region: Region) -> list[tuple[float, float]]:
    """A deterministic grid over the region, the row farthest from the robot first (then by |y|).

    Back to front because an object held from the side (after a handover) is set down with the
    hand horizontal on the robot's side of it: the slots nearer the robot must still be empty.
    """
    # The epsilon keeps a size that is a whole number of pitches from flooring one short.
    nx = max(1, int((region.size[0] - 2 * EDGE_MARGIN) / SLOT_PITCH + 1e-6) + 1)
    ny = max(1, int((region.size[1] - 2 * EDGE_MARGIN) / SLOT_PITCH + 1e-6) + 1)
    x0 = region.center[0] - (nx - 1) * SLOT_PITCH / 2
    y0 = region.center[1] - (ny - 1) * SLOT_PITCH / 2
    slots = [(x0 + i * SLOT_PITCH, y0 + j * SLOT_PITCH) for i in range(nx) for j in range(ny)]
    return sorted(slots, key=lambda s: (-round(s[0], 4), round(abs(s[1]), 4)))


def free_slots(region: Region, occupied: Iterable[tuple[float, float, float]], radius: float,
               *, beside: Region | None = None) -> list[tuple[float, float]]:
    """Slots no object (given as x, y, footprint radius) overlaps once ``radius`` is placed there.

    Least crowded first (fewest stored objects within one and a half pitches), then in grid
    order: a hand setting an object down beside a neighbour 6 cm away can knock it over, so the
    storage fills every other slot before it packs them.  Given the table (``beside``) and a
    storage that lies beside it (their x ranges overlap), the storage's line nearest the robot's
    middle (least |y|) comes last of all: a side grasp on the table's near half hangs the forearm
    over it (side-only-64, 30 objects stored: a box in that line was all that stood in the way of
    the target's one grasp).  A table that begins beyond the storage (shelf-30) hangs no forearm
    there, and its storage keeps the crowding order: with that line last, shelf-30 stored
    elsewhere, grasps later in the run went otherwise and it ended at its depth limit.
    """
    occ = list(occupied)
    grid = storage_slots(region)
    free = [s for s in grid if all(math.dist(s, (x, y)) > r + radius + SLOT_CLEARANCE for x, y, r in occ)]
    crowding = {s: sum(1 for x, y, _ in occ if math.dist(s, (x, y)) < 1.5 * SLOT_PITCH) for s in free}
    if beside is None or not _overlap(region.x_range, beside.x_range):
        return sorted(free, key=lambda s: crowding[s])
    inner = min(round(abs(y), 4) for _, y in grid)
    return sorted(free, key=lambda s: (round(abs(s[1]), 4) == inner, crowding[s]))


def _overlap(a: tuple[float, float], b: tuple[float, float]) -> bool:
    return a[0] < b[1] and b[0] < a[1]


def goal_positions(region: Region) -> list[tuple[float, float]]:
    """The goal's centre first, then a ring of nearby spots inside it."""
    cx, cy = region.center
    d = min(region.size) / 4
    return [(cx, cy), (cx - d, cy), (cx + d, cy), (cx, cy - d), (cx, cy + d)]


def object_place_pose(spec: SceneObject, xy: tuple[float, float], surface_z: float, current_orn: Quat) -> Pose:
    """Upright at ``xy`` on the surface, keeping only the object's present heading.

    An object that tilted in the hand (a slip, a handover) is set down straight: placing it at its
    tilted orientation would drive a bottom corner into the surface.
    """
    return (xy[0], xy[1], surface_z + spec.full_height / 2 + DROP_CLEARANCE), yaw_quat(_heading(current_orn))


def _heading(q: Quat) -> float:
    x, y, z, w = q
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def spots_around(center: tuple[float, float], occupied: Iterable[tuple[float, float, float]], radius: float,
                 inside: Region) -> list[tuple[float, float]]:
    """``center`` first, then rings around it, each spot inside the region and clear of the others."""
    occ = list(occupied)
    spots = [center]
    for ring, count in ((0.07, 8), (0.12, 12)):
        spots += [(center[0] + ring * math.cos(2 * math.pi * k / count), center[1] + ring * math.sin(2 * math.pi * k / count))
                  for k in range(count)]
    return [s for s in spots if inside.contains(s[0], s[1], radius + 0.01)
            and all(math.dist(s, (x, y)) > r + radius + 0.008 for x, y, r in occ)]


def gripper_targets(object_target: Pose, grip_to_object: Pose) -> list[tuple[Pose, Pose]]:
    """(place, pre-place) gripper poses that put the carried object at ``object_target``.

    The hand may turn about the vertical through the object: the object turns with it and stays
    upright, which gives IK several chances.
    """
    out = []
    object_to_grip = invert(grip_to_object)
    for turn in PLACE_TURNS:
        turned: Pose = (object_target[0], quat_mul(yaw_quat(turn), object_target[1]))
        grip = compose(turned, object_to_grip)
        pre: Pose = ((grip[0][0], grip[0][1], grip[0][2] + PRE_PLACE_HEIGHT), grip[1])
        out.append((grip, pre))
    return out


def lifted(pose: Pose, dz: float) -> Pose:
    p: Vec3 = pose[0]
    return (p[0], p[1], p[2] + dz), pose[1]


def table_spots(table: Region, occupied: Iterable[tuple[float, float, float]], radius: float,
                side: float) -> list[tuple[float, float]]:
    """Free spots on a grid over the table, the edge on the ``side`` (+1 left, -1 right) first."""
    grid = storage_slots(table)
    return free_slots(table, occupied, radius) if not grid else sorted(
        free_slots(table, occupied, radius), key=lambda s: (-side * round(s[1], 4), round(s[0], 4)))


BUFFER_PITCH = 0.05  # table buffers: a finer grid than storage, the table is shared with the clutter
BUFFER_TARGET_DISTANCE = 0.15  # a buffered object stays this far from the target's centre
CORRIDOR_HALF_WIDTH = 0.08  # the strip from the target toward the robot its grasps come through
BUFFER_FRONT_MARGIN = 0.05  # as the clutter: no object within 5 cm of the table's front edge


def buffer_spots(table: Region, occupied: Iterable[tuple[float, float, float]], radius: float,
                 target_xy: tuple[float, float] | None, side: float, *,
                 back_first: bool = False) -> list[tuple[float, float]]:
    """Free table spots out of the target's way: far from it, out of the strip between it and the
    robot, the ``side``'s edge (+1 left, -1 right) first, then nearest the robot (easy to reach).
    With no ``target_xy`` (the target unseen, or gone from view) only the other objects count.

    ``back_first`` (beneath a shelf board, where every hand comes in horizontally from the front):
    farthest from the robot first instead, so that a buffered object stands in no hand's way to
    the objects behind it (on shelf-30 a buffer in front of the rows blocked, and was knocked over
    by, the next side grasps).
    """
    occ = list(occupied)
    (x0, x1), (y0, y1) = ((table.center[0] - table.size[0] / 2 + BUFFER_FRONT_MARGIN, table.center[0] + table.size[0] / 2),
                          (table.center[1] - table.size[1] / 2, table.center[1] + table.size[1] / 2))
    m = radius + 0.01
    nx, ny = int((x1 - x0 - 2 * m) / BUFFER_PITCH + 1e-6) + 1, int((y1 - y0 - 2 * m) / BUFFER_PITCH + 1e-6) + 1
    spots = []
    for i in range(max(nx, 0)):
        for j in range(max(ny, 0)):
            s = (x0 + m + i * BUFFER_PITCH, y0 + m + j * BUFFER_PITCH)
            if target_xy is not None and _in_targets_way(s, target_xy):
                continue
            if all(math.dist(s, (x, y)) > r + radius + 0.012 for x, y, r in occ):
                spots.append(s)
    depth = -1.0 if back_first else 1.0
    return sorted(spots, key=lambda s: (-side * round(s[1], 4), depth * round(s[0], 4)))


def _in_targets_way(spot: tuple[float, float], target_xy: tuple[float, float]) -> bool:
    """Too near the target, or in the strip between it and the robot."""
    tx, ty = target_xy
    return (math.dist(spot, target_xy) < BUFFER_TARGET_DISTANCE
            or (spot[0] < tx + 0.02 and abs(spot[1] - ty) < CORRIDOR_HALF_WIDTH))
