"""Schema layer: deterministic clutter – ``clutter: {count, seed}`` → non-overlapping table objects.

Random sequential placement with ``random.Random(seed)``: the same spec and seed give the same
objects on every machine.  The target (drawn by the seed unless named, coloured red) is placed
first, anywhere on the usable area; the others gather around it within ``spread``, the circle
widening whenever it is full, so the target is really cluttered as on the paper's tables.
Objects are sized to fit Baxter's grippers.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

from tmp_idan_cli.schema.scenario import Box, Clutter, Cylinder, Region, usable_area
from tmp_idan_cli.schema.scenario_geometry import Footprint, footprint, too_close

TARGET_COLOR = "red"
PALETTE = ("blue", "green", "yellow", "orange", "purple", "brown", "gray", "white")
# positions tried per object before the table counts as full: enough for 64 objects (about 40 %
# of the usable area) to place in a few thousand draws in total
TRIES_PER_OBJECT = 4000
# the target is drawn this far inside the usable area's far edge and sides: the far corners are at
# the edge of the arms' reach, where a cluttered object has too few grasps left to be retrieved
TARGET_FAR_MARGIN = 0.08
TARGET_SIDE_MARGIN = 0.15
# draws around the target before the clutter circle widens, and by how much
TRIES_PER_SPREAD = 60
SPREAD_GROWTH = 1.15


class TableFull(Exception):
    """The generator ran out of room after placing ``placed`` of ``count`` objects."""

    def __init__(self, placed: int, count: int):
        super().__init__(f"placed {placed} of {count}")
        self.placed, self.count = placed, count


@dataclass(frozen=True)
class GeneratedClutter:
    objects: tuple[Cylinder | Box, ...]
    target: str


def object_id(index: int, count: int) -> str:
    """``obj01`` … ``obj64``: zero-padded so that id order is placement order."""
    return f"obj{index + 1:0{max(2, len(str(count)))}d}"


def _draw_shape(rng: random.Random, spec: Clutter) -> tuple[str, dict[str, object]]:
    if rng.random() < spec.cylinders_fraction:
        return "cylinder", {"radius": round(rng.uniform(*spec.radius), 4),
                            "height": round(rng.uniform(*spec.height), 4)}
    sx, sy = (round(rng.uniform(*spec.box_side), 4) for _ in range(2))
    return "box", {"size": (sx, sy, round(rng.uniform(*spec.height), 4)),
                   "yaw": round(rng.uniform(0.0, math.pi), 4)}


def _make(shape: str, dims: dict[str, object], oid: str, x: float, y: float) -> Cylinder | Box:
    data = {"id": oid, "shape": shape, "position": (x, y), **dims}
    return Cylinder.model_validate(data) if shape == "cylinder" else Box.model_validate(data)


def generate_clutter(spec: Clutter, seed: int, table: Region, target: str | None = None) -> GeneratedClutter:
    """Place ``spec.count`` objects; raises ``TableFull`` when the area cannot hold them."""
    rng = random.Random(seed)
    xs, ys = usable_area(table)
    ids = [object_id(i, spec.count) for i in range(spec.count)]
    drawn = rng.randrange(spec.count)
    target_index = ids.index(target) if target in ids else drawn
    # the target first, so the others can gather around it; ids stay in index order
    order = [target_index] + [i for i in range(spec.count) if i != target_index]
    placed: dict[int, tuple[Cylinder | Box, Footprint]] = {}
    spread = spec.spread
    diagonal = math.hypot(xs[1] - xs[0], ys[1] - ys[0])
    for index in order:
        shape, dims = _draw_shape(rng, spec)
        probe = footprint(_make(shape, dims, "probe", 0.0, 0.0))
        hx, hy = probe.extent()
        if xs[1] - xs[0] < 2 * hx or ys[1] - ys[0] < 2 * hy:
            raise TableFull(len(placed), spec.count)
        centre = placed[target_index][1] if placed and spread is not None else None
        for attempt in range(TRIES_PER_OBJECT):
            if centre is not None and spread is not None and spread > diagonal:
                centre = None  # the circle covers the whole area: draw uniformly from now on
            if index == target_index and spread is not None:
                x = rng.uniform(xs[0] + hx, xs[1] - TARGET_FAR_MARGIN)
                y = rng.uniform(ys[0] + TARGET_SIDE_MARGIN, ys[1] - TARGET_SIDE_MARGIN)
            elif centre is None:
                x = rng.uniform(xs[0] + hx, xs[1] - hx)
                y = rng.uniform(ys[0] + hy, ys[1] - hy)
            else:
                if attempt and attempt % TRIES_PER_SPREAD == 0:
                    spread = spread * SPREAD_GROWTH if spread is not None else None
                angle, r = rng.uniform(0.0, 2 * math.pi), spread * math.sqrt(rng.random())
                x, y = centre.x + r * math.cos(angle), centre.y + r * math.sin(angle)
                if not (xs[0] + hx <= x <= xs[1] - hx and ys[0] + hy <= y <= ys[1] - hy):
                    continue
            x, y = round(x, 4), round(y, 4)
            candidate = Footprint(x, y, probe.yaw, probe.radius, probe.half)
            if not any(too_close(candidate, other, spec.clearance) for _, other in placed.values()):
                break
        else:
            raise TableFull(len(placed), spec.count)
        placed[index] = (_make(shape, dims, ids[index], x, y), candidate)
    chosen = target if target is not None else ids[target_index]
    coloured = tuple(
        placed[i][0].model_copy(update={"color": TARGET_COLOR if ids[i] == chosen else PALETTE[i % len(PALETTE)]})
        for i in range(spec.count)
    )
    return GeneratedClutter(coloured, chosen)
