"""Task planner: NextOptimalState — the best candidate of a graph not yet excluded in it.

Under the ``paper`` strategy this is the cheapest candidate; ties go to the hyper-arc declared first,
then to the smaller object id (the order ``NextFeasibleStates`` produces).  Other strategies rank
candidates differently (``task_planner/selection.py``) with the same tie-break.  Candidates excluded
in this graph after a motion failure (``no_ik``/``no_motion_plan``) are skipped.
"""

from __future__ import annotations

from typing import AbstractSet, Any, Sequence

from tmp_idan_cli.task_planner.feasible import Candidate, FeasibleSet
from tmp_idan_cli.task_planner.protocol import ObjectChoiceHint
from tmp_idan_cli.task_planner.selection import STRATEGIES, SelectionStrategy

_EMPTY_HINT = ObjectChoiceHint()


def next_optimal_state(
    feasible: FeasibleSet,
    excluded: AbstractSet[tuple[str, str | None]] = frozenset(),
    strategy: SelectionStrategy = STRATEGIES["paper"],
    hint: ObjectChoiceHint = _EMPTY_HINT,
) -> Candidate | None:
    """The chosen candidate, or ``None`` when every candidate is excluded (or there are none)."""
    rank = strategy.make_rank(hint)
    excluded_by_arc: dict[str, set[str | None]] = {}
    for arc_id, object_id in excluded:
        excluded_by_arc.setdefault(arc_id, set()).add(object_id)
    best: Candidate | None = None
    best_key: Any = None
    for arc, objects, costs in feasible.blocks:
        keys: Sequence[Any] = costs if rank is None else rank(objects, costs)
        skip = excluded_by_arc.get(arc.id)
        if skip:
            allowed = [i for i, o in enumerate(objects) if o not in skip]
            if not allowed:
                continue
            i = min(allowed, key=keys.__getitem__)  # min keeps the first, i.e. smallest id, of equals
        else:
            i = keys.index(min(keys))
        # Strictly better only: an equal key in a later block loses to the earlier-declared arc.
        if best is None or keys[i] < best_key:
            best = Candidate(arc.id, objects[i], costs[i])
            best_key = keys[i]
    return best
