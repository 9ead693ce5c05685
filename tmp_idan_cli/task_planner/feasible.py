"""Task planner: NextFeasibleStates — the candidates of one augmented graph, with their costs.

A hyper-arc is feasible when all its children are achieved, its parent is not, its object selector
can be satisfied and its conditions hold for that object.  Selectors: ``target``/``other``/``any``
give one candidate per matching object still on the table and only while no object is bound (a
graph handles one object, as in the paper: it ends after a single re-arrangement), or, guarded by
``held_left``/``held_right``, per object that hand holds now (a graph resuming from a full hand); ``held`` needs
the bound object; no selector gives one candidate with the bound object, if any — or with no object
when the hyper-arc has no actions (a purely logical step).  A hyper-arc with actions and no object
to act on cannot be grounded and is not feasible.

Candidates are kept a block per hyper-arc (its objects and their costs, side by side) because a
64-object table gives over a hundred of them per graph and NextOptimalState needs only the
cheapest; ``Candidate`` tuples are made on demand.  The order is hyper-arc declaration order, then
object id, which is the tie-break order NextOptimalState relies on.
"""

from __future__ import annotations

from itertools import compress
from typing import Iterator, NamedTuple, Sequence

from tmp_idan_cli.andor.augmented import AugmentedGraph
from tmp_idan_cli.andor.graph import Arc
from tmp_idan_cli.schema.domain import Arm, Condition, ObjectSelector
from tmp_idan_cli.task_planner.costs import SceneColumns, SceneTimer, arc_costs
from tmp_idan_cli.task_planner.protocol import SceneView


class Candidate(NamedTuple):
    """A feasible state: a hyper-arc grounded on an object (``None``: no object) and its cost."""

    hyper_arc: str
    object_id: str | None
    cost: float

    def to_json(self) -> dict[str, object]:
        return {"hyper_arc": self.hyper_arc, "object": self.object_id, "cost": self.cost}


class ArcCandidates(NamedTuple):
    """The candidates of one hyper-arc: ``objects[i]`` costs ``costs[i]``; objects in id order."""

    arc: Arc
    objects: Sequence[str | None]
    costs: Sequence[float]


class FeasibleSet:
    """The result of NextFeasibleStates: a sequence of candidates stored by hyper-arc."""

    __slots__ = ("blocks", "_size")

    def __init__(self, blocks: Sequence[ArcCandidates]):
        self.blocks = tuple(blocks)
        self._size = sum(len(b.objects) for b in self.blocks)

    def __len__(self) -> int:
        return self._size

    def __iter__(self) -> Iterator[Candidate]:
        for arc, objects, costs in self.blocks:
            for o, c in zip(objects, costs):
                yield Candidate(arc.id, o, c)

    def candidates(self) -> tuple[Candidate, ...]:
        return tuple(self)


def next_feasible_states(
    graph: AugmentedGraph, scene: SceneView, timer: SceneTimer | None = None
) -> FeasibleSet:
    """The candidates of ``graph`` in the current configuration (exclusions are applied later).

    ``timer``, if given, accumulates the time spent waiting for the scene's answers.
    """
    achieved = graph.achieved
    bound = graph.bound
    target = scene.target
    columns = SceneColumns(scene, timer)
    table: list[str] | None = None  # movable objects, sorted, fetched only if a selector needs them
    others: list[str] | None = None
    blocks: list[ArcCandidates] = []
    for arc in graph.graph.arcs:
        if achieved[arc.parent] or not _children_achieved(arc, achieved):
            continue
        selector = arc.selector
        objects: Sequence[str | None]
        if selector is None:
            if bound is None and arc.actions:
                continue
            objects = [bound]
        elif selector is ObjectSelector.HELD:
            if bound is None:
                continue
            objects = [bound]
        else:
            if bound is not None:
                continue
            if arc.when and _HELD_CONDITIONS.intersection(arc.when):
                pool: list[str] = _held_objects(arc, scene)  # resuming from a full hand
            else:
                if table is None:
                    table = columns.movable_objects()
                pool = table
            if selector is ObjectSelector.TARGET:
                objects = [target] if target in pool else []
            elif selector is ObjectSelector.OTHER:
                if pool is not table:
                    objects = [o for o in pool if o != target]
                else:
                    if others is None:
                        others = [o for o in table if o != target]
                    objects = others
            else:
                objects = pool
        if arc.when:
            objects = _satisfying(arc, objects, target, columns)
        if objects:
            blocks.append(_new_tuple(ArcCandidates, (arc, objects, arc_costs(arc, objects, columns))))
    return FeasibleSet(blocks)


# tuple.__new__ directly: a named tuple's own __new__ is one more Python frame per call.
_new_tuple = tuple.__new__
# Scene-only conditions first, reachability (inverse kinematics on the real scene) last, so the
# expensive query runs only on objects that passed the cheap ones.
_CONDITION_ORDER = {Condition.OBJECT_IS_TARGET: 0, Condition.OBJECT_IS_NOT_TARGET: 0, Condition.HELD_LEFT: 0,
                    Condition.HELD_RIGHT: 0, Condition.REACHABLE: 1}
_HELD_CONDITIONS = frozenset({Condition.HELD_LEFT, Condition.HELD_RIGHT})
_GUARDED_ARM = {Condition.HELD_LEFT: Arm.LEFT, Condition.HELD_RIGHT: Arm.RIGHT}


def _held_objects(arc: Arc, scene: SceneView) -> list[str]:
    """What the hands a ``held_*`` guard names hold now (a scene without ``held_by``: nothing)."""
    held_by = getattr(scene, "held_by", None)
    if held_by is None:
        return []
    found = [held_by(_GUARDED_ARM[c]) for c in arc.when if c in _GUARDED_ARM]
    return sorted({o for o in found if o is not None})
_ordered_conditions: dict[tuple[Condition, ...], tuple[Condition, ...]] = {}


def _evaluation_order(when: tuple[Condition, ...]) -> tuple[Condition, ...]:
    order = _ordered_conditions.get(when)
    if order is None:
        order = _ordered_conditions[when] = tuple(sorted(when, key=_CONDITION_ORDER.__getitem__))
    return order


def _children_achieved(arc: Arc, achieved: bytearray) -> bool:
    for child in arc.children:
        if not achieved[child]:
            return False
    return True


def _satisfying(
    arc: Arc, objects: Sequence[str | None], target: str, columns: SceneColumns
) -> Sequence[str | None]:
    """The objects for which every condition of ``arc`` holds, in their given order."""
    for condition in _evaluation_order(arc.when):
        if condition is Condition.OBJECT_IS_TARGET:
            objects = [o for o in objects if o == target]
        elif condition is Condition.OBJECT_IS_NOT_TARGET:
            objects = [o for o in objects if o is not None and o != target]
        elif condition in _GUARDED_ARM:
            held_by = getattr(columns.scene, "held_by", None)
            holding = held_by(_GUARDED_ARM[condition]) if held_by is not None else None
            objects = [o for o in objects if o is not None and o == holding]
        elif condition is Condition.REACHABLE:
            # Every acting arm must reach the object; an arc without actions has nothing to reach with.
            if not arc.arms or None in objects:
                return []
            for arm in arc.arms:
                objects = list(compress(objects, columns.reachable(objects, arm)))  # type: ignore[arg-type]
                if not objects:
                    return objects
    return objects
