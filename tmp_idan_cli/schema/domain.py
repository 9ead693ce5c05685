"""Schema layer: the pydantic model of a domain file (an AND/OR graph with its skills and costs).

A domain declares one AND/OR graph G = <N, H> plus the virtual node n^v of its augmented form:
hyper-arcs whose children include the virtual node are the entry hyper-arcs H^v.  See
``domains/baxter-clutter.yaml`` for a commented example of the syntax.
"""

from __future__ import annotations

from enum import Enum
from typing import Annotated, Any, Union

from pydantic import BaseModel, ConfigDict, Discriminator, Field, Tag, field_validator

class _Frozen(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Terminal(str, Enum):
    """How a graph ends: the success terminal solves it, a failure terminal grows the next graph."""

    SUCCESS = "success"
    FAILURE = "failure"


class Arm(str, Enum):
    LEFT = "left"
    RIGHT = "right"

    @property
    def other(self) -> Arm:
        """The arm on the other side (a dual-arm robot: one definition for handovers and queries)."""
        return Arm.RIGHT if self is Arm.LEFT else Arm.LEFT


class ObjectSelector(str, Enum):
    """Which object a hyper-arc acts on.

    ``target``, ``other`` (any object but the target) and ``any`` bind an object for the rest of the
    graph, one candidate per object, chosen by cost; ``held`` acts on the object bound earlier.
    """

    TARGET = "target"
    OTHER = "other"
    ANY = "any"
    HELD = "held"

    @property
    def binds(self) -> bool:
        """Binds an object (``target``, ``other``, ``any``); ``held`` reuses the one bound before."""
        return self is not ObjectSelector.HELD


class CostTerm(str, Enum):
    """Scene quantities a hyper-arc cost may weigh (the paper's terms, plus distance to the target)."""

    BASE_DISTANCE = "base_distance"
    LEFT_GRIPPER_DISTANCE = "left_gripper_distance"
    RIGHT_GRIPPER_DISTANCE = "right_gripper_distance"
    SIZE = "size"
    TARGET_DISTANCE = "target_distance"


class Condition(str, Enum):
    """When a hyper-arc applies, evaluated on its object binding and the knowledge base."""

    OBJECT_IS_TARGET = "object_is_target"
    OBJECT_IS_NOT_TARGET = "object_is_not_target"
    REACHABLE = "reachable"  # every arm of the hyper-arc's actions can reach the object (IK, no obstacles)
    # the object is in that gripper now: the virtual node's entry hyper-arcs resume from a full hand
    HELD_LEFT = "held_left"
    HELD_RIGHT = "held_right"


class Place(str, Enum):
    STORAGE = "storage"
    GOAL = "goal"
    TABLE = "table"  # a buffer: free table away from the target and its approach corridor


# The largest cost or weight a domain may give (README, "Limits"): far above any real cost, and low
# enough that the sum of a million of them stays exact to a unit, never near float overflow.
MAX_COST = 1e12

# strict: a YAML ``true`` or ``"1"`` is a mistake, not the number 1 (ints are still accepted);
# .inf, .nan and 1e400 (read as inf) are refused: a cost must be a finite number
NonNegative = Annotated[float, Field(ge=0, le=MAX_COST, strict=True, allow_inf_nan=False)]


class Action(_Frozen):
    """One step of a hyper-arc: a skill named in ``schema/skill_catalogue.py``."""

    skill: str
    arm: Arm
    to: Place | Arm | None = None  # place: where it goes; handover: the receiving arm


class Cost(_Frozen):
    """A constant plus weighted cost terms evaluated on the scene for the bound object."""

    constant: NonNegative = 0.0
    terms: dict[CostTerm, NonNegative] = Field(default_factory=dict)


def _cost_kind(value: Any) -> str:
    return "cost" if isinstance(value, (dict, Cost)) else "number"


# A number or a Cost mapping; the discriminator picks one branch so that an error is reported
# once, against the form the author wrote, instead of once per union member.
CostSpec = Annotated[
    Union[Annotated[NonNegative, Tag("number")], Annotated[Cost, Tag("cost")]],
    Discriminator(_cost_kind),
]


class Node(_Frozen):
    cost: NonNegative = 0.0
    terminal: Terminal | None = None
    description: str | None = None


class HyperArc(_Frozen):
    """Children in AND achieve the parent; several hyper-arcs into one parent are in OR."""

    children: list[str] = Field(min_length=1)
    parent: str
    cost: CostSpec = 0.0
    object: ObjectSelector | None = None
    when: list[Condition] = Field(default_factory=list)
    actions: list[Action] = Field(default_factory=list)
    description: str | None = None


class Domain(_Frozen):
    """An AND/OR graph domain; the mapping order of ``nodes`` and ``hyper_arcs`` is kept."""

    name: str
    description: str | None = None
    virtual: str | None = None  # the virtual node; None for a static graph (no augmentation)
    goal: str | None = None  # static graphs: the node to solve; defaults to the success terminal
    nodes: dict[str, Node]
    hyper_arcs: dict[str, HyperArc]

    @field_validator("nodes", mode="before")
    @classmethod
    def _empty_nodes(cls, value: Any) -> Any:
        # ``target_held_left:`` with nothing after it reads as null in YAML; it means ``{}``
        if isinstance(value, dict):
            return {k: ({} if v is None else v) for k, v in value.items()}
        return value
