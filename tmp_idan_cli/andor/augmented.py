"""AND/OR graph: one augmented graph G^a_i = <N ∪ {n^v}, H ∪ H^v> and its online state.

The structure (nodes, hyper-arcs, adjacency) is the shared ``AndOrGraph``; an augmented graph adds
only what changes while it is being followed: the achieved nodes (initially the virtual node, which
stands for configuration i), the bound object, the candidates excluded after motion failures, the
progress flag and the status.  Growing one is therefore a handful of small allocations.
"""

from __future__ import annotations

from enum import Enum
from typing import Any

from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.schema.domain import Terminal


class GraphStatus(str, Enum):
    OPEN = "open"  # being followed
    SOLVED = "solved"  # ended at the success terminal
    FAILED = "failed"  # ended at a failure terminal (one re-arrangement done): the network grows
    ABANDONED = "abandoned"  # left early: no candidate left, an execution failure, or interrupted


class AugmentedGraph:
    """The i-th graph of a network: the shared domain graph plus the virtual node ``INIT#i``."""

    __slots__ = ("graph", "index", "achieved", "bound", "excluded", "progress", "status", "terminal")

    def __init__(self, graph: AndOrGraph, index: int):
        if graph.virtual is None:
            raise ValueError(f"graph {graph.name!r} declares no virtual node and cannot be augmented")
        self.graph = graph
        self.index = index
        # One flag per node: O(n) per graph and O(1) membership in the feasibility test.
        self.achieved = bytearray(graph.n_nodes)
        self.achieved[graph.virtual] = 1
        self.bound: str | None = None  # the object bound by a target/other/any hyper-arc
        self.excluded: set[tuple[str, str | None]] = set()  # (hyper-arc, object) after no_ik/no_motion_plan
        # Some task succeeded here, so the configuration has changed (set by the planner on each
        # successful acknowledgement; a logical hyper-arc without actions changes nothing).
        self.progress = False
        self.status = GraphStatus.OPEN
        self.terminal: str | None = None  # the terminal node that ended the graph, if any

    @property
    def label(self) -> str:
        """The virtual node's name for this configuration, as in the paper's ``INIT#0``."""
        assert self.graph.virtual is not None
        return f"{self.graph.node_ids[self.graph.virtual].upper()}#{self.index}"

    def is_achieved(self, node: str) -> bool:
        return bool(self.achieved[self.graph.node_index[node]])

    def achieved_nodes(self) -> tuple[str, ...]:
        """Achieved nodes in declaration order; the virtual node is reported by its label."""
        ids = self.graph.node_ids
        virtual = self.graph.virtual
        return tuple(self.label if i == virtual else ids[i] for i, flag in enumerate(self.achieved) if flag)

    def exclude(self, hyper_arc: str, object_id: str | None) -> None:
        self.excluded.add((hyper_arc, object_id))

    def achieve(self, arc_index: int, object_id: str | None) -> Terminal | None:
        """Record a completed hyper-arc: its parent is achieved and its object bound.

        Returns the parent's terminal kind; a terminal also ends the graph (solved or failed).
        """
        graph = self.graph
        parent = graph.arcs[arc_index].parent
        self.achieved[parent] = 1
        if object_id is not None:
            self.bound = object_id
        kind = graph.terminal[parent]
        if kind is not None:
            self.terminal = graph.node_ids[parent]
            self.status = GraphStatus.SOLVED if kind is Terminal.SUCCESS else GraphStatus.FAILED
        return kind

    def abandon(self) -> None:
        if self.status is GraphStatus.OPEN:
            self.status = GraphStatus.ABANDONED

    def to_json(self) -> dict[str, Any]:
        return {
            "index": self.index,
            "label": self.label,
            "status": self.status.value,
            "terminal": self.terminal,
            "achieved": list(self.achieved_nodes()),
            "bound": self.bound,
            "excluded": [list(pair) for pair in sorted(self.excluded, key=_pair_key)],
            "progress": self.progress,
        }


def _pair_key(pair: tuple[str, str | None]) -> tuple[str, str]:
    return (pair[0], pair[1] or "")
