"""Benchmarks: how quickly Ctrl-C (or SIGTERM) stops a ``plan`` run mid-way.

    python -m tmp_idan_cli.bench.interrupts [--scenario scenarios/clutter-64.yaml] [--runs 5] [--signal SIGTERM]

Each run starts ``tmp-idan plan`` as a real process on a pseudo-terminal (so rich draws the
progress line a user sees), sends the signal once that line counts a motion attempt (the
simulator has started and the run is under way) and reports the seconds from the signal to the
process's exit: the stop after the current motion query, the report, the simulator's close.
"""

from __future__ import annotations

import json
import os
import pty
import re
import select
import signal
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import click

TMP_IDAN = [sys.executable, "-c", "from tmp_idan_cli.cli.main import main; main()"]
UNDER_WAY = r"[1-9]\d* motion attempts"  # the progress line, once a motion query has run
_ANSI = re.compile(r"\x1b\[[0-9;?]*[A-Za-z]")


def plain(output: bytes) -> str:
    return _ANSI.sub("", output.decode("utf-8", "replace"))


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
    if sent_at is None:
        raise RuntimeError(f"never saw {ready!r}; output:\n{plain(output)[-2000:]}")
    return status, plain(output), time.monotonic() - sent_at


def bench_interrupts(scenario_file: str, runs: int, signum: int) -> dict[str, Any]:
    stops, statuses = [], []
    for _ in range(runs):
        status, _, took = run_until(["plan", scenario_file], UNDER_WAY, signum, Path.cwd())
        stops.append(took)
        statuses.append(status)
    return {"scenario": scenario_file, "signal": signal.Signals(signum).name, "runs": runs,
            "exit_statuses": sorted(set(statuses)),
            "stop_median_s": round(statistics.median(stops), 3), "stop_max_s": round(max(stops), 3),
            "load_average_1min": round(os.getloadavg()[0], 2)}


@click.command()
@click.option("--scenario", "scenario_file", type=click.Path(exists=True, dir_okay=False),
              default="scenarios/clutter-64.yaml", show_default=True,
              help="A table large enough that the run is still going when the signal lands.")
@click.option("--runs", type=click.IntRange(1), default=5, show_default=True)
@click.option("--signal", "signal_name", type=click.Choice(["SIGINT", "SIGTERM"]), default="SIGINT", show_default=True)
def main(scenario_file: str, runs: int, signal_name: str) -> None:
    """Time, over RUNS runs, how long ``plan SCENARIO`` takes to exit after the signal."""
    click.echo(json.dumps(bench_interrupts(scenario_file, runs, signal.Signals[signal_name]), indent=1))


if __name__ == "__main__":
    main()
