"""PDDL baseline: the observation of last resort — assumed blockers for objects no arm could pick.

``blocking_objects`` plans one grasp with the other objects ignored and names what its motion
sweeps through.  When the real picks of an object fail anyway (no IK: the grasp pose itself is
crowded, or every other grasp is), it has nothing to name, and Fast Downward would have no plan.
The paper's rule for this case — "the closest object to the target is set to be removed" — keeps
the loop going as our own planner does: the object nearest to the stuck one is assumed to block
it.  If that object cannot be picked either, the next nearest is assumed instead (our planner
likewise excludes a failed candidate and takes the next cheapest), never the target, nor anything
the stuck object blocks, so no cycle is made.  Assumptions last until the geometry is asked again.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from tmp_idan_cli.pddl.relations import BlockingRelations
from tmp_idan_cli.schema.domain import Arm


@dataclass
class Assumptions:
    assumed: dict[str, str] = field(default_factory=dict)  # stuck object → the object assumed to block it

    def clear(self) -> None:
        self.assumed.clear()

    def apply(self, kb: Any, relations: BlockingRelations,
              failed: set[tuple[Arm, str]]) -> tuple[BlockingRelations, str]:
        """The relations with the assumptions added; updates ``failed`` for the newly explained objects."""
        on_table = set(relations.on_table)
        unpickable = {x for x in on_table
                      if all((arm, x) in failed or (arm, x) in relations.unreachable for arm in Arm)}
        notes: list[str] = []
        for x, y in sorted(self.assumed.items()):
            if x in on_table and y in unpickable:
                self._assume(kb, relations, x, unpickable, notes)
        named = {x for x in on_table if any(b in on_table for b in relations.blockers_of(x))}
        for x in sorted((unpickable & self._needed(relations)) - named - set(self.assumed.values())):
            if x not in self.assumed and self._assume(kb, relations, x, unpickable, notes):
                failed -= {(arm, x) for arm in Arm}  # the assumed blocker explains these failures
        pairs = {(y, x) for x, y in self.assumed.items() if x in on_table}
        merged = BlockingRelations(relations.target, relations.on_table, relations.blocks | pairs,
                                   relations.unreachable)
        return merged, "; ".join(notes)

    def _needed(self, relations: BlockingRelations) -> set[str]:
        """The target and what blocks it, through the geometry's relations and the assumptions."""
        pairs = relations.blocks | {(y, x) for x, y in self.assumed.items()}
        needed, stack = {relations.target}, [relations.target]
        while stack:
            node = stack.pop()
            for y, x in pairs:
                if x == node and y not in needed:
                    needed.add(y)
                    stack.append(y)
        return needed

    def _assume(self, kb: Any, relations: BlockingRelations, x: str, unpickable: set[str], notes: list[str]) -> bool:
        excluded = {x, relations.target} | unpickable | _blocked_by(relations, x)
        others = [o for o in relations.on_table if o not in excluded]
        if not others:
            self.assumed.pop(x, None)
            return False
        px, py, _ = kb.obj(x).position
        nearest = min(others, key=lambda o: (math.dist(kb.obj(o).position[:2], (px, py)), o))
        self.assumed[x] = nearest
        notes.append(f"assumed {nearest} (nearest) blocks {x}")
        return True


def _blocked_by(relations: BlockingRelations, x: str) -> set[str]:
    """Everything ``x`` blocks, directly or through others."""
    found: set[str] = set()
    stack = [x]
    while stack:
        node = stack.pop()
        for y, z in relations.blocks:
            if y == node and z not in found:
                found.add(z)
                stack.append(z)
    return found
