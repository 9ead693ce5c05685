"""Every registered planner solves an easy query; the reproducible ones reproduce it."""

from __future__ import annotations

import pytest
from worlds import ARM_GOAL, ARM_START, arm, gap_wall, plan

from tmp_idan_cli.motion.path_check import path_is_valid
from tmp_idan_cli.motion.planners import DEFAULT_PLANNER, PLANNERS, get_spec, planner_names
from tmp_idan_cli.motion.protocol import resolution_of
from tmp_idan_cli.motion.result import MotionStatus

@pytest.mark.parametrize("name", sorted(PLANNERS))
def test_each_planner_solves_an_easy_query(name: str) -> None:
    world, start, goal = gap_wall((0.3, 0.7)), (0.1, 0.1), (0.9, 0.2)  # straight line blocked
    result = plan(world, start, goal, planner=name, max_checks=40_000)
    assert result.status is MotionStatus.SOLVED, result.message
    assert result.planner == name
    assert result.path[0] == start and result.path[-1] == goal
    assert path_is_valid(world, result.path, resolution_of(world))


@pytest.mark.parametrize("name", sorted(n for n, s in PLANNERS.items() if s.reproducible))
def test_reproducible_planners_give_the_same_path_for_the_same_seed(name: str) -> None:
    runs = [
        plan(
            gap_wall((0.3, 0.7)), (0.1, 0.1), (0.9, 0.2),
            planner=name, seed=5, max_checks=40_000,
        )
        for _ in range(2)
    ]
    assert runs[0].path == runs[1].path
    assert runs[0].validity_checks == runs[1].validity_checks


def test_anytime_lets_an_optimizing_planner_spend_the_budget() -> None:
    kwargs = dict(planner="BITstar", max_checks=30_000, seed=1)
    first = plan(arm(), ARM_START, ARM_GOAL, **kwargs)
    anytime = plan(arm(), ARM_START, ARM_GOAL, anytime=True, **kwargs)
    assert first.status is anytime.status is MotionStatus.SOLVED
    # The search ran to its 80 % share of the budget instead of stopping at the first solution.
    assert anytime.validity_checks >= 24_000 > first.validity_checks


def test_the_registry_lists_the_default_first_and_rejects_unknown_names() -> None:
    assert planner_names()[0] == DEFAULT_PLANNER == "RRTConnect+BKPIECE1"
    assert {"RRT", "RRTstar", "PRM", "KPIECE1", "BKPIECE1", "LBKPIECE1", "BITstar"} <= set(planner_names())
    with pytest.raises(ValueError, match="unknown planner 'EST'"):
        get_spec("EST")


def test_every_registered_class_exists_in_ompl() -> None:
    from ompl import geometric as og

    assert all(hasattr(og, spec.ompl_class) for spec in PLANNERS.values())
