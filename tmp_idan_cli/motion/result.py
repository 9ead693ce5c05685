"""Motion planner: the typed outcome of one motion query."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

Config = tuple[float, ...]


class MotionStatus(str, Enum):
    """How a motion query ended."""

    SOLVED = "solved"  # a path was found and re-checked densely
    NO_PATH = "no_path"  # no path within the budget (checks, time) or none exists
    INVALID_START = "invalid_start"  # the start configuration is in collision or out of bounds
    INVALID_GOAL = "invalid_goal"  # the goal configuration is in collision or out of bounds
    CANCELLED = "cancelled"  # the caller's cancel() returned true


@dataclass(frozen=True)
class MotionResult:
    """One motion query's answer; ``path`` is empty unless the status is SOLVED.

    ``path`` holds the vertices of the simplified path, start and goal exactly as given; every
    straight segment between them was checked densely (``path_check.path_is_valid`` at the
    space's resolution holds). ``waypoints(step)`` interpolates it for execution.

    ``planner`` names what produced the path: the requested planner, or ``"direct"`` when the
    straight line from start to goal was already valid. ``validity_checks`` counts every call to
    the space's ``is_valid`` made for this query, the final dense re-check included.
    ``hit_time_limit`` says the wall-clock bound ended the search before the check budget did:
    such a result may not reproduce with the same seed.
    """

    status: MotionStatus
    path: tuple[Config, ...]
    planner: str
    time_s: float
    validity_checks: int
    path_length: float | None = None
    message: str = ""
    hit_time_limit: bool = False

    @property
    def solved(self) -> bool:
        return self.status is MotionStatus.SOLVED

    def waypoints(self, max_step: float) -> tuple[Config, ...]:
        """The path with points inserted at most ``max_step`` apart, for execution.

        Re-check ``path`` (the vertices), not these: the same step then visits the same points.
        """
        from tmp_idan_cli.motion.path_check import densify

        return tuple(densify(self.path, max_step))
