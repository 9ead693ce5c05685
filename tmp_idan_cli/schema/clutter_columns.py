"""Schema layer: the ``columns`` clutter layout – objects behind one another in columns, finger-wide lanes between.

Side grasps come from the front: on a table where neighbours stand 1 cm apart all round, every
object's fingers brush the next one and no pick frees anything (the scatter tables with side grasps
only, measured).  Here the columns stand ``gap`` apart (a hand's fingers fit in the lane between
two), the objects of one column ``clearance`` apart front to back (at least ``MIN_ROW_GAP``).  The target stands in the back
row, its column drawn by the seed near the middle; the others fill the cells nearest it, so an
object is in the way of the ones behind it, and the more objects, the more of them stand in front
of the target.  Boxes face the robot (a side grasp closes across a face).
"""

from __future__ import annotations

import math
import random

from tmp_idan_cli.schema.clutter_shapes import GeneratedClutter, TableFull, coloured, draw_shape, make_object, object_id
from tmp_idan_cli.schema.scenario import Clutter, Region, usable_area
from tmp_idan_cli.schema.scenario_geometry import inside, too_close

# surface gaps between columns when ``gap`` is not given: a side grasp's finger and its slack, and
# no wider, so that 64 objects fit in 5 rows of 13
DEFAULT_LANE = (0.025, 0.028)
# front to back, objects stand at least this far apart whatever ``clearance`` says: at 1 cm a hand
# that nudged one object toppled it onto the next, and 13 of 20 fell like dominoes (measured)
MIN_ROW_GAP = 0.02
JITTER = 0.003  # metres a cell's object is moved off its cell's centre at random
# the target's column is drawn within this distance of the table's middle
TARGET_COLUMN_SPREAD = 0.10
BACK_INSET = 0.005  # the back row stands this far inside the usable area's far edge


def columns(spec: Clutter, rng: random.Random, table: Region, target: str | None) -> GeneratedClutter:
    ids = [object_id(i, spec.count) for i in range(spec.count)]
    drawn = rng.randrange(spec.count)
    target_index = ids.index(target) if target in ids else drawn
    shapes = [draw_shape(rng, spec) for _ in range(spec.count)]
    (x0, x1), (y0, y1) = usable_area(table)
    widest = max(max(s.at(0.0, 0.0, 0.0).extent()) for s in shapes) * 2
    lo, hi = spec.gap if spec.gap is not None else DEFAULT_LANE
    lane = rng.uniform(lo, hi)
    pitch_y, pitch_x = widest + lane, widest + max(spec.clearance, MIN_ROW_GAP)
    back = x1 - BACK_INSET - widest / 2
    middle = (y0 + y1) / 2
    target_y = middle + rng.uniform(-TARGET_COLUMN_SPREAD, TARGET_COLUMN_SPREAD)
    cells = [(back - row * pitch_x, target_y + col * pitch_y)
             for row in range(int((x1 - x0) / pitch_x) + 1)
             for col in range(-int((y1 - y0) / pitch_y) - 1, int((y1 - y0) / pitch_y) + 2)]
    cells = [c for c in cells if x0 + widest / 2 <= c[0] and y0 + widest / 2 <= c[1] <= y1 - widest / 2]
    # nearest the target first: a row in front (pitch_x) comes before the next column (pitch_y)
    cells.sort(key=lambda c: (math.hypot(c[0] - back, c[1] - target_y), c))
    if len(cells) < spec.count:
        raise TableFull(len(cells), spec.count)
    order = [target_index] + [i for i in range(spec.count) if i != target_index]
    placed = []
    for index, (cx, cy) in zip(order, cells):
        x = round(cx + rng.uniform(-JITTER, JITTER), 4) if index != target_index else round(cx, 4)
        y = round(cy + rng.uniform(-JITTER, JITTER), 4)
        fp = shapes[index].at(x, y, 0.0)
        if not inside(fp, (x0, x1), (y0, y1)) or any(too_close(fp, other, spec.clearance / 2) for _, _, other in placed):
            raise TableFull(len(placed), spec.count)
        placed.append((index, make_object(shapes[index], ids[index], x, y, 0.0), fp))
    by_index = {i: obj for i, obj, _ in placed}
    chosen = target if target is not None else ids[target_index]
    return GeneratedClutter(coloured([by_index[i] for i in range(spec.count)], chosen), chosen)
