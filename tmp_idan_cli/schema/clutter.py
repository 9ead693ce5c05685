"""Schema layer: deterministic clutter – ``clutter: {count, seed}`` → non-overlapping table objects.

Random sequential placement on the usable table area with ``random.Random(seed)``: the same spec
and seed give the same objects on every machine.  Objects are sized to fit Baxter's grippers;
the target is drawn by the same generator and coloured red, the others from a palette.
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
    placed: list[tuple[Cylinder | Box, Footprint]] = []
    for index in range(spec.count):
        shape, dims = _draw_shape(rng, spec)
        probe = footprint(_make(shape, dims, "probe", 0.0, 0.0))
        hx, hy = probe.extent()
        if xs[1] - xs[0] < 2 * hx or ys[1] - ys[0] < 2 * hy:
            raise TableFull(index, spec.count)
        for _ in range(TRIES_PER_OBJECT):
            x = round(rng.uniform(xs[0] + hx, xs[1] - hx), 4)
            y = round(rng.uniform(ys[0] + hy, ys[1] - hy), 4)
            candidate = Footprint(x, y, probe.yaw, probe.radius, probe.half)
            if not any(too_close(candidate, other, spec.clearance) for _, other in placed):
                break
        else:
            raise TableFull(index, spec.count)
        placed.append((_make(shape, dims, object_id(index, spec.count), x, y), candidate))
    objects = [obj for obj, _ in placed]
    drawn = objects[rng.randrange(len(objects))].id
    chosen = target if target is not None else drawn
    coloured = tuple(
        obj.model_copy(update={"color": TARGET_COLOR if obj.id == chosen else PALETTE[i % len(PALETTE)]})
        for i, obj in enumerate(objects)
    )
    return GeneratedClutter(coloured, chosen)
