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


def _box_areas(xy: np.ndarray, angles: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """For each heading, the points' extents along it and across it, and the box's area."""
    import numpy as np

    c, s = np.cos(angles), np.sin(angles)
    along = xy[:, :1] * c + xy[:, 1:] * s  # N × angles
    across = -xy[:, :1] * s + xy[:, 1:] * c
    return along, across, np.ptp(along, axis=0) * np.ptp(across, axis=0)


def min_area_rectangle(xy: np.ndarray) -> Rectangle:
    """The smallest rectangle around the points, its heading searched over a quarter turn.

    Every heading in 1° steps, then 0.05° steps around the best: vectorized, it costs less than a
    convex hull's rotating calipers in Python, and 0.05° moves a 4 cm box's corner by 0.02 mm.
    """
    import numpy as np

    if len(xy) < 3:
        raise ValueError("a rectangle needs at least 3 points")
    _, _, areas = _box_areas(xy, np.radians(np.arange(0.0, 90.0, 1.0)))
    coarse = math.radians(float(np.argmin(areas)))
    fine = coarse + np.radians(np.arange(-1.0, 1.0001, 0.05))
    along, across, areas = _box_areas(xy, fine)
    best = int(np.argmin(areas))
    angle = float(fine[best])
    lo_u, hi_u = float(along[:, best].min()), float(along[:, best].max())
    lo_v, hi_v = float(across[:, best].min()), float(across[:, best].max())
    mid_u, mid_v = (lo_u + hi_u) / 2, (lo_v + hi_v) / 2
    c, s = math.cos(angle), math.sin(angle)
    center = (c * mid_u - s * mid_v, s * mid_u + c * mid_v)
    size = (hi_u - lo_u, hi_v - lo_v)
    yaw = math.remainder(angle, math.pi / 2)  # the heading nearest zero; a quarter turn swaps the extents
    if abs(math.remainder(yaw - angle, math.pi)) > 1e-9:
        size = (size[1], size[0])
    return Rectangle(center, size, yaw)


def top_height(z: np.ndarray, tolerance: float, start_percentile: float = 95.0) -> float:
    """The height of the highest flat surface among the points, robust to noise and stray pixels.

    The top face fills at least a few percent of an object's pixels seen from above; start at the
    95th percentile and settle on the median of the points within ``tolerance`` of the estimate.
    """
    import numpy as np

    estimate = float(np.percentile(z, start_percentile))
    for _ in range(3):
        near = z[np.abs(z - estimate) <= tolerance]
        if len(near) == 0:
            break
        estimate = float(np.median(near))
    return estimate
