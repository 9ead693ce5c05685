"""Schema layer: footprint geometry for the scenario checks and the clutter generator (no numpy).

Footprints are circles (cylinders) and rotated rectangles (boxes).  ``gap`` is the separation of
two footprints: exact for circle–circle and circle–rectangle, the separating-axis bound for
rectangle–rectangle (never larger than the true distance, so a reported overlap is conservative).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from tmp_idan_cli.schema.scenario import Box, Cylinder


@dataclass(frozen=True)
class Footprint:
    x: float
    y: float
    yaw: float = 0.0
    radius: float | None = None  # a circle
    half: tuple[float, float] | None = None  # a rectangle's half sides, before the yaw

    def extent(self) -> tuple[float, float]:
        """Half sizes of the axis-aligned bounding box."""
        if self.radius is not None:
            return self.radius, self.radius
        assert self.half is not None
        c, s = abs(math.cos(self.yaw)), abs(math.sin(self.yaw))
        hx, hy = self.half
        return hx * c + hy * s, hx * s + hy * c

    def bounding_radius(self) -> float:
        return self.radius if self.radius is not None else math.hypot(*self.half)  # type: ignore[misc]


def footprint(obj: Cylinder | Box) -> Footprint:
    x, y = obj.position
    if isinstance(obj, Cylinder):
        return Footprint(x, y, obj.yaw, radius=obj.radius)
    return Footprint(x, y, obj.yaw, half=(obj.size[0] / 2, obj.size[1] / 2))


def _circle_rect(cx: float, cy: float, r: float, rect: Footprint) -> float:
    assert rect.half is not None
    dx, dy = cx - rect.x, cy - rect.y
    c, s = math.cos(rect.yaw), math.sin(rect.yaw)
    lx, ly = dx * c + dy * s, -dx * s + dy * c  # the circle's centre in the rectangle's frame
    qx, qy = abs(lx) - rect.half[0], abs(ly) - rect.half[1]
    outside = math.hypot(max(qx, 0.0), max(qy, 0.0))
    inside = min(max(qx, qy), 0.0)
    return outside + inside - r


def _axes(rect: Footprint) -> list[tuple[float, float]]:
    c, s = math.cos(rect.yaw), math.sin(rect.yaw)
    return [(c, s), (-s, c)]


def _projected_half(rect: Footprint, ax: float, ay: float) -> float:
    assert rect.half is not None
    (ux, uy), (vx, vy) = _axes(rect)
    return rect.half[0] * abs(ux * ax + uy * ay) + rect.half[1] * abs(vx * ax + vy * ay)


def _rect_rect(a: Footprint, b: Footprint) -> float:
    dx, dy = b.x - a.x, b.y - a.y
    return max(abs(dx * ax + dy * ay) - _projected_half(a, ax, ay) - _projected_half(b, ax, ay)
               for ax, ay in _axes(a) + _axes(b))


def gap(a: Footprint, b: Footprint) -> float:
    """Separation between two footprints in metres; negative when they overlap."""
    if a.radius is not None and b.radius is not None:
        return math.hypot(a.x - b.x, a.y - b.y) - a.radius - b.radius
    if a.radius is not None:
        return _circle_rect(a.x, a.y, a.radius, b)
    if b.radius is not None:
        return _circle_rect(b.x, b.y, b.radius, a)
    return _rect_rect(a, b)


def too_close(a: Footprint, b: Footprint, clearance: float) -> bool:
    """Whether two footprints are closer than ``clearance`` (a cheap bounding-circle test first)."""
    reach = a.bounding_radius() + b.bounding_radius() + clearance
    if abs(a.x - b.x) >= reach or abs(a.y - b.y) >= reach:
        return False
    return gap(a, b) < clearance


def inside(fp: Footprint, xs: tuple[float, float], ys: tuple[float, float], tol: float = 1e-9) -> bool:
    """Whether the footprint lies within the ranges (its bounding box, which is exact at yaw 0)."""
    hx, hy = fp.extent()
    return xs[0] - tol <= fp.x - hx and fp.x + hx <= xs[1] + tol and ys[0] - tol <= fp.y - hy and (
        fp.y + hy <= ys[1] + tol)
