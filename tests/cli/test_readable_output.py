"""Small readability promises of issue 12: trace's "feasible" lines stay short, counts are singular
when they are one."""

from __future__ import annotations

import io
from pathlib import Path

from click.testing import CliRunner
from rich.console import Console

from tmp_idan_cli.cli.main import cli
from tmp_idan_cli.task_planner import events as ev
from tmp_idan_cli.task_planner.feasible import Candidate
from tmp_idan_cli.trace.render import FEASIBLE_LINE_CHARS, TraceRenderer

ROOT = Path(__file__).resolve().parents[2]


def test_a_long_feasible_list_is_cut_to_one_readable_line() -> None:
    out = io.StringIO()
    renderer = TraceRenderer(Console(file=out, width=1000, color_system=None))
    candidates = tuple(Candidate("pick_other_left", f"obj{i:02d}", 10.0 + i) for i in range(60))
    renderer(ev.FeasibleStates(graph=0, candidates=candidates))
    (line,) = out.getvalue().splitlines()
    assert line.startswith("  feasible (60): pick_other_left(obj00) 10.000, pick_other_left(obj01) 11.000")
    shown = line.count("pick_other_left")
    assert line.endswith(f", … {60 - shown} more")
    assert len(line) <= FEASIBLE_LINE_CHARS + 40


def test_one_cylinder_and_one_box_are_singular(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.chdir(ROOT)
    result = CliRunner().invoke(cli, ["validate", "scenarios/unreachable-target.yaml"])
    assert result.exit_code == 0
    assert "2 objects (1 cylinder, 1 box)" in result.output
