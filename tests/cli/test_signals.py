"""Ctrl-C (SIGINT) and SIGTERM on ``plan``, ``trace`` and ``bench``: exit 130 / 143 within 2 s, with the
partial report (plan, trace) or every finished row kept (bench).

Each command runs as a real process on a pseudo-terminal, so that rich draws its live progress as
a user sees it; the signal is sent once that output shows the run is under way (a motion attempt,
a chosen state, a finished bench row), so it lands mid-run.  clutter-64 is used because the
smaller tables finish before a signal could arrive: stopped early, each run takes a few seconds.
"""

from __future__ import annotations

import json
import os
import pty
import re
import select
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
TMP_IDAN = [sys.executable, "-c", "from tmp_idan_cli.cli.main import main; main()"]
STOPPED_WITHIN_S = 2.0
STATUS = {signal.SIGINT: 130, signal.SIGTERM: 143}
ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]")


def plain(output: bytes) -> str:
    return ANSI.sub("", output.decode("utf-8", "replace"))


def run_until(args: list[str], ready: str, signum: int, cwd: Path, timeout_s: float = 120) -> tuple[int, str, float]:
    """Start ``tmp-idan ARGS`` on a pty, send ``signum`` once ``ready`` (a regex) is printed.

    Returns (exit status, everything printed, seconds from the signal to the exit).
    """
    leader, follower = pty.openpty()
    env = {**os.environ, "PYTHONUNBUFFERED": "1", "COLUMNS": "200"}
    # SIGINT back to its default in the child: a runner started in the background (nohup, `&`)
    # ignores it, and Python then never turns Ctrl-C into KeyboardInterrupt
    process = subprocess.Popen(TMP_IDAN + args, stdin=follower, stdout=follower, stderr=follower, cwd=cwd, env=env,
                               preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    os.close(follower)
    output, sent_at = b"", None
    deadline = time.monotonic() + timeout_s
    try:
        while time.monotonic() < deadline:
            readable, _, _ = select.select([leader], [], [], 0.1)
            if readable:
                try:
                    chunk = os.read(leader, 65536)
                except OSError:  # the pty closes when the process ends
                    chunk = b""
                if not chunk and process.poll() is not None:
                    break
                output += chunk
            elif process.poll() is not None:
                break
            if sent_at is None and re.search(ready, plain(output)):
                process.send_signal(signum)
                sent_at = time.monotonic()
        status = process.wait(timeout=max(1.0, deadline - time.monotonic()))
    finally:
        if process.poll() is None:
            process.kill()
        os.close(leader)
    assert sent_at is not None, f"never saw {ready!r}; output:\n{plain(output)[-2000:]}"
    return status, plain(output), time.monotonic() - sent_at


@pytest.mark.alone
@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_plan_prints_the_partial_report(signum: int) -> None:
    status, output, took = run_until(["plan", "scenarios/clutter-64.yaml"], r"[1-9]\d* motion attempts", signum, ROOT)
    assert status == STATUS[signum], output[-2000:]
    assert took <= STOPPED_WITHIN_S
    assert "stopping after the current motion query" in output
    assert "interrupted" in output and "simulator:" in output  # the summary, from where it stopped
    assert "Traceback" not in output


@pytest.mark.alone
@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM], ids=["SIGINT", "SIGTERM"])
def test_trace_and_plan_json_print_the_partial_report(signum: int) -> None:
    # --json prints nothing until the end: the signal goes after the simulator's start (a fixed
    # delay would race), so trace first shows its events, then the same run is checked with --json
    status, output, took = run_until(["trace", "scenarios/clutter-64.yaml"], r"chosen ", signum, ROOT)
    assert status == STATUS[signum] and took <= STOPPED_WITHIN_S, output[-2000:]
    assert "Traceback" not in output
    # --json: one report with the interrupted status, parsed from everything after the notice
    status, output, took = run_until(["plan", "scenarios/clutter-64.yaml", "--json"], r"motion attempts",
                                     signum, ROOT)
    assert status == STATUS[signum] and took <= STOPPED_WITHIN_S, output[-2000:]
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
    assert took <= STOPPED_WITHIN_S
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
