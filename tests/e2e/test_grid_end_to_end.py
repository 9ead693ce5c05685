"""End to end on the real Baxter: the issue's 5 x 5 grid of cylinders 1 cm apart, its target retrieved from the middle.

With both grasp kinds the right hand's top grasp passes between the cylinders along a diagonal
(3.1 cm of free surface there), so nothing needs to move; the final scene is read back from the
simulator (``RunReport.final_scene``).
"""

from __future__ import annotations

import math
from pathlib import Path

from tmp_idan_cli.planning import PlanOptions, plan_scenario
from tmp_idan_cli.schema.scenario_loader import load_scenario

SCENARIO = Path(__file__).resolve().parents[1] / "fixtures" / "scenarios" / "e2e" / "grid-5x5.yaml"


def test_the_grid_s_middle_cylinder_is_retrieved_and_its_neighbours_stay_put() -> None:
    loaded = load_scenario(str(SCENARIO))
    start = {o.id: o.position for o in loaded.scenario.objects}
    report = plan_scenario(loaded, PlanOptions())
    r, scene = report.result, report.final_scene
    assert r.solved, r.message
    assert r.depth == 1 and r.rearranged == () and r.pushed == ()
    assert scene is not None and scene.target_in_goal and scene.held == () and scene.fallen == ()
    assert sorted(scene.on_table) == sorted(oid for oid in start if oid != "red")
    for oid in scene.on_table:  # the fingers went between them: every neighbour still where it stood
        x, y, _ = scene.positions[oid]
        assert math.dist((x, y), start[oid]) < 0.005, oid
