"""Scene perception: one RGB-D frame → the table's height and each visible object's measured shape.

Per detected object (one segment of the detector's mask): its pixels are back-projected to a point
cloud in the base frame, points at the table's height are removed, the top face is the flat
surface at the highest level, and its outline, intersected with the top face's plane so that depth
noise does not blur it sideways, is fitted by a circle (cylinders) or a minimum-area rectangle
(boxes).  Edges where a nearer object cuts the top face off are left out of the circle fit.
Seen from the side (a wrist camera under a shelf board, the top face edge-on) the footprint is
fitted to the back-projected points instead: a circle through the cylinder's side, a rectangle
around the box's sides and top; the height is the top's, as from above.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from tmp_idan_cli.errors import TmpIdanError
from tmp_idan_cli.perception.shape_fit import fit_circle, min_area_rectangle, top_height

if TYPE_CHECKING:
    import numpy as np

    from tmp_idan_cli.perception.head_camera import Frame, HeadCamera

TABLE_MIN_PIXELS = 2000  # fewer table pixels than this (of 166,400): the camera does not see the table
TABLE_TOP_BAND = 0.01  # m around the table's declared height: the pixels of its top, measured
MIN_TOP_PIXELS = 12  # an object counts as seen when this much of its top face is in view
ABOVE_TABLE = 0.005  # m: points lower than this above the table are the table
OCCLUSION_STEP = 0.01  # m nearer to the camera: a neighbour pixel that hides part of the face
SIDE_TOP_PERCENTILE = 99.5  # where the search for the top face starts in a side view (95 was 2.4 mm low)
BASE_TOLERANCE = 0.001  # m: the top face's thickness without noise; 3 mm took in a row of the side wall (+0.8 mm)
# The tiny renderer draws a cylinder larger than the body it stands for: PyBullet tessellates it as
# the hull of a 32-gon prism swollen by a 1 mm collision margin, sampled in 42 directions (boxes
# keep their margin inside and are drawn to size).  Measured on known cylinders (radius 12-20 mm,
# 0.3-0.5 m away, no noise): from the side the fitted radius is 0.55-0.72 mm too large, median
# 0.60; the top face is 0.84-0.89 mm too high from above and from the side.  The camera is
# calibrated for it, as a real depth camera is against known objects.
RENDERED_CYLINDER_SIDE_SWELL = 0.0006
RENDERED_CYLINDER_TOP_SWELL = 0.00085


class NoTableInView(TmpIdanError):
    """The head camera's picture shows (almost) none of the table: nothing can be measured."""


@dataclass(frozen=True)
class Measurement:
    """An object as one frame shows it; sizes are full extents (m), the yaw about the base z axis."""

    object_id: str
    shape: str  # the detector's class
    center: tuple[float, float]
    height: float
    radius: float = 0.0  # cylinders
    size: tuple[float, float] = (0.0, 0.0)  # boxes: footprint extents along the yaw and across
    yaw: float = 0.0
    top_pixels: int = 0
    complete: bool = True  # no nearer object cuts off the top face, and the image's edge does not
    at_border: bool = False  # the object's pixels touch the image's edge: part of it may lie outside


@dataclass(frozen=True)
class FrameMeasurement:
    table_z: float
    objects: dict[str, Measurement]


def _neighbours_outside(inside: np.ndarray) -> np.ndarray:
    """Pixels of ``inside`` with a 4-neighbour outside it: the region's outline."""
    import numpy as np

    padded = np.pad(inside, 1, constant_values=False)
    all_in = padded[:-2, 1:-1] & padded[2:, 1:-1] & padded[1:-1, :-2] & padded[1:-1, 2:]
    return inside & ~all_in


def _occluded_edges(outline: np.ndarray, own: np.ndarray, depth: np.ndarray) -> np.ndarray:
    """Outline pixels next to another segment that is nearer to the camera (it hides the face)."""
    import numpy as np

    hidden = np.zeros_like(outline)
    pad_own = np.pad(own, 1, constant_values=False)
    pad_depth = np.pad(depth, 1, constant_values=np.inf)
    for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
        rows, cols = slice(1 + dr, pad_own.shape[0] - 1 + dr), slice(1 + dc, pad_own.shape[1] - 1 + dc)
        nearer = ~pad_own[rows, cols] & (pad_depth[rows, cols] < depth - OCCLUSION_STEP)
        hidden |= outline & nearer
    return hidden


def measure_frame(camera: HeadCamera, frame: Frame, shapes: dict[str, str], noise: float,
                  declared_table_z: float) -> FrameMeasurement:
    """Measure every object ``shapes`` names (id → detector class) that the frame shows."""
    import numpy as np

    seg = frame.segmentation
    table = seg == camera.bodies.table
    z = camera.eye[2] + camera.rays[table][:, 2] * frame.depth[table]
    # The table's top, near its declared height (its stand's sides are the table's body too).
    top = z[np.abs(z - declared_table_z) < max(TABLE_TOP_BAND, 4 * noise)]
    if len(top) < TABLE_MIN_PIXELS:
        raise NoTableInView(f"the head camera sees {len(top)} pixels of the table's top "
                            f"(at least {TABLE_MIN_PIXELS} needed)")
    table_z = float(np.median(top))
    tolerance = max(BASE_TOLERANCE, 2.5 * noise)
    found: dict[str, Measurement] = {}
    # Every object's pixels in one pass (a mask per object over the whole image costs 64× more).
    uid_of = {body: oid for oid, body in camera.bodies.objects.items() if oid in shapes}
    rows, cols = np.nonzero(np.isin(seg, list(uid_of)))
    labels = seg[rows, cols]
    order = np.argsort(labels, kind="stable")
    labels, rows, cols = labels[order], rows[order], cols[order]
    bodies, starts, counts = np.unique(labels, return_index=True, return_counts=True)
    for body, start, count in zip(bodies.tolist(), starts.tolist(), counts.tolist()):
        if count < MIN_TOP_PIXELS:
            continue
        r, c = rows[start:start + count], cols[start:start + count]
        crop = (slice(max(int(r.min()) - 1, 0), int(r.max()) + 2), slice(max(int(c.min()) - 1, 0), int(c.max()) + 2))
        oid = uid_of[body]
        m = _measure_segment(camera, frame, crop, body, oid, shapes[oid], table_z, tolerance)
        if m is not None:
            found[oid] = m
    return FrameMeasurement(table_z, found)


def _measure_segment(camera: HeadCamera, frame: Frame, crop: tuple[slice, slice], body: int, oid: str,
                     shape: str, table_z: float, tolerance: float) -> Measurement | None:
    import numpy as np

    own = frame.segmentation[crop] == body
    depth, rays = frame.depth[crop], camera.rays[crop]
    z = np.full(own.shape, -np.inf)
    z[own] = camera.eye[2] + rays[own][:, 2] * depth[own]
    solid = own & (z > table_z + ABOVE_TABLE)  # the table removed
    if int(solid.sum()) < MIN_TOP_PIXELS:
        return None
    # From the side most points are on the sides: the top face is the top percent, not the top 5.
    top_z = top_height(z[solid], tolerance, start_percentile=SIDE_TOP_PERCENTILE if camera.side_view else 95.0)
    top = solid & (z >= top_z - tolerance)
    if int(top.sum()) < MIN_TOP_PIXELS:
        return None

    def on_plane(mask: np.ndarray) -> np.ndarray:
        r = rays[mask]
        t = (top_z - camera.eye[2]) / r[:, 2]
        return camera.eye[:2] + r[:, :2] * t[:, None]

    if camera.side_view:
        return _measure_from_the_side(camera, frame, crop, own, solid, top, z, oid, shape, top_z, table_z, tolerance)
    outline = _neighbours_outside(top)
    outline_xy = on_plane(outline)
    cut = _occluded_edges(outline, own, depth)
    at_border = bool(own[0].any() or own[-1].any() or own[:, 0].any() or own[:, -1].any())
    complete = not cut.any() and not at_border
    height = top_z - table_z
    if shape == "cylinder":
        height -= RENDERED_CYLINDER_TOP_SWELL
        edges = outline & ~cut
        if int(edges.sum()) < 8:
            edges = outline
        circle = fit_circle(on_plane(edges) if edges is not outline else outline_xy)
        return Measurement(oid, shape, circle.center, height, radius=circle.radius,
                           top_pixels=int(top.sum()), complete=complete, at_border=at_border)
    rect = min_area_rectangle(outline_xy)
    return Measurement(oid, shape, rect.center, height, size=rect.size,
                       yaw=rect.yaw, top_pixels=int(top.sum()), complete=complete, at_border=at_border)


def _measure_from_the_side(camera: HeadCamera, frame: Frame, crop: tuple[slice, slice], own: np.ndarray,
                           solid: np.ndarray, top: np.ndarray, z: np.ndarray, oid: str, shape: str,
                           top_z: float, table_z: float, tolerance: float) -> Measurement | None:
    """A nearly horizontal view (a hand camera under a shelf board): the top face is seen edge-on,
    so the footprint comes from the point cloud of the sides, which the view shows square on."""
    import numpy as np

    depth = frame.depth[crop]
    points = camera.eye + camera.rays[crop] * depth[..., None]
    sides = solid & (z < top_z - tolerance)
    cut = _occluded_edges(_neighbours_outside(own), own, depth)
    at_border = bool(own[0].any() or own[-1].any() or own[:, 0].any() or own[:, -1].any())
    complete = not cut.any() and not at_border
    if int(sides.sum()) < MIN_TOP_PIXELS:
        return None
    height = top_z - table_z
    if shape == "cylinder":
        circle = fit_circle(points[sides][:, :2])
        return Measurement(oid, shape, circle.center, height - RENDERED_CYLINDER_TOP_SWELL,
                           radius=circle.radius - RENDERED_CYLINDER_SIDE_SWELL,
                           top_pixels=int(sides.sum()), complete=complete, at_border=at_border)
    rect = min_area_rectangle(points[solid][:, :2])
    return Measurement(oid, shape, rect.center, height, size=rect.size, yaw=rect.yaw,
                       top_pixels=int(sides.sum()), complete=complete, at_border=at_border)
