"""Schema layer: the dense clutter layouts – ``packed``, ``rings`` and ``rows`` (see ``schema/clutter.py``).

All three draw every shape first, then place them with surface gaps drawn from ``clutter.gap``:

- ``packed``: a hexagonal lattice grown outward from the target, ring by ring; each object slides
  in along its cell's direction until it stands its drawn gap from the objects already placed, so
  mixed cylinders and boxes pack as tightly as the gaps allow (boxes face the target);
- ``rings``: ring k holds 6k objects around the target, the gap between rings widening from the
  smallest gap (ring 1) to the largest (the outermost ring);
- ``rows``: rows across the table filled from the back, each row behind the next one's back edge.

Places off the usable area are skipped; ``TableFull`` says how many fitted.
"""

from __future__ import annotations

import math
import random

from tmp_idan_cli.schema.clutter_shapes import (
    Drawn,
    GeneratedClutter,
    TableFull,
    coloured,
    draw_shape,
    make_object,
    object_id,
    target_spot,
)
from tmp_idan_cli.schema.scenario import Box, Clutter, Cylinder, Region, TargetPlacement, usable_area
from tmp_idan_cli.schema.scenario_geometry import Footprint, inside, too_close

SLIDE_STEP = 0.001  # metres an object slides per probe towards its lattice place
ANGLE_JITTER = 0.04  # radians a lattice place (and a box's heading) is turned at random
MAX_RINGS = 40
EDGE_INSET = 0.0005  # beyond this many rings the usable area is certainly left behind
# the hexagonal lattice's six neighbour steps in axial coordinates, walked around each ring
_HEX_STEPS = ((1, 0), (1, -1), (0, -1), (-1, 0), (-1, 1), (0, 1))

Placed = list[tuple[int, Cylinder | Box, Footprint]]


def _start(spec: Clutter, rng: random.Random, table: Region, target: str | None):  # type: ignore[no-untyped-def]
    """Ids, drawn shapes, the target's index and the usable area, shared by the layouts."""
    ids = [object_id(i, spec.count) for i in range(spec.count)]
    drawn = rng.randrange(spec.count)
    target_index = ids.index(target) if target in ids else drawn
    shapes = [draw_shape(rng, spec) for _ in range(spec.count)]
    return ids, shapes, target_index, usable_area(table)


def _fits(fp: Footprint, placed: Placed, gap: float, area) -> bool:  # type: ignore[no-untyped-def]
    return inside(fp, *area) and not any(too_close(fp, other, gap) for _, _, other in placed)


def _finish(spec: Clutter, ids: list[str], placed: Placed, target_index: int, target: str | None) -> GeneratedClutter:
    if len(placed) < spec.count:
        raise TableFull(len(placed), spec.count)
    by_index = {i: obj for i, obj, _ in placed}
    chosen = target if target is not None else ids[target_index]
    return GeneratedClutter(coloured([by_index[i] for i in range(spec.count)], chosen), chosen)


def _place_target(spec: Clutter, rng: random.Random, ids, shapes, target_index, area) -> Placed:  # type: ignore[no-untyped-def]
    hx, _ = shapes[target_index].at(0.0, 0.0).extent()
    x, y = (round(v, 4) for v in target_spot(rng, spec.target, *area, hx))
    obj = make_object(shapes[target_index], ids[target_index], x, y)
    return [(target_index, obj, shapes[target_index].at(x, y))]


def _hex_directions() -> list[tuple[int, float, float]]:
    """(ring, angle, distance in pitches) of every lattice cell, ring by ring, by angle within a ring."""
    cells = []
    for k in range(1, MAX_RINGS + 1):
        q, r = -k, k  # the ring's corner at direction 4, walked around through the six steps
        ring = []
        for dq, dr in _HEX_STEPS:
            for _ in range(k):
                px, py = q + r / 2, r * math.sqrt(3) / 2
                ring.append((k, math.atan2(py, px) % (2 * math.pi), math.hypot(px, py)))
                q, r = q + dq, r + dr
        cells.extend(sorted(ring, key=lambda c: c[1]))
    return cells


def packed(spec: Clutter, rng: random.Random, table: Region, target: str | None) -> GeneratedClutter:
    ids, shapes, target_index, area = _start(spec, rng, table, target)
    placed = _place_target(spec, rng, ids, shapes, target_index, area)
    tx, ty = placed[0][2].x, placed[0][2].y
    lo, hi = spec.gap_range
    pitch = 2 * min(d.bounding_radius() for d in shapes) + lo  # the tightest possible spacing
    cells = iter(_hex_directions())
    for index in (i for i in range(spec.count) if i != target_index):
        gap = rng.uniform(lo, hi)
        for _, angle, distance in cells:
            angle += rng.uniform(-ANGLE_JITTER, ANGLE_JITTER)
            spot = _slide_in(shapes[index], (tx, ty), angle, max(0.0, (distance - 1) * pitch), placed, gap, area)
            if spot is not None:
                x, y, yaw = spot
                placed.append((index, make_object(shapes[index], ids[index], x, y, yaw), shapes[index].at(x, y, yaw)))
                break
        else:
            break
    return _finish(spec, ids, placed, target_index, target)


def _slide_in(shape: Drawn, centre: tuple[float, float], angle: float, start: float, placed: Placed, gap: float,
              area) -> tuple[float, float, float] | None:  # type: ignore[no-untyped-def]
    """The nearest place along the ray from ``centre`` at least ``start`` out where ``shape`` fits."""
    reach = start + 4 * (shape.bounding_radius() + gap) + 0.05
    yaw = angle if shape.shape == "box" else None
    d = start
    while d <= reach:
        x, y = round(centre[0] + d * math.cos(angle), 4), round(centre[1] + d * math.sin(angle), 4)
        fp = shape.at(x, y, yaw)
        if not any(too_close(fp, other, gap) for _, _, other in placed):
            return (x, y, round(yaw, 4) if yaw is not None else 0.0) if inside(fp, *area) else None
        d += SLIDE_STEP
    return None


def rings(spec: Clutter, rng: random.Random, table: Region, target: str | None) -> GeneratedClutter:
    ids, shapes, target_index, area = _start(spec, rng, table, target)
    placed = _place_target(spec, rng, ids, shapes, target_index, area)
    tx, ty = placed[0][2].x, placed[0][2].y
    lo, hi = spec.gap_range
    widest = max(d.bounding_radius() for d in shapes)
    needed = next(k for k in range(1, MAX_RINGS + 1) if 3 * k * (k + 1) >= spec.count - 1)
    queue = [i for i in range(spec.count) if i != target_index]
    radius = shapes[target_index].bounding_radius()
    for k in range(1, MAX_RINGS + 1):
        if not queue:
            break
        gap = lo + (hi - lo) * min(1.0, (k - 1) / max(1, needed - 1))
        radius += gap + widest if k == 1 else gap + 2 * widest
        # and wide enough for 6k neighbours on the circle to stand the smallest gap apart
        radius = max(radius, (2 * widest + lo) / (2 * math.sin(math.pi / (6 * k))))
        phase = rng.uniform(0.0, 2 * math.pi)
        for j in range(6 * k):
            if not queue:
                break
            angle = phase + 2 * math.pi * j / (6 * k) + rng.uniform(-ANGLE_JITTER, ANGLE_JITTER) / k
            x, y = round(tx + radius * math.cos(angle), 4), round(ty + radius * math.sin(angle), 4)
            shape = shapes[queue[0]]
            yaw = angle if shape.shape == "box" else None
            fp = shape.at(x, y, yaw)
            if _fits(fp, placed, lo, area):
                index = queue.pop(0)
                placed.append((index, make_object(shape, ids[index], x, y, yaw), fp))
    return _finish(spec, ids, placed, target_index, target)


def rows(spec: Clutter, rng: random.Random, table: Region, target: str | None) -> GeneratedClutter:
    ids, shapes, target_index, area = _start(spec, rng, table, target)
    # half a millimetre inside the edges: positions are rounded to 0.1 mm
    (x0, x1), (y0, y1) = (area[0][0] + EDGE_INSET, area[0][1] - EDGE_INSET), (area[1][0] + EDGE_INSET, area[1][1] - EDGE_INSET)
    lo, hi = spec.gap_range
    order = list(range(spec.count))  # placement order is id order: row by row from the back
    spots: list[tuple[int, float, float, int]] = []  # (index, x, y, row)
    back, row, cursor = x1, 0, 0
    while cursor < len(order):
        row_spots, y_edge, front = [], y0, back
        while cursor < len(order):
            hx, hy = shapes[order[cursor]].at(0.0, 0.0, 0.0).extent()
            if y_edge + 2 * hy > y1 + 1e-9:
                break
            row_spots.append((order[cursor], back - hx, y_edge + hy))
            front = min(front, back - 2 * hx)
            y_edge += 2 * hy + rng.uniform(lo, hi)
            cursor += 1
        if not row_spots or front < x0 - 1e-9:
            break
        shift = (y1 - (y_edge - lo)) / 2  # centre the row across the table
        spots.extend((i, x, y + max(0.0, shift), row) for i, x, y in row_spots)
        back, row = front - rng.uniform(lo, hi), row + 1
    if len(spots) < spec.count:
        raise TableFull(len(spots), spec.count)
    if target is None:
        target_index = _row_target(spec.target, spots, rng, target_index, area)
    placed: Placed = []
    for index, x, y, _ in spots:
        x, y = round(x, 4), round(y, 4)
        placed.append((index, make_object(shapes[index], ids[index], x, y, 0.0), shapes[index].at(x, y, 0.0)))
    return _finish(spec, ids, placed, target_index, target)


def _row_target(placement: TargetPlacement, spots: list[tuple[int, float, float, int]], rng: random.Random,
                drawn: int, area) -> int:  # type: ignore[no-untyped-def]
    """The target's index: drawn, nearest the filled block's centre, or in the back rows' middle.

    The back rows are the back half of the rows (at least the back row), within 15 cm of the middle.
    """
    if placement is TargetPlacement.RANDOM:
        return drawn
    if placement is TargetPlacement.BACK:
        back_rows = max(1, (spots[-1][3] + 1) // 2)
        middle = [s for s in spots if s[3] < back_rows and abs(s[2] - (area[1][0] + area[1][1]) / 2) <= 0.15]
        return rng.choice(middle or spots)[0]
    cx = sum(s[1] for s in spots) / len(spots)
    cy = sum(s[2] for s in spots) / len(spots)
    return min(spots, key=lambda s: math.hypot(s[1] - cx, s[2] - cy))[0]
