"""Test doubles for the geometric side: a table scene and a scripted TMP interface."""

from __future__ import annotations

import time
from typing import Iterable, Sequence

from tmp_idan_cli.bench.engine import clutter_domain
from tmp_idan_cli.schema.domain import Arm, CostTerm, Domain, Place
from tmp_idan_cli.task_planner.protocol import AckStatus, Acknowledgement, MotionAttempt, Task

def pick_only_domain() -> Domain:
    """The clutter domain without its push alternatives: scripts about the loop's mechanics stay short."""
    d = clutter_domain()
    arcs = {k: v for k, v in d.hyper_arcs.items() if not k.startswith("push_")}
    nodes = {k: v for k, v in d.nodes.items() if k != "object_pushed"}
    return d.model_copy(update={"hyper_arcs": arcs, "nodes": nodes})


OK = AckStatus.SUCCESS
NO_IK = AckStatus.NO_IK
NO_PLAN = AckStatus.NO_MOTION_PLAN
EXEC_FAILED = AckStatus.EXECUTION_FAILED


class TableScene:
    """Objects with fixed cost terms (missing terms are 0); placing an object takes it off the table."""

    def __init__(self, target: str, terms: dict[str, dict[CostTerm, float]],
                 unreachable: Iterable[tuple[str, Arm]] = ()):
        self._target = target
        self._terms = terms
        self.on_table = list(terms)  # deliberately not sorted: the engine must sort
        self.unreachable = set(unreachable)
        self.queries: list[tuple[str, str]] = []

    @property
    def target(self) -> str:
        return self._target

    def movable_objects(self) -> Sequence[str]:
        return list(self.on_table)

    def cost_term(self, term: CostTerm, object_id: str) -> float:
        self.queries.append((term.value, object_id))
        return self._terms[object_id].get(term, 0.0)

    def reachable(self, object_id: str, arm: Arm) -> bool:
        return (object_id, arm) not in self.unreachable


class BlockingScene(TableScene):
    """A scene that also reports which objects obstruct the target (the ``BlockerSource`` protocol)."""

    def __init__(self, *args: object, blockers: Sequence[str] = (), **kwargs: object):
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]
        self.blocking = list(blockers)

    def blockers(self) -> Sequence[str]:
        return [b for b in self.blocking if b in self.on_table]


class ColumnTableScene(TableScene):
    """The same scene answering whole columns (``ColumnSceneView``)."""

    def cost_column(self, term: CostTerm, object_ids: Sequence[str]) -> Sequence[float]:
        return [self._terms[o].get(term, 0.0) for o in object_ids]

    def reachable_column(self, object_ids: Sequence[str], arm: Arm) -> Sequence[bool]:
        return [(o, arm) not in self.unreachable for o in object_ids]


Step = tuple[str, str, str, AckStatus]  # (skill, object, arm, the acknowledgement's status)


class ScriptedExecutor:
    """Answers tasks from a script and fails the test on any task it did not expect."""

    def __init__(self, scene: TableScene, script: Sequence[Step], sleep_s: float = 0.0,
                 interrupt_at: int | None = None, cut_by_clock: bool = False):
        self.scene = scene
        self.script = list(script)
        self.sent: list[Task] = []
        self.sleep_s = sleep_s
        self.interrupt_at = interrupt_at
        self.cut_by_clock = cut_by_clock  # every motion query ended by the clock, as on a loaded machine

    def execute(self, task: Task) -> Acknowledgement:
        if self.interrupt_at is not None and len(self.sent) == self.interrupt_at:
            raise KeyboardInterrupt
        self.sent.append(task)
        assert self.script, f"unexpected task {task}"
        skill, object_id, arm, status = self.script.pop(0)
        assert (task.skill, task.object_id, task.arm.value) == (skill, object_id, arm), \
            f"task {len(self.sent)}: expected {(skill, object_id, arm)}, got {task}"
        if self.sleep_s:
            time.sleep(self.sleep_s)
        if status is OK and task.skill == "place" and task.to in (Place.STORAGE, Place.GOAL):
            self.scene.on_table.remove(task.object_id)
        attempt = MotionAttempt("RRTConnect", task.arm, task.skill, status is not NO_PLAN, 0.01, 42,
                                1.5 if status is not NO_PLAN else None, cut_by_clock=self.cut_by_clock)
        attempts = () if status is NO_IK else (attempt,)
        executions = 1 if status in (OK, EXEC_FAILED) else 0
        return Acknowledgement(status, task, status.value, attempts, executions, 0.25 * executions)
