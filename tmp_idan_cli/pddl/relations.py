"""PDDL baseline: the blocking relations our geometry reports, as facts for a PDDL problem.

``TmpInterface.blocking_objects(x)`` plans the cheapest grasp of ``x`` with every other object
ignored and names the objects the motion sweeps through.  The baseline asks it for the target and,
to ``depth`` levels, for each object it names (depth 1, the default: the target's blockers and
theirs), so that Fast Downward sees that a blocker may itself be blocked.  Deeper levels cost one
grasp query per object and rarely change the first action; ``--pddl-depth`` sets it.

Reachability (``reachable ?a ?x``) is the knowledge base's inverse-kinematics reach test (cached
per pose) for the objects in a relation; the objects in none are declared reachable by both arms
without asking: no plan needs them, and they stay in the problem only so that grounding is as
large as the scene, which is the cost the paper attributes to PDDL planners.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

from tmp_idan_cli.schema.domain import Arm


@dataclass(frozen=True)
class BlockingRelations:
    """One observation: who blocks whom, who can reach what, and what asking the geometry cost."""

    target: str
    on_table: tuple[str, ...]
    blocks: frozenset[tuple[str, str]]  # (blocker, blocked)
    unreachable: frozenset[tuple[Arm, str]] = frozenset()
    geometry_s: float = 0.0
    queries: int = 0  # blocking_objects calls made

    def blockers_of(self, object_id: str) -> list[str]:
        return sorted(y for y, x in self.blocks if x == object_id)

    def without(self, pairs: frozenset[tuple[str, str]]) -> BlockingRelations:
        """The same observation with some relations dropped (cycle fallback)."""
        return BlockingRelations(self.target, self.on_table, self.blocks - pairs, self.unreachable,
                                 self.geometry_s, self.queries)


@dataclass
class _Survey:
    tmpi: Any
    blocks: set[tuple[str, str]] = field(default_factory=set)
    asked: set[str] = field(default_factory=set)
    queries: int = 0

    def ask(self, object_id: str) -> list[str]:
        self.asked.add(object_id)
        self.queries += 1
        found = [b for b in self.tmpi.blocking_objects(object_id) if b != object_id]
        self.blocks.update((b, object_id) for b in found)
        return found


def observe_relations(tmpi: Any, depth: int = 1) -> BlockingRelations:
    """Ask the geometry, level by level from the target, which objects block which."""
    from tmp_idan_cli.perception.scene_perception import Location

    started = time.perf_counter()
    kb = tmpi.knowledge
    kb.refresh()
    target = kb.target
    on_table = tuple(kb.movable_objects())
    survey = _Survey(tmpi)
    frontier = [target] if target in on_table else []
    for _ in range(depth + 1):
        nxt: list[str] = []
        for oid in frontier:
            if oid not in survey.asked:
                nxt.extend(b for b in survey.ask(oid) if b not in survey.asked)
        frontier = sorted(set(nxt))
    involved = {target} | {o for pair in survey.blocks for o in pair}
    unreachable = frozenset(
        (arm, oid) for oid in sorted(involved) if kb.location(oid) is Location.TABLE
        for arm in Arm if not kb.reachable(oid, arm)
    )
    return BlockingRelations(target, on_table, frozenset(survey.blocks), unreachable,
                             time.perf_counter() - started, survey.queries)


def cyclic_pairs(relations: BlockingRelations) -> frozenset[tuple[str, str]]:
    """Relations on a blocking cycle (a blocks b, b blocks a, ...): no order of picks removes them.

    Two neighbours can each sweep through the other when each grasp is planned alone; the PDDL
    problem is then unsolvable although the robot could still pick one of them (the grasp actually
    chosen may avoid the other).  The loop drops these pairs and says so in its step record.
    """
    graph: dict[str, set[str]] = {}
    for y, x in relations.blocks:
        graph.setdefault(y, set()).add(x)

    def reaches(start: str, goal: str) -> bool:
        seen, stack = set(), [start]
        while stack:
            node = stack.pop()
            if node == goal:
                return True
            if node not in seen:
                seen.add(node)
                stack.extend(graph.get(node, ()))
        return False

    return frozenset((y, x) for y, x in relations.blocks if reaches(x, y))
