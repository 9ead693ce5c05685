"""Test helpers: compact builders for static AND/OR graphs (a node-cost map and hyper-arc tuples)."""

from __future__ import annotations

from typing import Iterable, Mapping

from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.schema.domain import Domain

ArcSpec = tuple[str, Iterable[str], str, float]  # (id, children, parent, cost)


def static_domain(nodes: Mapping[str, float], arcs: Iterable[ArcSpec], goal: str | None = None) -> Domain:
    return Domain.model_validate({
        "name": "test",
        "goal": goal,
        "nodes": {n: {"cost": c} for n, c in nodes.items()},
        "hyper_arcs": {a: {"children": list(ch), "parent": p, "cost": c} for a, ch, p, c in arcs},
    })


def static_graph(nodes: Mapping[str, float], arcs: Iterable[ArcSpec], goal: str | None = None) -> AndOrGraph:
    return AndOrGraph.from_domain(static_domain(nodes, arcs, goal))
