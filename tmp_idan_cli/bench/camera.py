"""Benchmarks: the head camera alone — time per observation, measurement errors, objects seen.

    python -m tmp_idan_cli.bench.camera scenarios/clutter-64.yaml --repeats 20 [--depth-noise 0.002]

Each observation renders a new picture (the simulation steps once between them, so none is served
from the cache) and measures every object in it.  Wall time depends on the machine's load; the
process's CPU time per observation does much less, and is reported beside it.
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
    sim = Simulation(scene)
    try:
        camera = CameraPerception(sim, scene, depth_noise=depth_noise, seed=seed)
        wall, cpu = [], []
        try:
            for _ in range(repeats):
                sim.step()
                w, c = time.perf_counter(), time.process_time()
                camera.observe()
                wall.append(time.perf_counter() - w)
                cpu.append(time.process_time() - c)
            quality = camera.quality()
        finally:
            camera.close()
    finally:
        sim.close()
    return {"scenario": scenario_file, "objects": len(scene.objects), "repeats": repeats,
            "observation_wall_median_s": round(statistics.median(wall), 4),
            "observation_wall_min_s": round(min(wall), 4),
            "observation_cpu_median_s": round(statistics.median(cpu), 4), "perception": quality}


@click.command()
@click.argument("scenario_file", type=click.Path(exists=True, dir_okay=False))
@click.option("--repeats", type=click.IntRange(1), default=20, show_default=True)
@click.option("--depth-noise", type=click.FloatRange(0, 0.05), default=0.0, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
def main(scenario_file: str, repeats: int, depth_noise: float, seed: int) -> None:
    """Time the head camera's observations on SCENARIO and report its errors against the simulator."""
    click.echo(json.dumps(bench_camera(scenario_file, repeats, depth_noise, seed), indent=1))


if __name__ == "__main__":
    main()
