"""Schema layer: the skill catalogue, the one place that says what each skill of the TMP interface is.

Plain data, so that validating a domain, encoding the PDDL baseline and dispatching tasks in the TMP
interface (``tmp_interface/skills.py`` binds an implementation to every name here) all read the same
facts without importing pybullet or OMPL: a skill's name, whether its arm must hold the bound object
or be empty, which destination (``to:``) it takes, and who holds the object after it.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from tmp_idan_cli.schema.domain import Place


class Needs(str, Enum):
    """What the acting arm must hold when the skill starts."""

    EMPTY = "empty"  # nobody holds the bound object (it stands on the table)
    HOLDS = "holds"  # the acting arm holds the bound object


class Takes(str, Enum):
    """What the action's ``to:`` names."""

    NOTHING = "nothing"
    PLACE = "place"  # a destination area (``Place``)
    OTHER_ARM = "other_arm"  # the receiving arm


class After(str, Enum):
    """Who holds the bound object once the skill succeeded."""

    ACTING_ARM = "acting_arm"
    RECEIVING_ARM = "receiving_arm"
    NOBODY = "nobody"


@dataclass(frozen=True)
class SkillSpec:
    name: str
    needs: Needs
    takes: Takes
    after: After
    summary: str
    places: tuple[Place, ...] = ()  # the destinations a ``Takes.PLACE`` skill accepts

    def to_hint(self) -> str:
        """How ``to:`` must be written for this skill, for error messages."""
        if self.takes is Takes.PLACE:
            names = [f"'to: {p.value}'" for p in self.places]
            return ", ".join(names[:-1]) + f" or {names[-1]}" if len(names) > 1 else names[0]
        return "'to: left' or 'to: right' (the receiving arm)"


SKILL_CATALOGUE: dict[str, SkillSpec] = {
    s.name: s
    for s in (
        SkillSpec("pick", Needs.EMPTY, Takes.NOTHING, After.ACTING_ARM,
                  "grasp the object on the table and lift it"),
        SkillSpec("handover", Needs.HOLDS, Takes.OTHER_ARM, After.RECEIVING_ARM,
                  "pass the held object to the other arm"),
        SkillSpec("place", Needs.HOLDS, Takes.PLACE, After.NOBODY,
                  "set the held object down in storage, the goal area or on free table (a buffer)",
                  places=(Place.STORAGE, Place.GOAL, Place.TABLE)),
        SkillSpec("push", Needs.EMPTY, Takes.NOTHING, After.NOBODY,
                  "push the object a few centimetres across the table with the closed gripper"),
    )
}

KNOWN_SKILLS: tuple[str, ...] = tuple(SKILL_CATALOGUE)
