"""Schema layer: semantic checks of a schema-valid domain (references, terminals, reachability, skills).

Errors are what makes a graph wrong or unrunnable; warnings are legal but suspicious:

- error: an unknown node; the virtual node listed under ``nodes`` or used as a parent; a terminal
  used as a child; a node a hyper-arc needs that nothing achieves; a terminal (or static goal)
  that no choice of hyper-arcs reaches; no success terminal; no entry hyper-arc; ``held`` (or
  actions, or object conditions) where no object can be bound on any path; an unknown skill; a
  ``place``/``handover``/``pick`` with the wrong ``to``; a condition that contradicts the selector;
  an action whose arm cannot hold the object when it runs on any path (``domain_arms``).
- warning: a node no hyper-arc uses; a non-terminal node that leads nowhere; a node only a cycle
  could achieve; a hyper-arc identical to an earlier one; a binding hyper-arc without actions;
  ``reachable`` without actions; an action whose arm holds the object on some paths only.
"""

from __future__ import annotations

import difflib

from tmp_idan_cli.errors import Problem, Severity
from tmp_idan_cli.schema.domain import (
    Arm,
    Condition,
    Domain,
    HyperArc,
    ObjectSelector,
    Place,
    Terminal,
)
from tmp_idan_cli.schema.domain_arms import check_arms
from tmp_idan_cli.schema.locator import Locator
from tmp_idan_cli.schema.skill_catalogue import KNOWN_SKILLS, SKILL_CATALOGUE, Takes

_WARNING = Severity.WARNING


def _hint(name: str, known: list[str]) -> str:
    close = difflib.get_close_matches(name, known, n=1)
    return f" (did you mean '{close[0]}'?)" if close else ""


def derivable(domain: Domain) -> set[str]:
    """Nodes some choice of hyper-arcs achieves: the virtual node (or the leaves), then every parent
    of a hyper-arc whose children are all derivable, to a fixpoint (cycles cannot bootstrap)."""
    parents = {arc.parent for arc in domain.hyper_arcs.values()}
    done = {domain.virtual} if domain.virtual else {n for n in domain.nodes if n not in parents}
    changed = True
    while changed:
        changed = False
        for arc in domain.hyper_arcs.values():
            if arc.parent not in done and all(c in done for c in arc.children):
                done.add(arc.parent)
                changed = True
    return done


def may_bind(domain: Domain) -> dict[str, bool]:
    """For each hyper-arc: whether an object can already be bound when it fires (on some path)."""
    node_binds: set[str] = set()
    changed = True
    while changed:
        changed = False
        for arc in domain.hyper_arcs.values():
            if arc.parent in node_binds:
                continue
            if (arc.object is not None and arc.object.binds) or any(c in node_binds for c in arc.children):
                node_binds.add(arc.parent)
                changed = True
    return {name: any(c in node_binds for c in arc.children) for name, arc in domain.hyper_arcs.items()}


def check_domain(domain: Domain, at: Locator, *, goal_required: bool = True) -> list[Problem]:
    """Every semantic error and warning of ``domain``, positioned by ``at``.

    ``goal_required=False`` (``tmp-idan solve``) reports an unreachable goal as a warning: there,
    "cannot be solved" is the answer asked for, not bad input.

    When a hyper-arc names an unknown node, the reachability and binding checks are skipped, and the
    arm check runs only on an otherwise error-free domain: their findings would be consequences of
    the earlier errors, not further mistakes.
    """
    problems = _check_references(domain, at) + _check_goal(domain, at)
    if not _names_unknown_nodes(domain):
        # reachability and binding rest on the graph's references: on a broken graph they would
        # only repeat the unknown-node errors as consequences
        problems += _check_reachability(domain, at, goal_required)
        problems += _check_objects(domain, at)
    for name, arc in domain.hyper_arcs.items():
        problems += _check_actions(name, arc, at)
    if not any(p.severity is Severity.ERROR for p in problems):
        # who holds the object follows from valid skills, destinations and bindings only
        problems += check_arms(domain, at)
    problems += _check_suspicious(domain, at)
    return problems


def _names_unknown_nodes(domain: Domain) -> bool:
    """Some hyper-arc's child or parent is neither a listed node nor the virtual node."""
    known = set(domain.nodes) | ({domain.virtual} if domain.virtual is not None else set())
    return any(arc.parent not in known or any(c not in known for c in arc.children)
               for arc in domain.hyper_arcs.values())


def _check_references(domain: Domain, at: Locator) -> list[Problem]:
    out: list[Problem] = []
    virtual, known = domain.virtual, list(domain.nodes)
    if virtual is not None and virtual in domain.nodes:
        out.append(at.problem(("nodes", virtual), f"the virtual node '{virtual}' must not be listed "
                              "under nodes (it stands for the current configuration)", at_key=True))
    for name, arc in domain.hyper_arcs.items():
        for i, child in enumerate(arc.children):
            where = ("hyper_arcs", name, "children", i)
            if child == virtual:
                continue
            if child not in domain.nodes:
                out.append(at.problem(where, f"unknown node '{child}'{_hint(child, known)}"))
            elif domain.nodes[child].terminal is not None:
                out.append(at.problem(where, f"terminal node '{child}' cannot be a child: "
                                      "a terminal ends the graph"))
        where = ("hyper_arcs", name, "parent")
        if arc.parent == virtual and virtual is not None:
            out.append(at.problem(where, f"the virtual node '{virtual}' cannot be a parent"))
        elif arc.parent not in domain.nodes:
            out.append(at.problem(where, f"unknown node '{arc.parent}'{_hint(arc.parent, known)}"))
        elif arc.parent in arc.children:
            out.append(at.problem(where, f"node '{arc.parent}' is both parent and child of '{name}'"))
    return out


def _success_terminals(domain: Domain) -> list[str]:
    return [n for n, node in domain.nodes.items() if node.terminal is Terminal.SUCCESS]


def _check_goal(domain: Domain, at: Locator) -> list[Problem]:
    success = _success_terminals(domain)
    if domain.goal is not None:
        if domain.goal not in domain.nodes:
            return [at.problem(("goal",), f"unknown goal node '{domain.goal}'"
                               f"{_hint(domain.goal, list(domain.nodes))}")]
        return []
    if domain.virtual is not None:
        out = []
        if not success:
            out.append(at.problem(("nodes",), "no success terminal: mark the node that solves the "
                                  "graph with 'terminal: success'", at_key=True))
        if not any(domain.virtual in arc.children for arc in domain.hyper_arcs.values()):
            out.append(at.problem(("virtual",), "no entry hyper-arc: no hyper-arc has the virtual "
                                  f"node '{domain.virtual}' among its children"))
        return out
    if not success:
        return [at.problem((), "no goal: set 'goal:' or mark one node 'terminal: success'")]
    if len(success) > 1:
        return [at.problem((), f"several success terminals ({', '.join(success)}): "
                           "set 'goal:' to choose one")]
    return []


def _check_reachability(domain: Domain, at: Locator, goal_required: bool) -> list[Problem]:
    out: list[Problem] = []
    reached = derivable(domain)
    parents = {arc.parent for arc in domain.hyper_arcs.values()}
    start = f"the virtual node '{domain.virtual}'" if domain.virtual else "the leaves"
    if domain.virtual is not None:
        for name, arc in domain.hyper_arcs.items():
            for i, child in enumerate(arc.children):
                if child in domain.nodes and child not in parents and domain.nodes[child].terminal is None:
                    out.append(at.problem(("hyper_arcs", name, "children", i), f"node '{child}' is never "
                               f"achieved: no hyper-arc leads to it, and only {start} holds at the start"))
    ends = [n for n, node in domain.nodes.items() if node.terminal is not None]
    if domain.goal is not None and domain.goal not in ends:
        ends.append(domain.goal)
    for node in ends:
        if node in domain.nodes and node not in reached:
            what = "terminal" if domain.nodes[node].terminal is not None else "goal"
            severity = Severity.ERROR if goal_required else Severity.WARNING
            out.append(at.problem(("nodes", node), f"{what} '{node}' can never be reached: no choice of "
                                  f"hyper-arcs leads to it from {start}", at_key=True, severity=severity))
    for node in domain.nodes:
        if node in parents and node not in reached and node not in ends:
            out.append(at.problem(("nodes", node), f"node '{node}' can never be achieved from {start}",
                                  at_key=True, severity=_WARNING))
    return out


def _check_objects(domain: Domain, at: Locator) -> list[Problem]:
    out: list[Problem] = []
    bound = may_bind(domain)
    for name, arc in domain.hyper_arcs.items():
        has_object = arc.object is not None and arc.object is not ObjectSelector.HELD
        if arc.object is ObjectSelector.HELD and not bound[name]:
            out.append(at.problem(("hyper_arcs", name, "object"), "'held' needs an object bound earlier, "
                                  f"but no hyper-arc on any path to '{name}' binds one "
                                  "(use target, other or any)"))
        elif arc.object is None and not bound[name]:
            if arc.actions:
                out.append(at.problem(("hyper_arcs", name, "actions"), "actions need an object, but "
                                      f"'{name}' binds none and none is bound on any path to it "
                                      "(set 'object:')"))
            for i, cond in enumerate(arc.when):
                if cond is not Condition.REACHABLE or arc.actions:
                    out.append(at.problem(("hyper_arcs", name, "when", i), f"condition '{cond.value}' "
                                          f"needs an object, but none is bound on any path to '{name}'"))
        if has_object:
            contradiction = {ObjectSelector.TARGET: Condition.OBJECT_IS_NOT_TARGET,
                             ObjectSelector.OTHER: Condition.OBJECT_IS_TARGET}.get(arc.object)
            for i, cond in enumerate(arc.when):
                if cond is contradiction:
                    out.append(at.problem(("hyper_arcs", name, "when", i), f"condition '{cond.value}' "
                                          f"never holds for object: {arc.object.value}"))
    return out


def _check_actions(name: str, arc: HyperArc, at: Locator) -> list[Problem]:
    out: list[Problem] = []
    for i, action in enumerate(arc.actions):
        where: KeyPath = ("hyper_arcs", name, "actions", i)
        spec = SKILL_CATALOGUE.get(action.skill)
        if spec is None:
            out.append(at.problem(where + ("skill",), f"unknown skill '{action.skill}' "
                                  f"(known: {', '.join(KNOWN_SKILLS)})"))
        elif spec.takes is Takes.PLACE and (not isinstance(action.to, Place) or action.to not in spec.places):
            out.append(at.problem(where + ("to",) if action.to else where,
                                  f"{spec.name} needs {spec.to_hint()}"))
        elif spec.takes is Takes.OTHER_ARM and not isinstance(action.to, Arm):
            out.append(at.problem(where + ("to",) if action.to else where,
                                  f"{spec.name} needs {spec.to_hint()}"))
        elif spec.takes is Takes.OTHER_ARM and action.to is action.arm:
            out.append(at.problem(where + ("to",), f"{spec.name} from the {action.arm.value} arm to itself"))
        elif spec.takes is Takes.NOTHING and action.to is not None:
            out.append(at.problem(where + ("to",), f"{spec.name} takes no 'to'"))
    if Condition.REACHABLE in arc.when and not arc.actions:
        out.append(at.problem(("hyper_arcs", name, "when"), "'reachable' with no actions always holds",
                              severity=_WARNING))
    return out


def _check_suspicious(domain: Domain, at: Locator) -> list[Problem]:
    out: list[Problem] = []
    used_as_child = {c for arc in domain.hyper_arcs.values() for c in arc.children}
    parents = {arc.parent for arc in domain.hyper_arcs.values()}
    for node, spec in domain.nodes.items():
        if node not in used_as_child and node not in parents:
            out.append(at.problem(("nodes", node), f"node '{node}' is not used by any hyper-arc",
                                  at_key=True, severity=_WARNING))
        elif node not in used_as_child and spec.terminal is None and node != domain.goal:
            end = "the goal" if domain.virtual is None else "a terminal"
            out.append(at.problem(("nodes", node), f"node '{node}' leads nowhere: it is no hyper-arc's "
                                  f"child and not {end}", at_key=True, severity=_WARNING))
    seen: dict[tuple[tuple[str, ...], str], str] = {}
    for name, arc in domain.hyper_arcs.items():
        # the same hyper-arc under another name: children are a set (AND), the description is prose
        key = (tuple(sorted(set(arc.children))), arc.model_dump_json(exclude={"children", "description"}))
        if key in seen:
            out.append(at.problem(("hyper_arcs", name), f"hyper-arc '{name}' repeats '{seen[key]}' "
                                  f"(same children and parent '{arc.parent}')", at_key=True, severity=_WARNING))
        else:
            seen[key] = name
        resumes = any(c in (Condition.HELD_LEFT, Condition.HELD_RIGHT) for c in arc.when)
        if arc.object is not None and arc.object.binds and not arc.actions and not resumes:  # resuming from a full hand needs none
            out.append(at.problem(("hyper_arcs", name, "object"), f"'{name}' binds an object but has no "
                                  "actions", severity=_WARNING))
    return out
