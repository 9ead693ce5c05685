"""Scene perception: which remembered objects a picture shows to be gone from where they were seen.

An object the detector does not find in a picture is either hidden (behind a taller one, or out of
the picture) or no longer there: knocked off the table, out of every view.  The depth image tells
the two apart.  Where a hidden object stands, the ray toward its centre stops short of it, on the
object in front; where an object stood and has gone, the ray runs on past that point to the table
or to what stands behind.  A remembered object whose body every ray passes through in some picture
is gone, and the knowledge base stops placing it there.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Iterable

if TYPE_CHECKING:
    from tmp_idan_cli.perception.head_camera import Frame, HeadCamera
    from tmp_idan_cli.perception.scene_perception import ObjectObservation

# A ray counts as passing through a remembered point only if the depth it meets lies this far
# beyond it: the object there would stop the ray at least its radius (>= 12 mm on every shipped
# table) in front of its centre, so a free place stays free under 2 mm of depth noise.
SEE_THROUGH = 0.005
# The body is probed at its centre and at four points this fraction of its footprint radius out,
# so that a neighbour's edge or one noisy pixel cannot make an object vanish.
PROBE_SPREAD = 0.5


def probe_points(o: ObjectObservation) -> list[tuple[float, float, float]]:
    """Points inside the remembered body, at half its height: its centre and four around it."""
    x, y, z = o.position
    r = PROBE_SPREAD * o.spec.footprint_radius
    around = [(x + r * math.cos(a), y + r * math.sin(a), z) for a in (0.0, math.pi / 2, math.pi, 3 * math.pi / 2)]
    return [(x, y, z), *around]


def gone_from_view(camera: HeadCamera, frame: Frame, remembered: Iterable[ObjectObservation]) -> set[str]:
    """The remembered objects whose every probe point this picture sees through."""
    import numpy as np

    objects = list(remembered)
    if not objects:
        return set()
    points = np.array([p for o in objects for p in probe_points(o)])
    col, row, depth = camera.project(points)
    rows, cols = frame.depth.shape
    inside = (col >= 0) & (col < cols) & (row >= 0) & (row < rows) & (depth > 0)
    through = np.zeros(len(points), dtype=bool)
    through[inside] = frame.depth[row[inside], col[inside]] > depth[inside] + SEE_THROUGH
    per_object = through.reshape(len(objects), -1).all(axis=1)
    return {o.id for o, gone in zip(objects, per_object) if gone}
