"""Scene perception: the camera's measured quality against the simulator's truth, for the run report.

Every object measured in every observation counts once: the position error is the distance
between the estimated and the true centre (3-D), the size error the largest error among the
object's dimensions (a cylinder's diameter and height; a box's footprint extents, compared
sorted since a box's yaw is ambiguous by a quarter turn, and its height).
"""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass, field
from typing import Any

from tmp_idan_cli.schema.scenario import Box, Cylinder, SceneObject


def size_error(estimate: SceneObject, truth: SceneObject) -> float:
    """The largest error (m) among the object's dimensions."""
    if isinstance(truth, Box) and isinstance(estimate, Box):
        footprint = zip(sorted(estimate.size[:2]), sorted(truth.size[:2]))
        return max(*(abs(a - b) for a, b in footprint), abs(estimate.size[2] - truth.size[2]))
    if isinstance(truth, Cylinder) and isinstance(estimate, Cylinder):
        return max(abs(2 * estimate.radius - 2 * truth.radius), abs(estimate.height - truth.height))
    # the camera classifies by the simulator's body, so the shapes always agree
    raise ValueError(f"{truth.id}: estimated as a {estimate.shape}, but it is a {truth.shape}")


def _summary(values: list[float]) -> dict[str, float | None]:
    if not values:
        return {"median": None, "max": None}
    return {"median": round(statistics.median(values), 3), "max": round(max(values), 3)}


@dataclass
class QualityLog:
    position_mm: list[float] = field(default_factory=list)
    size_mm: list[float] = field(default_factory=list)
    observation_s: list[float] = field(default_factory=list)
    picture_s: list[float] = field(default_factory=list)  # hand-camera pictures alone (no arm motion)
    seen_at_start: int | None = None
    target_seen_at_start: bool | None = None
    total: int = 0

    def measured(self, estimate: SceneObject, center: tuple[float, ...], truth: SceneObject,
                 true_center: tuple[float, ...]) -> None:
        self.position_mm.append(1000 * math.dist(center, true_center))
        self.size_mm.append(1000 * size_error(estimate, truth))

    def to_json(self, mode: str, depth_noise: float) -> dict[str, Any]:
        return {
            "mode": mode,
            "depth_noise": depth_noise,
            "position_error_mm": _summary(self.position_mm),
            "size_error_mm": _summary(self.size_mm),
            "seen_at_start": self.seen_at_start,
            "objects": self.total,
            "target_seen_at_start": self.target_seen_at_start,
            "observations": len(self.observation_s),
            "observation_s": round(statistics.median(self.observation_s), 4) if self.observation_s else None,
            "observation_max_s": round(max(self.observation_s), 4) if self.observation_s else None,
            **({"hand_pictures": len(self.picture_s), "hand_picture_s": round(statistics.median(self.picture_s), 4)}
               if self.picture_s else {}),
        }
