"""Planners in turns: each resumes its own search, the turns end on check counts, one budget."""

from __future__ import annotations

from typing import Any

from worlds import UNIT, plan

from tmp_idan_cli.motion.benchmark import BoxWorld
from tmp_idan_cli.motion.budget import CheckBudget
from tmp_idan_cli.motion.ompl_search import _solve_in_turns
from tmp_idan_cli.motion.planners import DEFAULT_PLANNER, get_spec
from tmp_idan_cli.motion.result import MotionStatus


class Problem:
    """Stands in for OMPL's problem definition: solved once a planner says so."""

    def __init__(self) -> None:
        self.solved = False

    def hasExactSolution(self) -> bool:  # noqa: N802 - OMPL's name
        return self.solved


class CountingPlanner:
    """Checks states until its own search has made ``needs`` checks, over as many turns as it gets."""

    def __init__(self, name: str, budget: CheckBudget, problem: Problem, needs: int, log: list[str]) -> None:
        self.name, self.budget, self.problem, self.needs, self.log = name, budget, problem, needs, log
        self.done = 0

    def setProblemDefinition(self, problem: Any) -> None:  # noqa: N802
        assert problem is self.problem

    def setup(self) -> None:
        pass

    def solve(self, ptc: Any) -> str:
        self.log.append(self.name)
        if self.needs < 0:  # a planner that gives up without checking anything
            return "Timeout"
        while self.done < self.needs:
            # A new state each time: the budget answers a state it has seen without counting it.
            if not self.budget.check((float(ord(self.name)), float(self.done))):
                return "Timeout"
            self.done += 1
        self.problem.solved = True
        return "Exact solution"


def turns(needs: tuple[int, int], cap: int, turn: int) -> tuple[list[str], CheckBudget]:
    from ompl import base as ob

    world = BoxWorld(*UNIT)
    budget = CheckBudget(world, cap, 60.0)
    problem, log = Problem(), []
    planners = [CountingPlanner(n, budget, problem, k, log) for n, k in zip("AB", needs)]
    _solve_in_turns(planners, problem, budget, ob.timedPlannerTerminationCondition(60.0), turn,
                    first_solution=lambda _: ob.plannerNonTerminatingCondition())
    return log, budget


def test_the_planners_alternate_until_the_second_finishes_first() -> None:
    log, budget = turns((1_000, 400), cap=5_000, turn=300)
    assert log == ["A", "B", "A", "B"]  # A 300, B 300, A 300, B its last 100
    assert budget.count == 1_000


def test_turns_never_pass_the_budget() -> None:
    log, budget = turns((10_000, 10_000), cap=1_000, turn=300)
    assert log == ["A", "B", "A", "B"]
    assert budget.count == 1_000


def test_a_solution_without_a_check_ends_the_turns_at_once() -> None:
    log, budget = turns((0, 0), cap=1_000, turn=300)
    assert log == ["A"] and budget.count == 0


def test_a_planner_that_checks_nothing_is_not_asked_again() -> None:
    log, budget = turns((-1, 700), cap=5_000, turn=300)  # A returns at once, every turn
    assert log == ["A", "B", "B", "B"]  # B alone for the rest: no turn is wasted on A
    assert budget.count == 700


def test_the_default_takes_turns_with_bkpiece() -> None:
    spec = get_spec(DEFAULT_PLANNER)
    assert spec.ompl_class == "RRTConnect" and spec.partner == "BKPIECE1" and spec.turn_checks > 0


def test_the_default_solves_a_blocked_query_on_its_budget_and_reproduces() -> None:
    # A wall across the square with one door: the straight line is blocked.
    world = BoxWorld(*UNIT, blocks=(((0.45, 0.55), (-1.0, 0.70)), ((0.45, 0.55), (0.80, 2.0))))
    runs = [plan(world, (0.1, 0.2), (0.9, 0.2), seed=4, max_checks=3_000) for _ in range(2)]
    assert runs[0].status is MotionStatus.SOLVED, runs[0].message
    assert runs[0].path == runs[1].path and runs[0].validity_checks == runs[1].validity_checks
