"""Motion planner: OMPL planning over a small collision-checking protocol.

The names below import nothing heavy; OMPL is loaded on the first query that needs a search.
"""

from tmp_idan_cli.motion.path_check import densify, path_is_valid, path_length
from tmp_idan_cli.motion.planner import DIRECT, default_max_checks, plan_motion
from tmp_idan_cli.motion.planners import DEFAULT_PLANNER, PLANNERS, planner_names
from tmp_idan_cli.motion.protocol import ConfigurationSpace, resolution_of
from tmp_idan_cli.motion.result import MotionResult, MotionStatus

__all__ = [
    "DEFAULT_PLANNER",
    "DIRECT",
    "PLANNERS",
    "ConfigurationSpace",
    "MotionResult",
    "MotionStatus",
    "default_max_checks",
    "densify",
    "path_is_valid",
    "path_length",
    "plan_motion",
    "planner_names",
    "resolution_of",
]
