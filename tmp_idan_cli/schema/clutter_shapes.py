"""Schema layer: what every clutter layout shares: object ids, drawn shapes, footprints, a full table.

The layouts (``schema/clutter.py`` scatter, ``schema/clutter_lattices.py`` packed, rings, rows) draw
shapes through ``draw_shape`` with one ``random.Random`` each, so a seed fixes the scene.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

from tmp_idan_cli.schema.scenario import Box, Clutter, Cylinder, TargetPlacement
from tmp_idan_cli.schema.scenario_geometry import Footprint, footprint

TARGET_COLOR = "red"
# the target is drawn this far inside the usable area's far edge and sides: the far corners are at
# the edge of the arms' reach, where a cluttered object has too few grasps left to be retrieved
TARGET_FAR_MARGIN = 0.08
TARGET_SIDE_MARGIN = 0.15
PALETTE = ("blue", "green", "yellow", "orange", "purple", "brown", "gray", "white")


class TableFull(Exception):
    """The generator ran out of room after placing ``placed`` of ``count`` objects."""

    def __init__(self, placed: int, count: int):
        super().__init__(f"placed {placed} of {count}")
        self.placed, self.count = placed, count


@dataclass(frozen=True)
class GeneratedClutter:
    objects: tuple[Cylinder | Box, ...]
    target: str


@dataclass(frozen=True)
class Drawn:
    """A shape drawn for one object, before it has a place: its dimensions and a probe footprint."""

    shape: str
    dims: dict[str, object]

    def at(self, x: float, y: float, yaw: float | None = None) -> Footprint:
        # a probe may stand off the table (a lattice tries sites beyond it): not a scenario object
        return footprint(make_object(self, "probe", x, y, yaw, validate=False))

    def bounding_radius(self) -> float:
        return self.at(0.0, 0.0).bounding_radius()


def object_id(index: int, count: int) -> str:
    """``obj01`` … ``obj64``: zero-padded so that id order is placement order."""
    return f"obj{index + 1:0{max(2, len(str(count)))}d}"


def draw_shape(rng: random.Random, spec: Clutter) -> Drawn:
    if rng.random() < spec.cylinders_fraction:
        return Drawn("cylinder", {"radius": round(rng.uniform(*spec.radius), 4),
                                  "height": round(rng.uniform(*spec.height), 4)})
    sx, sy = (round(rng.uniform(*spec.box_side), 4) for _ in range(2))
    return Drawn("box", {"size": (sx, sy, round(rng.uniform(*spec.height), 4)),
                         "yaw": round(rng.uniform(0.0, math.pi), 4)})


def make_object(drawn: Drawn, oid: str, x: float, y: float, yaw: float | None = None, *,
                validate: bool = True) -> Cylinder | Box:
    """The object ``drawn`` at (x, y); ``yaw`` overrides a drawn box yaw (lattices align boxes).

    A box looks the same turned half a turn, so its yaw is kept in [0, pi): the scenario's range.
    """
    dims = dict(drawn.dims)
    if yaw is not None and drawn.shape == "box":
        dims["yaw"] = round(yaw % math.pi, 4)
    data = {"id": oid, "shape": drawn.shape, "position": (x, y), **dims}
    model = Cylinder if drawn.shape == "cylinder" else Box
    return model.model_validate(data) if validate else model.model_construct(**data)


def coloured(objects: list[Cylinder | Box], target: str) -> tuple[Cylinder | Box, ...]:
    """The target red, the others from the palette by index (so colours follow ids)."""
    return tuple(o.model_copy(update={"color": TARGET_COLOR if o.id == target else PALETTE[i % len(PALETTE)]})
                 for i, o in enumerate(objects))


def target_spot(rng: random.Random, placement: TargetPlacement, xs: tuple[float, float],
                ys: tuple[float, float], hx: float) -> tuple[float, float]:
    """Where a target of half-depth ``hx`` stands: drawn, at the usable area's centre, or at its back."""
    if placement is TargetPlacement.CENTER:
        return (xs[0] + xs[1]) / 2, (ys[0] + ys[1]) / 2
    x = xs[1] - hx - 0.005 if placement is TargetPlacement.BACK else rng.uniform(xs[0] + hx, xs[1] - TARGET_FAR_MARGIN)
    return x, rng.uniform(ys[0] + TARGET_SIDE_MARGIN, ys[1] - TARGET_SIDE_MARGIN)
