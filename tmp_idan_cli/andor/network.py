"""AND/OR graph: the graph network Γ = (𝒢, T), grown one augmented graph at a time.

Each transition t_i records why G^a_i was left for G^a_{i+1}.  The depth of the network is the
number of graphs; ``depth_limit`` bounds it (``None``: unbounded).  All graphs share one compiled
``AndOrGraph``, so growing the network costs O(n) bytes per graph.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Any

from tmp_idan_cli.andor.augmented import AugmentedGraph, GraphStatus
from tmp_idan_cli.andor.graph import AndOrGraph


class TransitionReason(str, Enum):
    FAILURE_TERMINAL = "failure_terminal"  # the graph ended at a failure node (an object was moved)
    EXECUTION_FAILURE = "execution_failure"  # a task failed in execution: retry on the current configuration
    NO_CANDIDATES = "no_candidates"  # every feasible candidate failed motion planning


@dataclass(frozen=True)
class Transition:
    """t_i: G^a_target = t_i(G^a_source)."""

    source: int
    target: int
    reason: TransitionReason

    def to_json(self) -> dict[str, Any]:
        return {"source": self.source, "target": self.target, "reason": self.reason.value}


class DepthLimitReached(Exception):
    """Growing would exceed the network's depth limit (the loop checks ``can_grow`` first)."""


class GraphNetwork:
    """An AND/OR graph network over one domain graph."""

    def __init__(self, graph: AndOrGraph, depth_limit: int | None = None):
        if depth_limit is not None and depth_limit < 1:
            raise ValueError(f"depth limit must be at least 1, got {depth_limit}")
        self.graph = graph
        self.depth_limit = depth_limit
        self.graphs: list[AugmentedGraph] = []
        self.transitions: list[Transition] = []

    @property
    def depth(self) -> int:
        return len(self.graphs)

    @property
    def can_grow(self) -> bool:
        return self.depth_limit is None or len(self.graphs) < self.depth_limit

    @property
    def current(self) -> AugmentedGraph | None:
        return self.graphs[-1] if self.graphs else None

    def grow(self, reason: TransitionReason | None = None) -> AugmentedGraph:
        """AddNewGraph: augment the domain graph with the virtual node of the next configuration.

        ``reason`` is required from the second graph on; it becomes the transition from the last one.
        """
        if not self.can_grow:
            raise DepthLimitReached(f"depth limit {self.depth_limit} reached")
        index = len(self.graphs)
        if index:
            if reason is None:
                raise ValueError("a transition reason is needed to grow past the first graph")
            self.graphs[-1].abandon()
            self.transitions.append(Transition(index - 1, index, reason))
        elif reason is not None:
            raise ValueError("the first graph has no transition into it")
        graph = AugmentedGraph(self.graph, index)
        self.graphs.append(graph)
        return graph

    def transition_into(self, index: int) -> Transition | None:
        return self.transitions[index - 1] if index > 0 else None

    @property
    def solved(self) -> bool:
        return bool(self.graphs) and self.graphs[-1].status is GraphStatus.SOLVED

    def to_json(self) -> dict[str, Any]:
        return {
            "domain": self.graph.name,
            "depth": self.depth,
            "depth_limit": self.depth_limit,
            "graphs": [g.to_json() for g in self.graphs],
            "transitions": [t.to_json() for t in self.transitions],
        }
