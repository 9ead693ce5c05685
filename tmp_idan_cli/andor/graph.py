"""AND/OR graph: a domain compiled once into integer-indexed nodes, hyper-arcs and adjacency.

Every augmented graph of a network shares one ``AndOrGraph``; the per-graph online state lives in
``andor/augmented.py``.  Indices follow the domain's declaration order, which is also the order used
to break ties, so everything built on these indices is deterministic.
"""

from __future__ import annotations

from dataclasses import dataclass

from tmp_idan_cli.errors import Problem, SemanticError
from tmp_idan_cli.schema.domain import (
    Action,
    Arm,
    Condition,
    Cost,
    CostTerm,
    Domain,
    ObjectSelector,
    Terminal,
)


@dataclass(frozen=True, slots=True)
class Arc:
    """One hyper-arc, compiled: children in AND achieve ``parent``; arcs sharing a parent are in OR."""

    index: int  # declaration order in the domain
    id: str
    parent: int
    children: tuple[int, ...]
    constant: float  # the constant part of the cost (the whole cost of a static graph)
    terms: tuple[tuple[CostTerm, float], ...]  # (term, weight), evaluated on the scene online
    selector: ObjectSelector | None
    when: tuple[Condition, ...]
    actions: tuple[Action, ...]
    arms: tuple[Arm, ...]  # distinct acting arms of ``actions``, in order of first use

    @property
    def binds(self) -> bool:
        return self.selector is not None and self.selector.binds


class AndOrGraph:
    """G = <N, H> of a domain (plus its virtual node, if any), as flat tuples indexed by integers.

    Memory is O(N + Σ|children|): the node tables, one record per hyper-arc and the two adjacency
    lists (each hyper-arc appears once in ``by_parent`` and once per child in ``by_child``).
    """

    __slots__ = (
        "name",
        "node_ids",
        "node_index",
        "node_cost",
        "terminal",
        "arcs",
        "arc_index",
        "by_parent",
        "by_child",
        "virtual",
        "goal",
    )

    def __init__(
        self,
        name: str,
        node_ids: tuple[str, ...],
        node_cost: tuple[float, ...],
        terminal: tuple[Terminal | None, ...],
        arcs: tuple[Arc, ...],
        virtual: int | None,
        goal: int | None,
    ):
        self.name = name
        self.node_ids = node_ids
        self.node_index = {node: i for i, node in enumerate(node_ids)}
        self.node_cost = node_cost
        self.terminal = terminal
        self.arcs = arcs
        self.arc_index = {arc.id: arc.index for arc in arcs}
        by_parent: list[list[int]] = [[] for _ in node_ids]
        by_child: list[list[int]] = [[] for _ in node_ids]
        for arc in arcs:
            by_parent[arc.parent].append(arc.index)
            # A child listed twice in one hyper-arc still counts once for adjacency.
            for child in dict.fromkeys(arc.children):
                by_child[child].append(arc.index)
        self.by_parent: tuple[tuple[int, ...], ...] = tuple(map(tuple, by_parent))
        self.by_child: tuple[tuple[int, ...], ...] = tuple(map(tuple, by_child))
        self.virtual = virtual
        self.goal = goal

    @classmethod
    def from_domain(cls, domain: Domain) -> AndOrGraph:
        """Compile a validated domain; the virtual node, if declared, becomes the last node."""
        node_ids = list(domain.nodes)
        node_cost = [node.cost for node in domain.nodes.values()]
        terminal = [node.terminal for node in domain.nodes.values()]
        virtual: int | None = None
        if domain.virtual is not None:
            virtual = len(node_ids)
            node_ids.append(domain.virtual)
            node_cost.append(0.0)
            terminal.append(None)
        index = {node: i for i, node in enumerate(node_ids)}
        problems: list[Problem] = []

        def resolve(node: str, key_path: str) -> int:
            if node in index:
                return index[node]
            problems.append(_problem(domain, key_path, f"unknown node {node!r}"))
            return -1

        arcs = []
        for i, (arc_id, arc) in enumerate(domain.hyper_arcs.items()):
            key = f"hyper_arcs.{arc_id}"
            parent = resolve(arc.parent, f"{key}.parent")
            children = tuple(resolve(c, f"{key}.children[{j}]") for j, c in enumerate(arc.children))
            cost = arc.cost if isinstance(arc.cost, Cost) else Cost(constant=arc.cost)
            arcs.append(
                Arc(
                    index=i,
                    id=arc_id,
                    parent=parent,
                    children=children,
                    constant=float(cost.constant),
                    terms=tuple((term, float(w)) for term, w in cost.terms.items()),
                    selector=arc.object,
                    when=tuple(arc.when),
                    actions=tuple(arc.actions),
                    arms=tuple(dict.fromkeys(action.arm for action in arc.actions)),
                )
            )
        goal = _goal(domain, index, problems)
        if problems:
            raise SemanticError(problems)
        return cls(domain.name, tuple(node_ids), tuple(node_cost), tuple(terminal), tuple(arcs), virtual, goal)

    @property
    def n_nodes(self) -> int:
        return len(self.node_ids)

    def is_leaf(self, node: int) -> bool:
        """A leaf is no hyper-arc's parent: a state that holds at the start."""
        return not self.by_parent[node]

    def arc(self, arc_id: str) -> Arc:
        return self.arcs[self.arc_index[arc_id]]

    def index_of(self, node: str) -> int:
        return self.node_index[node]


def _problem(domain: Domain, key_path: str, message: str) -> Problem:
    # The compiled model has no source positions; the schema layer reports these with lines first,
    # so this only fires for domains built in code.
    return Problem(f"<domain {domain.name}>", 1, 1, key_path, message)


def _goal(domain: Domain, index: dict[str, int], problems: list[Problem]) -> int | None:
    if domain.goal is not None:
        if domain.goal not in index:
            problems.append(_problem(domain, "goal", f"unknown node {domain.goal!r}"))
            return None
        return index[domain.goal]
    successes = [node for node, spec in domain.nodes.items() if spec.terminal is Terminal.SUCCESS]
    return index[successes[0]] if successes else None
