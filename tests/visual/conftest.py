"""Shared runs for the visual tests: each real PyBullet + OMPL run is made once per session."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

from tmp_idan_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]


@dataclass
class VisualRun:
    run: dict[str, Any]  # plan --json's report
    json_file: Path
    snapshots: Path
    video: Path
    report: Path


def _plan(out: Path, scenario: str, *options: str) -> VisualRun:
    snapshots, video, report = out / "S", out / "run.mp4", out / "r.html"
    paths = {"--snapshots": snapshots, "--record": video, "--report": report}
    args = [a for o in options for a in (o, str(paths[o]))]
    result = CliRunner().invoke(cli, ["plan", str(ROOT / "scenarios" / f"{scenario}.yaml"), "--json", *args],
                                catch_exceptions=False)
    assert result.exit_code == 0, result.output
    run = json.loads(result.stdout)
    json_file = out / "run.json"
    json_file.write_text(result.stdout, encoding="utf-8")
    return VisualRun(run, json_file, snapshots, video, report)


@pytest.fixture(scope="session")
def blocked_run(tmp_path_factory: pytest.TempPathFactory) -> VisualRun:
    """blocked-target: four graphs (three objects moved first), with snapshots."""
    return _plan(tmp_path_factory.mktemp("blocked"), "blocked-target", "--snapshots")


@pytest.fixture(scope="session")
def report_run(tmp_path_factory: pytest.TempPathFactory) -> VisualRun:
    """target-free: one graph, with snapshots, an MP4 video and the HTML report."""
    return _plan(tmp_path_factory.mktemp("free"), "target-free", "--snapshots", "--record", "--report")
