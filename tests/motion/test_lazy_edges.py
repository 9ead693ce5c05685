"""The coarse search and its repair: paths valid at the full resolution, reproducible, on budget."""

from __future__ import annotations

from worlds import UNIT, plan

from tmp_idan_cli.motion.benchmark import BoxWorld
from tmp_idan_cli.motion.path_check import path_is_valid
from tmp_idan_cli.motion.planner import COARSE_FACTOR, ESCALATION
from tmp_idan_cli.motion.result import MotionStatus


def thin_walls() -> BoxWorld:
    """Walls 0.02 thick, far thinner than the coarse step (8 x 0.01), with a small door each:
    the coarse search steps straight through them, only the full-resolution check sees them."""
    blocks = (
        ((0.30, 0.32), (-1.0, 0.80)), ((0.30, 0.32), (0.86, 2.0)),
        ((0.60, 0.62), (-1.0, 0.14)), ((0.60, 0.62), (0.20, 2.0)),
    )
    return BoxWorld(*UNIT, blocks=blocks, resolution=0.01)


def test_the_coarse_step_would_miss_the_walls() -> None:
    assert COARSE_FACTOR * 0.01 >= 0.02 * 4


def test_a_path_through_thin_walls_is_valid_at_the_full_resolution() -> None:
    world = thin_walls()
    start, goal = (0.1, 0.5), (0.9, 0.5)
    # RRTConnect alone: in this 2-D toy the default's turns leave RRTConnect half the budget, and
    # one seed in 8 runs out of it; the repair, not the planner, is what this test is about.
    results = [plan(world, start, goal, seed=s, planner="RRTConnect") for s in range(8)]
    for r in results:
        assert r.status is MotionStatus.SOLVED, r.message
        assert path_is_valid(world, r.path, 0.01)  # every point the executor may visit
        assert r.path[0] == start and r.path[-1] == goal


def test_the_repaired_search_reproduces_for_a_seed() -> None:
    a = plan(thin_walls(), (0.1, 0.5), (0.9, 0.5), seed=3)
    b = plan(thin_walls(), (0.1, 0.5), (0.9, 0.5), seed=3)
    assert a.path == b.path and a.validity_checks == b.validity_checks


def test_an_unrepairable_coarse_path_is_searched_again_finer_and_reproduces(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    # The coarse path steps through a wall far from its door: its segment's repair (a short search
    # between ends on either side) fails, so the search from start to goal runs again, finer.
    from tmp_idan_cli.motion import ompl_search

    searches: list[tuple[float, bool]] = []
    real = ompl_search.search

    def recording(space, a, b, spec, budget, **kwargs):  # type: ignore[no-untyped-def]
        searches.append((round(kwargs["resolution"] / 0.01, 6), (a, b) == (start, goal)))
        return real(space, a, b, spec, budget, **kwargs)

    monkeypatch.setattr(ompl_search, "search", recording)
    start, goal = (0.1, 0.5), (0.9, 0.5)
    first = plan(thin_walls(), start, goal, seed=3, planner="RRTConnect")
    assert (COARSE_FACTOR / ESCALATION, True) in searches
    searches.clear()
    again = plan(thin_walls(), start, goal, seed=3, planner="RRTConnect")
    assert first.status is MotionStatus.SOLVED
    assert path_is_valid(thin_walls(), first.path, 0.01)
    assert again.path == first.path and again.validity_checks == first.validity_checks


def test_repairs_and_fallback_share_the_one_budget() -> None:
    # Thin walls without doors: no path exists; the coarse search's path through them must be
    # repaired and then re-searched, yet the budgeted checks never pass max_checks.
    world = BoxWorld(*UNIT, blocks=(((0.30, 0.32), (-1.0, 2.0)),), resolution=0.01)
    result = plan(world, (0.1, 0.5), (0.9, 0.5), max_checks=1_500)
    assert result.status is MotionStatus.NO_PATH
    assert result.validity_checks <= 1_500
    assert world.checks == result.validity_checks


def test_coarse_one_is_the_single_full_resolution_search() -> None:
    world = thin_walls()
    r = plan(world, (0.1, 0.5), (0.9, 0.5), seed=1, coarse=1.0, planner="RRTConnect")
    assert r.status is MotionStatus.SOLVED
    assert path_is_valid(world, r.path, 0.01)
