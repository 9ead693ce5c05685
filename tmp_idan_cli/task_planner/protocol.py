"""Task planner: the small typed interface between the geometry-free engine and the geometric side.

The engine never imports the simulator.  It asks a ``SceneView`` (the knowledge base) for the values
its costs and conditions need, and hands ``Task``s to a ``TaskExecutor`` (the TMP interface), which
answers with an ``Acknowledgement``.  The PyBullet backend implements both; tests use small doubles.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Protocol, Sequence, runtime_checkable

from tmp_idan_cli.schema.domain import Arm, CostTerm, Place


@dataclass(frozen=True)
class Task:
    """One grounded action: a skill on an object by an arm, with its destination if any."""

    skill: str
    object_id: str
    arm: Arm
    to: Place | Arm | None = None


class AckStatus(str, Enum):
    """What the TMP interface reports back for a task (the paper's acknowledgement)."""

    SUCCESS = "success"
    NO_IK = "no_ik"  # no collision-free inverse-kinematics solution for a needed pose
    NO_MOTION_PLAN = "no_motion_plan"  # the motion planner found no path within its bound
    NO_ROOM = "no_room"  # the destination has no free spot left (storage, or the table's buffers)
    EXECUTION_FAILED = "execution_failed"  # planned, executed, but perception says it did not work


@dataclass(frozen=True)
class MotionAttempt:
    """One query to the motion planner, recorded for the trace and the summary."""

    planner: str
    arm: Arm
    purpose: str  # e.g. "pre-grasp", "carry to storage"
    solved: bool
    time_s: float
    validity_checks: int
    path_length: float | None = None
    # The wall-clock bound ended the query before its check budget (a loaded machine): its answer,
    # and so the run, may differ from an idle machine's with the same seed.
    cut_by_clock: bool = False


@dataclass(frozen=True)
class Acknowledgement:
    status: AckStatus
    task: Task
    message: str = ""
    attempts: tuple[MotionAttempt, ...] = ()
    executions: int = 0  # trajectories actually executed in the simulator
    execution_s: float = 0.0  # simulated-execution wall time
    faults: tuple[str, ...] = ()  # injected failures that struck this task (``grasp_miss``, ``slip``)

    @property
    def ok(self) -> bool:
        return self.status is AckStatus.SUCCESS

    @property
    def is_motion_failure(self) -> bool:
        return self.status in (AckStatus.NO_IK, AckStatus.NO_MOTION_PLAN)


class SceneView(Protocol):
    """What the task planner may ask the knowledge base."""

    @property
    def target(self) -> str: ...

    def movable_objects(self) -> Sequence[str]:
        """Objects still on the table, in a stable order (the candidates for ``any``/``other``)."""

    def cost_term(self, term: CostTerm, object_id: str) -> float:
        """The value of one cost term for an object in the current configuration."""

    def reachable(self, object_id: str, arm: Arm) -> bool:
        """Whether the arm could grasp the object were nothing in the way."""


@runtime_checkable
class ColumnSceneView(Protocol):
    """Optional bulk form of ``SceneView``'s queries: one call per term or arm instead of per object.

    A knowledge base that can vectorize (numpy over all objects) implements these as well; the
    engine then asks a whole column at once.  The engine detects them with ``getattr``.
    """

    def cost_column(self, term: CostTerm, object_ids: Sequence[str]) -> Sequence[float]:
        """``[cost_term(term, o) for o in object_ids]``."""

    def reachable_column(self, object_ids: Sequence[str], arm: Arm) -> Sequence[bool]:
        """``[reachable(o, arm) for o in object_ids]``."""


@runtime_checkable
class BlockerSource(Protocol):
    """Optional, on the ``SceneView`` or the ``TaskExecutor``: objects now obstructing the target.

    The ``blockers`` selection strategy moves these first (e.g. the objects the last failed motion
    plan to the target collided with).  Asked before every NextOptimalState.
    """

    def blockers(self) -> Sequence[str]:
        """Object ids, any order; ids no longer on the table are ignored."""


@runtime_checkable
class LossReport(Protocol):
    """Optional, on the ``SceneView``: whether an object is lost to the robot (fell off the table or
    lies on its side, where no grasp of ours takes it). A lost target ends the run: growing more
    graphs on that configuration could only repeat what no skill can do."""

    def lost(self, object_id: str) -> bool:
        """True once the object is out of every skill's reach for good."""


class TaskExecutor(Protocol):
    """The TMP interface as the task planner sees it."""

    def execute(self, task: Task) -> Acknowledgement:
        """Map the task to geometry, plan, execute, perceive, and acknowledge."""


@dataclass
class ObjectChoiceHint:
    """An optional ordering of objects to move first (the blocker-aware selection fills it)."""

    preferred: tuple[str, ...] = field(default_factory=tuple)
