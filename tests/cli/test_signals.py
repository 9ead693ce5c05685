"""Ctrl-C (SIGINT) and SIGTERM on ``plan``, ``trace`` and ``bench``: exit 130 / 143 long before the run
would have ended, with the partial report (plan, trace) or every finished row kept (bench).

Each command runs as a real process on a pseudo-terminal, so that rich draws its live progress as
a user sees it; the signal is sent once that output shows the run is under way (a motion attempt,
a chosen state, a finished bench row), so it lands mid-run.  clutter-64 is used because the
smaller tables finish before a signal could arrive: stopped early, each run takes a few seconds.

How quickly a run stops (the README's "within 2 s", about 0.4-0.9 s idle here) is measured by
``python -m tmp_idan_cli.bench.interrupts``, not here: on a loaded CI host the same stop took 2.6 s.
``HANG_GUARD_S`` only tells a stop from a run that went on regardless (clutter-64 runs 20 s and more).
"""

from __future__ import annotations

import json
import signal
from pathlib import Path

import pytest

from tmp_idan_cli.bench.interrupts import UNDER_WAY, run_until

ROOT = Path(__file__).resolve().parents[2]
HANG_GUARD_S = 10.0
STATUS = {signal.SIGINT: 130, signal.SIGTERM: 143}


@pytest.mark.alone
@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_plan_prints_the_partial_report(signum: int) -> None:
    status, output, took = run_until(["plan", "scenarios/clutter-64.yaml"], UNDER_WAY, signum, ROOT)
    assert status == STATUS[signum], output[-2000:]
    assert took <= HANG_GUARD_S
    assert "stopping after the current motion query" in output
    assert "interrupted" in output and "simulator:" in output  # the summary, from where it stopped
    assert "Traceback" not in output


@pytest.mark.alone
@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_trace_and_plan_json_print_the_partial_report(signum: int) -> None:
    # --json prints nothing on stdout until the end: the signal goes once the progress line counts
    # a motion attempt (the simulator has started; a fixed delay would race)
    status, output, took = run_until(["trace", "scenarios/clutter-64.yaml"], r"chosen ", signum, ROOT)
    assert status == STATUS[signum] and took <= HANG_GUARD_S, output[-2000:]
    assert "Traceback" not in output
    # --json: one report with the interrupted status, parsed from everything after the notice
    status, output, took = run_until(["plan", "scenarios/clutter-64.yaml", "--json"], UNDER_WAY,
                                     signum, ROOT)
    assert status == STATUS[signum] and took <= HANG_GUARD_S, output[-2000:]
    report = json.loads(output[output.index("{"):output.rindex("}") + 1])
    assert report["status"] == "interrupted" and report["events"]


@pytest.mark.alone
@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_bench_stops_its_workers_and_keeps_finished_rows(signum: int, tmp_path: Path) -> None:
    out = tmp_path / "bench"
    status, output, took = run_until(["bench", "--profile", "scatter", "--objects", "4,64", "--runs", "1", "--no-pddl",
                                      "--out", str(out)],
                                     r"4 objects, run 0", signum, ROOT)
    assert status == STATUS[signum], output[-2000:]
    assert took <= HANG_GUARD_S
    assert "finished runs are kept" in output and "Traceback" not in output
    rows = json.loads((out / "runs.json").read_text())
    assert [(r["objects"], r["run"]) for r in rows] == [(4, 0)]


def test_the_stopping_notice_imports_nothing(capfd: pytest.CaptureFixture[str]) -> None:
    # A signal may land inside an import (pybullet's of numpy, at start-up); a handler that imports
    # breaks that import's lock (CI saw "numpy._core.multiarray failed to import", exit 3).
    import sys

    from tmp_idan_cli.cli.interrupts import stopping_notice

    before = set(sys.modules)
    stopping_notice()
    assert set(sys.modules) == before
    assert "stopping after the current motion query" in capfd.readouterr().err
