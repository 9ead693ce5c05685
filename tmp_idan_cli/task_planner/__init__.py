"""Task planner: feasible and optimal states, the cost function and the network-growing loop."""

from tmp_idan_cli.task_planner.feasible import ArcCandidates, Candidate, FeasibleSet, next_feasible_states
from tmp_idan_cli.task_planner.loop import Cancel, run_plan
from tmp_idan_cli.task_planner.optimal import next_optimal_state
from tmp_idan_cli.task_planner.result import MovedObject, PlanCounts, PlanResult, PlanStatus
from tmp_idan_cli.task_planner.selection import STRATEGIES, SelectionStrategy, get_strategy

__all__ = [
    "ArcCandidates",
    "Cancel",
    "Candidate",
    "FeasibleSet",
    "MovedObject",
    "PlanCounts",
    "PlanResult",
    "PlanStatus",
    "STRATEGIES",
    "SelectionStrategy",
    "get_strategy",
    "next_feasible_states",
    "next_optimal_state",
    "run_plan",
]
