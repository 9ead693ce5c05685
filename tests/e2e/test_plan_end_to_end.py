"""End to end: the real PyBullet Baxter and OMPL retrieve targets; checks read the simulator's state.

The final positions come from the simulator (``FinalScene.positions``) and are checked here against
the scenario's regions with plain geometry, not against the planner's own bookkeeping.
"""

from __future__ import annotations

import json
from functools import lru_cache
from pathlib import Path

import pytest
from click.testing import CliRunner

from tmp_idan_cli.cli.main import cli
from tmp_idan_cli.planning import PlanOptions, plan_scenario
from tmp_idan_cli.schema.scenario import Region
from tmp_idan_cli.schema.scenario_loader import load_scenario
from tmp_idan_cli.trace.report import RunReport

ROOT = Path(__file__).resolve().parents[2]
# small scenarios only (big ones belong to `tmp-idan bench`): one free target, one single-arm
# domain, one target that needs re-arrangements
SCENARIOS = ["target-free", "pick-place", "blocked-target"]
# a little slack on the region edges: an object's centre may sit at a pad's rim
EDGE = 0.01


@lru_cache(maxsize=None)
def planned(name: str) -> tuple[RunReport, object]:
    loaded = load_scenario(str(ROOT / "scenarios" / f"{name}.yaml"))
    return plan_scenario(loaded, PlanOptions()), loaded.scenario


def inside(region: Region, xyz: tuple[float, float, float]) -> bool:
    (cx, cy), (sx, sy) = region.center, region.size
    return abs(xyz[0] - cx) <= sx / 2 + EDGE and abs(xyz[1] - cy) <= sy / 2 + EDGE


def standing_on(region: Region, xyz: tuple[float, float, float]) -> bool:
    """The object's centre is above the region's surface (not dropped below it)."""
    return xyz[2] > region.height


@pytest.mark.parametrize("name", SCENARIOS)
def test_target_ends_in_the_goal_area_and_removed_objects_in_storage(name: str) -> None:
    report, scenario = planned(name)
    assert report.result.solved, report.result.message
    positions = report.final_scene.positions  # type: ignore[union-attr]
    target = positions[scenario.target]  # type: ignore[attr-defined]
    assert inside(scenario.goal, target) and standing_on(scenario.goal, target), target  # type: ignore[attr-defined]
    for moved in report.rearranged:
        xyz = positions[moved]
        assert inside(scenario.storage, xyz) and standing_on(scenario.storage, xyz), (moved, xyz)  # type: ignore[attr-defined]
    # nothing fell off the table: every other object still stands on the table top
    untouched = set(positions) - set(report.rearranged) - {scenario.target}  # type: ignore[attr-defined]
    for oid in untouched:
        xyz = positions[oid]
        assert inside(scenario.table, xyz) and standing_on(scenario.table, xyz), (oid, xyz)  # type: ignore[attr-defined]


@pytest.mark.parametrize("name", SCENARIOS)
def test_report_agrees_with_the_simulator(name: str) -> None:
    report, scenario = planned(name)
    final = report.final_scene
    assert final is not None
    assert final.target_in_goal is report.result.solved
    assert sorted(final.in_storage) == sorted(report.rearranged)
    assert final.fallen == ()
    data = report.to_json()
    assert data["objects_rearranged"] == len(final.in_storage)
    assert data["depth"] == len([e for e in data["events"] if e["type"] == "GraphGrown"])


def test_target_free_is_retrieved_in_the_first_graph() -> None:
    report, _ = planned("target-free")
    assert report.result.depth == 1
    assert report.rearranged == []


def test_network_grows_one_graph_per_removed_object() -> None:
    report, _ = planned("blocked-target")
    assert report.result.depth >= 2
    grown = [e for e in report.events if type(e).__name__ == "GraphGrown"]
    ended = [e for e in report.events if type(e).__name__ == "GraphEnded"]
    assert len(grown) == report.result.depth
    assert [e.graph for e in grown] == list(range(report.result.depth))
    failures = [e for e in ended if e.terminal == "object_stored"]
    assert len(failures) == len(report.rearranged)
    assert ended[-1].terminal == "target_retrieved"


def test_unreachable_target_stops_at_once_with_exit_1(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    result = CliRunner().invoke(cli, ["plan", "--json", "scenarios/unreachable-target.yaml"], catch_exceptions=False)
    assert result.exit_code == 1, result.output
    data = json.loads(result.stdout)
    assert data["status"] == "target_unreachable"
    assert data["motion_planning_attempts"] == 0
    assert data["depth"] <= 1  # no search to the depth limit


def test_depth_limit_ends_the_run_with_exit_1(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(ROOT)
    result = CliRunner().invoke(cli, ["plan", "--json", "--depth-limit", "1", "scenarios/blocked-target.yaml"],
                                catch_exceptions=False)
    assert result.exit_code == 1, result.output
    data = json.loads(result.stdout)
    assert data["status"] == "depth_limit" and data["depth"] == 1 and not data["solved"]


def test_queries_ended_by_the_clock_are_reported(tmp_path: Path) -> None:
    # A bound no query can meet (a microsecond for a million checks): every query ends on the clock,
    # as on a heavily loaded machine, and the run says so rather than passing it off as reproducible.
    text = (ROOT / "scenarios" / "target-free.yaml").read_text()
    text = text.replace("../domains/", f"{ROOT / 'domains'}/").replace(
        "limits: {depth: 5}", "limits: {depth: 1, motion_time_s: 0.000001, motion_checks: 1000000}")
    text = "\n".join(line for line in text.splitlines() if "id: red" in line or "id:" not in line)  # the target alone
    scenario = tmp_path / "slow-machine.yaml"
    scenario.write_text(text)
    result = CliRunner().invoke(cli, ["plan", "--json", str(scenario)], catch_exceptions=False)
    data = json.loads(result.stdout)
    assert data["motion_planning_attempts"] > 0
    assert data["motion_queries_cut_by_clock"] == data["motion_planning_attempts"]
    attempts = [a for e in data["events"] if e["type"] == "Acknowledged" for a in e["ack"]["attempts"]]
    assert attempts and all(a["cut_by_clock"] for a in attempts)
