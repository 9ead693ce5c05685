"""AND/OR graph: static solving of a graph with its tree cost (the ``tmp-idan solve`` command).

The cost of a leaf (a node that is no hyper-arc's parent) is its node cost; the cost of any other
node is its node cost plus the cheapest, over its hyper-arcs, of the hyper-arc cost plus the sum of
its children's costs.  These equations are solved with Knuth's generalization of Dijkstra's
algorithm to superior functions (Knuth 1977, "A generalization of Dijkstra's algorithm"): nodes are
settled in order of cost from a priority queue, and a hyper-arc offers its parent a cost once all of
its children are settled.  Cycles are therefore harmless (a node on a cycle with no way out is never
settled) and the run takes O((N + H) log N + Σ|children|).

Static solving uses only the *constant* of a hyper-arc's cost: the weighted terms (distances,
sizes) need a scene to be evaluated and are ignored here; ``SolveResult.ignored_terms`` names the
hyper-arcs that had some.

Ties are broken deterministically: among equal costs the queue settles the lower node index first,
and a node keeps the earliest-declared of its equally cheap hyper-arcs complete when it is settled.
"""

from __future__ import annotations

import heapq
import math
import sys
from dataclasses import dataclass
from typing import Any

from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.errors import Problem, SemanticError


@dataclass(frozen=True)
class SolveResult:
    """The cheapest solution tree of ``goal``, or ``solved=False`` when the goal cannot be derived.

    ``hyper_arcs`` is in a valid execution order: each hyper-arc's children are leaves or parents of
    hyper-arcs earlier in the tuple.  A node shared by two branches of the tree is counted twice in
    ``cost`` (tree cost) but its hyper-arcs are listed once.
    """

    solved: bool
    cost: float | None
    hyper_arcs: tuple[str, ...]
    goal: str
    ignored_terms: tuple[str, ...] = ()

    def to_json(self) -> dict[str, Any]:
        return {
            "goal": self.goal,
            "solved": self.solved,
            "cost": self.cost,
            "hyper_arcs": list(self.hyper_arcs),
            "ignored_terms": list(self.ignored_terms),
        }


def solve(graph: AndOrGraph, goal: str | None = None) -> SolveResult:
    """Solve ``goal`` (default: the graph's goal, i.e. ``goal:`` or the success terminal)."""
    target = _resolve_goal(graph, goal)
    node_cost = graph.node_cost
    arcs = graph.arcs
    by_child = graph.by_child
    n = graph.n_nodes

    settled = [False] * n
    cost = [0.0] * n
    best_arc = [-1] * n  # the hyper-arc that achieves each settled non-leaf node
    offered = [float("inf")] * n  # cheapest cost offered so far to a not-yet-settled node
    # Children still unsettled per hyper-arc (a child repeated in one hyper-arc counts once).
    missing = [len(set(arc.children)) for arc in arcs]

    overflowed: set[int] = set()  # parents offered only a tree cost beyond float range
    heap = [(node_cost[v], v) for v in range(n) if graph.is_leaf(v)]
    heapq.heapify(heap)
    while heap:
        c, v = heapq.heappop(heap)
        if settled[v]:
            continue  # a stale, dearer offer
        settled[v] = True
        cost[v] = c
        if v == target:
            break  # everything the goal's tree needs is settled already
        for a in by_child[v]:
            missing[a] -= 1
            if missing[a]:
                continue
            arc = arcs[a]
            p = arc.parent
            if settled[p]:
                continue
            # fsum: exact, so equal trees tie exactly; a shared sub-tree counts once per use, so
            # totals can double with every level and leave float range: such an offer is dropped
            try:
                total = math.fsum([node_cost[p], arc.constant, *(cost[child] for child in arc.children)])
            except OverflowError:
                total = math.inf
            if math.isinf(total):
                overflowed.add(p)
                continue
            if total < offered[p] or (total == offered[p] and a < best_arc[p]):
                offered[p] = total
                best_arc[p] = a
                heapq.heappush(heap, (total, p))

    goal_id = graph.node_ids[target]
    ignored = tuple(arc.id for arc in arcs if arc.terms)
    if not settled[target]:
        if overflowed:
            raise SemanticError([Problem(f"<graph {graph.name}>", 1, 1, "goal", f"'{goal_id}' has no tree "
                                         f"cost within {sys.float_info.max:.3g}: a shared sub-tree counts "
                                         "once per use, so its cost doubles with every level that shares it")])
        return SolveResult(False, None, (), goal_id, ignored)
    order = _execution_order(graph, target, best_arc)
    return SolveResult(True, cost[target], order, goal_id, ignored)


def _execution_order(graph: AndOrGraph, goal: int, best_arc: list[int]) -> tuple[str, ...]:
    """Post-order walk of the solution tree: children (in declared order) before their parent.

    Every child of a chosen hyper-arc was settled before its parent, so the walk cannot loop; it is
    iterative because a deep chain would exceed Python's recursion limit.
    """
    arcs = graph.arcs
    order: list[str] = []
    visited = {goal}
    stack: list[tuple[int, int]] = [(goal, 0)]  # (node, index of the next child to visit)
    while stack:
        node, next_child = stack[-1]
        a = best_arc[node]
        children = arcs[a].children if a >= 0 else ()
        if next_child < len(children):
            stack[-1] = (node, next_child + 1)
            child = children[next_child]
            if child not in visited:
                visited.add(child)
                stack.append((child, 0))
            continue
        stack.pop()
        if a >= 0:
            order.append(arcs[a].id)
    return tuple(order)


def _resolve_goal(graph: AndOrGraph, goal: str | None) -> int:
    where = f"<graph {graph.name}>"
    if goal is None:
        if graph.goal is None:
            message = "no goal: name one with `goal:` or mark a node `terminal: success`"
            raise SemanticError([Problem(where, 1, 1, "goal", message)])
        return graph.goal
    if goal not in graph.node_index:
        raise SemanticError([Problem(where, 1, 1, "goal", f"unknown node {goal!r}")])
    return graph.node_index[goal]
