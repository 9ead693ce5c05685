"""AND/OR graphs: the graph, its augmented form, the graph network and static solving."""

from tmp_idan_cli.andor.augmented import AugmentedGraph, GraphStatus
from tmp_idan_cli.andor.graph import AndOrGraph, Arc
from tmp_idan_cli.andor.network import DepthLimitReached, GraphNetwork, Transition, TransitionReason
from tmp_idan_cli.andor.solve import SolveResult, solve

__all__ = [
    "AndOrGraph",
    "Arc",
    "AugmentedGraph",
    "DepthLimitReached",
    "GraphNetwork",
    "GraphStatus",
    "SolveResult",
    "Transition",
    "TransitionReason",
    "solve",
]
