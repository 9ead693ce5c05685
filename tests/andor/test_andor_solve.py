"""Static solving by tree cost: AND, OR, node costs, cycles, unsolvable goals, execution order."""

from __future__ import annotations

import math
import random

import pytest

from andor_builders import static_domain, static_graph
from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.andor.solve import solve
from tmp_idan_cli.bench.engine import generated_domain
from tmp_idan_cli.errors import SemanticError
from tmp_idan_cli.schema.domain import Domain


def test_and_needs_every_child() -> None:
    # p needs a and c; c has no way to be achieved, so neither has p.
    graph = static_graph({"a": 0, "c": 0, "p": 0}, [("h", ["a", "c"], "p", 1), ("hc", ["c"], "c", 1)], goal="p")
    assert not solve(graph).solved
    graph = static_graph({"a": 1, "b": 2, "p": 0}, [("h", ["a", "b"], "p", 1)], goal="p")
    result = solve(graph)
    assert (result.solved, result.cost, result.hyper_arcs) == (True, 4.0, ("h",))  # 1 + 1 + 2


def test_or_picks_the_cheapest_alternative_counting_children() -> None:
    nodes = {"a": 0, "b": 5, "p": 0}
    graph = static_graph(nodes, [("dear", ["b"], "p", 1), ("cheap_arc_dear_child", ["b"], "p", 0),
                                 ("cheap", ["a"], "p", 3)], goal="p")
    result = solve(graph)
    assert result.cost == 3.0 and result.hyper_arcs == ("cheap",)


def test_node_costs_count_at_every_level() -> None:
    graph = static_graph({"a": 1, "m": 10, "g": 100}, [("h1", ["a"], "m", 2), ("h2", ["m"], "g", 3)], goal="g")
    assert solve(graph).cost == 116.0


def test_tree_cost_counts_a_shared_child_twice_but_lists_its_arc_once() -> None:
    graph = static_graph({"a": 0, "s": 0, "x": 0, "y": 0, "g": 0},
                         [("hs", ["a"], "s", 4), ("hx", ["s"], "x", 1), ("hy", ["s"], "y", 1),
                          ("hg", ["x", "y"], "g", 1)], goal="g")
    result = solve(graph)
    assert result.cost == 1 + (1 + 4) + (1 + 4)
    assert result.hyper_arcs == ("hs", "hx", "hy", "hg")


def test_equal_costs_go_to_the_earlier_declared_arc() -> None:
    graph = static_graph({"a": 0, "b": 0, "g": 0}, [("second", ["b"], "g", 1), ("first", ["a"], "g", 1)], goal="g")
    assert solve(graph).hyper_arcs == ("second",)  # "second" is declared first
    graph = static_graph({"a": 0, "b": 0, "g": 0}, [("x", ["a"], "g", 1), ("y", ["b"], "g", 1)], goal="g")
    assert solve(graph).hyper_arcs == ("x",)


def test_a_cycle_without_a_way_in_is_unsolvable_and_terminates() -> None:
    graph = static_graph({"x": 0, "y": 0, "g": 0},
                         [("xy", ["x"], "y", 1), ("yx", ["y"], "x", 1), ("g", ["y"], "g", 1)], goal="g")
    result = solve(graph)
    assert (result.solved, result.cost, result.hyper_arcs) == (False, None, ())


def test_a_cycle_with_a_way_in_is_solved_through_it() -> None:
    graph = static_graph({"leaf": 0, "x": 0, "y": 0, "g": 0},
                         [("xy", ["x"], "y", 1), ("yx", ["y"], "x", 1), ("in", ["leaf"], "x", 2),
                          ("out", ["y"], "g", 1)], goal="g")
    result = solve(graph)
    assert result.cost == 4.0 and result.hyper_arcs == ("in", "xy", "out")


def test_a_leaf_goal_costs_its_node_cost_with_no_arcs() -> None:
    graph = static_graph({"a": 2, "b": 0}, [("h", ["a"], "b", 1)], goal="a")
    assert (solve(graph).cost, solve(graph).hyper_arcs) == (2.0, ())


def test_goal_defaults_to_the_success_terminal_and_can_be_overridden() -> None:
    domain = Domain.model_validate({
        "name": "t", "nodes": {"a": {}, "done": {"terminal": "success"}, "other": {}},
        "hyper_arcs": {"h": {"children": ["a"], "parent": "done", "cost": 2},
                       "o": {"children": ["a"], "parent": "other", "cost": 5}},
    })
    graph = AndOrGraph.from_domain(domain)
    assert solve(graph).goal == "done" and solve(graph).cost == 2.0
    assert solve(graph, "other").cost == 5.0


def test_a_missing_or_unknown_goal_is_a_semantic_error() -> None:
    graph = static_graph({"a": 0, "b": 0}, [("h", ["a"], "b", 1)])
    with pytest.raises(SemanticError, match="no goal"):
        solve(graph)
    with pytest.raises(SemanticError, match="unknown node 'zzz'"):
        solve(graph, "zzz")


def test_cost_terms_are_ignored_and_reported() -> None:
    domain = Domain.model_validate({
        "name": "t", "goal": "b", "nodes": {"a": {}, "b": {}},
        "hyper_arcs": {"h": {"children": ["a"], "parent": "b",
                             "cost": {"constant": 2, "terms": {"size": 100.0}}}},
    })
    result = solve(AndOrGraph.from_domain(domain))
    assert result.cost == 2.0 and result.ignored_terms == ("h",)
    assert result.to_json() == {"goal": "b", "solved": True, "cost": 2.0, "hyper_arcs": ["h"], "ignored_terms": ["h"]}


def test_a_deep_chain_does_not_hit_the_recursion_limit() -> None:
    n = 5000
    nodes = {f"n{i}": 0.0 for i in range(n)}
    arcs = [(f"h{i}", [f"n{i - 1}"], f"n{i}", 1.0) for i in range(1, n)]
    result = solve(static_graph(nodes, arcs, goal=f"n{n - 1}"))
    assert result.cost == n - 1 and len(result.hyper_arcs) == n - 1


def test_ten_thousand_nodes_solve_to_a_valid_order() -> None:
    # its speed is measured by `tmp-idan bench-engine`, not asserted here
    graph = AndOrGraph.from_domain(generated_domain(10_000, seed=2))
    result = solve(graph)
    assert result.solved
    done: set[int] = set()
    for name in result.hyper_arcs:
        arc = graph.arc(name)
        assert all(graph.is_leaf(c) or c in done for c in arc.children), name
        done.add(arc.parent)
    assert graph.node_index[result.goal] in done


# --- properties on random graphs ------------------------------------------------------------

def _reference_costs(nodes: dict[str, float], arcs: list[tuple[str, list[str], str, float]]) -> dict[str, float]:
    """Least fixpoint of the tree-cost equations by plain iteration (Bellman-Ford style)."""
    parents = {p for _, _, p, _ in arcs}
    cost = {n: (c if n not in parents else math.inf) for n, c in nodes.items()}
    for _ in range(len(nodes) + len(arcs) + 1):
        for _, children, parent, c in arcs:
            total = nodes[parent] + c + sum(cost[ch] for ch in children)
            if total < cost[parent]:
                cost[parent] = total
    return cost


def _random_graph(rng: random.Random) -> tuple[dict[str, float], list[tuple[str, list[str], str, float]], str]:
    """2–7 nodes, up to 12 hyper-arcs of 1–3 children anywhere: cycles, self-loops, repeats."""
    names = [f"v{i}" for i in range(rng.randint(2, 7))]
    nodes = {name: float(rng.randint(0, 3)) for name in names}
    arcs = [(f"h{i}", [rng.choice(names) for _ in range(rng.randint(1, 3))], rng.choice(names),
             float(rng.randint(0, 4))) for i in range(rng.randint(0, 12))]
    return nodes, arcs, rng.choice(names)


PROPERTY_EXAMPLES = 400  # one test over 400 seeded random graphs (reported as one test, not 400)


def test_solve_matches_the_fixpoint_and_orders_arcs_validly() -> None:
    checked = [_check_random_graph(seed) for seed in range(PROPERTY_EXAMPLES)]
    assert len(checked) == PROPERTY_EXAMPLES and any(checked) and not all(checked)  # solvable and not


def _check_random_graph(seed: int) -> bool:
    """One example; returns whether its goal was solvable (a failed assertion names the seed)."""
    nodes, arcs, goal = _random_graph(random.Random(seed))
    graph = AndOrGraph.from_domain(static_domain(nodes, arcs, goal))
    result = solve(graph)
    expected = _reference_costs(nodes, arcs)[goal]
    assert result.solved == (expected != math.inf), f"seed {seed}"
    if not result.solved:
        return False
    assert result.cost == expected, f"seed {seed}"
    by_id = {a: (children, parent, c) for a, children, parent, c in arcs}
    parents = {p for _, _, p, _ in arcs}
    achieved: set[str] = set()
    chosen: dict[str, str] = {}
    for arc_id in result.hyper_arcs:  # each arc's children are leaves or achieved earlier
        children, parent, _ = by_id[arc_id]
        assert all(ch not in parents or ch in achieved for ch in children)
        assert parent not in chosen  # one hyper-arc per node
        chosen[parent] = arc_id
        achieved.add(parent)
    assert goal in achieved or goal not in parents

    def tree_cost(node: str) -> float:
        if node not in chosen:
            return nodes[node]
        children, _, c = by_id[chosen[node]]
        return nodes[node] + c + sum(tree_cost(ch) for ch in children)

    assert tree_cost(goal) == result.cost, f"seed {seed}"
    return True
