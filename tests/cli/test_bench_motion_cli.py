"""``tmp-idan bench-motion`` through click's runner: a few blocked queries, the JSON figures."""

from __future__ import annotations

import json

from click.testing import CliRunner

from tmp_idan_cli.cli.main import COMMANDS, cli


def test_bench_motion_is_registered() -> None:
    assert COMMANDS["bench-motion"] == "tmp_idan_cli.cli.commands.bench_motion:bench_motion"


def test_a_small_bench_prints_its_figures_as_json() -> None:
    result = CliRunner().invoke(cli, ["bench-motion", "--scene", "scatter", "--queries", "4", "--json"],
                                catch_exceptions=False)
    assert result.exit_code == 0, result.output
    data = json.loads(result.output)
    assert data["queries"] == 4 == len(data["records"])
    assert 0 <= data["solved"] <= 4
    assert data["median_s"] <= data["p95_s"] <= data["max_s"]
    assert {r["kind"] for r in data["records"]} == {"reach", "grasp", "carry", "handover"}  # trimmed evenly
    assert all(r["scene"] == "scatter" and r["planner"] != "direct" for r in data["records"])
    assert data["by_scene"]["scatter"]["queries"] == 4


def test_an_unknown_scene_is_a_usage_error() -> None:
    result = CliRunner().invoke(cli, ["bench-motion", "--scene", "attic"])
    assert result.exit_code == 2
    assert "attic" in result.output
