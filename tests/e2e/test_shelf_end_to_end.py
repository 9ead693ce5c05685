"""End to end beneath a shelf board: side grasps only, objects carried out beneath the board.

The final positions come from the simulator (``FinalScene.positions``), not the planner's records.
"""

from __future__ import annotations

from pathlib import Path

from tmp_idan_cli.planning import PlanOptions, plan_scenario
from tmp_idan_cli.schema.scenario_loader import load_scenario

SCENARIO = Path(__file__).resolve().parents[1] / "fixtures" / "scenarios" / "e2e" / "shelf-blocked.yaml"
EDGE = 0.01


def test_shelf_target_is_retrieved_after_the_object_in_front_goes_to_storage() -> None:
    loaded = load_scenario(str(SCENARIO))
    scenario = loaded.scenario
    report = plan_scenario(loaded, PlanOptions())
    assert report.result.solved, report.result.message
    final = report.final_scene
    assert final is not None and final.fallen == ()
    positions = final.positions

    def inside(region, xyz) -> bool:  # type: ignore[no-untyped-def]
        (cx, cy), (sx, sy) = region.center, region.size
        return abs(xyz[0] - cx) <= sx / 2 + EDGE and abs(xyz[1] - cy) <= sy / 2 + EDGE and xyz[2] > region.height

    assert inside(scenario.goal, positions["red"])
    # the object in front of the target was in the way of every side approach: it went to storage
    assert report.rearranged == ["front"] and inside(scenario.storage, positions["front"])
    assert inside(scenario.table, positions["left"]) and inside(scenario.table, positions["right"])
    # every pick was a side grasp: top grasps are impossible beneath the board
    picks = [e.ack.message for e in report.events if type(e).__name__ == "Acknowledged"
             and e.ack.task.skill == "pick" and e.ack.ok]
    assert picks and all("side grasp" in m for m in picks)
