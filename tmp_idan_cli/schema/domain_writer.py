"""Schema layer: a ``Domain`` → domain YAML in our syntax, such that loading it yields an equal ``Domain``.

Written by hand rather than dumped, so that the output reads like the shipped domains: one flow
mapping per node, block hyper-arcs, and a commented header saying where the graph came from.
"""

from __future__ import annotations

import json
import re

from tmp_idan_cli.schema.domain import Action, Cost, Domain, HyperArc, Node

_PLAIN = re.compile(r"^[A-Za-z_][A-Za-z0-9_.\-]*$")
# plain scalars YAML (1.1 or 1.2) would read as something other than a string
_RESERVED = {"true", "false", "yes", "no", "on", "off", "null", "y", "n", "~"}


def _text(value: str) -> str:
    if _PLAIN.match(value) and value.lower() not in _RESERVED:
        return value
    return json.dumps(value, ensure_ascii=False)  # a JSON string is a valid YAML double-quoted scalar


def _number(value: float) -> str:
    return str(int(value)) if value.is_integer() and abs(value) < 1e15 else repr(value)


def _cost(cost: float | Cost) -> str:
    if isinstance(cost, Cost):
        terms = ", ".join(f"{t.value}: {_number(w)}" for t, w in cost.terms.items())
        return f"{{constant: {_number(cost.constant)}, terms: {{{terms}}}}}"
    return _number(cost)


def _node(node: Node) -> str:
    parts = []
    if node.cost:
        parts.append(f"cost: {_number(node.cost)}")
    if node.terminal is not None:
        parts.append(f"terminal: {node.terminal.value}")
    if node.description is not None:
        parts.append(f"description: {_text(node.description)}")
    return "{" + ", ".join(parts) + "}"


def _action(action: Action) -> str:
    parts = [f"skill: {_text(action.skill)}", f"arm: {action.arm.value}"]
    if action.to is not None:
        parts.append(f"to: {action.to.value}")
    return "{" + ", ".join(parts) + "}"


def _arc(name: str, arc: HyperArc) -> list[str]:
    lines = [f"  {_text(name)}:",
             f"    children: [{', '.join(_text(c) for c in arc.children)}]",
             f"    parent: {_text(arc.parent)}"]
    if arc.cost != 0:
        lines.append(f"    cost: {_cost(arc.cost)}")
    if arc.object is not None:
        lines.append(f"    object: {arc.object.value}")
    if arc.when:
        lines.append(f"    when: [{', '.join(c.value for c in arc.when)}]")
    if arc.actions:
        lines.append("    actions:")
        lines += [f"      - {_action(a)}" for a in arc.actions]
    if arc.description is not None:
        lines.append(f"    description: {_text(arc.description)}")
    return lines


def domain_to_yaml(domain: Domain, source: str | None = None) -> str:
    """The domain as YAML text; ``source`` (e.g. the ANDOR file) is named in the header comment."""
    lines = [f"# Domain '{domain.name}'" + (f", converted from {source}" if source else "") + " by tmp-idan.",
             "# Syntax: docs/architecture.md, 'Domain files'; commented example: domains/baxter-clutter.yaml."]
    if domain.virtual is None:
        lines.append("# A static AND/OR graph: no virtual node; leaves are the nodes no hyper-arc leads to.")
    lines += ["", f"name: {_text(domain.name)}"]
    if domain.description is not None:
        lines.append(f"description: {_text(domain.description)}")
    if domain.virtual is not None:
        lines.append(f"virtual: {_text(domain.virtual)}")
    if domain.goal is not None:
        lines.append(f"goal: {_text(domain.goal)}")
    lines.append("nodes:" if domain.nodes else "nodes: {}")
    width = max((len(_text(n)) for n in domain.nodes), default=0) + 1
    lines += [f"  {(_text(n) + ':').ljust(width)} {_node(node)}" for n, node in domain.nodes.items()]
    lines.append("hyper_arcs:" if domain.hyper_arcs else "hyper_arcs: {}")
    for name, arc in domain.hyper_arcs.items():
        lines += _arc(name, arc)
    return "\n".join(lines) + "\n"
