"""Bad ``--snapshots``/``--record``/``--report`` paths: exit 2 naming the file, before any planning."""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from tmp_idan_cli.cli.main import cli

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = str(ROOT / "scenarios" / "target-free.yaml")


@pytest.fixture(autouse=True)
def no_planning(monkeypatch: pytest.MonkeyPatch) -> None:
    def fail(*args: object, **kwargs: object) -> None:
        raise AssertionError("planning started despite a bad output path")

    monkeypatch.setattr("tmp_idan_cli.planning.plan_scenario", fail)


def plan(*args: str) -> object:
    return CliRunner().invoke(cli, ["plan", SCENARIO, *args], catch_exceptions=False)


def test_unknown_suffixes(tmp_path: Path) -> None:
    for option, name, expected in (("--record", "run.avi", "expected one of .mp4, .gif"),
                                   ("--report", "r.pdf", "expected one of .html, .htm"),
                                   ("--record", "run", "unknown suffix '(none)'")):
        path = tmp_path / name
        result = plan(option, str(path))
        assert result.exit_code == 2, result.output
        assert f"{path}:1:1: {option}: unknown suffix" in result.stderr and expected in result.stderr
        assert "Traceback" not in result.output and not path.exists()


def test_paths_that_cannot_be_written(tmp_path: Path) -> None:
    missing = tmp_path / "missing" / "run.mp4"
    a_file = tmp_path / "file.txt"
    a_file.write_text("x")
    cases = [("--record", missing, "cannot write: folder"),
             ("--report", tmp_path / "missing" / "r.html", "cannot write: folder"),
             ("--snapshots", a_file, "exists and is not a directory"),
             ("--snapshots", tmp_path / "a" / "b" / "S", "cannot create: folder"),
             ("--record", tmp_path, "unknown suffix")]
    for option, path, expected in cases:
        result = plan(option, str(path))
        assert result.exit_code == 2, (option, path, result.output)
        assert result.stderr.startswith(f"{path}:1:1: {option}: ") and expected in result.stderr


def test_every_bad_path_is_reported_at_once(tmp_path: Path) -> None:
    result = plan("--record", str(tmp_path / "a.avi"), "--report", str(tmp_path / "r.txt"))
    assert result.exit_code == 2
    assert "--record: unknown suffix" in result.stderr and "--report: unknown suffix" in result.stderr


def test_trace_takes_the_same_options_and_checks_them_first(tmp_path: Path) -> None:
    result = CliRunner().invoke(cli, ["trace", SCENARIO, "--snapshots", str(tmp_path / "x" / "y" / "S")],
                                catch_exceptions=False)
    assert result.exit_code == 2 and "--snapshots: cannot create: folder" in result.stderr


def test_graph_needs_exactly_one_input(tmp_path: Path) -> None:
    for args in ([], [str(ROOT / "domains" / "baxter-clutter.yaml"), "--network", str(tmp_path / "run.json")]):
        result = CliRunner().invoke(cli, ["graph", *args])
        assert result.exit_code == 2 and "give either a graph FILE or --network RUN.json" in result.output
