"""PDDL baseline: the observation-replanning loop the paper describes for PDDL planners.

    loop: observe → write the blocking relations as a PDDL problem → Fast Downward →
          execute the plan's first action with our own TMP interface skills → observe again

The geometry (``relations.observe_relations``) is asked again whenever both grippers are empty and
the table differs from the last time it was asked, i.e. after every object placed; while an object
is held the problem just drops it from the table.  Relations on a blocking cycle (no order of picks
removes them) are dropped before encoding.  A pick that fails (no IK / no motion plan) is remembered
for that arm and object until the table changes, so the next plan tries something else; a problem
left unsolvable by remembered failures forgets them once.  When every arm failed on an object the
target needs and the geometry names no blocker, the object nearest it is assumed to block it
(``assumptions.py``).  FD cannot know why a handover or a place failed: the same action failing
``REPEATS`` times on one table ends the loop as ``repeated_failure``.  Otherwise the loop stops
when the target is in the goal area, when the planner finds no plan, or after ``max_steps`` actions.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from functools import partial
from typing import Any, Callable

from tmp_idan_cli.pddl.assumptions import Assumptions
from tmp_idan_cli.pddl.planner_call import PLANNER, PlannerCall, solve
from tmp_idan_cli.pddl.problem import SceneFacts, encode, to_task
from tmp_idan_cli.pddl.relations import BlockingRelations, cyclic_pairs, observe_relations
from tmp_idan_cli.schema.domain import Arm

REPEATS = 3


@dataclass(frozen=True)
class BaselineStep:
    """One replanning step: the problem's size, the planner's times, the action and its outcome."""

    objects: int
    blocks: int
    plan_length: int
    action: str | None
    ack: str | None
    search_s: float | None
    translate_s: float | None
    total_s: float
    encode_s: float
    note: str = ""


@dataclass
class BaselineResult:
    planner: str
    solved: bool = False
    status: str = "running"
    steps: list[BaselineStep] = field(default_factory=list)
    removed: list[str] = field(default_factory=list)  # objects taken off the table, in order
    geometry_s: float = 0.0  # asking our geometry for the relations (not task planning)
    geometry_queries: int = 0
    wall_s: float = 0.0

    @property
    def search_s(self) -> float:
        return sum(s.search_s or 0.0 for s in self.steps)

    @property
    def total_s(self) -> float:
        return sum(s.total_s for s in self.steps)

    @property
    def encode_s(self) -> float:
        return sum(s.encode_s for s in self.steps)

    def to_json(self) -> dict[str, Any]:
        data = asdict(self)
        data.update(search_s=self.search_s, total_s=self.total_s, encode_s=self.encode_s)
        return data


def run_baseline(tmpi: Any, *, depth: int = 1, max_steps: int | None = None, planner: str = PLANNER) -> BaselineResult:
    """Retrieve the target of ``tmpi``'s scene by replanning with a PDDL planner after every action."""
    started = time.perf_counter()
    loop = _Loop(tmpi, depth, planner)
    limit = max_steps if max_steps is not None else 4 * len(tmpi.knowledge.movable_objects()) + 10
    out = loop.out
    while len(out.steps) < limit and loop.step():
        pass
    if len(out.steps) >= limit and out.status == "running":
        out.status = "step_limit"
    loop.finish()
    out.wall_s = time.perf_counter() - started
    return out


class _Loop:
    def __init__(self, tmpi: Any, depth: int, planner: str):
        self.tmpi, self.kb, self.depth, self.planner = tmpi, tmpi.knowledge, depth, planner
        self.out = BaselineResult(planner)
        self.geometry: BlockingRelations | None = None  # the last answer of the geometry
        self.observed: set[str] = set()  # the table when the geometry was last asked
        self.assumptions = Assumptions()
        self.failed: set[tuple[Arm, str]] = set()
        self.repeats: dict[str, int] = {}
        self.forgave = False

    def step(self) -> bool:
        """Observe, plan, act once; False when the loop is over (``out.status`` says why)."""
        from tmp_idan_cli.perception.scene_perception import Location

        kb = self.kb
        kb.refresh()
        if kb.location(kb.target) is Location.GOAL:
            self.out.solved, self.out.status = True, "solved"
            return False
        holding = {arm: kb.held_by(arm) for arm in Arm}
        relations, notes = self._observe(holding)
        calls = [self._solve(SceneFacts(relations, holding, frozenset(self.failed)))]
        if not calls[0][0].solved and self.failed and not self.forgave:
            self.failed.clear()  # motion planning is randomized: give every failed pick one more try
            self.forgave = True
            notes.append("forgot failed picks")
            calls.append(self._solve(SceneFacts(relations, holding, frozenset())))
        call = calls[-1][0]
        # every call made was waited for: the step's planner times are their sums
        step = partial(
            BaselineStep, objects=len(relations.on_table) + sum(1 for h in holding.values() if h),
            blocks=len(relations.blocks), plan_length=len(call.actions),
            search_s=_total([c.search_s for c, _ in calls]), translate_s=_total([c.translate_s for c, _ in calls]),
            total_s=sum(c.total_s for c, _ in calls), encode_s=sum(e for _, e in calls), note="; ".join(notes))
        if not call.solved:
            self.out.steps.append(step(action=None, ack=None))
            self.out.status = f"no_plan ({call.status})"
            return False
        return self._act(call, step)

    def _observe(self, holding: dict[Arm, str | None]) -> tuple[BlockingRelations, list[str]]:
        kb, out = self.kb, self.out
        if self.geometry is None or not any(holding.values()) and set(kb.movable_objects()) != self.observed:
            self.geometry = observe_relations(self.tmpi, self.depth)
            self.observed = set(self.geometry.on_table)
            out.geometry_s += self.geometry.geometry_s
            out.geometry_queries += self.geometry.queries
            # the table changed: earlier failures and assumptions say nothing about it
            self.failed.clear()
            self.repeats.clear()
            self.assumptions.clear()
        g = self.geometry
        relations = BlockingRelations(g.target, tuple(kb.movable_objects()), g.blocks, g.unreachable)
        cycles = cyclic_pairs(relations)
        notes = [f"dropped {len(cycles)} cyclic blocking relations"] if cycles else []
        relations, assumed = self.assumptions.apply(kb, relations.without(cycles), self.failed)
        return relations, notes + ([assumed] if assumed else [])

    def _solve(self, facts: SceneFacts) -> tuple[PlannerCall, float]:
        t = time.perf_counter()
        problem = encode(facts)
        encode_s = time.perf_counter() - t
        return solve(problem, self.planner), encode_s

    def _act(self, call: PlannerCall, step: Callable[..., BaselineStep]) -> bool:
        task = to_task(call.first)
        ack = self.tmpi.execute(task)
        self.out.steps.append(step(action=str(call.first), ack=ack.status.value))
        removed = self.out.removed
        if ack.ok and task.skill == "pick" and task.object_id != self.kb.target and task.object_id not in removed:
            removed.append(task.object_id)
        if ack.is_motion_failure and task.skill == "pick":
            self.failed.add((task.arm, task.object_id))
        if not ack.ok:
            key = str(call.first)
            self.repeats[key] = self.repeats.get(key, 0) + 1
            if self.repeats[key] >= REPEATS:
                self.out.status = "repeated_failure"
                return False
        return True

    def finish(self) -> None:
        from tmp_idan_cli.perception.scene_perception import Location

        self.kb.refresh()
        # re-arranged = picked and not back on the table (a failed place puts its object back)
        self.out.removed = [o for o in self.out.removed if self.kb.location(o) is not Location.TABLE]


def _total(values: list[float | None]) -> float | None:
    known = [v for v in values if v is not None]
    return sum(known) if known else None
