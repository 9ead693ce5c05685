"""Motion planner: a joint-space test world with a costed check, and ``measure`` over it.

``BoxWorld`` stands in for the PyBullet world where planning time is concerned: a box of joint
limits, a wall across joint 0 with a window in joints 1 and 2 (the narrow passage) and a few
blocks, and a busy-wait per check that imitates a Baxter collision check (60 us by default: PyBullet's
contact query near the home pose; a whole check at random configurations costs more, see
``motion/planner.py``).
Run ``python -m tmp_idan_cli.motion.benchmark`` for a short measurement.
"""

from __future__ import annotations

import argparse
import random
import statistics
import time
from dataclasses import dataclass, field
from typing import Any, Sequence

from tmp_idan_cli.motion.planners import DEFAULT_PLANNER
from tmp_idan_cli.motion.protocol import ConfigurationSpace
from tmp_idan_cli.robot.baxter import ARM_LOWER, ARM_UPPER

Box = tuple[tuple[float, float], ...]  # one (low, high) interval per constrained joint


@dataclass
class BoxWorld:
    """An n-joint box with axis-aligned blocked regions; ``blocks`` constrain the first joints.

    A configuration is invalid inside any block: a block of k intervals constrains joints
    0..k-1 and spans the others entirely. ``check_cost_s`` busy-waits per check.
    """

    lower: tuple[float, ...]
    upper: tuple[float, ...]
    blocks: tuple[Box, ...] = ()
    check_cost_s: float = 0.0
    resolution: float | None = None
    checks: int = field(default=0, init=False)

    def is_valid(self, q: Sequence[float]) -> bool:
        self.checks += 1
        if self.check_cost_s:
            end = time.perf_counter() + self.check_cost_s
            while time.perf_counter() < end:
                pass
        for block in self.blocks:
            if all(lo < q[i] < hi for i, (lo, hi) in enumerate(block)):
                return False
        return True


def wall_with_window(
    lower: Sequence[float],
    upper: Sequence[float],
    thickness: float,
    window: tuple[float, float, float, float],
) -> tuple[Box, ...]:
    """Blocks forming a wall ``|q0| < thickness/2`` with a window ``q1 in (a,b), q2 in (c,d)``."""
    a, b, c, d = window
    t = thickness / 2
    full1, full2 = (lower[1] - 1, upper[1] + 1), (lower[2] - 1, upper[2] + 1)
    return (
        ((-t, t), (full1[0], a), full2),
        ((-t, t), (b, full1[1]), full2),
        ((-t, t), (a, b), (full2[0], c)),
        ((-t, t), (a, b), (d, full2[1])),
    )


def arm_world(check_cost_s: float = 60e-6, window: float = 1.0) -> BoxWorld:
    """A 7-D Baxter-arm-sized world: a wall across s0 with a ``window``-wide opening, two blocks."""
    lo, hi = ARM_LOWER, ARM_UPPER
    blocks = wall_with_window(lo, hi, 0.3, (-0.5, -0.5 + window, -window / 2, window / 2))
    blocks += (
        ((0.6, 1.2), (-1.5, -0.3), (-1.0, 1.0), (0.5, 1.8)),
        ((-1.2, -0.6), (-0.5, 0.6), (-2.0, 0.0)),
    )
    return BoxWorld(lo, hi, blocks, check_cost_s)


def random_valid(world: BoxWorld, rng: random.Random, side: float) -> tuple[float, ...]:
    """A valid configuration with joint 0 on the given side of the wall (sign of ``side``)."""
    while True:
        q = [rng.uniform(lo, hi) for lo, hi in zip(world.lower, world.upper)]
        q[0] = side * rng.uniform(0.25, world.upper[0] - 0.05)
        cost, world.check_cost_s = world.check_cost_s, 0.0
        ok = world.is_valid(q)
        world.check_cost_s = cost
        if ok:
            return tuple(q)


def query_pair(world: BoxWorld, rng: random.Random, kind: str) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """``cross``: start and goal on either side of the wall (the window must be found);
    ``near``: a goal within 0.6 rad per joint of the start, like a move to a pre-grasp."""
    if kind == "cross":
        return random_valid(world, rng, -1.0), random_valid(world, rng, 1.0)
    if kind != "near":
        raise ValueError(f"unknown query kind {kind!r}: cross or near")
    start = random_valid(world, rng, rng.choice((-1.0, 1.0)))
    while True:
        goal = tuple(
            min(hi, max(lo, v + rng.uniform(-0.6, 0.6))) for v, lo, hi in zip(start, world.lower, world.upper)
        )
        cost, world.check_cost_s = world.check_cost_s, 0.0
        ok = world.is_valid(goal)
        world.check_cost_s = cost
        if ok:
            return start, goal


@dataclass(frozen=True)
class Measurement:
    """The summary of one batch of queries."""

    planner: str
    kind: str
    queries: int
    solved: int
    median_time_s: float
    max_time_s: float
    checks_per_s: float
    median_checks: float
    median_length: float | None
    time_limited: int  # queries the wall clock ended instead of the check budget
    direct: int  # queries solved by the straight line

    def __str__(self) -> str:
        length = f"{self.median_length:.2f} rad" if self.median_length is not None else "-"
        return (
            f"{self.planner} ({self.kind}): {self.solved}/{self.queries} solved, "
            f"median {self.median_time_s * 1e3:.0f} ms (max {self.max_time_s * 1e3:.0f} ms), "
            f"{self.checks_per_s:,.0f} checks/s, "
            f"median {self.median_checks:.0f} checks, median path {length}, "
            f"{self.direct} direct, {self.time_limited} ended by the clock"
        )


def measure_queries(
    space: ConfigurationSpace,
    pairs: Sequence[tuple[Sequence[float], Sequence[float]]],
    planner: str = DEFAULT_PLANNER,
    *,
    kind: str = "given",
    **plan_kwargs: Any,
) -> Measurement:
    """Plan each (start, goal) of ``pairs`` in any space (query k gets seed k) and summarize.

    Works as well on the PyBullet world's arm space as on the doubles here.
    """
    from tmp_idan_cli.motion.planner import DIRECT, plan_motion

    results = [
        plan_motion(space, a, b, planner=planner, seed=k, **plan_kwargs) for k, (a, b) in enumerate(pairs)
    ]
    times = [r.time_s for r in results]
    lengths = [r.path_length for r in results if r.solved and r.path_length is not None]
    return Measurement(
        planner=planner,
        kind=kind,
        queries=len(results),
        solved=sum(r.solved for r in results),
        median_time_s=statistics.median(times),
        max_time_s=max(times),
        checks_per_s=sum(r.validity_checks for r in results) / sum(times),
        median_checks=statistics.median(r.validity_checks for r in results),
        median_length=statistics.median(lengths) if lengths else None,
        time_limited=sum(r.hit_time_limit for r in results),
        direct=sum(r.planner == DIRECT for r in results),
    )


def measure(
    planner: str = DEFAULT_PLANNER,
    queries: int = 10,
    *,
    check_cost_s: float = 60e-6,
    time_limit_s: float = 1.0,
    max_checks: int | None = None,
    seed: int = 0,
    kind: str = "cross",
) -> Measurement:
    """Plan ``queries`` random queries of ``kind`` (see ``query_pair``) in ``arm_world``."""
    world = arm_world(check_cost_s)
    rng = random.Random(seed)
    pairs = [query_pair(world, rng, kind) for _ in range(queries)]
    return measure_queries(world, pairs, planner, kind=kind, time_limit_s=time_limit_s, max_checks=max_checks)


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("planners", nargs="*", default=[DEFAULT_PLANNER])
    parser.add_argument("--queries", type=int, default=10)
    parser.add_argument("--check-us", type=float, default=60.0)
    parser.add_argument("--time-limit", type=float, default=1.0)
    parser.add_argument("--max-checks", type=int, default=None)
    parser.add_argument("--kind", choices=("cross", "near"), default="cross")
    args = parser.parse_args(argv)
    for name in args.planners:
        print(measure(name, args.queries, check_cost_s=args.check_us * 1e-6,
                      time_limit_s=args.time_limit, max_checks=args.max_checks, kind=args.kind), flush=True)


if __name__ == "__main__":
    main()
