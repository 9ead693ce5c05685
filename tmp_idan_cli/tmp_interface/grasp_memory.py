"""TMP interface: the run's memory of picks (and pushes) that found no collision-free way, and what was in the way.

On a dense table with side grasps most objects have no grasp at all, and Algorithm 1 asks for each
of them again in every graph: at 64 objects more than a hundred such picks a graph, each ~25 IK
solutions, were most of a run's planning time.  Whether an object has a collision-free grasp
depends on its own pose, on where the arms stand (the IK seed, the other arm) and on the objects
the checked configurations ran into; an object that was not in the way can only come into the way
by moving, which makes the answer "none" no less true.  So the answer is remembered with that
situation and the obstacles' poses, and the pick asks the planning world again only once one of
them has changed (by more than the tolerances below).  Nothing is remembered while a hand holds
something: the carried object's transform is part of every check then.  A push's "no clear push"
is remembered alike, its obstacles also the neighbours that ruled out directions and the target
(the directions lead away from it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Iterable

from tmp_idan_cli.schema.domain import Arm

if TYPE_CHECKING:
    from tmp_idan_cli.knowledge.knowledge_base import KnowledgeBase
    from tmp_idan_cli.perception.scene_perception import ObjectObservation

POSITION_TOLERANCE = 0.0005  # m: resting objects jitter by micrometres as the arm passes them
ANGLE_TOLERANCE = 0.01  # rad, for an object's yaw and tilt
JOINT_TOLERANCE = 0.01  # rad per joint: the arms come back to their waiting poses within a few mrad


@dataclass(frozen=True)
class _ObjectState:
    spec: object  # dimensions too: a camera's estimate may improve
    position: tuple[float, float, float]
    yaw: float
    tilt: float

    @classmethod
    def of(cls, o: ObjectObservation) -> _ObjectState:
        return cls(o.spec, tuple(o.position), o.yaw, o.tilt)  # type: ignore[arg-type]

    def near(self, other: _ObjectState) -> bool:
        return (self.spec == other.spec and math.dist(self.position, other.position) <= POSITION_TOLERANCE
                and abs(_wrap(self.yaw - other.yaw)) <= ANGLE_TOLERANCE and abs(self.tilt - other.tilt) <= ANGLE_TOLERANCE)


@dataclass(frozen=True)
class _Situation:
    obj: _ObjectState
    arms: tuple[tuple[float, ...], ...]  # both arms' joints then fingers, in Arm order

    def near(self, other: _Situation) -> bool:
        return self.obj.near(other.obj) and all(
            len(a) == len(b) and all(abs(x - y) <= JOINT_TOLERANCE for x, y in zip(a, b))
            for a, b in zip(self.arms, other.arms))


@dataclass(frozen=True)
class _NoGrasp:
    situation: _Situation
    obstacles: tuple[tuple[str, _ObjectState | None], ...]  # None: the obstacle was not known


class GraspFailureMemory:
    """``blocked(object, arm, skill)``: the skill found no collision-free way, and nothing that decided it changed."""

    def __init__(self, kb: KnowledgeBase):
        self.kb = kb
        self._none: dict[tuple[str, str, Arm], _NoGrasp] = {}
        self.reused = 0  # answers given from memory, for the record

    def _situation(self, object_id: str) -> _Situation | None:
        arms = self.kb.observation.arms
        if any(a.holding is not None for a in arms.values()):
            return None
        return _Situation(_ObjectState.of(self.kb.obj(object_id)),
                          tuple(tuple(arms[arm].joints) + tuple(arms[arm].fingers) for arm in Arm))

    def _state(self, object_id: str) -> _ObjectState | None:
        return _ObjectState.of(self.kb.obj(object_id)) if self.kb.knows(object_id) else None

    def blocked(self, object_id: str, arm: Arm, skill: str) -> bool:
        entry = self._none.get((skill, object_id, arm))
        if entry is None:
            return False
        now = self._situation(object_id)
        if now is None or not now.near(entry.situation):
            return False
        for oid, then in entry.obstacles:
            state = self._state(oid)
            if (state is None) != (then is None) or (state is not None and then is not None and not state.near(then)):
                return False
        self.reused += 1
        return True

    def remember(self, object_id: str, arm: Arm, skill: str, obstacles: Iterable[str]) -> None:
        """The skill found no collision-free way; ``obstacles``: every object a failed check ran into."""
        situation = self._situation(object_id)
        if situation is None:
            self._none.pop((skill, object_id, arm), None)
            return
        self._none[(skill, object_id, arm)] = _NoGrasp(situation, tuple((o, self._state(o)) for o in sorted(set(obstacles))))


def _wrap(a: float) -> float:
    return (a + math.pi) % (2 * math.pi) - math.pi
