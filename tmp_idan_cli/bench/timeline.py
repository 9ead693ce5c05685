"""Benchmarks: per-graph figures of one run, read from the planner's events as they arrive.

The events carry no clock, but the engine pauses its own clock while the observer runs and while
the TMP interface executes a task, so the time between two observer calls is engine time, except
between ``TaskSent`` and ``Acknowledged`` (the TMP interface at work).  Summing those gaps per
graph gives each augmented graph's task-planning time — the quantity of the paper's Table I — to
within the observer's own overhead.

The engine also asks the geometry questions while its clock runs: the reach test of a candidate
(inverse kinematics, cached per pose) and, with ``blockers``, which objects obstruct the target
(a motion plan).  ``geometry_timed()`` wraps those two calls for the duration of a run, so each
graph's engine time splits into the AND/OR graph search itself and the geometric queries it made.
"""

from __future__ import annotations

import statistics
import time
from collections import defaultdict
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Callable, Iterator

from tmp_idan_cli.task_planner import events as ev


@dataclass
class GraphFigures:
    engine_s: float = 0.0  # engine time attributed to this graph, geometric queries included
    geometry_s: float = 0.0  # of which: reach tests and blocker queries
    attempts: int = 0
    motion_s: float = 0.0
    executions: int = 0
    execution_s: float = 0.0

    @property
    def search_s(self) -> float:
        """The AND/OR graph work alone: feasible states, optimal state, growing, bookkeeping."""
        return max(0.0, self.engine_s - self.geometry_s)


@dataclass
class Timeline:
    """An observer (``events.Observer``) that attributes engine time and motion figures to graphs."""

    graphs: dict[int, GraphFigures] = field(default_factory=lambda: defaultdict(GraphFigures))
    attempt_s: list[float] = field(default_factory=list)  # every motion-planning attempt, in order
    _mark: float | None = None
    _executing: bool = False
    _geometry_since_mark: float = 0.0
    _last_graph: int = 0

    def __call__(self, event: ev.PlanEvent) -> None:
        now = time.perf_counter()
        graph = event.graph if event.graph is not None else (self._last_graph if self._mark is not None else None)
        if self._mark is not None and not self._executing and graph is not None:
            g = self.graphs[graph]
            g.engine_s += now - self._mark
            g.geometry_s += self._geometry_since_mark
        self._geometry_since_mark = 0.0
        if event.graph is not None:
            self._last_graph = event.graph
        if isinstance(event, ev.TaskSent):
            self._executing = True
        elif isinstance(event, ev.Acknowledged):
            self._executing = False
            g = self.graphs[event.graph or 0]
            g.attempts += len(event.ack.attempts)
            g.motion_s += sum(a.time_s for a in event.ack.attempts)
            g.executions += event.ack.executions
            g.execution_s += event.ack.execution_s
            self.attempt_s.extend(a.time_s for a in event.ack.attempts)
        self._mark = time.perf_counter()

    def geometry(self, seconds: float) -> None:
        """A geometric query made by the engine (outside the TMP interface's own task execution)."""
        if not self._executing:
            self._geometry_since_mark += seconds

    def per_graph(self) -> list[GraphFigures]:
        return [self.graphs[i] for i in sorted(self.graphs)]


def median_ms(values: list[float]) -> float | None:
    return statistics.median(values) * 1e3 if values else None


@contextmanager
def geometry_timed(timeline: Timeline) -> Iterator[None]:
    """Time the engine's geometric queries (reach test, blockers) into ``timeline`` for one run.

    Patches the two classes' methods and restores them on exit.  Runs execute one at a time per
    process (one worker thread each), so the patch sees only its own run.
    """
    from tmp_idan_cli.knowledge.knowledge_base import KnowledgeBase
    from tmp_idan_cli.tmp_interface.interface import TmpInterface

    depth = [0]  # the blocker query refreshes the knowledge base: count only the outermost call

    def timed(method: Callable[..., Any]) -> Callable[..., Any]:
        def wrapper(*args: Any, **kwargs: Any) -> Any:
            depth[0] += 1
            started = time.perf_counter()
            try:
                return method(*args, **kwargs)
            finally:
                depth[0] -= 1
                if depth[0] == 0:
                    timeline.geometry(time.perf_counter() - started)
        return wrapper

    # the column form calls ``reachable`` per object today; wrapped too in case it stops doing so
    targets = [(KnowledgeBase, "reachable"), (KnowledgeBase, "reachable_column"), (TmpInterface, "blockers")]
    saved = [(cls, name, cls.__dict__[name]) for cls, name in targets if name in cls.__dict__]
    for cls, name, method in saved:
        setattr(cls, name, timed(method))
    try:
        yield
    finally:
        for cls, name, method in saved:
            setattr(cls, name, method)
