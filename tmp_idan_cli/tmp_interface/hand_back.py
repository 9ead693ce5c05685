"""TMP interface: freeing a hand after a failed place: put the object back, else hand it to the other arm.

Apart from ``recovery`` because it calls the handover skill, and the handover skill itself
recovers through ``recovery``: this module sits above both, so the imports form no cycle.
"""

from __future__ import annotations

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.task_planner.protocol import Task
from tmp_idan_cli.tmp_interface.handover import handover
from tmp_idan_cli.tmp_interface.motions import Episode, MotionToolkit
from tmp_idan_cli.tmp_interface.recovery import put_back


def free_the_hand(tk: MotionToolkit, ep: Episode, arm: Arm, oid: str) -> None:
    """Put the object back; if this arm cannot (it came by a handover), hand it back first."""
    if put_back(tk, ep, arm, oid) or tk.kb.held_by(arm) != oid:
        return
    if tk.kb.held_by(arm.other) is not None:
        return
    back = handover(tk, Task("handover", oid, arm, arm.other))
    ep.attempts.extend(back.attempts)
    ep.executions += back.executions
    ep.execution_s += back.execution_s
    if back.ok:
        put_back(tk, ep, arm.other, oid)
