"""Task planner: the typed trace events Algorithm 1 emits, each with a deterministic JSON form.

Every event is a frozen dataclass whose ``to_json()`` has a ``type`` (the class name) and a
``graph`` (the index of the augmented graph it concerns, ``None`` before the first one).  Given a
deterministic scene and executor the JSON is deterministic except for wall-clock durations, which
live only in fields ending in ``_s`` so that golden comparisons can drop them.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Union

from tmp_idan_cli.andor.augmented import GraphStatus
from tmp_idan_cli.andor.network import TransitionReason
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.task_planner.feasible import Candidate
from tmp_idan_cli.task_planner.protocol import Acknowledgement, MotionAttempt, Task
from tmp_idan_cli.task_planner.result import PlanResult


def task_json(task: Task) -> dict[str, Any]:
    to = task.to.value if task.to is not None else None
    return {"skill": task.skill, "object": task.object_id, "arm": task.arm.value, "to": to}


def attempt_json(attempt: MotionAttempt) -> dict[str, Any]:
    return {
        "planner": attempt.planner,
        "arm": attempt.arm.value,
        "purpose": attempt.purpose,
        "solved": attempt.solved,
        "validity_checks": attempt.validity_checks,
        "path_length": attempt.path_length,
        "time_s": attempt.time_s,
        "cut_by_clock": attempt.cut_by_clock,
    }


def ack_json(ack: Acknowledgement) -> dict[str, Any]:
    return {
        "status": ack.status.value,
        "task": task_json(ack.task),
        "message": ack.message,
        "attempts": [attempt_json(a) for a in ack.attempts],
        "executions": ack.executions,
        "execution_s": ack.execution_s,
        "faults": list(ack.faults),
    }


class _Event:
    graph: int | None

    def _fields(self) -> dict[str, Any]:
        raise NotImplementedError

    def to_json(self) -> dict[str, Any]:
        return {"type": type(self).__name__, "graph": self.graph, **self._fields()}


@dataclass(frozen=True)
class TargetChecked(_Event):
    """Before the first graph: which of the arms that act on the target could reach it."""

    graph: int | None
    target: str
    arms: tuple[Arm, ...]
    reachable: tuple[Arm, ...]

    def _fields(self) -> dict[str, Any]:
        return {
            "target": self.target,
            "arms": [a.value for a in self.arms],
            "reachable": [a.value for a in self.reachable],
        }


@dataclass(frozen=True)
class GraphGrown(_Event):
    """AddNewGraph: G^a_graph with virtual node ``label``; ``reason`` is t_{graph-1} (None at first)."""

    graph: int | None
    label: str
    reason: TransitionReason | None

    def _fields(self) -> dict[str, Any]:
        return {"label": self.label, "reason": self.reason.value if self.reason else None}


@dataclass(frozen=True)
class FeasibleStates(_Event):
    graph: int | None
    candidates: tuple[Candidate, ...]

    def _fields(self) -> dict[str, Any]:
        return {"candidates": [c.to_json() for c in self.candidates]}


@dataclass(frozen=True)
class StateChosen(_Event):
    graph: int | None
    candidate: Candidate
    cost: float
    strategy: str

    def _fields(self) -> dict[str, Any]:
        return {"candidate": self.candidate.to_json(), "cost": self.cost, "strategy": self.strategy}


@dataclass(frozen=True)
class CandidateExcluded(_Event):
    """A motion failure (``no_ik``/``no_motion_plan``) ruled the candidate out for this graph."""

    graph: int | None
    candidate: Candidate
    status: str

    def _fields(self) -> dict[str, Any]:
        return {"candidate": self.candidate.to_json(), "status": self.status}


@dataclass(frozen=True)
class TaskSent(_Event):
    """SendToTMPI: task ``step`` (0-based) of ``steps`` of the chosen hyper-arc."""

    graph: int | None
    task: Task
    hyper_arc: str
    step: int
    steps: int

    def _fields(self) -> dict[str, Any]:
        return {"task": task_json(self.task), "hyper_arc": self.hyper_arc, "step": self.step, "steps": self.steps}


@dataclass(frozen=True)
class Acknowledged(_Event):
    graph: int | None
    ack: Acknowledgement

    def _fields(self) -> dict[str, Any]:
        return {"ack": ack_json(self.ack)}


@dataclass(frozen=True)
class FaultInjected(_Event):
    """An injected failure (``faults:`` / ``--faults``) struck the task just acknowledged."""

    graph: int | None
    kind: str  # grasp_miss | slip
    task: Task

    def _fields(self) -> dict[str, Any]:
        return {"kind": self.kind, "task": task_json(self.task)}


@dataclass(frozen=True)
class GraphEnded(_Event):
    """A graph left: ``terminal`` is the terminal node reached, ``reason`` the transition it causes."""

    graph: int | None
    status: GraphStatus
    terminal: str | None
    reason: TransitionReason | None
    achieved: tuple[str, ...]

    def _fields(self) -> dict[str, Any]:
        return {
            "status": self.status.value,
            "terminal": self.terminal,
            "reason": self.reason.value if self.reason else None,
            "achieved": list(self.achieved),
        }


@dataclass(frozen=True)
class PlanFinished(_Event):
    graph: int | None
    result: PlanResult

    def _fields(self) -> dict[str, Any]:
        return {"result": self.result.to_json()}


PlanEvent = Union[
    TargetChecked,
    GraphGrown,
    FeasibleStates,
    StateChosen,
    CandidateExcluded,
    TaskSent,
    Acknowledged,
    FaultInjected,
    GraphEnded,
    PlanFinished,
]
Observer = Callable[[PlanEvent], None]


# What the machine's speed decides besides the ``*_s`` timings: whether the clock cut a query
# (in events, the report and the bench's rows).
CLOCK_FIELDS = frozenset({"cut_by_clock", "motion_cut_by_clock", "motion_queries_cut_by_clock", "mp_cut_by_clock"})


def drop_timings(value: Any) -> Any:
    """A copy of an event's JSON without the ``*_s`` fields and the clock's cuts, for golden comparisons."""
    if isinstance(value, dict):
        return {k: drop_timings(v) for k, v in value.items() if not k.endswith("_s") and k not in CLOCK_FIELDS}
    if isinstance(value, list):
        return [drop_timings(v) for v in value]
    return value
