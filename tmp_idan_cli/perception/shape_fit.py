"""Scene perception: fitting shapes to an object's top face (circle for cylinders, rectangle for boxes).

Pure numpy on base-frame points, so the fits can be tested on known shapes without a renderer.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np


@dataclass(frozen=True)
class Circle:
    center: tuple[float, float]
    radius: float


@dataclass(frozen=True)
class Rectangle:
    center: tuple[float, float]
    size: tuple[float, float]  # extents along yaw and across it
    yaw: float  # in (-pi/2, pi/2]


def fit_circle(xy: np.ndarray) -> Circle:
    """Least-squares (Kåsa) circle through edge points: x² + y² = 2ax + 2by + c, solved linearly."""
    import numpy as np

    if len(xy) < 3:
        raise ValueError("a circle needs at least 3 points")
    x, y = xy[:, 0], xy[:, 1]
    mx, my = x.mean(), y.mean()  # centred for a well-conditioned system
    x, y = x - mx, y - my
    a = np.c_[2 * x, 2 * y, np.ones_like(x)]
    (cx, cy, c), *_ = np.linalg.lstsq(a, x * x + y * y, rcond=None)
    return Circle((float(cx + mx), float(cy + my)), float(math.sqrt(max(c + cx * cx + cy * cy, 0.0))))


def convex_hull(xy: np.ndarray) -> np.ndarray:
    """Andrew's monotone chain; the hull's vertices counter-clockwise (M×2)."""
    import numpy as np

    pts = np.unique(xy, axis=0)
    if len(pts) <= 2:
        return pts
    order = np.lexsort((pts[:, 1], pts[:, 0]))
    pts = pts[order]

    def half(points: np.ndarray) -> list[np.ndarray]:
        chain: list[np.ndarray] = []
        for p in points:
            while len(chain) >= 2:
                (ax, ay), (bx, by) = chain[-2], chain[-1]
                if (bx - ax) * (p[1] - ay) - (by - ay) * (p[0] - ax) > 0:
                    break
                chain.pop()
            chain.append(p)
        return chain

    lower, upper = half(pts), half(pts[::-1])
    return np.array(lower[:-1] + upper[:-1])


def min_area_rectangle(xy: np.ndarray) -> Rectangle:
    """The smallest rectangle around the points: one of its sides lies along a hull edge."""
    import numpy as np

    hull = convex_hull(xy)
    if len(hull) < 3:
        raise ValueError("a rectangle needs at least 3 points not on a line")
    edges = np.roll(hull, -1, axis=0) - hull
    angles = np.unique(np.mod(np.arctan2(edges[:, 1], edges[:, 0]), math.pi / 2))
    best: tuple[float, float, np.ndarray, np.ndarray] | None = None
    for angle in angles:
        c, s = math.cos(angle), math.sin(angle)
        rot = np.array([[c, s], [-s, c]])  # base frame → rectangle frame
        local = hull @ rot.T
        lo, hi = local.min(axis=0), local.max(axis=0)
        area = float(np.prod(hi - lo))
        if best is None or area < best[0]:
            best = (area, angle, lo, hi)
    assert best is not None
    _, angle, lo, hi = best
    mid = (lo + hi) / 2
    c, s = math.cos(angle), math.sin(angle)
    center = (c * mid[0] - s * mid[1], s * mid[0] + c * mid[1])
    size = (float(hi[0] - lo[0]), float(hi[1] - lo[1]))
    yaw = float(angle)
    if yaw > math.pi / 4:  # report the yaw nearest zero: swap the extents with a quarter turn
        yaw -= math.pi / 2
        size = (size[1], size[0])
    return Rectangle((float(center[0]), float(center[1])), size, yaw)


def top_height(z: np.ndarray, tolerance: float) -> float:
    """The height of the highest flat surface among the points, robust to noise and stray pixels.

    The top face fills at least a few percent of an object's pixels seen from above; start at the
    95th percentile and settle on the median of the points within ``tolerance`` of the estimate.
    """
    import numpy as np

    estimate = float(np.percentile(z, 95))
    for _ in range(3):
        near = z[np.abs(z - estimate) <= tolerance]
        if len(near) == 0:
            break
        estimate = float(np.median(near))
    return estimate
