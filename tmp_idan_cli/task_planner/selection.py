"""Task planner: the registry of object-selection strategies NextOptimalState can follow.

A strategy ranks candidates; the best-ranked is chosen, ties going to declaration order then object
id.  ``paper`` uses the domain's costs alone (the paper's cost function).  ``blockers`` puts first
the candidates whose object the geometric side reports as obstructing the target, then falls back
on the domain's costs — the object-selection heuristic the paper names as future work.  ``fewest``
follows a shortest sequence of removals that frees the target (the blocking relation and its search,
``knowledge/blocking.py``): the candidate whose object comes first on it wins.  The reports come
from optional sources (``BlockerSource`` in ``protocol.py``, or a ``fewest_order()`` method), so a
``SceneView`` or ``TaskExecutor`` need not implement them; without a source, both behave as ``paper``.

This registry is the one list of selections: ``--selection`` in plan, trace and bench and the
scenario's ``selection:`` key are checked against it.  Keep it free of heavy imports.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Sequence

from tmp_idan_cli.task_planner.protocol import ObjectChoiceHint

# Ranks one hyper-arc's candidates: (objects, costs) → one sort key per candidate.  ``None`` means
# "the costs themselves", which spares building a list per hyper-arc in the common case.
Rank = Callable[[Sequence["str | None"], Sequence[float]], Sequence[Any]]


@dataclass(frozen=True)
class SelectionStrategy:
    name: str
    description: str
    uses_hint: bool  # whether the loop should ask a source before each choice
    make_rank: Callable[[ObjectChoiceHint], Rank | None]
    source: str = "blockers"  # the method of the scene or executor that fills the hint


def _by_cost(hint: ObjectChoiceHint) -> Rank | None:
    return None


def _blockers_first(hint: ObjectChoiceHint) -> Rank | None:
    if not hint.preferred:
        return None
    preferred = frozenset(hint.preferred)
    return lambda objects, costs: [(o not in preferred, c) for o, c in zip(objects, costs)]


def _in_order(hint: ObjectChoiceHint) -> Rank | None:
    if not hint.preferred:
        return None
    place = {o: i for i, o in enumerate(hint.preferred)}
    last = len(place)
    return lambda objects, costs: [(place.get(o, last) if o is not None else last, c) for o, c in zip(objects, costs)]


STRATEGIES: dict[str, SelectionStrategy] = {
    "paper": SelectionStrategy("paper", "the domain's costs (the paper's cost function)", False, _by_cost),
    "blockers": SelectionStrategy(
        "blockers", "objects obstructing the target first, then the domain's costs", True, _blockers_first
    ),
    "fewest": SelectionStrategy(
        "fewest", "the next object on a shortest sequence of removals freeing the target, then the domain's costs",
        True, _in_order, source="fewest_order",
    ),
}


def get_strategy(name: str) -> SelectionStrategy:
    try:
        return STRATEGIES[name]
    except KeyError:
        known = ", ".join(sorted(STRATEGIES))
        raise ValueError(f"unknown selection strategy {name!r} (known: {known})") from None


def choice_hint(*sources: object, method: str = "blockers") -> ObjectChoiceHint:
    """Ask the first source that implements ``method`` (``BlockerSource`` by default); none → an empty hint."""
    for source in sources:
        report = getattr(source, method, None)  # cheaper than isinstance on a Protocol
        if callable(report):
            return ObjectChoiceHint(preferred=tuple(report()))
    return ObjectChoiceHint()
