"""``tmp-idan bench`` through click's runner: a small sweep writes rows, tables and plots, and resumes."""

from __future__ import annotations

import csv
import json
from pathlib import Path

from click.testing import CliRunner

from tmp_idan_cli.cli.main import COMMANDS, cli

PNG = b"\x89PNG\r\n\x1a\n"


def test_bench_is_registered() -> None:
    assert COMMANDS["bench"] == "tmp_idan_cli.cli.commands.bench:bench"


def test_a_small_sweep_writes_rows_tables_and_plots(tmp_path: Path) -> None:
    out = tmp_path / "bench"
    runner = CliRunner()
    result = runner.invoke(cli, ["bench", "--objects", "4,8", "--runs", "1", "--profile", "scatter", "--workers", "1", "--out", str(out)],
                           catch_exceptions=False)
    assert result.exit_code == 0, result.output

    rows = json.loads((out / "runs.json").read_text())
    assert [(r["objects"], r["run"], r["selection"]) for r in rows] == [(4, 0, "paper"), (8, 0, "paper")]
    for r in rows:
        assert r["status"] != "error", r.get("traceback")
        assert r["d"] >= 1 and len(r["graphs"]) == r["d"]
        assert r["mp_attempts"] >= 1 and r["peak_rss_mb"] > 50
        assert r["pddl_planner"] == "fast-downward" and r["pddl_steps"] >= 1
        assert r["pddl_total_s"] >= r["pddl_search_s"] > 0
    with open(out / "runs.csv", newline="") as handle:
        table = list(csv.DictReader(handle))
    assert [row["objects"] for row in table] == ["4", "8"]
    assert {"d", "tp_s", "mp_attempts", "objects_rearranged", "pddl_total_s"} <= set(table[0])

    text = result.output
    for title in ("Table II", "Table I", "PDDL baseline", "targets"):
        assert title in text
    assert "(1.67)" in text and "(7.33)" in text  # the paper's d for 4 and 8 objects, beside ours
    for name in ("fig3a_tp_vs_depth.png", "fig3b_motion_vs_depth.png", "fig3c_execution_vs_depth.png",
                 "tp_linear_fit.png"):
        assert (out / name).read_bytes()[:8] == PNG
    for stem in ("table_ii_paper", "table_i", "pddl_comparison"):  # the tables as files too
        assert (out / f"{stem}.md").read_text().startswith("# ") and (out / f"{stem}.csv").stat().st_size > 0

    again = runner.invoke(cli, ["bench", "--objects", "4,8", "--runs", "1", "--profile", "scatter", "--workers", "1", "--out", str(out)],
                          catch_exceptions=False)
    assert again.exit_code == 0, again.output
    assert "0 runs in" in again.output and "(2 resumed)" in again.output
    assert json.loads((out / "runs.json").read_text()) == rows


def test_bad_options_are_input_errors(tmp_path: Path) -> None:
    runner = CliRunner()
    for args in (["--objects", "4,x"], ["--selection", "cheapest"], ["--scheduler", "tcp://x:1"],
                 ["--grasps", "diagonal"], ["--layout", "heap"], ["--profile", "tidy"], ["--idle-retries", "-1"]):
        result = runner.invoke(cli, ["bench", *args, "--out", str(tmp_path)])
        assert result.exit_code == 2, (args, result.output)


def test_runs_the_clock_cut_are_named_after_the_tables() -> None:
    from tmp_idan_cli.cli.commands.bench import clock_note

    assert clock_note([{"mp_cut_by_clock": 0}, {"mp_cut_by_clock": None}, {}]) is None
    note = clock_note([{"mp_cut_by_clock": 3}, {"mp_cut_by_clock": 0}, {"mp_cut_by_clock": 2}])
    assert note is not None and note.startswith("2 of 3 runs") and "(5 in all" in note
