"""Motion planner: joint-space paths: densifying, dense validity re-checks and length."""

from __future__ import annotations

import math
from typing import Callable, Iterator, Sequence

from tmp_idan_cli.motion.protocol import ConfigurationSpace

Config = tuple[float, ...]


def segment_steps(a: Sequence[float], b: Sequence[float], max_step: float) -> int:
    """How many equal steps keep the Euclidean joint-space move from ``a`` to ``b`` within ``max_step``.

    So no joint moves more than ``max_step`` in a step either. This is OMPL's own discretization
    (``ceil(distance / longest valid segment)``), so a dense re-check at the planner's resolution
    visits the very configurations OMPL checked instead of points a hair beside them (with a
    per-joint count, 3 in 600 2-D paths clipped a wall corner between OMPL's samples).
    """
    if max_step <= 0:
        raise ValueError(f"max_step must be positive, not {max_step}")
    if len(a) != len(b):
        raise ValueError(f"configurations of different sizes: {len(a)} and {len(b)}")
    return max(1, math.ceil(math.dist(a, b) / max_step))


def _segment(a: Sequence[float], b: Sequence[float], max_step: float) -> Iterator[Config]:
    """The points after ``a`` up to and including ``b``, evenly spaced."""
    n = segment_steps(a, b, max_step)
    for k in range(1, n):
        t = k / n
        yield tuple(x + t * (y - x) for x, y in zip(a, b))
    yield tuple(float(v) for v in b)


def densify(path: Sequence[Sequence[float]], max_step: float) -> list[Config]:
    """The path with points inserted so that consecutive points are at most ``max_step`` apart.

    The original waypoints are kept exactly; an empty path stays empty.
    """
    if not path:
        return []
    out: list[Config] = [tuple(float(v) for v in path[0])]
    for a, b in zip(path, path[1:]):
        out.extend(_segment(a, b, max_step))
    return out


def first_invalid(
    is_valid: Callable[[Sequence[float]], bool], path: Sequence[Sequence[float]], max_step: float
) -> int | None:
    """Index of the first segment whose densified points fail ``is_valid`` (-1: the first point).

    Points are checked in path order, so a query stops at the first collision it meets.
    """
    if not path:
        return None
    if not is_valid(path[0]):
        return -1
    for i, (a, b) in enumerate(zip(path, path[1:])):
        for q in _segment(a, b, max_step):
            if not is_valid(q):
                return i
    return None


def bisection_order(n: int) -> list[int]:
    """The interior indices 1..n-1 of an n-step segment, midpoints first (as OMPL's validator).

    A blocked straight line is usually blocked in the middle: this finds it in a few checks.
    """
    order: list[int] = []
    spans = [(0, n)]
    while spans:
        nxt = []
        for lo, hi in spans:
            if hi - lo > 1:
                mid = (lo + hi) // 2
                order.append(mid)
                nxt += [(lo, mid), (mid, hi)]
        spans = nxt
    return order


def motion_is_valid(
    is_valid: Callable[[Sequence[float]], bool], a: Sequence[float], b: Sequence[float], max_step: float
) -> bool:
    """Whether the straight joint-space motion from ``a`` to ``b`` is valid between its ends.

    The ends themselves are not checked (the caller knows them); the interior points, at most
    ``max_step`` apart, are checked midpoints first and the test stops at the first failure.
    """
    n = segment_steps(a, b, max_step)
    for k in bisection_order(n):
        t = k / n
        if not is_valid(tuple(x + t * (y - x) for x, y in zip(a, b))):
            return False
    return True


def path_is_clear(
    is_valid: Callable[[Sequence[float]], bool], path: Sequence[Sequence[float]], max_step: float
) -> bool:
    """Whether every point of the path, densified to ``max_step``, passes ``is_valid``.

    The same points as ``first_invalid`` checks, in another order: the waypoints first, then each
    segment's interior midpoints first, so a path that clips something (a coarse search's, before
    its repair) is usually rejected in a few checks instead of after everything in front of the clip.
    An empty path is not clear.
    """
    if not path or not all(is_valid(q) for q in path):
        return False
    return all(motion_is_valid(is_valid, a, b, max_step) for a, b in zip(path, path[1:]))


def path_is_valid(space: ConfigurationSpace, path: Sequence[Sequence[float]], max_step: float) -> bool:
    """Whether every point of the path, densified to ``max_step``, is valid in ``space``.

    Re-checking a planned path (its vertices, ``MotionResult.path``) at ``resolution_of(space)``
    checks exactly the configurations the planner checked. An empty path is not valid.
    """
    return bool(path) and first_invalid(space.is_valid, path, max_step) is None


def path_length(path: Sequence[Sequence[float]]) -> float:
    """The sum of the Euclidean joint-space distances between consecutive waypoints (radians)."""
    return sum(math.dist(a, b) for a, b in zip(path, path[1:]))
