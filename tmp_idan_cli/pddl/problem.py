"""PDDL baseline: one observation of the table → one PDDL problem of the clutter domain.

Objects are those on the table or in a gripper (stored ones are gone for good).  The initial state
holds the observed facts: on the table, held by which arm, the blocking relations, reachability,
and which arm reaches storage (right) and the goal (left).  The goal is the target in the goal area
with both grippers empty.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping

from tmp_idan_cli.pddl.domain import clutter_domain
from tmp_idan_cli.pddl.relations import BlockingRelations
from tmp_idan_cli.schema.domain import Arm, Place
from tmp_idan_cli.schema.skill_catalogue import SKILL_CATALOGUE, Takes
from tmp_idan_cli.task_planner.protocol import Task

STORING_ARM = Arm.RIGHT  # storage is beside the right arm, as in the paper
DELIVERING_ARM = Arm.LEFT  # the goal area is beside the left arm


@dataclass(frozen=True)
class SceneFacts:
    """What the robot observes now, beside the blocking relations."""

    relations: BlockingRelations
    holding: Mapping[Arm, str | None]
    failed: frozenset[tuple[Arm, str]] = field(default_factory=frozenset)  # picks that failed here

    @property
    def objects(self) -> list[str]:
        held = [o for o in self.holding.values() if o is not None]
        return sorted(set(self.relations.on_table) | set(held))


def encode(facts: SceneFacts, name: str = "clutter") -> Any:
    """The unified-planning ``Problem`` for this observation."""
    from unified_planning.shortcuts import Object, Problem

    d = clutter_domain()
    problem = Problem(name)
    for fluent in d.fluents.values():
        problem.add_fluent(fluent, default_initial_value=False)
    for action in d.actions:
        problem.add_action(action)
    objs = {oid: Object(oid, d.obj) for oid in facts.objects}
    arms = {arm: Object(arm.value, d.arm) for arm in Arm}
    problem.add_objects(list(objs.values()) + list(arms.values()))

    rel = facts.relations
    init = problem.set_initial_value
    init(d.stores(arms[STORING_ARM]), True)
    init(d.delivers(arms[DELIVERING_ARM]), True)
    init(d.target(objs[rel.target]), True)
    for oid in rel.on_table:
        init(d.on_table(objs[oid]), True)
    for arm, held in facts.holding.items():
        init(d.holding(arms[arm], objs[held]) if held else d.gripper_empty(arms[arm]), True)
    for y, x in sorted(rel.blocks):
        if y in objs and x in objs:
            init(d.blocks(objs[y], objs[x]), True)
    for oid in objs:
        for arm in Arm:
            if (arm, oid) not in rel.unreachable and (arm, oid) not in facts.failed:
                init(d.reachable(arms[arm], objs[oid]), True)
    problem.add_goal(d.in_goal(objs[rel.target]))
    for arm in arms.values():
        # Both hands empty at the end: a removed object goes to storage, as in the paper's runs,
        # rather than staying in the other hand (a shorter plan FD would otherwise prefer).
        problem.add_goal(d.gripper_empty(arm))
    return problem


def to_task(action: Any) -> Task:
    """A plan step (``ActionInstance``) → the TMP interface's ``Task``, read off the skill catalogue.

    PDDL action names are ``<skill>`` or ``<skill>-<destination>`` (``place-storage``); the
    catalogue says which parameters are the acting arm, the receiving arm and the object.
    """
    name = action.action.name
    args = [str(p) for p in action.actual_parameters]
    skill, _, destination = name.partition("-")
    spec = SKILL_CATALOGUE.get(skill)
    if spec is None:
        raise ValueError(f"unknown action {name!r}")
    if spec.takes is Takes.OTHER_ARM:
        return Task(skill, args[2], Arm(args[0]), Arm(args[1]))
    if spec.takes is Takes.PLACE:
        return Task(skill, args[1], Arm(args[0]), Place(destination))
    return Task(skill, args[1], Arm(args[0]))


def removed_objects(plan_actions: list[Any]) -> list[str]:
    """The objects a plan puts in storage, in order (what 'same objects removed' compares)."""
    return [str(a.actual_parameters[1]) for a in plan_actions if a.action.name == "place-storage"]
