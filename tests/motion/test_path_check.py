"""densify, path_is_valid and path_length on hand-made paths."""

from __future__ import annotations

import math

import pytest
from worlds import gap_wall, open_square

from tmp_idan_cli.motion.path_check import (
    densify,
    first_invalid,
    path_is_clear,
    path_is_valid,
    path_length,
    segment_steps,
)


def test_densify_keeps_waypoints_and_bounds_every_step() -> None:
    path = [(0.0, 0.0), (0.75, 1.0), (0.75, 1.5)]  # segments of length 1.25 and 0.5
    dense = densify(path, 0.25)
    assert dense[0] == (0.0, 0.0) and dense[-1] == (0.75, 1.5)
    assert (0.75, 1.0) in dense
    assert len(dense) == 1 + 5 + 2
    assert all(math.dist(p, q) <= 0.25 + 1e-12 for p, q in zip(dense, dense[1:]))


def test_densify_matches_ompls_discretization() -> None:
    # OMPL checks ceil(distance / step) equal steps: j / n of the way, j = 1 .. n.
    a, b = (0.1, 0.2), (0.7, 0.5)
    n = math.ceil(math.dist(a, b) / 0.01)
    expected = [tuple(x + (j / n) * (y - x) for x, y in zip(a, b)) for j in range(1, n)] + [b]
    assert densify([a, b], 0.01)[1:] == expected


def test_densify_of_an_exact_multiple_adds_no_extra_step() -> None:
    assert segment_steps((0.0,), (0.3,), 0.1) == 3
    assert densify([], 0.1) == []
    assert densify([(0.5, 0.5)], 0.1) == [(0.5, 0.5)]


def test_densify_rejects_a_non_positive_step() -> None:
    with pytest.raises(ValueError, match="max_step must be positive"):
        densify([(0.0,), (1.0,)], 0.0)


def test_path_length_sums_euclidean_segments() -> None:
    assert path_length([(0.0, 0.0), (3.0, 4.0), (3.0, 5.0)]) == pytest.approx(6.0)
    assert path_length([(1.0, 1.0)]) == 0.0
    assert path_length(densify([(0.0, 0.0), (1.0, 1.0)], 0.01)) == pytest.approx(math.sqrt(2))


def test_path_is_valid_finds_a_wall_between_valid_waypoints() -> None:
    world = gap_wall()
    through_wall = [(0.1, 0.1), (0.9, 0.1)]  # both ends valid, the wall between them
    through_gap = [(0.1, 0.5), (0.9, 0.5)]
    assert all(world.is_valid(q) for q in through_wall)
    assert not path_is_valid(world, through_wall, 0.01)
    assert first_invalid(world.is_valid, through_wall, 0.01) == 0
    assert path_is_valid(world, through_gap, 0.01)


def test_path_is_valid_rejects_empty_and_invalid_first_points() -> None:
    assert not path_is_valid(open_square(), [], 0.01)
    world = gap_wall()
    assert first_invalid(world.is_valid, [(0.5, 0.1), (0.1, 0.1)], 0.01) == -1


@pytest.mark.parametrize("n", [1, 2, 3, 7, 8, 100])
def test_bisection_order_visits_every_interior_index_once(n: int) -> None:
    from tmp_idan_cli.motion.path_check import bisection_order

    order = bisection_order(n)
    assert sorted(order) == list(range(1, n))
    if n > 1:
        assert order[0] == n // 2


def test_motion_is_valid_checks_the_interior_midpoint_first() -> None:
    from tmp_idan_cli.motion.path_check import motion_is_valid

    world = gap_wall()
    assert not motion_is_valid(world.is_valid, (0.1, 0.1), (0.9, 0.1), 0.01)
    assert world.checks == 1  # the midpoint (0.5, 0.1) is in the wall
    assert motion_is_valid(world.is_valid, (0.1, 0.5), (0.9, 0.5), 0.01)
    assert world.checks == 1 + 79  # 80 steps: 79 interior points, the ends not re-checked


def _recording(world):  # type: ignore[no-untyped-def]
    asked: list[tuple[float, ...]] = []

    def is_valid(q):  # type: ignore[no-untyped-def]
        asked.append(tuple(q))
        return world.is_valid(q)

    return is_valid, asked


@pytest.mark.parametrize("path", [
    [(0.1, 0.1), (0.9, 0.1)],  # through the wall
    [(0.1, 0.5), (0.9, 0.5)],  # through the gap
    [(0.1, 0.1), (0.3, 0.5), (0.7, 0.5), (0.9, 0.1)],  # around through the gap
    [(0.1, 0.1), (0.3, 0.5), (0.7, 0.1), (0.9, 0.5)],  # clips the wall in its middle segment
    [(0.5, 0.1), (0.1, 0.1)],  # starts in the wall
])
def test_path_is_clear_agrees_with_the_ordered_check_on_the_same_points(path) -> None:  # type: ignore[no-untyped-def]
    world = gap_wall()
    clear_check, clear_asked = _recording(world)
    ordered_check, ordered_asked = _recording(world)
    assert path_is_clear(clear_check, path, 0.01) == (first_invalid(ordered_check, path, 0.01) is None)
    dense = set(densify(path, 0.01))
    assert set(clear_asked) <= dense  # never a point the executor's check would not visit
    if first_invalid(world.is_valid, path, 0.01) is None:
        assert set(clear_asked) == dense  # a clear path had every point checked


def test_path_is_clear_rejects_a_clipping_path_in_fewer_checks() -> None:
    # The wall sits in the middle of a long segment: path order walks up to it, midpoints hit it.
    world = gap_wall()
    path = [(0.0, 0.1), (1.0, 0.1)]
    clear_check, clear_asked = _recording(world)
    ordered_check, ordered_asked = _recording(world)
    assert not path_is_clear(clear_check, path, 0.01)
    assert first_invalid(ordered_check, path, 0.01) == 0
    assert len(clear_asked) < len(ordered_asked) // 4
    assert not path_is_clear(world.is_valid, [], 0.01)
