"""PDDL baseline: the clutter domain — pick, handover, place — with the paper's predicates.

The paper's introduction models the table top with ``(clear ?x)``, ``(gripper-empty)`` and
``(holding ?x)``.  Baxter has two arms and the experiments route objects through a handover, so
``gripper-empty`` and ``holding`` take the arm, and the domain adds what the observation supplies:

    (on-table ?x)          the object stands on the table
    (blocks ?y ?x)         ?y obstructs the motion that grasps ?x (reported by our geometry)
    (reachable ?a ?x)      arm ?a has an inverse-kinematics grasp of ?x, obstacles ignored
    (stores ?a)            arm ?a reaches the storage area (the right arm)
    (delivers ?a)          arm ?a reaches the goal area (the left arm)
    (target ?x) (stored ?x) (in-goal ?x)

``clear ?x`` is the formula "no object on the table blocks ?x", ∀y ¬(on-table y ∧ blocks y x),
written as ``pick``'s precondition; Fast Downward's translator turns it into a derived predicate
(an axiom), so it stays up to date as objects leave the table without conditional effects.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class ClutterDomain:
    """The unified-planning types, fluents and actions of the domain, built once per process."""

    obj: Any
    arm: Any
    fluents: dict[str, Any]
    actions: tuple[Any, ...]

    def __getattr__(self, name: str) -> Any:
        # ``d.on_table(x)`` reads better in the encoder than ``d.fluents["on_table"](x)``.
        try:
            return self.__dict__["fluents"][name]
        except KeyError:
            raise AttributeError(name) from None


_DOMAIN: ClutterDomain | None = None


def clutter_domain() -> ClutterDomain:
    """The domain (cached: unified-planning expressions belong to one environment, build them once)."""
    global _DOMAIN
    if _DOMAIN is None:
        _DOMAIN = _build()
    return _DOMAIN


def _build() -> ClutterDomain:
    from unified_planning.shortcuts import (
        And, BoolType, Equals, Fluent, Forall, InstantaneousAction, Not, UserType, Variable,
    )

    obj, arm = UserType("obj"), UserType("arm")
    f = {
        "on_table": Fluent("on-table", BoolType(), x=obj),
        "blocks": Fluent("blocks", BoolType(), y=obj, x=obj),
        "gripper_empty": Fluent("gripper-empty", BoolType(), a=arm),
        "holding": Fluent("holding", BoolType(), a=arm, x=obj),
        "reachable": Fluent("reachable", BoolType(), a=arm, x=obj),
        "stores": Fluent("stores", BoolType(), a=arm),
        "delivers": Fluent("delivers", BoolType(), a=arm),
        "target": Fluent("target", BoolType(), x=obj),
        "stored": Fluent("stored", BoolType(), x=obj),
        "in_goal": Fluent("in-goal", BoolType(), x=obj),
    }

    pick = InstantaneousAction("pick", a=arm, x=obj)
    a, x = pick.parameters
    y = Variable("y", obj)
    pick.add_precondition(f["gripper_empty"](a))
    pick.add_precondition(f["on_table"](x))
    pick.add_precondition(f["reachable"](a, x))
    pick.add_precondition(Forall(Not(And(f["on_table"](y), f["blocks"](y, x))), y))  # (clear ?x)
    pick.add_effect(f["holding"](a, x), True)
    pick.add_effect(f["gripper_empty"](a), False)
    pick.add_effect(f["on_table"](x), False)

    handover = InstantaneousAction("handover", src=arm, dst=arm, x=obj)
    src, dst, x = handover.parameters
    handover.add_precondition(Not(Equals(src, dst)))
    handover.add_precondition(f["holding"](src, x))
    handover.add_precondition(f["gripper_empty"](dst))
    handover.add_effect(f["holding"](dst, x), True)
    handover.add_effect(f["gripper_empty"](dst), False)
    handover.add_effect(f["holding"](src, x), False)
    handover.add_effect(f["gripper_empty"](src), True)

    place_storage = InstantaneousAction("place-storage", a=arm, x=obj)
    a, x = place_storage.parameters
    place_storage.add_precondition(f["holding"](a, x))
    place_storage.add_precondition(f["stores"](a))
    place_storage.add_precondition(Not(f["target"](x)))  # the target goes to the goal, not away
    _release(place_storage, f, a, x, f["stored"](x))

    place_goal = InstantaneousAction("place-goal", a=arm, x=obj)
    a, x = place_goal.parameters
    place_goal.add_precondition(f["holding"](a, x))
    place_goal.add_precondition(f["delivers"](a))
    place_goal.add_precondition(f["target"](x))
    _release(place_goal, f, a, x, f["in_goal"](x))

    actions = (pick, handover, place_storage, place_goal)
    # Every action is a catalogued skill (``<skill>`` or ``<skill>-<destination>``): ``to_task`` maps
    # plan steps back through the catalogue.  The baseline does not push or buffer (the paper's
    # PDDL planners only remove objects), so those skills have no action here.
    from tmp_idan_cli.schema.skill_catalogue import SKILL_CATALOGUE

    assert all(a.name.partition("-")[0] in SKILL_CATALOGUE for a in actions)
    return ClutterDomain(obj, arm, f, actions)


def _release(action: Any, f: dict[str, Any], a: Any, x: Any, result: Any) -> None:
    action.add_effect(result, True)
    action.add_effect(f["holding"](a, x), False)
    action.add_effect(f["gripper_empty"](a), True)
