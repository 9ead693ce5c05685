"""Test doubles of the configuration-space protocol: small box worlds with known geometry."""

from __future__ import annotations

from typing import Any

from tmp_idan_cli.motion.benchmark import BoxWorld, arm_world, wall_with_window
from tmp_idan_cli.motion.planner import default_max_checks, plan_motion
from tmp_idan_cli.motion.result import MotionResult

UNIT = ((0.0, 0.0), (1.0, 1.0))


def plan(space: Any, start: Any, goal: Any, **kwargs: Any) -> MotionResult:
    """``plan_motion`` with the default 1 s check budget but a 60 s clock: on a loaded machine the
    clock must never be what ends a test's query (results would then depend on the load)."""
    kwargs.setdefault("max_checks", default_max_checks(1.0))
    kwargs.setdefault("time_limit_s", 60.0)
    return plan_motion(space, start, goal, **kwargs)


def open_square() -> BoxWorld:
    """The unit square with nothing in it."""
    return BoxWorld(*UNIT, resolution=0.01)


def gap_wall(gap: tuple[float, float] = (0.45, 0.55)) -> BoxWorld:
    """The unit square with a wall at x in (0.45, 0.55) open only for y in ``gap``."""
    lo, hi = gap
    return BoxWorld(*UNIT, blocks=(((0.45, 0.55), (-1.0, lo)), ((0.45, 0.55), (hi, 2.0))), resolution=0.01)


def shell_around(cx: float, cy: float, inner: float = 0.05, outer: float = 0.1) -> BoxWorld:
    """The unit square with a closed square ring around (cx, cy): the centre is valid, unreachable."""
    blocks = (
        ((cx - outer, cx + outer), (cy + inner, cy + outer)),
        ((cx - outer, cx + outer), (cy - outer, cy - inner)),
        ((cx - outer, cx - inner), (cy - outer, cy + outer)),
        ((cx + inner, cx + outer), (cy - outer, cy + outer)),
    )
    return BoxWorld(*UNIT, blocks=blocks, resolution=0.01)


def arm(window: float = 1.0) -> BoxWorld:
    """The 7-D Baxter-sized world of the benchmark, without the check cost."""
    return arm_world(check_cost_s=0.0, window=window)


def arm_narrow() -> BoxWorld:
    """The 7-D world whose wall window is a narrow passage (0.3 rad in joints 1 and 2)."""
    return arm_world(check_cost_s=0.0, window=0.3)


# Start and goal on either side of the wall in the 7-D worlds (joint 0 is -0.8 / +0.8).
ARM_START = (-0.8, -1.8, 2.0, 1.0, 0.5, 0.3, 0.0)
ARM_GOAL = (0.8, -1.6, 1.8, 1.5, -0.5, 0.8, 1.0)

__all__ = [
    "ARM_GOAL",
    "ARM_START",
    "BoxWorld",
    "arm",
    "arm_narrow",
    "gap_wall",
    "open_square",
    "plan",
    "shell_around",
    "wall_with_window",
]
