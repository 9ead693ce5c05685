"""AndOrGraph: compilation of a domain into indices and adjacency."""

from __future__ import annotations

import pytest

from andor_builders import static_graph
from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.bench.engine import clutter_domain
from tmp_idan_cli.errors import SemanticError
from tmp_idan_cli.schema.domain import Arm, CostTerm, Domain, ObjectSelector


def test_indices_follow_declaration_order_and_virtual_node_comes_last() -> None:
    graph = AndOrGraph.from_domain(clutter_domain())
    assert graph.node_ids[:2] == ("target_held_left", "target_held_right")
    assert graph.virtual == graph.n_nodes - 1 and graph.node_ids[-1] == "init"
    assert [a.id for a in graph.arcs][:2] == ["resume_target_left", "resume_target_right"]
    assert [a.index for a in graph.arcs] == list(range(len(graph.arcs)))
    # The goal defaults to the success terminal.
    assert graph.goal is not None and graph.node_ids[graph.goal] == "target_retrieved"


def test_adjacency_lists_every_hyper_arc_by_parent_and_by_child() -> None:
    graph = static_graph({"a": 0, "b": 0, "p": 0, "q": 0},
                         [("h1", ["a", "b"], "p", 1), ("h2", ["a"], "p", 2), ("h3", ["p", "p"], "q", 1)])
    idx = graph.index_of
    assert graph.by_parent[idx("p")] == (0, 1)
    assert graph.by_child[idx("a")] == (0, 1)
    assert graph.by_child[idx("b")] == (0,)
    assert graph.by_child[idx("p")] == (2,)  # a child repeated in one hyper-arc is listed once
    assert graph.is_leaf(idx("a")) and not graph.is_leaf(idx("p"))


def test_costs_and_bindings_are_compiled() -> None:
    graph = AndOrGraph.from_domain(clutter_domain())
    arc = graph.arc("pick_other_left")
    assert arc.constant == 10.0
    assert dict(arc.terms)[CostTerm.TARGET_DISTANCE] == 4.0
    assert arc.selector is ObjectSelector.OTHER and arc.binds
    assert arc.arms == (Arm.LEFT,)
    assert graph.arc("hand_over").arms == (Arm.LEFT,)  # the receiving arm does not act on the table
    assert not graph.arc("store").binds
    assert graph.arc("store").constant == 1.0


def test_unknown_nodes_are_reported_together() -> None:
    domain = Domain.model_validate({
        "name": "broken", "nodes": {"a": {}},
        "hyper_arcs": {"h": {"children": ["a", "ghost"], "parent": "nowhere"}},
    })
    with pytest.raises(SemanticError) as caught:
        AndOrGraph.from_domain(domain)
    messages = sorted(str(p) for p in caught.value.problems)
    assert len(messages) == 2
    assert "hyper_arcs.h.children[1]: unknown node 'ghost'" in messages[0]
    assert "hyper_arcs.h.parent: unknown node 'nowhere'" in messages[1]
