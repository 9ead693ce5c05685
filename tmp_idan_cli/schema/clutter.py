"""Schema layer: deterministic clutter – ``clutter: {count, seed, layout}`` → non-overlapping table objects.

``generate_clutter`` looks the layout up in ``LAYOUTS``.  ``scatter`` (here) is random sequential
placement with ``random.Random(seed)``: the target (drawn by the seed unless named, coloured red)
is placed first, the others gather around it within ``spread``, the circle widening whenever it
is full, so the target is really cluttered as on the paper's tables.  The lattice layouts are in
``schema/clutter_lattices.py``.  The same spec and seed give the same objects on every machine.
"""

from __future__ import annotations

import math
import random
from typing import Callable

from tmp_idan_cli.schema.clutter_columns import columns
from tmp_idan_cli.schema.clutter_lattices import packed, rings, rows
from tmp_idan_cli.schema.clutter_shapes import (
    PALETTE,
    TARGET_COLOR,
    GeneratedClutter,
    TableFull,
    coloured,
    draw_shape,
    make_object,
    object_id,
    target_spot,
)
from tmp_idan_cli.schema.scenario import Box, Clutter, Cylinder, Layout, Region, TargetPlacement, usable_area
from tmp_idan_cli.schema.scenario_geometry import Footprint, too_close

__all__ = ["PALETTE", "TARGET_COLOR", "GeneratedClutter", "LAYOUTS", "TableFull", "generate_clutter", "object_id"]

# positions tried per object before the table counts as full: enough for 64 objects (about 40 %
# of the usable area) to place in a few thousand draws in total
TRIES_PER_OBJECT = 4000
# draws around the target before the clutter circle widens, and by how much
TRIES_PER_SPREAD = 60
SPREAD_GROWTH = 1.15


def scatter(spec: Clutter, rng: random.Random, table: Region, target: str | None) -> GeneratedClutter:
    """Random sequential placement around the target; raises ``TableFull`` when there is no room."""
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
        shape = draw_shape(rng, spec)
        probe = shape.at(0.0, 0.0)
        hx, hy = probe.extent()
        if xs[1] - xs[0] < 2 * hx or ys[1] - ys[0] < 2 * hy:
            raise TableFull(len(placed), spec.count)
        centre = placed[target_index][1] if placed and spread is not None else None
        for attempt in range(TRIES_PER_OBJECT):
            if centre is not None and spread is not None and spread > diagonal:
                centre = None  # the circle covers the whole area: draw uniformly from now on
            if index == target_index and (spread is not None or spec.target is not TargetPlacement.RANDOM):
                x, y = target_spot(rng, spec.target, xs, ys, hx)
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
        placed[index] = (make_object(shape, ids[index], x, y), candidate)
    chosen = target if target is not None else ids[target_index]
    return GeneratedClutter(coloured([placed[i][0] for i in range(spec.count)], chosen), chosen)


Generator = Callable[[Clutter, random.Random, Region, "str | None"], GeneratedClutter]
LAYOUTS: dict[Layout, Generator] = {Layout.SCATTER: scatter, Layout.PACKED: packed, Layout.RINGS: rings,
                                    Layout.ROWS: rows, Layout.COLUMNS: columns}


def generate_clutter(spec: Clutter, seed: int, table: Region, target: str | None = None) -> GeneratedClutter:
    """Place ``spec.count`` objects by ``spec.layout``; raises ``TableFull`` when the area cannot hold them."""
    return LAYOUTS[spec.layout](spec, random.Random(seed), table, target)
