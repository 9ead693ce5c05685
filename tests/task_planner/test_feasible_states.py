"""NextFeasibleStates: selectors, conditions, bindings and costs on the clutter domain."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from planner_doubles import ColumnTableScene, TableScene
from tmp_idan_cli.andor.augmented import AugmentedGraph
from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.bench.engine import clutter_domain
from tmp_idan_cli.schema.domain import Arm, CostTerm, Domain
from tmp_idan_cli.schema.domain_loader import load_domain
from tmp_idan_cli.task_planner.costs import arc_cost
from tmp_idan_cli.task_planner.optimal import next_optimal_state
from tmp_idan_cli.task_planner.feasible import Candidate, next_feasible_states

TD, LG, RG, SIZE, BASE = (CostTerm.TARGET_DISTANCE, CostTerm.LEFT_GRIPPER_DISTANCE,
                          CostTerm.RIGHT_GRIPPER_DISTANCE, CostTerm.SIZE, CostTerm.BASE_DISTANCE)
TERMS = {
    "red": {LG: 0.2, RG: 0.3},
    "b2": {TD: 0.2, LG: 0.1, RG: 0.3, SIZE: 0.05, BASE: 0.7},
    "b1": {TD: 0.1, LG: 0.4, RG: 0.2, SIZE: 0.04, BASE: 0.6},
}


@pytest.fixture()
def graph() -> AndOrGraph:
    return AndOrGraph.from_domain(clutter_domain())


def _pairs(candidates: object) -> list[tuple[str, str | None]]:
    return [(c.hyper_arc, c.object_id) for c in candidates]  # type: ignore[attr-defined]


def test_the_built_in_clutter_domain_mirrors_the_shipped_file() -> None:
    shipped = Path(__file__).resolve().parents[2] / "domains" / "baxter-clutter.yaml"
    strip: Any = {"description": True, "nodes": {"__all__": {"description"}},
             "hyper_arcs": {"__all__": {"description"}}}
    assert load_domain(str(shipped)).domain.model_dump(exclude=strip) == clutter_domain().model_dump(exclude=strip)


def test_first_candidates_in_declaration_then_object_order(graph: AndOrGraph) -> None:
    scene = TableScene("red", TERMS)
    feasible = next_feasible_states(AugmentedGraph(graph, 0), scene)
    assert _pairs(feasible) == [
        ("pick_target_left", "red"), ("pick_target_right", "red"),
        ("pick_other_left", "b1"), ("pick_other_left", "b2"),
        ("pick_other_right", "b1"), ("pick_other_right", "b2"),
        ("push_other_left", "b1"), ("push_other_left", "b2"),
        ("push_other_right", "b1"), ("push_other_right", "b2"),
    ]
    assert len(feasible) == 10  # with empty hands the resume_* entry hyper-arcs offer nothing


def test_costs_are_the_constant_plus_weighted_terms(graph: AndOrGraph) -> None:
    scene = TableScene("red", TERMS)
    candidates = next_feasible_states(AugmentedGraph(graph, 0), scene).candidates()
    by_pair = {(c.hyper_arc, c.object_id): c.cost for c in candidates}
    assert by_pair[("pick_target_left", "red")] == pytest.approx(0.2)
    # 10 + 4·0.1 + 0.5·0.6 + 0.5·0.4 + 1·0.04
    assert by_pair[("pick_other_left", "b1")] == pytest.approx(10.94)
    for c in candidates:  # the column form agrees exactly with the one-by-one reference
        assert c.cost == arc_cost(graph.arc(c.hyper_arc), c.object_id, scene)


def test_each_term_of_an_object_is_asked_once_per_call(graph: AndOrGraph) -> None:
    scene = TableScene("red", TERMS)
    next_feasible_states(AugmentedGraph(graph, 0), scene)
    assert len(scene.queries) == len(set(scene.queries))
    assert ("target_distance", "b1") in scene.queries


def test_reachable_needs_the_acting_arm(graph: AndOrGraph) -> None:
    scene = TableScene("red", TERMS, unreachable=[("b2", Arm.LEFT), ("red", Arm.RIGHT)])
    pairs = _pairs(next_feasible_states(AugmentedGraph(graph, 0), scene))
    assert ("pick_other_left", "b2") not in pairs and ("pick_other_right", "b2") in pairs
    assert ("pick_target_right", "red") not in pairs and ("pick_target_left", "red") in pairs


def test_a_bound_object_allows_only_its_held_arcs(graph: AndOrGraph) -> None:
    g = AugmentedGraph(graph, 0)
    g.achieve(graph.arc_index["pick_other_left"], "b2")
    candidates = next_feasible_states(g, TableScene("red", TERMS)).candidates()
    assert candidates == (Candidate("hand_over", "b2", 2.0),)  # buffer_left: no hand holds b2 in this scene
    g.achieve(graph.arc_index["hand_over"], None)
    assert _pairs(next_feasible_states(g, TableScene("red", TERMS))) == [("store", "b2"), ("buffer", "b2")]


class _HandsScene(TableScene):
    """A scene whose hands hold objects (the optional ``held_by`` query of the knowledge base)."""

    def __init__(self, held: dict[Arm, str]):
        super().__init__("red", TERMS)
        self.held = held
        for o in held.values():
            self.on_table.remove(o)

    def held_by(self, arm: Arm) -> str | None:
        return self.held.get(arm)


def test_a_full_hand_is_resumed_before_anything_else(graph: AndOrGraph) -> None:
    feasible = next_feasible_states(AugmentedGraph(graph, 0), _HandsScene({Arm.LEFT: "b2"}))
    pairs = _pairs(feasible)
    assert pairs[0] == ("resume_object_left", "b2")
    assert ("resume_object_right", "b2") not in pairs and ("pick_other_left", "b2") not in pairs
    assert next_optimal_state(feasible, set()) == Candidate("resume_object_left", "b2", 0.0)


def test_the_left_arm_buffers_its_object_itself_only_while_it_holds_it(graph: AndOrGraph) -> None:
    # Beneath a shelf board no path may lead to the handover pose: the left arm's own table buffer
    # is the alternative, dearer than handing over (2) and storing (1).
    g = AugmentedGraph(graph, 0)
    g.achieve(graph.arc_index["pick_other_left"], "b2")
    scene = _HandsScene({Arm.LEFT: "b2"})
    assert next_feasible_states(g, scene).candidates() == (Candidate("hand_over", "b2", 2.0),
                                                           Candidate("buffer_left", "b2", 4.0))
    g.achieve(graph.arc_index["hand_over"], None)
    scene.held = {Arm.RIGHT: "b2"}  # passed to the right hand: the left has nothing to set down
    assert _pairs(next_feasible_states(g, scene)) == [("store", "b2"), ("buffer", "b2")]


def test_a_held_target_resumes_toward_the_goal(graph: AndOrGraph) -> None:
    g = AugmentedGraph(graph, 0)
    scene = _HandsScene({Arm.RIGHT: "red"})
    chosen = next_optimal_state(next_feasible_states(g, scene), set())
    assert chosen == Candidate("resume_target_right", "red", 0.0)
    g.achieve(graph.arc_index["resume_target_right"], "red")
    assert _pairs(next_feasible_states(g, scene)) == [("hand_target_over", "red")]


def test_the_target_off_the_table_gives_no_target_candidates(graph: AndOrGraph) -> None:
    scene = TableScene("red", TERMS)
    scene.on_table.remove("red")
    pairs = _pairs(next_feasible_states(AugmentedGraph(graph, 0), scene))
    assert all(not arc.startswith("pick_target") for arc, _ in pairs) and pairs


def test_the_column_scene_gives_the_same_candidates(graph: AndOrGraph) -> None:
    unreachable = [("b1", Arm.RIGHT)]
    plain = next_feasible_states(AugmentedGraph(graph, 0), TableScene("red", TERMS, unreachable))
    column = next_feasible_states(AugmentedGraph(graph, 0), ColumnTableScene("red", TERMS, unreachable))
    assert plain.candidates() == column.candidates()


def _selector_domain() -> Domain:
    return Domain.model_validate({
        "name": "selectors", "virtual": "init",
        "nodes": {"touched": {}, "noted": {}, "told": {}, "done": {"terminal": "success"}},
        "hyper_arcs": {
            "touch_target": {"children": ["init"], "parent": "touched", "object": "any",
                             "when": ["object_is_target"], "actions": [{"skill": "pick", "arm": "left"}]},
            "touch_other": {"children": ["init"], "parent": "touched", "object": "any",
                            "when": ["object_is_not_target", "reachable"],
                            "cost": {"constant": 1, "terms": {"size": 2.0}},
                            "actions": [{"skill": "pick", "arm": "right"}]},
            "note": {"children": ["init"], "parent": "noted", "cost": 0.5},  # logical: no actions
            "tell": {"children": ["init"], "parent": "told", "actions": [{"skill": "pick", "arm": "left"}]},
            "finish": {"children": ["touched", "noted"], "parent": "done",
                       "actions": [{"skill": "place", "arm": "left", "to": "goal"}]},
        },
    })


def test_any_with_target_conditions_and_object_less_arcs() -> None:
    graph = AndOrGraph.from_domain(_selector_domain())
    g = AugmentedGraph(graph, 0)
    scene = TableScene("red", TERMS, unreachable=[("b2", Arm.RIGHT)])
    candidates = next_feasible_states(g, scene).candidates()
    assert candidates == (
        Candidate("touch_target", "red", 0.0),
        Candidate("touch_other", "b1", 1.08),
        Candidate("note", None, 0.5),  # no object and no actions: a logical step
    )  # "tell" has actions but no object to act on: not feasible
    g.achieve(graph.arc_index["note"], None)
    g.achieve(graph.arc_index["touch_target"], "red")
    # Arcs without a selector act on the bound object once there is one.
    pairs = _pairs(next_feasible_states(g, scene))
    assert pairs == [("tell", "red"), ("finish", "red")]
