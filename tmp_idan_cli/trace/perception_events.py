"""Trace: the camera perception's event (an object first seen) and the run status it can change.

Perception runs inside the TMP interface, below the task planner, and knows nothing of graphs:
``FirstSeenEvents`` sits between the planner's events and the observers, remembers the graph in
progress, and turns each first sighting into an ``ObjectFirstSeen`` event of that graph.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from tmp_idan_cli.task_planner import events as ev
from tmp_idan_cli.task_planner.result import PlanResult, PlanStatus


@dataclass(frozen=True)
class ObjectFirstSeen(ev._Event):
    """The head camera saw an object for the first time: it enters the knowledge base."""

    graph: int | None  # None: in the first picture, before the first graph
    object_id: str
    shape: str
    position: tuple[float, float, float]
    size: tuple[float, ...]  # cylinder: diameter, height; box: extents x, y, z (m, as measured)

    def _fields(self) -> dict[str, Any]:
        return {"object": self.object_id, "shape": self.shape, "position": [round(v, 4) for v in self.position],
                "size": [round(v, 4) for v in self.size]}


class FirstSeenEvents:
    """Forwards the planner's events to ``observer`` and adds an ``ObjectFirstSeen`` per sighting."""

    def __init__(self, observer: ev.Observer):
        self.observer = observer
        self.graph: int | None = None
        self.perception: Any = None  # set once built: the last event then carries the run's final status

    def track(self, event: Any) -> None:
        if isinstance(event, ev.GraphGrown):
            self.graph = event.graph
        elif isinstance(event, ev.PlanFinished) and self.perception is not None:
            event = ev.PlanFinished(event.graph, target_not_seen(event.result, self.perception))
        self.observer(event)

    def __call__(self, object_id: str, observation: Any) -> None:
        spec = observation.spec
        size = spec.size if spec.shape == "box" and spec.size else (2 * spec.radius, spec.height)
        self.observer(ObjectFirstSeen(self.graph, object_id, spec.shape, tuple(observation.position), tuple(size)))


def target_not_seen(result: PlanResult, perception: Any) -> PlanResult:
    """A run that ended unsolved without the camera ever seeing the target says so plainly."""
    seen = getattr(perception, "seen", None)
    if result.solved or result.status is PlanStatus.INTERRUPTED or seen is None or seen(result.target):
        return result
    return replace(result, status=PlanStatus.TARGET_NOT_SEEN,
                   message=f"{perception.never_saw(result.target)}: clearing what could "
                           f"hide it did not reveal it ({result.message})")
