"""Task planner: the cost function of a candidate, evaluated on the knowledge base.

cost(h, o) = constant(h) + Σ_t weight(h, t) × term_t(o), where the terms are the scene quantities of
``CostTerm`` (distance to the robot base, to each gripper, size, distance to the target), asked of
the ``SceneView``.  A candidate without an object has only its constant: the terms measure an object.

Costs are computed a column at a time (one term over all candidate objects of a hyper-arc): a
64-object table gives a graph over a hundred candidates, and C-level ``map`` over a column is
several times faster than evaluating candidates one by one.  A scene may answer a whole column at
once through the optional ``ColumnSceneView`` protocol of ``protocol.py`` (a vectorized KB).
"""

from __future__ import annotations

from itertools import repeat
from time import perf_counter
from typing import Sequence, cast

from tmp_idan_cli.andor.graph import Arc
from tmp_idan_cli.schema.domain import Arm, CostTerm
from tmp_idan_cli.task_planner.protocol import ColumnSceneView, SceneView


class SceneTimer:
    """Accumulates the wall time of the knowledge-base queries (terms, reachability, the table).

    The scene's answers may need geometry (reachability runs inverse kinematics), which is not
    task planning; the loop reports this time apart from the engine's own.
    """

    __slots__ = ("spent_s",)

    def __init__(self) -> None:
        self.spent_s = 0.0


class SceneColumns:
    """One configuration's scene queries, a column at a time, memoized for one NextFeasibleStates.

    Both arms' picks weigh the same terms of the same objects and the configuration cannot change
    while one graph's feasible states are computed, so a column asked twice for the same objects is
    asked of the scene once.
    """

    __slots__ = ("_scene", "_bulk", "_memo", "_timer")

    def __init__(self, scene: SceneView, timer: SceneTimer | None = None):
        self._scene = scene
        self._timer = timer  # None: not timed (a perf_counter pair per column is cheap, not free)
        # getattr, not isinstance: a runtime-checkable Protocol check costs ~20 µs, a fifth of the
        # budget for growing a graph.
        bulk = callable(getattr(scene, "cost_column", None))
        self._bulk: ColumnSceneView | None = cast(ColumnSceneView, scene) if bulk else None
        self._memo: dict[CostTerm, tuple[Sequence[str], Sequence[float]]] = {}

    def cost_column(self, term: CostTerm, objects: Sequence[str]) -> Sequence[float]:
        hit = self._memo.get(term)
        if hit is not None and hit[0] == objects:
            return hit[1]
        start = perf_counter() if self._timer is not None else 0.0
        if self._bulk is not None:
            values = self._bulk.cost_column(term, objects)
        else:
            values = list(map(self._scene.cost_term, repeat(term), objects))
        if self._timer is not None:
            self._timer.spent_s += perf_counter() - start
        self._memo[term] = (objects, values)
        return values

    def reachable(self, objects: Sequence[str], arm: Arm) -> Sequence[bool]:
        start = perf_counter() if self._timer is not None else 0.0
        if self._bulk is not None:
            answers = self._bulk.reachable_column(objects, arm)
        else:
            answers = list(map(self._scene.reachable, objects, repeat(arm)))
        if self._timer is not None:
            self._timer.spent_s += perf_counter() - start
        return answers

    @property
    def scene(self) -> SceneView:
        return self._scene

    def movable_objects(self) -> list[str]:
        """The objects on the table, sorted by id (the candidate order)."""
        start = perf_counter() if self._timer is not None else 0.0
        table = sorted(self._scene.movable_objects())
        if self._timer is not None:
            self._timer.spent_s += perf_counter() - start
        return table


def arc_costs(arc: Arc, objects: Sequence[str | None], columns: SceneColumns) -> list[float]:
    """The cost of ``arc`` on each of ``objects``, in order."""
    k = arc.constant
    terms = arc.terms
    if not terms or None in objects:
        # No terms, or the single object-less candidate: the constant alone.
        return [k] * len(objects)
    named: Sequence[str] = objects  # type: ignore[assignment]  # no None, checked above
    cols = [columns.cost_column(term, named) for term, _ in terms]
    ws = [w for _, w in terms]
    # One fused pass per arc: a pass per term costs a list and a loop each (the shipped clutter
    # domain weighs four terms).  Evaluation order matches ``arc_cost`` exactly: k + w1·a + w2·b ...
    n = len(cols)
    if n == 1:
        (w1,), (c1,) = ws, cols
        return [k + w1 * a for a in c1]
    if n == 2:
        w1, w2 = ws
        return [k + w1 * a + w2 * b for a, b in zip(*cols)]
    if n == 3:
        w1, w2, w3 = ws
        return [k + w1 * a + w2 * b + w3 * c for a, b, c in zip(*cols)]
    w1, w2, w3, w4 = ws[:4]
    costs = [k + w1 * a + w2 * b + w3 * c + w4 * d for a, b, c, d in zip(*cols[:4])]
    for w, col in zip(ws[4:], cols[4:]):  # all five terms
        costs = [x + w * a for x, a in zip(costs, col)]
    return costs


def arc_cost(arc: Arc, object_id: str | None, scene: SceneView) -> float:
    """The cost of one candidate, straight from the scene (the reference form of ``arc_costs``)."""
    cost = arc.constant
    if object_id is not None:
        for term, weight in arc.terms:
            cost += weight * scene.cost_term(term, object_id)
    return cost
