"""bench-motion's scenes and blocked queries on real planning worlds; their paths exact-checked."""

from __future__ import annotations

import math
import random

import pytest

from tmp_idan_cli.motion.path_check import motion_is_valid, path_is_valid
from tmp_idan_cli.motion.planner import DIRECT, plan_motion
from tmp_idan_cli.motion.protocol import resolution_of
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.world import baxter_model as bm
from tmp_idan_cli.world.bench_scenes import RADIUS, SHELF_CLEARANCE, add_board, bench_scene, packed_objects
from tmp_idan_cli.world.blocked_queries import QUERY_KINDS, QueryDrawer, draw_queries, query_state
from tmp_idan_cli.world.planning_world import PlanningWorld


def test_the_packed_lattice_leaves_gaps_of_4_to_10_mm() -> None:
    for seed in range(5):
        objects = packed_objects(random.Random(seed))
        gaps = [min(math.dist(a.position, b.position) for b in objects if b is not a) - 2 * RADIUS
                for a in objects]
        assert len(objects) > 20
        assert 0.004 - 1e-4 <= min(gaps) and max(gaps) <= 0.010 + 1e-4  # each one's nearest neighbour


def test_scenes_are_fixed_by_their_seed() -> None:
    assert bench_scene("scatter", 4) == bench_scene("scatter", 4)
    assert bench_scene("scatter", 4) != bench_scene("scatter", 5)
    with pytest.raises(ValueError, match="unknown bench scene"):
        bench_scene("attic", 0)


def test_the_shelf_board_spans_the_table_a_quarter_metre_up_and_blocks_home() -> None:
    scene = bench_scene("shelf", 0)
    assert scene.board is not None
    (cx, cy, cz), (hx, hy, hz) = scene.board
    table = scene.spec.table
    assert (2 * hx, 2 * hy) == pytest.approx(table.size)
    assert cz - hz == pytest.approx(table.height + SHELF_CLEARANCE)
    world = PlanningWorld(scene.spec)
    try:
        assert world.is_valid(Arm.LEFT, bm.home(Arm.LEFT))
        add_board(world, scene.board)
        assert not world.is_valid(Arm.LEFT, bm.home(Arm.LEFT))  # the elbows go through the board
        drawer = QueryDrawer(world, "shelf", table.height, shelf=True)
        for arm in Arm:  # the rest pose the shelf scene's queries start from is free
            assert world.is_valid(arm, drawer.rest[arm])
    finally:
        world.close()


@pytest.fixture(scope="module")
def scatter():  # type: ignore[no-untyped-def]
    scene = bench_scene("scatter", 0)
    world = PlanningWorld(scene.spec)
    queries = draw_queries(world, "scatter", scene.spec.table.height, shelf=False, per_kind=1, first_seed=0)
    yield world, queries
    world.close()


def test_every_kind_is_drawn_blocked_with_valid_ends(scatter) -> None:  # type: ignore[no-untyped-def]
    world, queries = scatter
    assert [q.kind for q in queries] == list(QUERY_KINDS)
    for q in queries:
        with query_state(world, q):
            space = world.space(q.arm, q.ignored)
            assert space.is_valid(q.start) and space.is_valid(q.goal)
            assert not motion_is_valid(space.is_valid, q.start, q.goal, resolution_of(space))
    carried = [q for q in queries if q.held is not None]
    assert {q.kind for q in carried} == {"carry", "handover"}


def test_blocked_queries_are_solved_with_exactly_checked_reproducible_paths(scatter) -> None:  # type: ignore[no-untyped-def]
    world, queries = scatter
    for q in queries:
        with query_state(world, q):
            space = world.space(q.arm, q.ignored)
            first = plan_motion(space, q.start, q.goal, seed=q.seed, time_limit_s=30.0, max_checks=5_000)
            again = plan_motion(space, q.start, q.goal, seed=q.seed, time_limit_s=30.0, max_checks=5_000)
            assert first.solved, (q.kind, first.message)
            assert first.planner != DIRECT
            # The coarse search's path, as returned, passes the exact model at full resolution,
            # with the held object carried (query_state attached it).
            assert path_is_valid(space, first.path, resolution_of(space))
            assert again.path == first.path
