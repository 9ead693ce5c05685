"""PDDL baseline: one timed call of Fast Downward through unified-planning, with FD's own timings.

Three times per call, from the narrowest to the widest:

* ``search_s``: FD's "Search time" (the search engine alone, heuristic set-up included);
* ``translate_s``: the translator's wall clock ("Done! [... wall-clock]"): parsing, grounding,
  invariant synthesis, SAS+ output;
* ``total_s``: the whole ``solve()`` call as the caller waits for it: unified-planning writing the
  PDDL files, both subprocesses starting, translation, search, reading the plan back.

Fast Downward runs its default satisficing configuration in up-fast-downward (lazy greedy search
with FF and landmark heuristics).  Its driver writes the translator's output to ``output.sas`` in
the current directory, so two calls at once (``--workers 2``) would read each other's tasks; each
call here writes it beside its own PDDL files instead (``_engine``).
"""

from __future__ import annotations

import os
import re
import time
from dataclasses import dataclass
from typing import Any

PLANNER = "fast-downward"

_SEARCH = re.compile(r"\] Search time: ([0-9.]+)s")
_TRANSLATE = re.compile(r"Done! \[[0-9.]+s CPU, ([0-9.]+)s wall-clock\]")


@dataclass(frozen=True)
class PlannerCall:
    solved: bool
    status: str  # unified-planning's PlanGenerationResultStatus name
    actions: tuple[Any, ...]  # unified-planning ActionInstances, in order
    search_s: float | None  # None when FD's log did not say (e.g. the translator proved it unsolvable)
    translate_s: float | None
    total_s: float

    @property
    def first(self) -> Any:
        return self.actions[0] if self.actions else None


def solve(problem: Any, planner: str = PLANNER) -> PlannerCall:
    """Solve ``problem`` with a unified-planning one-shot planner; the wall time of the call is kept."""
    from unified_planning.engines import PlanGenerationResultStatus as S
    from unified_planning.shortcuts import get_environment

    get_environment().credits_stream = None  # the engines' banner would otherwise print on every call
    with _engine(planner) as engine:
        started = time.perf_counter()
        result = engine.solve(problem)
        total = time.perf_counter() - started
    log = "\n".join(m.message for m in (result.log_messages or ()))
    solved = result.status in (S.SOLVED_SATISFICING, S.SOLVED_OPTIMALLY)
    actions = tuple(result.plan.actions) if solved and result.plan is not None else ()
    return PlannerCall(solved, result.status.name, actions, _last(_SEARCH, log), _last(_TRANSLATE, log), total)


def _engine(planner: str) -> Any:
    from unified_planning.shortcuts import OneshotPlanner

    if planner != PLANNER:
        return OneshotPlanner(name=planner)
    from up_fast_downward import FastDownwardPDDLPlanner

    class IsolatedFastDownward(FastDownwardPDDLPlanner):  # type: ignore[misc]
        def _base_cmd(self, plan_filename: str) -> list[str]:
            cmd: list[str] = super()._base_cmd(plan_filename)
            sas = os.path.join(os.path.dirname(plan_filename), "output.sas")
            return cmd[:2] + ["--sas-file", sas] + cmd[2:]  # after the driver script, before its options

    return IsolatedFastDownward()


def _last(pattern: re.Pattern[str], log: str) -> float | None:
    found = pattern.findall(log)
    return float(found[-1]) if found else None


def available(planner: str = PLANNER) -> str | None:
    """``None`` if the planner can run here, otherwise why not (reported instead of PDDL figures)."""
    try:
        from unified_planning.shortcuts import get_environment

        get_environment().factory.engine(planner)
    except Exception as error:  # unified-planning raises its own error kinds per missing engine
        return f"{planner} unavailable: {type(error).__name__}: {error}"
    return None
