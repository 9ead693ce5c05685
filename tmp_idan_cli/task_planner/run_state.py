"""Task planner: the bookkeeping of one planning run — engine clock, counters, moved objects, events."""

from __future__ import annotations

import time
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from typing import Callable, Iterator

from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.andor.network import GraphNetwork
from tmp_idan_cli.schema.domain import Arm, Condition, ObjectSelector
from tmp_idan_cli.task_planner import events as ev
from tmp_idan_cli.task_planner.costs import SceneTimer
from tmp_idan_cli.task_planner.protocol import Acknowledgement
from tmp_idan_cli.task_planner.result import MovedObject, PlanCounts, PlanResult, PlanStatus


@dataclass
class _Tally:
    """The run's counts while they accumulate (``PlanCounts`` is their frozen form, with the graphs
    and the scene's query time added at the end)."""

    candidates_evaluated: int = 0
    states_chosen: int = 0
    tasks_sent: int = 0
    motion_attempts: int = 0
    motion_solved: int = 0
    motion_cut_by_clock: int = 0
    executions: int = 0
    motion_planning_s: float = 0.0
    execution_s: float = 0.0


class EngineClock:
    """Accumulates engine time only: the executor's and the observer's calls run ``paused()``."""

    def __init__(self) -> None:
        self._total = 0.0
        self._since: float | None = None

    def start(self) -> None:
        self._since = time.perf_counter()

    def stop(self) -> float:
        if self._since is not None:
            self._total += time.perf_counter() - self._since
            self._since = None
        return self._total

    @contextmanager
    def paused(self) -> Iterator[None]:
        running = self._since is not None
        self.stop()
        try:
            yield
        finally:
            if running:
                self.start()


class RunState:
    def __init__(self, observer: ev.Observer | None):
        self.clock = EngineClock()
        self.scene_timer = SceneTimer()
        self._observer = observer
        self._counts = _Tally()
        self._moved: list[tuple[str, list[Arm], int]] = []
        self._pushed: list[str] = []
        self._faults: dict[str, int] = {}

    @property
    def observing(self) -> bool:
        return self._observer is not None

    def emit(self, event: ev.PlanEvent | Callable[[], ev.PlanEvent]) -> None:
        """Report an event; pass a factory when building it costs time (it is built off the clock:
        what the trace needs is not task planning)."""
        if self._observer is not None:
            with self.clock.paused():
                self._observer(event() if callable(event) else event)

    def count_candidates(self, n: int) -> None:
        self._counts.candidates_evaluated += n

    def count_choice(self) -> None:
        self._counts.states_chosen += 1

    def count_ack(self, graph: int, ack: Acknowledgement) -> None:
        c = self._counts
        c.tasks_sent += 1
        c.motion_attempts += len(ack.attempts)
        c.motion_solved += sum(1 for a in ack.attempts if a.solved)
        c.motion_cut_by_clock += sum(1 for a in ack.attempts if a.cut_by_clock)
        c.motion_planning_s += sum(a.time_s for a in ack.attempts)
        c.executions += ack.executions
        c.execution_s += ack.execution_s
        for fault in ack.faults:
            self._faults[fault] = self._faults.get(fault, 0) + 1
        if ack.ok and ack.task.skill == "push":
            self._pushed.append(ack.task.object_id)
        if ack.ok:
            task = ack.task
            arms = [task.arm] + ([task.to] if isinstance(task.to, Arm) else [])
            self._record_move(task.object_id, arms, graph)

    def _record_move(self, object_id: str, arms: list[Arm], graph: int) -> None:
        # Successive tasks on one object in one graph (pick, hand over, place) are one move.
        if self._moved and self._moved[-1][0] == object_id and self._moved[-1][2] == graph:
            known = self._moved[-1][1]
            known.extend(a for a in arms if a not in known)
        else:
            self._moved.append((object_id, list(dict.fromkeys(arms)), graph))

    def result(self, status: PlanStatus, message: str, network: GraphNetwork, target: str) -> PlanResult:
        # The scene's answers were timed inside engine time; they are reported on their own.
        scene_s = self.scene_timer.spent_s
        engine_s = max(0.0, self.clock.stop() - scene_s)
        counts = PlanCounts(graphs=network.depth, scene_query_s=scene_s, **asdict(self._counts))
        moved = tuple(MovedObject(o, tuple(arms), g) for o, arms, g in self._moved)
        return PlanResult(status, network, moved, counts, engine_s, target, message, tuple(self._pushed),
                          dict(sorted(self._faults.items())))


def target_arms(graph: AndOrGraph) -> tuple[Arm, ...]:
    """The arms of the hyper-arcs that can bind the target, in order of first use."""
    arms: dict[Arm, None] = {}
    for arc in graph.arcs:
        binds_target = arc.selector is ObjectSelector.TARGET or (
            arc.selector is ObjectSelector.ANY and Condition.OBJECT_IS_NOT_TARGET not in arc.when
        )
        if binds_target:
            arms.update(dict.fromkeys(arc.arms))
    return tuple(arms)
