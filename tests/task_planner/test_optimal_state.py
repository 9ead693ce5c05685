"""NextOptimalState and the selection strategies: cost order, tie-breaks, exclusions, blockers."""

from __future__ import annotations

import pytest

from planner_doubles import BlockingScene, TableScene
from tmp_idan_cli.andor.augmented import AugmentedGraph
from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.bench.engine import clutter_domain
from tmp_idan_cli.schema.domain import CostTerm, Domain
from tmp_idan_cli.task_planner.feasible import Candidate, FeasibleSet, next_feasible_states
from tmp_idan_cli.task_planner.optimal import next_optimal_state
from tmp_idan_cli.task_planner.protocol import ObjectChoiceHint
from tmp_idan_cli.task_planner.selection import STRATEGIES, choice_hint, get_strategy

TD = CostTerm.TARGET_DISTANCE
TERMS = {"red": {}, "b1": {TD: 0.3}, "b2": {TD: 0.1}, "b3": {TD: 0.2}}


def _feasible(domain: Domain, scene: TableScene) -> FeasibleSet:
    return next_feasible_states(AugmentedGraph(AndOrGraph.from_domain(domain), 0), scene)


def _ties_domain() -> Domain:
    pick = {"children": ["init"], "object": "other", "actions": [{"skill": "pick", "arm": "left"}]}
    return Domain.model_validate({
        "name": "ties", "virtual": "init", "nodes": {"a": {}, "b": {}},
        "hyper_arcs": {"second": {**pick, "parent": "b", "cost": 1}, "first": {**pick, "parent": "a", "cost": 1}},
    })


def test_the_cheapest_candidate_is_chosen() -> None:
    feasible = _feasible(clutter_domain(), TableScene("red", TERMS))
    assert next_optimal_state(feasible) == Candidate("pick_target_left", "red", 0.0)
    excluded = {("pick_target_left", "red"), ("pick_target_right", "red")}
    assert next_optimal_state(feasible, excluded) == Candidate("pick_other_left", "b2", 10.4)


def test_ties_go_to_declaration_order_then_object_id() -> None:
    feasible = _feasible(_ties_domain(), TableScene("red", TERMS))
    assert next_optimal_state(feasible) == Candidate("second", "b1", 1.0)  # declared first, smallest id
    assert next_optimal_state(feasible, {("second", "b1")}) == Candidate("second", "b2", 1.0)
    every_second = {("second", o) for o in ("b1", "b2", "b3")}
    assert next_optimal_state(feasible, every_second) == Candidate("first", "b1", 1.0)


def test_nothing_left_gives_none() -> None:
    feasible = _feasible(_ties_domain(), TableScene("red", TERMS))
    everything = {(c.hyper_arc, c.object_id) for c in feasible}
    assert next_optimal_state(feasible, everything) is None
    assert next_optimal_state(FeasibleSet([])) is None


def test_blockers_come_first_then_domain_cost() -> None:
    feasible = _feasible(clutter_domain(), TableScene("red", TERMS))
    blockers = STRATEGIES["blockers"]
    hint = ObjectChoiceHint(preferred=("b3", "b1"))
    # Both blockers rank before the cheaper target pick; between them, the domain cost (b3 is nearer).
    assert next_optimal_state(feasible, frozenset(), blockers, hint) == Candidate("pick_other_left", "b3", 10.8)
    assert next_optimal_state(feasible, {("pick_other_left", "b3")}, blockers, hint) == \
        Candidate("pick_other_right", "b3", 10.8)
    # Without a report the strategy is the paper's.
    assert next_optimal_state(feasible, frozenset(), blockers, ObjectChoiceHint()) == next_optimal_state(feasible)


def test_choice_hint_asks_the_first_blocker_source() -> None:
    plain = TableScene("red", TERMS)
    blocking = BlockingScene("red", TERMS, blockers=["b2", "gone"])
    blocking.on_table.remove("b1")
    assert choice_hint(plain) == ObjectChoiceHint()
    assert choice_hint(plain, blocking) == ObjectChoiceHint(preferred=("b2",))


def test_fewest_follows_the_sequence_in_order_the_target_last() -> None:
    feasible = _feasible(clutter_domain(), TableScene("red", TERMS))
    fewest = STRATEGIES["fewest"]
    # b1 is the dearest by the domain's costs, and the target the cheapest: the sequence decides.
    hint = ObjectChoiceHint(preferred=("b1", "b3", "red"))
    assert next_optimal_state(feasible, frozenset(), fewest, hint) == Candidate("pick_other_left", "b1", 11.2)
    every_b1 = {(c.hyper_arc, c.object_id) for c in feasible if c.object_id == "b1"}
    assert next_optimal_state(feasible, every_b1, fewest, hint).object_id == "b3"
    assert next_optimal_state(feasible, frozenset(), fewest, ObjectChoiceHint()) == next_optimal_state(feasible)


def test_choice_hint_asks_the_strategys_own_source() -> None:
    class Ordered:
        def fewest_order(self) -> list[str]:
            return ["b2", "red"]

    assert choice_hint(TableScene("red", TERMS), Ordered(), method=STRATEGIES["fewest"].source) == \
        ObjectChoiceHint(preferred=("b2", "red"))
    assert choice_hint(Ordered()) == ObjectChoiceHint()  # it is no BlockerSource


def test_strategy_registry() -> None:
    assert set(STRATEGIES) == {"paper", "blockers", "fewest"}
    assert get_strategy("paper") is STRATEGIES["paper"] and not STRATEGIES["paper"].uses_hint
    with pytest.raises(ValueError, match="unknown selection strategy 'greedy' \\(known: blockers, fewest, paper\\)"):
        get_strategy("greedy")
