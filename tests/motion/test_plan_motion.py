"""plan_motion over box-world doubles: path properties, statuses, budget, determinism, cancel."""

from __future__ import annotations

import math

import pytest
from worlds import ARM_GOAL, ARM_START, BoxWorld, arm, arm_narrow, gap_wall, open_square, plan, shell_around

from tmp_idan_cli.motion.path_check import densify, path_is_valid, path_length
from tmp_idan_cli.motion.planner import DIRECT, default_max_checks
from tmp_idan_cli.motion.planners import DEFAULT_PLANNER
from tmp_idan_cli.motion.protocol import ConfigurationSpace, resolution_of
from tmp_idan_cli.motion.result import MotionStatus

# (world factory, start, goal, check budget): queries whose straight line is blocked.
THROUGH_WALL = {
    "2d-gap": (gap_wall, (0.1, 0.1), (0.9, 0.3), 20_000),
    "2d-narrow": (lambda: gap_wall((0.47, 0.5)), (0.1, 0.1), (0.9, 0.3), 40_000),
    "7d-window": (arm, ARM_START, ARM_GOAL, 40_000),
    "7d-narrow": (lambda: arm(window=0.6), ARM_START, ARM_GOAL, 60_000),
}


def assert_good_path(world: BoxWorld, result, start, goal) -> None:
    assert result.status is MotionStatus.SOLVED, result.message
    assert result.path[0] == tuple(start)
    assert result.path[-1] == tuple(goal)
    step = resolution_of(world)
    assert all(world.is_valid(q) for q in densify(result.path, step))
    assert path_is_valid(world, result.path, step)
    assert result.path_length == pytest.approx(path_length(result.path))


@pytest.mark.parametrize("case", sorted(THROUGH_WALL))
def test_solved_path_runs_from_start_to_goal_and_is_valid_densely(case: str) -> None:
    make, start, goal, budget = THROUGH_WALL[case]
    world = make()
    result = plan(world, start, goal, max_checks=budget)
    assert result.validity_checks == world.checks  # every call counted, nothing else
    assert_good_path(world, result, start, goal)
    assert result.planner == DEFAULT_PLANNER
    assert result.time_s > 0


def test_the_straight_line_is_returned_when_valid() -> None:
    world = open_square()
    result = plan(world, (0.1, 0.2), (0.8, 0.7))
    assert_good_path(world, result, (0.1, 0.2), (0.8, 0.7))
    assert result.planner == DIRECT
    assert result.path == ((0.1, 0.2), (0.8, 0.7))
    assert result.message == "straight line is valid"


def test_waypoints_interpolate_the_path_for_execution() -> None:
    result = plan(open_square(), (0.1, 0.2), (0.8, 0.7))
    points = result.waypoints(0.05)
    assert points[0] == (0.1, 0.2) and points[-1] == (0.8, 0.7)
    assert len(points) == 19  # a 0.86-long line in 18 steps
    assert all(math.dist(p, q) <= 0.05 + 1e-12 for p, q in zip(points, points[1:]))


def test_try_direct_false_still_plans() -> None:
    world = open_square()
    result = plan(world, (0.1, 0.2), (0.8, 0.7), try_direct=False)
    assert_good_path(world, result, (0.1, 0.2), (0.8, 0.7))
    assert result.planner == DEFAULT_PLANNER


def test_an_enclosed_goal_gives_no_path_within_the_budget() -> None:
    world = shell_around(0.7, 0.7)
    result = plan(world, (0.1, 0.1), (0.7, 0.7), max_checks=3_000)
    assert result.status is MotionStatus.NO_PATH
    assert result.path == ()
    assert result.path_length is None
    assert result.validity_checks <= 3_000


@pytest.mark.parametrize(
    ("start", "goal", "status", "words"),
    [
        ((0.5, 0.2), (0.9, 0.9), MotionStatus.INVALID_START, "start is in collision"),
        ((0.1, 0.1), (0.5, 0.9), MotionStatus.INVALID_GOAL, "goal is in collision"),
        ((-0.1, 0.1), (0.9, 0.9), MotionStatus.INVALID_START, "start is outside the joint limits"),
        ((0.1, 0.1), (0.9, 1.2), MotionStatus.INVALID_GOAL, "goal is outside the joint limits"),
    ],
)
def test_invalid_start_or_goal(start, goal, status: MotionStatus, words: str) -> None:
    result = plan(gap_wall(), start, goal)
    assert result.status is status
    assert result.message == words
    assert result.path == ()
    assert result.validity_checks <= 2


def test_same_seed_same_path_other_seeds_differ() -> None:
    runs = {s: plan(arm(), ARM_START, ARM_GOAL, seed=s, max_checks=40_000) for s in (0, 1, 2, 3)}
    again = plan(arm(), ARM_START, ARM_GOAL, seed=0, max_checks=40_000)
    assert again.path == runs[0].path
    assert again.validity_checks == runs[0].validity_checks
    assert len({r.path for r in runs.values()}) > 1


def test_the_search_budget_is_honoured() -> None:
    # The narrow 7-D passage is not found in 300 checks: the count stops exactly at the cap.
    world = arm_narrow()
    result = plan(world, ARM_START, ARM_GOAL, max_checks=300)
    assert result.status is MotionStatus.NO_PATH
    assert result.validity_checks <= 300
    assert world.checks == result.validity_checks


def test_a_solved_query_spends_at_most_the_budget_plus_the_dense_recheck() -> None:
    world = arm()
    budget = 40_000
    result = plan(world, ARM_START, ARM_GOAL, max_checks=budget)
    assert result.status is MotionStatus.SOLVED
    recheck = len(densify(result.path, resolution_of(world)))
    assert result.validity_checks <= budget + 2 * recheck


def test_the_time_limit_ends_a_search_whose_budget_would_not() -> None:
    world = arm_narrow()
    world.check_cost_s = 1e-3  # 1,000,000 checks of 1 ms cannot fit in 0.05 s
    result = plan(world, ARM_START, ARM_GOAL, max_checks=1_000_000, time_limit_s=0.05)
    assert result.status is MotionStatus.NO_PATH
    assert result.hit_time_limit
    assert result.message == "no path within the time limit"
    assert result.validity_checks < 1_000


def test_a_budget_ending_is_marked_reproducible() -> None:
    result = plan(arm_narrow(), ARM_START, ARM_GOAL, max_checks=500)
    assert result.status is MotionStatus.NO_PATH and not result.hit_time_limit
    assert result.message == "no path within the search's 400 validity checks"


def test_default_budget_follows_the_time_limit() -> None:
    assert default_max_checks(2.0) == 2 * default_max_checks(1.0)


def test_cancel_before_planning() -> None:
    result = plan(gap_wall(), (0.1, 0.1), (0.9, 0.9), cancel=lambda: True)
    assert result.status is MotionStatus.CANCELLED
    assert result.validity_checks == 0


def test_cancel_during_the_search() -> None:
    world = arm_narrow()
    calls = 0

    def cancel() -> bool:
        nonlocal calls
        calls += 1
        return calls > 100

    result = plan(world, ARM_START, ARM_GOAL, max_checks=1_000_000, cancel=cancel)
    assert result.status is MotionStatus.CANCELLED
    # cancel is asked before every budgeted check; the space only for states not seen before
    # (OMPL asks about the start and goal again), so at most 100 reached it.
    assert 0 < result.validity_checks == world.checks <= 100
    assert result.message == "cancelled"


class Interrupting(BoxWorld):
    """Raises from inside OMPL's solve(): as Ctrl-C would, in the middle of a check."""

    def __init__(self, after: int, error: BaseException) -> None:
        base = arm_narrow()
        super().__init__(base.lower, base.upper, base.blocks)
        self.after, self.error = after, error

    def is_valid(self, q) -> bool:
        if self.checks >= self.after:
            raise self.error
        return super().is_valid(q)


@pytest.mark.parametrize("error", [KeyboardInterrupt(), RuntimeError("collision server gone")])
def test_an_exception_inside_a_check_ends_the_search_and_propagates(error: BaseException) -> None:
    world = Interrupting(1_000, error)
    with pytest.raises(type(error)):
        plan(world, ARM_START, ARM_GOAL, max_checks=100_000)
    # The planner is usable afterwards.
    assert plan(open_square(), (0.1, 0.1), (0.9, 0.9)).status is MotionStatus.SOLVED


def test_wrong_dimension_and_unknown_planner_are_value_errors() -> None:
    with pytest.raises(ValueError, match="start has 3 joint values, the space has 2"):
        plan(open_square(), (0.1, 0.1, 0.1), (0.9, 0.9))
    with pytest.raises(ValueError, match="unknown planner 'RRTfoo'; known: RRTConnect"):
        plan(open_square(), (0.1, 0.1), (0.9, 0.9), planner="RRTfoo")


def test_box_world_satisfies_the_protocol() -> None:
    assert isinstance(open_square(), ConfigurationSpace)


def _fake_search(raw, simplified):
    from tmp_idan_cli.motion.ompl_search import SearchOutcome

    def search(space, start, goal, spec, budget, **kwargs):
        return SearchOutcome(raw=raw, simplified=simplified, status="Exact solution")

    return search


def test_a_simplified_path_failing_the_dense_recheck_falls_back_to_the_raw_path(monkeypatch) -> None:
    from tmp_idan_cli.motion import ompl_search

    start, goal = (0.1, 0.1), (0.9, 0.1)
    raw = (start, (0.3, 0.5), (0.7, 0.5), goal)  # through the gap
    shortcut = (start, (0.5, 0.12), goal)  # its vertex is fine for OMPL's eyes only: in the wall
    monkeypatch.setattr(ompl_search, "search", _fake_search(raw, shortcut))
    result = plan(gap_wall(), start, goal)
    assert result.status is MotionStatus.SOLVED
    assert result.path == raw


def test_a_path_failing_the_dense_recheck_is_never_returned(monkeypatch) -> None:
    from tmp_idan_cli.motion import ompl_search

    start, goal = (0.1, 0.1), (0.9, 0.1)
    monkeypatch.setattr(ompl_search, "search", _fake_search((start, (0.5, 0.2), goal), None))
    result = plan(gap_wall(), start, goal)
    assert result.status is MotionStatus.NO_PATH
    assert result.path == ()
    assert result.message == f"{DEFAULT_PLANNER}'s path failed the dense re-check"


def test_a_locked_joint_and_numpy_inputs_are_accepted() -> None:
    import numpy as np

    # Joint 2 is locked at 0.3: lower == upper. The wall is at x in (0.45, 0.55) with a gap.
    world = BoxWorld(
        lower=np.array([0.0, 0.0, 0.3]),
        upper=np.array([1.0, 1.0, 0.3]),
        blocks=(((0.45, 0.55), (-1.0, 0.45)), ((0.45, 0.55), (0.55, 2.0))),
        resolution=0.01,
    )
    start, goal = np.array([0.1, 0.1, 0.3]), np.array([0.9, 0.3, 0.3])
    result = plan(world, start, goal, max_checks=20_000)
    assert result.status is MotionStatus.SOLVED
    assert all(abs(q[2] - 0.3) < 1e-8 for q in result.path)
    assert result.path[0] == (0.1, 0.1, 0.3) and result.path[-1] == (0.9, 0.3, 0.3)


def test_start_equal_to_goal_is_the_trivial_direct_path() -> None:
    result = plan(gap_wall(), (0.2, 0.2), (0.2, 0.2))
    assert result.status is MotionStatus.SOLVED and result.planner == DIRECT
    assert result.path_length == 0.0


def test_the_budget_asks_the_space_once_per_configuration() -> None:
    from tmp_idan_cli.motion.budget import CheckBudget

    world = gap_wall()
    budget = CheckBudget(world, 10, 60.0)
    assert budget.check((0.5, 0.1)) is False and budget.check((0.5, 0.1)) is False
    assert budget.unbudgeted((0.5, 0.1)) is False
    assert budget.check((0.1, 0.1)) is True and budget.unbudgeted((0.1, 0.1)) is True
    assert budget.count == world.checks == 2
