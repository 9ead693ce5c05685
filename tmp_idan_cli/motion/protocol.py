"""Motion planner: the configuration-space protocol the planner sees (bounds and a validity test).

The planner never imports the simulator: the PyBullet world (or a test double) implements this
protocol, in the manner of caelan/motion-planners' ``collision_fn``.
"""

from __future__ import annotations

import math
from typing import Protocol, Sequence, runtime_checkable

# Without a ``resolution`` the straight-line step between checks is this fraction of the largest
# extent of the box (the notes: OMPL's default 0.01 skips 0.12 rad on a 7-DoF arm and clips links).
DEFAULT_RESOLUTION_FRACTION = 0.001


@runtime_checkable
class ConfigurationSpace(Protocol):
    """A box of joint values with a collision test.

    ``lower``/``upper`` are the joint limits, one entry per planned joint. ``is_valid(q)`` answers
    whether configuration ``q`` is collision-free; it may cost tens of microseconds and is counted.
    A space may also define ``resolution``: the largest step (Euclidean in joint space, radians,
    so no joint moves more) between two checked configurations along a motion. Without it the
    step is 0.1 % of the box's diagonal: 0.012 rad for a Baxter arm.
    """

    @property
    def lower(self) -> Sequence[float]: ...

    @property
    def upper(self) -> Sequence[float]: ...

    def is_valid(self, q: Sequence[float]) -> bool: ...


def dimension(space: ConfigurationSpace) -> int:
    """The number of joints, after checking that the bounds agree with each other."""
    lower, upper = space.lower, space.upper
    if len(lower) != len(upper) or len(lower) == 0:
        raise ValueError(f"space bounds disagree: {len(lower)} lower, {len(upper)} upper values")
    for i, (lo, hi) in enumerate(zip(lower, upper)):
        if not (math.isfinite(lo) and math.isfinite(hi)) or lo > hi:
            raise ValueError(f"space bounds of joint {i} are not a finite interval: [{lo}, {hi}]")
    return len(lower)


def max_extent(space: ConfigurationSpace) -> float:
    """The diagonal of the bounding box (OMPL's ``getMaximumExtent`` for a real vector space)."""
    return math.sqrt(sum((hi - lo) ** 2 for lo, hi in zip(space.lower, space.upper)))


def resolution_of(space: ConfigurationSpace) -> float:
    """The largest step between checks: the space's own ``resolution`` or 0.1 % of its extent."""
    own = getattr(space, "resolution", None)
    if own is not None:
        if not (isinstance(own, (int, float)) and own > 0 and math.isfinite(own)):
            raise ValueError(f"space resolution must be a positive number, not {own!r}")
        return float(own)
    extent = max_extent(space)
    return DEFAULT_RESOLUTION_FRACTION * extent if extent > 0 else 1e-3


def within_bounds(space: ConfigurationSpace, q: Sequence[float]) -> bool:
    """Whether every joint value of ``q`` lies inside the limits (a little float slack allowed)."""
    return all(lo - 1e-9 <= v <= hi + 1e-9 for v, lo, hi in zip(q, space.lower, space.upper))
