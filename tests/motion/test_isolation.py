"""The motion layer in a fresh interpreter: OMPL loaded lazily, a clean exit, Ctrl-C mid-search."""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent


def run(code: str) -> subprocess.CompletedProcess[str]:
    prelude = f"import sys; sys.path[:0] = [{str(ROOT)!r}, {str(HERE)!r}]\n"
    return subprocess.run(
        [sys.executable, "-c", prelude + textwrap.dedent(code)], capture_output=True, text=True, timeout=120,
        # a runner started in the background ignores SIGINT, and the child would inherit that
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )


def test_importing_the_motion_api_does_not_import_ompl() -> None:
    proc = run(
        """
        import tmp_idan_cli.motion.planner, tmp_idan_cli.motion.planners, tmp_idan_cli.motion.path_check
        import tmp_idan_cli.motion.protocol, tmp_idan_cli.motion.result, tmp_idan_cli.motion.benchmark
        print(sorted(m for m in sys.modules if m.split('.')[0] == 'ompl'))
        """
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "[]"


def test_planning_then_exiting_is_silent() -> None:
    proc = run(
        """
        from worlds import ARM_GOAL, ARM_START, arm, gap_wall
        from tmp_idan_cli.motion.planner import plan_motion
        results = [plan_motion(arm(), ARM_START, ARM_GOAL, max_checks=40_000, time_limit_s=60.0, planner=p)
                   for p in ("RRTConnect", "PRM", "BITstar")]
        # The budget ends this one:
        results.append(plan_motion(gap_wall(), (0.1, 0.1), (0.9, 0.3), max_checks=40, time_limit_s=60.0))
        print([r.status.value for r in results])
        """
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "['solved', 'solved', 'solved', 'no_path']"
    assert proc.stderr == ""  # no OMPL log lines, no "nanobind: leaked instances"


def test_ctrl_c_during_the_search_raises_keyboard_interrupt_after_solve_returns() -> None:
    proc = run(
        """
        import os, signal
        from worlds import ARM_GOAL, ARM_START, arm_narrow
        from tmp_idan_cli.motion.planner import plan_motion

        world = arm_narrow()
        base = world.is_valid
        def is_valid(q):
            if world.checks == 1_000:
                os.kill(os.getpid(), signal.SIGINT)
            return base(q)
        world.is_valid = is_valid
        try:
            plan_motion(world, ARM_START, ARM_GOAL, max_checks=1_000_000, time_limit_s=60.0)
        except KeyboardInterrupt:
            print("interrupted after", world.checks)
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
        """
    )
    assert proc.returncode == 0, proc.stderr
    checks = int(proc.stdout.split()[-1])
    assert 1_000 <= checks <= 1_010
    assert proc.stderr == ""


def test_the_same_seed_gives_the_same_path_in_another_process() -> None:
    code = """
        from worlds import ARM_GOAL, ARM_START, arm
        from tmp_idan_cli.motion.planner import plan_motion
        r = plan_motion(arm(), ARM_START, ARM_GOAL, max_checks=40_000, time_limit_s=60.0, seed=3)
        print(r.status.value, r.validity_checks, hash(r.path))
        """
    first, second = run(code), run(code)
    assert first.returncode == 0, first.stderr
    assert first.stdout == second.stdout
    assert first.stdout.startswith("solved ")
