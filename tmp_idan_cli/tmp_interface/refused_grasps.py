"""TMP interface: the objects the skills refused on the table as it stands, for ``--selection fewest``.

The blocking relation models a grasp's straight approach and lift, not the motion to the pre-grasp
nor everything the pick checks, so it can call an object free that the pick then refuses (20-object
columns tables: ``no path to a pre-grasp``, ``every straight approach collides`` on an object whose
relation was clear).  ``fewest`` then had no feasible object on its sequence and the domain's costs
chose, as for ``paper``.  A refusal holds for the configuration it was made on: once anything
moves, the object is asked about afresh.
"""

from __future__ import annotations

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.task_planner.protocol import Acknowledgement, AckStatus, Task
from tmp_idan_cli.tmp_interface.grasp_blockers import GraspBlockerCache

# What a skill answers when it finds no way to act without moving anything (nothing was executed)
REFUSALS = frozenset({AckStatus.NO_IK, AckStatus.NO_MOTION_PLAN})
TAKING_SKILLS = frozenset({"pick", "push"})  # the skills that clear an object from the target's way


class RefusedGrasps:
    """Which arms were refused which object, on the configuration ``cache`` last read."""

    def __init__(self, cache: GraspBlockerCache):
        self.cache = cache
        self._configuration: tuple[object, ...] = ()
        self._arms: dict[str, set[Arm]] = {}

    def note(self, task: Task, ack: Acknowledgement) -> None:
        """Remember a pick or push that found no way and moved nothing."""
        if task.skill not in TAKING_SKILLS or ack.status not in REFUSALS or ack.executions:
            return
        if self._configuration != self.cache.configuration:
            self._configuration, self._arms = self.cache.configuration, {}
        self._arms.setdefault(task.object_id, set()).add(task.arm)

    def objects(self) -> frozenset[str]:
        """The objects every arm with a grasp clear by the relation was refused on this configuration
        (an object without grasp motions goes by a push, either arm)."""
        if self._configuration != self.cache.configuration:
            return frozenset()
        refused = set()
        for object_id, arms in sorted(self._arms.items()):
            motions = self.cache.motions(object_id)
            clear = {m.arm for m, hits in zip(motions, self.cache.blockers_of(object_id)) if not hits}
            if (clear or set(Arm)) <= arms:
                refused.add(object_id)
        return frozenset(refused)
