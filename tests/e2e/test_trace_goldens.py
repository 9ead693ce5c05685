"""Golden ``tmp-idan trace --json`` reports (timings dropped) and determinism across two runs.

Rewrite the goldens on purpose with ``TMP_IDAN_UPDATE_GOLDENS=1 python -m pytest tests/e2e``.
"""

from __future__ import annotations

import json
import os
from typing import Any

import pytest
from golden_files import check_golden
from click.testing import CliRunner
from test_plan_end_to_end import ROOT, SCENARIOS, planned

from tmp_idan_cli.cli.main import cli
from tmp_idan_cli.task_planner.events import drop_timings

GOLDENS = ROOT / "tests" / "fixtures" / "traces"
# fields that measure the machine, not the plan
MACHINE_FIELDS = ("wall_s",)


def normalised(report: dict[str, Any]) -> dict[str, Any]:
    """Timings dropped and floats rounded, so the golden holds the plan and nothing of the clock."""

    def walk(value: Any) -> Any:
        if isinstance(value, float):
            return round(value, 4)
        if isinstance(value, dict):
            return {k: walk(v) for k, v in value.items()}
        if isinstance(value, list):
            return [walk(v) for v in value]
        return value

    return walk(drop_timings({k: v for k, v in report.items() if k not in MACHINE_FIELDS}))


@pytest.fixture(scope="module")
def traced() -> dict[str, dict[str, Any]]:
    runner = CliRunner()
    out: dict[str, dict[str, Any]] = {}
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        for name in SCENARIOS:
            result = runner.invoke(cli, ["trace", "--json", f"scenarios/{name}.yaml"], catch_exceptions=False)
            assert result.exit_code == 0, result.output
            out[name] = json.loads(result.stdout)
    finally:
        os.chdir(cwd)
    return out


@pytest.mark.parametrize("name", SCENARIOS)
def test_trace_json_matches_its_golden(traced: dict[str, dict[str, Any]], name: str) -> None:
    actual = normalised(traced[name])
    check_golden(GOLDENS / f"{name}.json", json.dumps(actual, indent=1) + "\n", parse=json.loads)


@pytest.mark.parametrize("name", SCENARIOS)
def test_same_scenario_and_seed_give_the_same_events(traced: dict[str, dict[str, Any]], name: str) -> None:
    # the CLI run above and an in-process run of plan_scenario: two runs, one seed
    report, _ = planned(name)
    again = json.loads(json.dumps(report.to_json()))
    first = dict(traced[name])
    assert again.pop("scenario").endswith(first.pop("scenario"))  # an absolute and a relative path
    assert normalised(again) == normalised(first)


def test_the_trace_has_the_fields_the_issue_names(traced: dict[str, dict[str, Any]]) -> None:
    data = traced["blocked-target"]
    for key, kind in [("solved", bool), ("status", str), ("depth", int), ("objects_rearranged", int),
                      ("rearranged", list), ("task_planning_s", float), ("motion_planning_s", float),
                      ("motion_planning_attempts", int), ("motion_executions", int), ("execution_s", float),
                      ("events", list)]:
        assert isinstance(data[key], kind), key
    assert all("type" in e and "graph" in e for e in data["events"])
    types = {e["type"] for e in data["events"]}
    assert {"GraphGrown", "FeasibleStates", "StateChosen", "TaskSent", "Acknowledged", "GraphEnded"} <= types
