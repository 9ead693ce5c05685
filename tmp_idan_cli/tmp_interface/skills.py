"""TMP interface: the skill registry: each skill maps a ``Task`` to geometry, motions, execution and an ack."""

from __future__ import annotations

from typing import Callable

from tmp_idan_cli.task_planner.protocol import Acknowledgement, Task
from tmp_idan_cli.tmp_interface.handover import handover
from tmp_idan_cli.tmp_interface.motions import MotionToolkit
from tmp_idan_cli.tmp_interface.pick import pick
from tmp_idan_cli.tmp_interface.place import place

Skill = Callable[[MotionToolkit, Task], Acknowledgement]

# The schema layer keeps the same names as a plain tuple so validation needs no import of this.
SKILLS: dict[str, Skill] = {
    "pick": pick,
    "handover": handover,
    "place": place,
}
