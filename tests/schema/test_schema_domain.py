"""The domain model, its loader and its semantic checks (beyond the golden fixtures)."""

from __future__ import annotations

from pathlib import Path

import pytest
from schema_paths import ROOT

from tmp_idan_cli.errors import InputSyntaxError, SchemaError, SemanticError
from tmp_idan_cli.schema.domain import Cost, CostTerm, Domain, HyperArc, Node, ObjectSelector
from tmp_idan_cli.schema.skill_catalogue import KNOWN_SKILLS, SKILL_CATALOGUE, After, Needs
from tmp_idan_cli.schema.domain_checks import derivable, may_bind
from tmp_idan_cli.schema.domain_loader import load_domain, parse_domain

SHIPPED = sorted((ROOT / "domains").glob("*.yaml"))


def _domain(arcs: dict[str, dict], nodes: dict[str, dict], virtual: str | None = "v") -> Domain:
    return Domain.model_validate({"name": "t", "virtual": virtual, "nodes": nodes, "hyper_arcs": arcs})


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_shipped_domains_load_without_warnings(path: Path) -> None:
    loaded = load_domain(str(path))
    assert loaded.warnings == ()
    assert loaded.domain.virtual is not None


def test_shipped_domains_are_two() -> None:
    assert {p.name for p in SHIPPED} >= {"pick-place.yaml", "baxter-clutter.yaml"}


def test_baxter_clutter_shape() -> None:
    domain = load_domain(str(ROOT / "domains" / "baxter-clutter.yaml")).domain
    entry = [h for h, arc in domain.hyper_arcs.items() if domain.virtual in arc.children]
    assert entry == ["resume_target_left", "resume_target_right", "resume_object_left", "resume_object_right",
                     "pick_target_left", "pick_target_right", "pick_other_left", "pick_other_right",
                     "push_other_left", "push_other_right"]
    assert domain.nodes["target_retrieved"].terminal.value == "success"
    for failure in ("object_stored", "object_buffered", "object_pushed"):
        assert domain.nodes[failure].terminal.value == "failure"
    push, pick = domain.hyper_arcs["push_other_left"].cost, domain.hyper_arcs["pick_other_left"].cost
    assert isinstance(push, Cost) and isinstance(pick, Cost) and push.constant > pick.constant
    pick_other = domain.hyper_arcs["pick_other_left"].cost
    assert isinstance(pick_other, Cost) and CostTerm.TARGET_DISTANCE in pick_other.terms
    hand_over = domain.hyper_arcs["hand_over"].actions[0]
    assert (hand_over.skill, hand_over.arm.value, hand_over.to.value) == ("handover", "left", "right")


def test_pick_place_is_figure_2() -> None:
    domain = load_domain(str(ROOT / "domains" / "pick-place.yaml")).domain
    pick = domain.hyper_arcs["pick_object"]
    assert sorted(pick.children) == ["graspable", "gripper_empty"]
    assert pick.object is ObjectSelector.ANY
    assert {a.arm.value for arc in domain.hyper_arcs.values() for a in arc.actions} == {"right"}


def test_model_refinements() -> None:
    # a number or a Cost mapping, one branch reported; bools are not numbers
    assert HyperArc(children=["a"], parent="b", cost=2).cost == 2.0
    assert isinstance(HyperArc(children=["a"], parent="b", cost={"constant": 1}).cost, Cost)
    with pytest.raises(ValueError):
        Node(cost=True)
    # `node:` with nothing after it is an empty node
    parsed = parse_domain("name: n\ngoal: b\nnodes: {a: , b: }\nhyper_arcs: {h: {children: [a], parent: b}}\n")
    assert parsed.domain.nodes == {"a": Node(), "b": Node()}


def test_derivable_is_a_fixpoint_and_cycle_safe() -> None:
    nodes = {"a": {}, "b": {}, "c": {}, "d": {}}
    domain = _domain({
        "h1": {"children": ["v"], "parent": "a"},
        "h2": {"children": ["a", "c"], "parent": "b"},  # AND: c is needed too
        "h3": {"children": ["b"], "parent": "c"},  # b and c wait on each other
        "h4": {"children": ["a"], "parent": "d"},
    }, nodes)
    assert derivable(domain) == {"v", "a", "d"}


def test_static_leaves_are_derivable() -> None:
    domain = _domain({"h": {"children": ["a", "b"], "parent": "c"}}, {"a": {}, "b": {}, "c": {}}, None)
    assert derivable(domain) == {"a", "b", "c"}


def test_may_bind_follows_paths() -> None:
    domain = _domain({
        "bind": {"children": ["v"], "parent": "a", "object": "any"},
        "carry": {"children": ["a"], "parent": "b"},
        "plain": {"children": ["v"], "parent": "c"},
        "use": {"children": ["b"], "parent": "d", "object": "held"},
        "orphan": {"children": ["c"], "parent": "d", "object": "held"},
    }, {"a": {}, "b": {}, "c": {}, "d": {}})
    assert may_bind(domain) == {"bind": False, "carry": True, "plain": False, "use": True, "orphan": False}


def test_schema_errors_are_schema_error_class() -> None:
    with pytest.raises(SchemaError) as info:
        parse_domain("name: n\nnodes: {}\nhyper_arcs: {h: {children: [], parent: x}}\n", "s.yaml")
    assert [str(p) for p in info.value.problems] == [
        "s.yaml:3:28: hyper_arcs.h.children: expected at least 1 item (got 0)"]


def test_problems_come_in_file_order() -> None:
    text = ("name: n\nvirtual: v\nnodes: {done: {terminal: success}}\nhyper_arcs:\n"
            "  z: {children: [v], parent: nowhere}\n  a: {children: [v, gone], parent: done}\n")
    with pytest.raises(SemanticError) as info:
        parse_domain(text, "o.yaml")
    assert [(p.line, p.key_path) for p in info.value.problems] == [
        (5, "hyper_arcs.z.parent"), (6, "hyper_arcs.a.children[1]")]


def test_the_tmp_interface_implements_every_catalogued_skill() -> None:
    # the catalogue is plain data so validation never imports the TMP interface; one implementation each
    from tmp_idan_cli.tmp_interface.skills import SKILLS

    assert tuple(SKILLS) == KNOWN_SKILLS


def test_the_catalogue_says_who_holds_the_object() -> None:
    assert SKILL_CATALOGUE["push"].needs is Needs.EMPTY and SKILL_CATALOGUE["push"].after is After.NOBODY
    assert SKILL_CATALOGUE["handover"].after is After.RECEIVING_ARM
    assert SKILL_CATALOGUE["place"].to_hint() == "'to: storage', 'to: goal' or 'to: table'"


def test_a_domain_file_edited_between_loads_is_read_afresh(tmp_path: Path) -> None:
    # load_domain keeps one parse per file content: an edit must never be answered from it
    path = tmp_path / "pick-place.yaml"
    text = (ROOT / "domains" / "pick-place.yaml").read_text(encoding="utf-8")
    path.write_text(text, encoding="utf-8")
    first = load_domain(str(path))
    assert load_domain(str(path)) is first  # the same content: parsed once
    path.write_text(text.replace("constant: 1\n", "constant: 7\n", 1), encoding="utf-8")
    edited = load_domain(str(path))
    assert edited.domain.hyper_arcs["pick_object"].cost.constant == 7
    assert first.domain.hyper_arcs["pick_object"].cost.constant == 1
    path.write_text(text.replace("hyper_arcs:", "hyper_arcs: [", 1), encoding="utf-8")
    with pytest.raises(InputSyntaxError):  # a broken edit is an error, not the last good parse
        load_domain(str(path))
