"""Motion planner: one OMPL search and its simplification (the only module that imports OMPL).

Pitfalls of the 2.0.1 nanobind bindings this module works around (see the shared notes):
states are filled by index after ``allocState()`` (``copyFromReals`` segfaults, indexing is not
bounds-checked); ``getSolutionPath()`` raises after a timeout unless ``haveExactSolutionPath()``;
``solve()`` holds the GIL, so a Python termination callable evaluated on PRM's helper thread
deadlocks: termination is a native condition that the counted checker ends by ``terminate()``.
Paths become plain tuples at once and every OMPL object is dropped before returning, so no
"nanobind: leaked instances" report appears at exit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Sequence

from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from tmp_idan_cli.motion.budget import CheckBudget, StopReason
from tmp_idan_cli.motion.planners import PlannerSpec, get_spec, make_planner
from tmp_idan_cli.motion.protocol import ConfigurationSpace

Config = tuple[float, ...]

# A native wall-clock guard beside the check budget, in case a planner spins without checking
# states (then the budget's own time test never runs); generous so that it almost never decides.
_GUARD_FACTOR = 1.5
_GUARD_SLACK_S = 0.05


@dataclass(frozen=True)
class SearchOutcome:
    """What OMPL produced: the raw path and, if simplification ran, the simplified one."""

    raw: tuple[Config, ...] | None
    simplified: tuple[Config, ...] | None
    status: str


def set_quiet(debug: bool = False) -> None:
    """OMPL's console output off unless debugging: the result's status and message say what failed."""
    ou.setLogLevel(ou.LOG_INFO if debug else ou.LOG_NONE)


def seed_rng(seed: int) -> None:
    """Seed OMPL's seed generator before any planner object exists.

    Re-seeding logs "Random number generation already started" although it does re-seed the
    generator that hands out every later RNG's seed (measured: same seed, same path), so the log
    is silenced around the call. OMPL ignores a seed of 0 once seeds were handed out, so the
    caller's seed is shifted by one.
    """
    if not 0 <= seed < 2**32 - 1:
        raise ValueError(f"seed must be in [0, 2**32 - 2], not {seed}")
    level = ou.getLogLevel()
    ou.setLogLevel(ou.LOG_NONE)
    try:
        ou.RNG.setSeed(seed + 1)
    finally:
        ou.setLogLevel(level)


def _fill(state: Any, q: Sequence[float]) -> Any:
    for i, v in enumerate(q):  # exactly len(q) == dimension entries: indexing is not bounds-checked
        state[i] = float(v)
    return state


def _to_tuples(path: Any, n: int) -> tuple[Config, ...]:
    states = []
    for k in range(path.getStateCount()):
        s = path.getState(k)
        states.append(tuple(float(s[i]) for i in range(n)))
    return tuple(states)


def search(
    space: ConfigurationSpace,
    start: Config,
    goal: Config,
    spec: PlannerSpec,
    budget: CheckBudget,
    *,
    resolution: float,
    time_limit_s: float,
    simplify_max_checks: int | None,
    anytime: bool,
    range_fraction: float | None = None,
) -> SearchOutcome:
    """Plan from ``start`` to ``goal`` with one OMPL planner, every check through ``budget``.

    With ``simplify_max_checks`` set, an exact path is then simplified with the budget's cap
    raised to that many checks. ``resolution`` is the step between the states checked along a
    motion; ``range_fraction`` sets the planner's range (if it has one) to that share of the
    space's maximum extent, None keeps OMPL's default.
    """
    n = len(start)
    state_space = ob.RealVectorStateSpace(n)
    bounds = ob.RealVectorBounds(n)
    for i, (lo, hi) in enumerate(zip(space.lower, space.upper)):
        # OMPL rejects an empty interval; a locked joint gets a sliver it can never leave by much.
        bounds.setLow(i, float(lo))
        bounds.setHigh(i, float(hi) if hi > lo else float(lo) + 1e-9)
    state_space.setBounds(bounds)
    extent = state_space.getMaximumExtent()
    # OMPL steps by L2 distance; an L2 step of `resolution` moves no joint by more than that.
    state_space.setLongestValidSegmentFraction(min(1.0, resolution / extent) if extent > 0 else 1.0)

    setup = og.SimpleSetup(state_space)
    n_dim = n

    def is_valid(state: Any) -> bool:
        return budget.check([state[i] for i in range(n_dim)])

    setup.setStateValidityChecker(is_valid)
    a = _fill(state_space.allocState(), start)
    b = _fill(state_space.allocState(), goal)
    setup.setStartAndGoalStates(a, b)
    si = setup.getSpaceInformation()
    objective = None
    if not anytime:
        # Any exact solution satisfies this objective, so optimizing planners (and PRM, which
        # otherwise grows its roadmap until the end) return their first solution.
        objective = ob.PathLengthOptimizationObjective(si)
        objective.setCostThreshold(ob.Cost(math.inf))
        setup.setOptimizationObjective(objective)
    planners = [make_planner(spec, si)]
    if spec.partner is not None:
        planners.append(make_planner(get_spec(spec.partner), si))
    for planner in planners:
        if range_fraction is not None and hasattr(planner, "setRange"):
            planner.setRange(range_fraction * extent)
    setup.setPlanner(planners[0])
    pdef = setup.getProblemDefinition()

    guard = ob.timedPlannerTerminationCondition(time_limit_s * _GUARD_FACTOR + _GUARD_SLACK_S)
    try:
        if len(planners) == 1:
            status = _solve_alone(setup, budget, guard, anytime)
        else:
            setup.setup()
            status = _solve_in_turns(planners, pdef, budget, guard, spec.turn_checks)
        raw: tuple[Config, ...] | None = None
        simplified: tuple[Config, ...] | None = None
        if budget.error is None and setup.haveExactSolutionPath():
            path = setup.getSolutionPath()
            raw = _to_tuples(path, n)
            if simplify_max_checks is not None and len(raw) > 2:
                budget.extend(simplify_max_checks)
                if budget.stopped is None:
                    simplified = _simplify(si, path, budget, n)
            del path
        return SearchOutcome(raw=raw, simplified=simplified, status=status)
    finally:
        budget.on_stop = None
        del setup, si, planners, pdef, a, b, state_space, bounds, objective, guard


def _solve_alone(setup: Any, budget: CheckBudget, guard: Any, anytime: bool) -> str:
    """One planner's ``solve`` until a solution (or, ``anytime``, the end of the budget)."""
    stop = ob.plannerNonTerminatingCondition()
    budget.on_stop = stop.terminate
    ptc = ob.plannerOrTerminationCondition(stop, guard)
    first = None
    if not anytime:
        # AORRTC ignores the objective's threshold: end on the first exact solution it reports.
        first = ob.exactSolnPlannerTerminationCondition(setup.getProblemDefinition())
        ptc = ob.plannerOrTerminationCondition(ptc, first)
    try:
        return str(setup.solve(ptc))
    finally:
        budget.on_stop = None
        del stop, ptc, first


def _solve_in_turns(planners: list[Any], pdef: Any, budget: CheckBudget, guard: Any, turn_checks: int,
                    first_solution: Callable[[Any], Any] = ob.exactSolnPlannerTerminationCondition) -> str:
    """The planners take turns of ``turn_checks`` checks each on one problem until one solves it.

    Each keeps its trees between turns (OMPL's ``solve`` resumes), so a query costs about twice
    what the better planner alone would need: RRTConnect and BKPIECE1 fail on different queries.
    Turns end on check counts, so the result reproduces like a single planner's.
    ``first_solution(pdef)`` is the condition that ends a turn on a solution (tests replace it).
    """
    cap = budget.max_checks
    status = "Timeout"
    for planner in planners[1:]:  # the first is set up by its SimpleSetup
        planner.setProblemDefinition(pdef)
        planner.setup()
    idle = [False] * len(planners)
    turn = 0
    while not all(idle):
        k = turn % len(planners)
        turn += 1
        if idle[k]:
            continue
        if budget.count >= cap or budget.stopped not in (None, StopReason.CHECKS):
            break
        budget.restart(min(budget.count + turn_checks, cap))
        stop = ob.plannerNonTerminatingCondition()
        budget.on_stop = stop.terminate
        first = first_solution(pdef)
        ptc = ob.plannerOrTerminationCondition(ob.plannerOrTerminationCondition(stop, guard), first)
        before = budget.count
        try:
            status = str(planners[k].solve(ptc))
        finally:
            budget.on_stop = None
            del stop, first, ptc
        if pdef.hasExactSolution():
            break
        idle[k] = budget.count == before  # a planner that checks nothing more would spin forever
    budget.restart(cap)
    return status


def _simplify(si: Any, path: Any, budget: CheckBudget, n: int) -> tuple[Config, ...] | None:
    """Shorten a copy of ``path``: drop vertices, rope-shortcut, drop vertices again.

    Measured on raw RRTConnect paths through the 7-D window world (median of 8): this costs 2,500
    checks for a 36 % shorter path; OMPL's full ``simplify`` (which adds B-spline smoothing and
    repair passes) 7,900 checks for 40 %, and runs on until its budget is spent. Each step is
    bounded by the path's size; a spent budget just makes the remaining steps change nothing.
    """
    copy = og.PathGeometric(path)
    simplifier = og.PathSimplifier(si)
    try:
        simplifier.reduceVertices(copy)
        simplifier.ropeShortcutPath(copy)
        simplifier.reduceVertices(copy)
        if budget.error is not None:
            return None
        return _to_tuples(copy, n)
    finally:
        del copy, simplifier
