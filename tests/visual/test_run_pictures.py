"""``plan --snapshots/--record``: PNGs per graph, videos whose frames change, the simulation's frame hook."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario_loader import load_scenario
from tmp_idan_cli.visual.frames import TARGET_MARK
from tmp_idan_cli.visual.recorder import FRAME_EVERY_STEPS, VideoRecorder
from tmp_idan_cli.visual.snapshots import HEIGHT, WIDTH, snapshot_names
from tmp_idan_cli.world import baxter_model as bm
from tmp_idan_cli.world.simulation import Simulation

ROOT = Path(__file__).resolve().parents[2]


def has_colour(image: Image.Image, rgb: tuple[int, int, int], tolerance: int = 12) -> bool:
    pixels = np.asarray(image.convert("RGB")).astype(int)
    return bool((np.abs(pixels - np.array(rgb)).max(axis=2) <= tolerance).any())


def test_one_snapshot_per_graph_and_one_at_the_end(blocked_run) -> None:
    depth = blocked_run.run["depth"]
    assert depth == 4
    names = sorted(p.name for p in blocked_run.snapshots.iterdir())
    assert names == sorted(snapshot_names(depth)) == sorted(["G0.png", "G1.png", "G2.png", "G3.png", "final.png"])
    images = {n: Image.open(blocked_run.snapshots / n) for n in names}
    for name, image in images.items():
        assert image.format == "PNG" and image.width == WIDTH + HEIGHT  # perspective + top-down beside it
        assert has_colour(image, TARGET_MARK), f"{name}: target not ringed"
    moved = [m["object"] for m in blocked_run.run["moved"]][:3]
    assert len(moved) == 3
    from tmp_idan_cli.visual.frames import NEXT_MARK

    for i in range(3):  # the graphs that stored an object mark it; the last one only takes the target
        assert has_colour(images[f"G{i}.png"], NEXT_MARK), f"G{i}: moved object not marked"
    assert not has_colour(images["G3.png"], NEXT_MARK)
    # the scene changes between graphs: an object left for storage each time
    a, b = (np.asarray(images[n].convert("RGB")).astype(int) for n in ("G0.png", "G1.png"))
    assert np.abs(a - b).mean() > 0.05


@pytest.fixture(scope="module")
def sim():
    simulation = Simulation(load_scenario(str(ROOT / "scenarios" / "target-free.yaml")).scenario)
    yield simulation
    simulation.close()


def test_the_frame_hook_fires_every_n_steps_and_can_be_removed(sim) -> None:
    calls: list[str] = []
    every_10, every_4 = (lambda: calls.append("10")), (lambda: calls.append("4"))
    sim.add_step_hook(10, every_10)
    sim.step(35)
    assert calls == ["10"] * 3
    sim.add_step_hook(4, every_4)
    sim.step(5)  # 40 steps: the fourth call of the first, the first of the second
    assert calls.count("10") == 4 and calls.count("4") == 1
    sim.remove_step_hook(every_10)
    sim.remove_step_hook(every_4)
    sim.step(30)
    assert len(calls) == 5


def _move_arm(sim) -> None:
    home = bm.home(Arm.LEFT)
    raised = (home[0] + 0.6, home[1] - 0.3, *home[2:])
    sim.execute_path(Arm.LEFT, [raised, home])


@pytest.mark.parametrize("suffix", [".mp4", ".gif"])
def test_a_recording_has_frames_at_a_fixed_simulated_rate_that_change(sim, tmp_path: Path, suffix: str) -> None:
    import imageio.v2 as imageio

    path = tmp_path / f"run{suffix}"
    recorder = VideoRecorder(path)
    recorder.start(sim)
    start = sim.sim_time
    _move_arm(sim)
    steps = round((sim.sim_time - start) * 240)
    recorder.finish(True)
    assert recorder.frames == 1 + steps // FRAME_EVERY_STEPS + 1  # first, one per 48 steps, last
    assert path.exists() and not list(tmp_path.glob(".*part*"))
    frames = [np.asarray(f)[..., :3].astype(int) for f in imageio.mimread(path, memtest=False)]
    assert len(frames) == recorder.frames
    differences = [np.abs(frames[k] - frames[0]).mean() for k in range(1, len(frames))]
    assert max(differences) > 1.0  # the arm moved on screen


def test_an_aborted_recording_leaves_no_file(sim, tmp_path: Path) -> None:
    path = tmp_path / "run.mp4"
    recorder = VideoRecorder(path)
    recorder.start(sim)
    sim.step(100)
    recorder.abort()
    assert list(tmp_path.iterdir()) == [] and sim._step_hooks == []
