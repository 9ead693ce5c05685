"""Which objects ``fewest`` treats as refused: every arm with a grasp clear by the relation was
refused on the table as it stands (``tmp_interface/refused_grasps.py``), on a stand-in relation."""

from __future__ import annotations

from dataclasses import dataclass, field

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.task_planner.protocol import Acknowledgement, AckStatus, Task
from tmp_idan_cli.tmp_interface.refused_grasps import RefusedGrasps


@dataclass(frozen=True)
class _Motion:
    arm: Arm


@dataclass
class _Relation:
    """Stands in for ``GraspBlockerCache``: per object, (arm, blockers) per grasp motion."""

    grasps: dict[str, list[tuple[Arm, frozenset[str]]]] = field(default_factory=dict)
    configuration: tuple[object, ...] = ("table", 1)

    def motions(self, object_id: str) -> tuple[_Motion, ...]:
        return tuple(_Motion(arm) for arm, _ in self.grasps.get(object_id, []))

    def blockers_of(self, object_id: str) -> tuple[frozenset[str], ...]:
        return tuple(hits for _, hits in self.grasps.get(object_id, []))


def _ack(skill: str, object_id: str, arm: Arm, status: AckStatus, executions: int = 0) -> tuple[Task, Acknowledgement]:
    task = Task(skill, object_id, arm)
    return task, Acknowledgement(status, task, executions=executions)


RELATION = {
    "a": [(Arm.LEFT, frozenset()), (Arm.RIGHT, frozenset())],  # clear for both arms
    "b": [(Arm.LEFT, frozenset()), (Arm.RIGHT, frozenset({"a"}))],  # clear for the left only
    # "p" has no grasp motion: it goes by a push, either arm
}


def test_an_object_is_refused_once_every_arm_with_a_clear_grasp_was() -> None:
    relation = _Relation(dict(RELATION))
    refused = RefusedGrasps(relation)  # type: ignore[arg-type]
    refused.note(*_ack("pick", "a", Arm.RIGHT, AckStatus.NO_MOTION_PLAN))
    refused.note(*_ack("pick", "b", Arm.RIGHT, AckStatus.NO_IK))
    assert refused.objects() == frozenset()  # the left arms may still take a and b
    refused.note(*_ack("pick", "a", Arm.LEFT, AckStatus.NO_IK))
    refused.note(*_ack("push", "p", Arm.LEFT, AckStatus.NO_IK))
    assert refused.objects() == {"a"}
    refused.note(*_ack("pick", "b", Arm.LEFT, AckStatus.NO_MOTION_PLAN))
    refused.note(*_ack("push", "p", Arm.RIGHT, AckStatus.NO_MOTION_PLAN))
    assert refused.objects() == {"a", "b", "p"}


def test_what_moved_something_or_succeeded_is_no_refusal() -> None:
    refused = RefusedGrasps(_Relation(dict(RELATION)))  # type: ignore[arg-type]
    for arm in Arm:
        refused.note(*_ack("pick", "a", arm, AckStatus.EXECUTION_FAILED, executions=1))
        refused.note(*_ack("pick", "b", arm, AckStatus.SUCCESS, executions=2))
        refused.note(*_ack("place", "a", arm, AckStatus.NO_IK))  # a place does not clear the way
    assert refused.objects() == frozenset()


def test_refusals_hold_for_the_configuration_they_were_made_on() -> None:
    relation = _Relation(dict(RELATION))
    refused = RefusedGrasps(relation)  # type: ignore[arg-type]
    for arm in Arm:
        refused.note(*_ack("pick", "a", arm, AckStatus.NO_IK))
    assert refused.objects() == {"a"}
    relation.configuration = ("table", 2)  # something moved: a may be takeable now
    assert refused.objects() == frozenset()
    refused.note(*_ack("pick", "a", Arm.LEFT, AckStatus.NO_IK))
    assert refused.objects() == frozenset()  # the right arm's refusal was on the old table
