"""Augmented graphs and the graph network: virtual nodes, online state, transitions, depth."""

from __future__ import annotations

import sys

import pytest

from andor_builders import static_graph
from tmp_idan_cli.andor.augmented import AugmentedGraph, GraphStatus
from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.andor.network import DepthLimitReached, GraphNetwork, Transition, TransitionReason
from tmp_idan_cli.bench.engine import clutter_domain, generated_domain
from tmp_idan_cli.schema.domain import Terminal


@pytest.fixture()
def clutter() -> AndOrGraph:
    return AndOrGraph.from_domain(clutter_domain())


def test_a_new_graph_has_only_its_virtual_node_achieved(clutter: AndOrGraph) -> None:
    g = AugmentedGraph(clutter, 3)
    assert g.label == "INIT#3"
    assert g.achieved_nodes() == ("INIT#3",)
    assert g.is_achieved("init") and not g.is_achieved("object_held_left")
    assert (g.bound, g.excluded, g.progress, g.status) == (None, set(), False, GraphStatus.OPEN)


def test_achieving_a_terminal_ends_the_graph(clutter: AndOrGraph) -> None:
    g = AugmentedGraph(clutter, 0)
    assert g.achieve(clutter.arc_index["pick_other_left"], "b1") is None
    assert g.bound == "b1" and g.status is GraphStatus.OPEN
    assert not g.progress  # only the planner knows whether the robot did anything
    assert g.achieve(clutter.arc_index["hand_over"], None) is None
    assert g.bound == "b1"  # ``held`` keeps the bound object
    assert g.achieve(clutter.arc_index["store"], None) is Terminal.FAILURE
    assert (g.status, g.terminal) == (GraphStatus.FAILED, "object_stored")
    solved = AugmentedGraph(clutter, 1)
    solved.achieve(clutter.arc_index["pick_target_right"], "red")
    assert solved.achieve(clutter.arc_index["hand_target_over"], None) is None
    assert solved.achieve(clutter.arc_index["place_target_left"], None) is Terminal.SUCCESS
    assert (solved.status, solved.terminal) == (GraphStatus.SOLVED, "target_retrieved")
    assert solved.achieved_nodes() == ("target_held_left", "target_held_right", "target_retrieved", "INIT#1")


def test_a_static_graph_cannot_be_augmented() -> None:
    graph = static_graph({"a": 0, "b": 0}, [("h", ["a"], "b", 1)])
    with pytest.raises(ValueError, match="no virtual node"):
        AugmentedGraph(graph, 0)


def test_the_network_records_one_transition_per_grown_graph(clutter: AndOrGraph) -> None:
    net = GraphNetwork(clutter, depth_limit=3)
    first = net.grow()
    assert net.depth == 1 and net.current is first and net.transitions == []
    second = net.grow(TransitionReason.EXECUTION_FAILURE)
    assert first.status is GraphStatus.ABANDONED  # left while still open
    net.grow(TransitionReason.NO_CANDIDATES)
    assert net.depth == 3 and not net.can_grow
    assert net.transitions == [Transition(0, 1, TransitionReason.EXECUTION_FAILURE),
                               Transition(1, 2, TransitionReason.NO_CANDIDATES)]
    assert net.transition_into(1) == net.transitions[0] and net.transition_into(0) is None
    assert second.label == "INIT#1"
    with pytest.raises(DepthLimitReached):
        net.grow(TransitionReason.FAILURE_TERMINAL)
    data = net.to_json()
    assert data["depth"] == 3 and data["transitions"][1] == {"source": 1, "target": 2, "reason": "no_candidates"}
    assert [g["label"] for g in data["graphs"]] == ["INIT#0", "INIT#1", "INIT#2"]


def test_growth_needs_a_reason_exactly_after_the_first_graph(clutter: AndOrGraph) -> None:
    net = GraphNetwork(clutter)
    with pytest.raises(ValueError):
        net.grow(TransitionReason.FAILURE_TERMINAL)
    net.grow()
    with pytest.raises(ValueError):
        net.grow()
    with pytest.raises(ValueError):
        GraphNetwork(clutter, depth_limit=0)


def test_a_failed_graph_keeps_its_status_when_the_network_grows(clutter: AndOrGraph) -> None:
    net = GraphNetwork(clutter)
    g = net.grow()
    g.achieve(clutter.arc_index["pick_other_right"], "b2")
    g.achieve(clutter.arc_index["store"], None)
    net.grow(TransitionReason.FAILURE_TERMINAL)
    assert g.status is GraphStatus.FAILED and not net.solved


def test_per_graph_state_is_linear_in_the_nodes_and_shares_the_structure() -> None:
    small = AndOrGraph.from_domain(generated_domain(100, virtual=True))
    large = AndOrGraph.from_domain(generated_domain(10_000, virtual=True))
    g_small, g_large = AugmentedGraph(small, 0), AugmentedGraph(large, 0)
    assert g_small.graph is small  # no copy of the structure
    growth = sys.getsizeof(g_large.achieved) - sys.getsizeof(g_small.achieved)
    assert 9_900 <= growth <= 10_000  # one byte per extra node
