"""Benchmarks: the camera alone — time per observation, measurement errors, objects seen.

    python -m tmp_idan_cli.bench.camera scenarios/clutter-64.yaml --repeats 20 [--depth-noise 0.002]

Each observation renders a new picture (the simulation steps once between them, so none is served
from the cache) and measures every object in it.  Wall time depends on the machine's load; the
process's CPU time per observation does much less, and is reported beside it.  Under a shelf
board an observation is both wrist cameras' looks: the arms' motions (planned and executed) and
two pictures; the pictures' own time is reported apart.
"""

from __future__ import annotations

import json
import statistics
import time
from typing import Any

import click


def bench_camera(scenario_file: str, repeats: int, depth_noise: float, seed: int) -> dict[str, Any]:
    from tmp_idan_cli.perception.camera_perception import CameraPerception
    from tmp_idan_cli.schema.scenario_loader import load_scenario
    from tmp_idan_cli.world.simulation import Simulation

    scene = load_scenario(scenario_file).scenario
    if scene.shelf_board is not None:  # the wrist cameras need the arms: the whole TMP interface
        from tmp_idan_cli.perception.protocol import PerceptionSettings
        from tmp_idan_cli.tmp_interface.interface import TmpInterface

        with TmpInterface(scene, perception=PerceptionSettings("camera", depth_noise, seed)) as tmpi:
            wall, cpu = _time_observations(tmpi.sim, tmpi.perception, repeats)
            quality = tmpi.perception.quality()
            pictures = tmpi.perception.picture_cpu_s
    else:
        sim = Simulation(scene)
        try:
            camera = CameraPerception(sim, scene, depth_noise=depth_noise, seed=seed)
            try:
                wall, cpu = _time_observations(sim, camera, repeats)
                quality = camera.quality()
                pictures: list[float] = []
            finally:
                camera.close()
        finally:
            sim.close()
    extra = {"hand_picture_cpu_median_s": round(statistics.median(pictures), 4)} if pictures else {}
    return {"scenario": scenario_file, "objects": len(scene.objects), "repeats": repeats,
            "observation_wall_median_s": round(statistics.median(wall), 4),
            "observation_wall_min_s": round(min(wall), 4),
            "observation_cpu_median_s": round(statistics.median(cpu), 4), **extra, "perception": quality}


def _time_observations(sim: Any, camera: Any, repeats: int) -> tuple[list[float], list[float]]:
    wall, cpu = [], []
    for _ in range(repeats):
        sim.step()
        w, c = time.perf_counter(), time.process_time()
        camera.observe()
        wall.append(time.perf_counter() - w)
        cpu.append(time.process_time() - c)
    return wall, cpu


@click.command()
@click.argument("scenario_file", type=click.Path(exists=True, dir_okay=False))
@click.option("--repeats", type=click.IntRange(1), default=20, show_default=True)
@click.option("--depth-noise", type=click.FloatRange(0, 0.05), default=0.0, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
def main(scenario_file: str, repeats: int, depth_noise: float, seed: int) -> None:
    """Time the camera's observations on SCENARIO and report its errors against the simulator."""
    click.echo(json.dumps(bench_camera(scenario_file, repeats, depth_noise, seed), indent=1))


if __name__ == "__main__":
    main()
