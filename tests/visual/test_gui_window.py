"""``--gui``: a real PyBullet window on a virtual screen (Xvfb), drawn by a process of its own."""

from __future__ import annotations

import json
import multiprocessing
import os
import subprocess
import time
from pathlib import Path
from typing import Iterator

import numpy as np
import pytest
from click.testing import CliRunner
from PIL import Image, ImageGrab

from tmp_idan_cli.cli.main import cli
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario_loader import load_scenario
from tmp_idan_cli.world import baxter_model as bm
from tmp_idan_cli.visual.gui import GuiMirror
from tmp_idan_cli.world.simulation import Simulation

ROOT = Path(__file__).resolve().parents[2]
TARGET_FREE = ROOT / "scenarios" / "target-free.yaml"


@pytest.fixture(scope="module")
def display() -> Iterator[str]:
    """A fresh X server for this module (Debian's xvfb; .ci/run installs it)."""
    read, write = os.pipe()
    server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                              pass_fds=(write,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write)
    with os.fdopen(read) as numbers:
        name = ":" + numbers.readline().strip()
    saved = os.environ.get("DISPLAY")
    os.environ["DISPLAY"] = name
    yield name
    if saved is None:
        del os.environ["DISPLAY"]
    else:
        os.environ["DISPLAY"] = saved
    server.terminate()
    server.wait(timeout=10)


def screen(name: str, timeout_s: float = 30.0) -> np.ndarray:
    """The screen once it stops changing: the last frame's pixels reach the X server a moment after."""
    def grab() -> np.ndarray:
        return np.asarray(ImageGrab.grab(xdisplay=name).convert("RGB")).astype(int)

    deadline, last = time.monotonic() + timeout_s, grab()
    while True:
        time.sleep(0.5)
        now = grab()
        if np.array_equal(now, last) or time.monotonic() > deadline:
            return now
        last = now


def wait_for(done, timeout_s: float = 120.0) -> None:  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + timeout_s
    while not done():
        assert time.monotonic() < deadline, "the window did not catch up"
        time.sleep(0.05)


def test_the_window_opens_beside_the_run_and_follows_the_arm(display: str) -> None:
    sim = Simulation(load_scenario(str(TARGET_FREE)).scenario, window=GuiMirror)
    window = sim.window
    assert window is not None and window.process.is_alive()
    wait_for(lambda: window.shown.value == window.written.value)  # opened, drew the settled scene
    before = screen(display)
    assert len(np.unique(before.reshape(-1, 3), axis=0)) > 50  # a rendered scene, not an empty screen
    home = bm.home(Arm.LEFT)
    sim.execute_path(Arm.LEFT, [(home[0] + 0.6, home[1] - 0.4, *home[2:])])
    assert window.written.value > 1  # the simulation handed it poses as it stepped, without waiting
    wait_for(lambda: window.shown.value == window.written.value)
    after = screen(display)
    moved = (np.abs(after - before).max(axis=2) > 30).mean()
    assert 0.001 < moved < 0.2  # the arm moved on screen; the camera and the table did not
    sim.close()
    assert window.shown.value == window.written.value  # the last poses were drawn before closing
    assert not window.process.is_alive()
    assert window.frames.value >= 2


def test_plan_with_the_window_makes_the_same_plan_and_leaves_no_process(display: str) -> None:
    reports = []
    for flags in ([], ["--gui"]):
        result = CliRunner().invoke(cli, ["plan", str(TARGET_FREE), "--json", *flags], catch_exceptions=False)
        assert result.exit_code == 0, result.output
        reports.append(json.loads(result.stdout))
    plain, shown = reports
    assert shown["status"] == plain["status"] == "solved"
    assert shown["moved"] == plain["moved"]
    assert shown["final_scene"]["positions"] == plain["final_scene"]["positions"]  # the window never touches physics
    assert multiprocessing.active_children() == []


def test_a_screenshot_of_the_window_is_framed_on_table_and_robot(display: str, tmp_path: Path) -> None:
    sim = Simulation(load_scenario(str(TARGET_FREE)).scenario, window=GuiMirror)
    window = sim.window
    assert window is not None
    wait_for(lambda: window.shown.value == window.written.value)
    pixels = screen(display)
    sim.close()
    Image.fromarray(pixels.astype(np.uint8)).save(tmp_path / "window.png")
    # the window is 1024x768 at the screen's corner; PyBullet's side panels would be dark-grey boxes
    view = pixels[:768, :1024]
    table = (np.abs(view - np.array([166, 134, 97])).max(axis=2) < 40).mean()  # the table's brown top
    robot = (np.abs(view - np.array([180, 180, 182])).max(axis=2) < 40).mean()  # Baxter's light grey
    assert table > 0.02 and robot > 0.02, (table, robot)
