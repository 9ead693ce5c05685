"""A shelf board (``table.ceiling``) is a real collision body in both worlds, clear of the home pose."""

from __future__ import annotations

import pytest

from scene_objects import cylinder

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Scene, Table
from tmp_idan_cli.tmp_interface.grasps import GraspAccess, grasp_candidates
from tmp_idan_cli.world import baxter_model as bm
from tmp_idan_cli.world.ik import solve_ik
from tmp_idan_cli.world.planning_world import PlanningWorld
from tmp_idan_cli.world.simulation import Simulation

SHELF_TABLE = Table(center=(0.785, 0.0), size=(0.25, 0.90), height=-0.10, ceiling=0.18)
OBJ = cylinder("a", (0.78, 0.05), radius=0.018, height=0.10)
SCENE = Scene(objects=(OBJ,), target="a", table=SHELF_TABLE, grasps=("side",))


@pytest.fixture(scope="module")
def shelf_world():  # type: ignore[no-untyped-def]
    world = PlanningWorld(SCENE)
    yield world
    world.close()


def test_both_worlds_build_the_board_over_the_table(shelf_world) -> None:  # type: ignore[no-untyped-def]
    sim = Simulation(SCENE)
    try:
        for world in (sim, shelf_world):
            board = world.bodies.shelf
            assert board is not None and board in world.bodies.fixtures
            lo, hi = world.p.getAABB(board, physicsClientId=world.client)
            assert abs(lo[2] - (SHELF_TABLE.height + 0.18)) < 1e-3 and lo[0] <= 0.661 and hi[0] >= 0.909
        # the simulated object settled on the table, beneath the board
        assert sim.object_pose("a")[0][2] < SHELF_TABLE.height + 0.18
    finally:
        sim.close()


def test_home_pose_clears_the_board_and_a_top_grasp_pose_does_not(shelf_world) -> None:  # type: ignore[no-untyped-def]
    for arm in Arm:
        assert shelf_world.is_valid(arm, bm.home(arm))
    # a top grasp of the object (allowed here only to probe the board) puts the hand through it
    tops = [g for g in grasp_candidates(OBJ, (0.78, 0.05, -0.05), 0.0, Arm.LEFT) if g.kind == "top"]
    probed = [q for g in tops if (q := solve_ik(shelf_world, Arm.LEFT, g.pre_pose, bm.home(Arm.LEFT))) is not None]
    assert probed and not any(shelf_world.is_valid(Arm.LEFT, q) for q in probed)
    # beneath the board only side grasps are offered
    access = GraspAccess.of(SCENE)
    assert {g.kind for g in grasp_candidates(OBJ, (0.78, 0.05, -0.05), 0.0, Arm.LEFT, access)} == {"side"}
