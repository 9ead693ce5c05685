"""TMP interface: the skill registry: an implementation for every skill of the catalogue.

What a skill is (its arms, destinations, who holds what after it) is written once, as plain data,
in ``schema/skill_catalogue.py``; this module binds each name there to the function that maps a
``Task`` to geometry, motions, execution and an acknowledgement.
"""

from __future__ import annotations

from typing import Callable

from tmp_idan_cli.schema.skill_catalogue import SKILL_CATALOGUE
from tmp_idan_cli.task_planner.protocol import Acknowledgement, Task
from tmp_idan_cli.tmp_interface.handover import handover
from tmp_idan_cli.tmp_interface.motions import MotionToolkit
from tmp_idan_cli.tmp_interface.pick import pick
from tmp_idan_cli.tmp_interface.place import place
from tmp_idan_cli.tmp_interface.push import push

Skill = Callable[[MotionToolkit, Task], Acknowledgement]

_IMPLEMENTATIONS: dict[str, Skill] = {"pick": pick, "handover": handover, "place": place, "push": push}

# In catalogue order; a catalogue entry without an implementation fails at import, not mid-run.
SKILLS: dict[str, Skill] = {name: _IMPLEMENTATIONS[name] for name in SKILL_CATALOGUE}
