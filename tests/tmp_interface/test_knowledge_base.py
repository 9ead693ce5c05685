"""The knowledge base as the engine's SceneView."""

from __future__ import annotations

import math

from tmp_idan_cli.schema.domain import Arm, CostTerm
from tmp_idan_cli.task_planner.protocol import Task


def test_movable_objects_are_the_table_objects_in_scenario_order(free_scene) -> None:  # type: ignore[no-untyped-def]
    kb = free_scene.knowledge
    assert kb.target == "red"
    assert list(kb.movable_objects()) == ["red", "b1", "g1"]
    assert free_scene.execute(Task("pick", "b1", Arm.LEFT)).ok
    assert list(kb.movable_objects()) == ["red", "g1"]


def test_cost_terms_come_from_perceived_poses(free_scene) -> None:  # type: ignore[no-untyped-def]
    kb = free_scene.knowledge
    x, y, _ = kb.obj("g1").position
    assert math.isclose(kb.cost_term(CostTerm.BASE_DISTANCE, "g1"), math.hypot(x, y), rel_tol=1e-9)
    assert kb.cost_term(CostTerm.TARGET_DISTANCE, "red") < 1e-6
    assert math.isclose(kb.cost_term(CostTerm.SIZE, "g1"), 0.04 * 0.12, rel_tol=1e-9)
    # g1 (y = +0.18) is nearer the left gripper than the right one.
    assert kb.cost_term(CostTerm.LEFT_GRIPPER_DISTANCE, "g1") < kb.cost_term(CostTerm.RIGHT_GRIPPER_DISTANCE, "g1")


def test_reachable_asks_ik_and_caches(free_scene) -> None:  # type: ignore[no-untyped-def]
    kb = free_scene.knowledge
    assert kb.reachable("red", Arm.RIGHT) and kb.reachable("g1", Arm.LEFT)
    sim = free_scene.sim
    sim.p.resetBasePositionAndOrientation(sim.bodies.objects["g1"], (1.0, 0.6, -0.04), (0, 0, 0, 1),
                                          physicsClientId=sim.client)
    kb.refresh()
    assert not kb.reachable("g1", Arm.RIGHT)
