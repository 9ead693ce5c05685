"""The camera perception end to end: a hidden target found by clearing, bad input, the report."""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

import pytest
from click.testing import CliRunner

from tmp_idan_cli.cli.main import cli
from tmp_idan_cli.planning import PlanOptions, plan_scenario
from tmp_idan_cli.schema.scenario_loader import load_scenario
from tmp_idan_cli.task_planner.events import drop_timings
from tmp_idan_cli.task_planner.result import PlanStatus
from tmp_idan_cli.trace.report import RunReport

ROOT = Path(__file__).resolve().parents[2]
HIDDEN = ROOT / "scenarios" / "hidden-behind-tall.yaml"


@lru_cache(maxsize=None)
def hidden_run(run: int) -> RunReport:
    return plan_scenario(load_scenario(str(HIDDEN)), PlanOptions())


def test_objects_behind_the_tall_row_are_discovered_as_it_is_cleared() -> None:
    report = hidden_run(0)
    assert report.result.solved, report.result.message
    seen = {e.object_id: e.graph for e in report.events if type(e).__name__ == "ObjectFirstSeen"}
    assert set(seen) == {o.id for o in load_scenario(str(HIDDEN)).scenario.objects}
    # the row and the object beside it are in the first picture; the short ones only once a
    # removal opened the row, each in the graph that removed what hid it
    assert all(seen[o] is None for o in ("tall1", "tall2", "tall3", "aside"))
    assert all(seen[o] is not None for o in ("red", "short1", "short2"))
    removed_first = {m.object_id: m.graph for m in report.result.rearranged}
    assert seen["red"] <= max(removed_first.values())
    quality = report.perception
    assert quality["mode"] == "camera" and quality["seen_at_start"] == 4 and quality["target_seen_at_start"] is False
    assert quality["position_error_mm"]["median"] < 3 and quality["size_error_mm"]["median"] < 3
    assert report.final_scene is not None and report.final_scene.target_in_goal


def test_the_same_scenario_and_seed_give_the_same_camera_trace() -> None:
    first, second = (drop_timings(hidden_run(i).to_json()) for i in (0, 1))
    assert first == second


def _write(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "scenario.yaml"
    path.write_text(f"domain: {ROOT / 'domains' / 'baxter-clutter.yaml'}\ntarget: a\n{body}", encoding="utf-8")
    return path


ONE_OBJECT = "objects:\n  - {id: a, shape: cylinder, radius: 0.02, height: 0.12, position: [POS]}\n"


def test_a_camera_that_sees_no_table_is_bad_input_at_the_table(tmp_path: Path) -> None:
    # behind the robot: the head camera, looking forward and down, sees none of it
    path = _write(tmp_path, "table: {center: [-1.2, 0.0], size: [0.35, 0.90], height: -0.10}\n"
                  + ONE_OBJECT.replace("POS", "-1.2, 0.0"))
    result = CliRunner().invoke(cli, ["plan", str(path), "--perception", "camera"])
    assert result.exit_code == 2, result.output
    assert f"{path}:3:8: table: perception: camera: the head camera sees 0 pixels of the table's top" in result.output
    assert "Traceback" not in result.output


@pytest.mark.parametrize("perception, message", [
    ("kamera", "4:13: perception: unknown value 'kamera' (expected one of: truth, camera)"),
    ("{mode: camera, depth_noise: -0.001}", "4:41: perception.depth_noise: must be ≥ 0 (got -0.001)"),
])
def test_bad_perception_settings_are_reported_with_their_position(tmp_path: Path, perception: str, message: str) -> None:
    path = _write(tmp_path, f"seed: 1\nperception: {perception}\n" + ONE_OBJECT.replace("POS", "0.65, 0.0"))
    result = CliRunner().invoke(cli, ["validate", str(path)])
    assert result.exit_code == 2
    assert f"{path}:{message}" in result.output


def test_a_target_the_camera_never_sees_ends_with_its_own_status(tmp_path: Path) -> None:
    # A short target behind two tall boxes 5 mm apart, each enough to hide it: neither has room for
    # a gripper beside the other, so nothing can be cleared and the target is never seen.
    path = _write(tmp_path, "perception: camera\nlimits: {depth: 1}\nobjects:\n"
                  "  - {id: a, shape: cylinder, radius: 0.018, height: 0.04, position: [0.69, 0.0]}\n"
                  "  - {id: wall1, shape: box, size: [0.035, 0.10, 0.20], position: [0.60, 0.0]}\n"
                  "  - {id: wall2, shape: box, size: [0.035, 0.10, 0.20], position: [0.64, 0.0]}\n")
    result = CliRunner().invoke(cli, ["plan", str(path), "--json"])
    assert result.exit_code == 1, result.output
    report = json.loads(result.output[result.output.index("{"):])
    assert report["status"] == PlanStatus.TARGET_NOT_SEEN.value
    assert report["events"][-1]["result"]["status"] == PlanStatus.TARGET_NOT_SEEN.value  # the last event agrees
    assert "never saw the target 'a'" in report["message"]
    assert report["perception"]["target_seen_at_start"] is False
