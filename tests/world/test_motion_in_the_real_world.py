"""OMPL's search on the real Baxter planning copy, for a query the straight line cannot answer."""

from __future__ import annotations

import random

from tmp_idan_cli.motion.path_check import motion_is_valid, path_is_valid
from tmp_idan_cli.motion.planner import plan_motion
from tmp_idan_cli.motion.protocol import resolution_of
from tmp_idan_cli.schema.domain import Arm


def _blocked_query(space, rng: random.Random):  # type: ignore[no-untyped-def]
    """Two valid configurations whose straight joint-space line is not collision-free."""
    step = resolution_of(space)
    while True:
        a = [rng.uniform(lo, hi) for lo, hi in zip(space.lower, space.upper)]
        b = [rng.uniform(lo, hi) for lo, hi in zip(space.lower, space.upper)]
        if space.is_valid(a) and space.is_valid(b) and not motion_is_valid(space.is_valid, a, b, step):
            return a, b


def test_rrtconnect_finds_a_collision_free_path_around_the_robot_and_table(world) -> None:  # type: ignore[no-untyped-def]
    space = world.space(Arm.LEFT)
    start, goal = _blocked_query(space, random.Random(3))
    result = plan_motion(space, start, goal, planner="RRTConnect", time_limit_s=5.0, max_checks=40_000, seed=1)
    assert result.solved, result.message
    assert result.planner == "RRTConnect"  # the search ran: the direct line was blocked
    assert tuple(result.path[0]) == tuple(start) and tuple(result.path[-1]) == tuple(goal)
    assert path_is_valid(space, result.path, resolution_of(space))
    again = plan_motion(space, start, goal, planner="RRTConnect", time_limit_s=5.0, max_checks=40_000, seed=1)
    assert again.path == result.path  # same seed, same path, on the real collision model
