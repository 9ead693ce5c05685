"""World backend: ``tmp-idan bench-motion``'s work: blocked queries planned on real Baxter worlds.

One planning world per scene (packed, shelf, scatter); its queries (``blocked_queries``) are
planned one at a time, each with its own fixed seed, under the scenario default's 1 s bound and
check budget. The summary gives the median, p95, share solved, checks per query and time per check.
"""

from __future__ import annotations

import math
import statistics
import time
from dataclasses import asdict, dataclass
from typing import Any, Callable, Sequence

from tmp_idan_cli.motion.planner import plan_motion
from tmp_idan_cli.motion.planners import DEFAULT_PLANNER
from tmp_idan_cli.world.bench_scenes import SCENE_KINDS, add_board, bench_scene
from tmp_idan_cli.world.blocked_queries import QUERY_KINDS, BlockedQuery, draw_queries, query_state
from tmp_idan_cli.world.planning_world import PlanningWorld

DEFAULT_QUERIES = 60
TIME_LIMIT_S = 1.0


@dataclass(frozen=True)
class QueryRecord:
    """How one blocked query went."""

    scene: str
    kind: str
    arm: str
    seed: int
    solved: bool
    time_s: float
    checks: int
    planner: str
    path_length: float | None
    hit_time_limit: bool


def percentile(values: Sequence[float], q: float) -> float:
    """The ``q``-quantile by nearest rank (p95 of 60 values is the 57th smallest)."""
    ordered = sorted(values)
    if not ordered:
        return math.nan
    return ordered[max(0, math.ceil(q * len(ordered)) - 1)]


@dataclass(frozen=True)
class BenchSummary:
    planner: str
    records: tuple[QueryRecord, ...]
    draw_s: float

    @property
    def solved(self) -> int:
        return sum(r.solved and r.time_s <= TIME_LIMIT_S for r in self.records)

    def stats(self, records: Sequence[QueryRecord] | None = None) -> dict[str, Any]:
        rs = list(self.records if records is None else records)
        times = [r.time_s for r in rs]
        checks = [r.checks for r in rs]
        return {
            "queries": len(rs),
            "solved": sum(r.solved and r.time_s <= TIME_LIMIT_S for r in rs),
            "median_s": statistics.median(times) if rs else math.nan,
            "p95_s": percentile(times, 0.95),
            "max_s": max(times) if rs else math.nan,
            "solved_share": (sum(r.solved and r.time_s <= TIME_LIMIT_S for r in rs) / len(rs)) if rs else math.nan,
            "median_checks": statistics.median(checks) if rs else math.nan,
            "mean_checks": statistics.fmean(checks) if rs else math.nan,
            "time_per_check_us": 1e6 * sum(times) / sum(checks) if sum(checks) else math.nan,
        }

    def to_json(self) -> dict[str, Any]:
        out = self.stats()
        out["planner"] = self.planner
        out["time_limit_s"] = TIME_LIMIT_S
        out["draw_s"] = self.draw_s
        out["by_scene"] = {s: self.stats([r for r in self.records if r.scene == s]) for s in SCENE_KINDS}
        out["by_kind"] = {k: self.stats([r for r in self.records if r.kind == k]) for k in QUERY_KINDS}
        out["records"] = [asdict(r) for r in self.records]
        return out


def run_bench(
    *,
    queries: int = DEFAULT_QUERIES,
    planner: str = DEFAULT_PLANNER,
    scenes: Sequence[str] = SCENE_KINDS,
    scene_seed: int = 0,
    on_drawn: Callable[[int], None] | None = None,
    on_query: Callable[[QueryRecord], None] | None = None,
) -> BenchSummary:
    """Draw ``queries`` blocked queries spread over ``scenes`` and the query kinds; plan each."""
    # One more per kind than an even share: some kinds are rare in some scenes (see draw_queries).
    per_kind = math.ceil(queries / (len(scenes) * len(QUERY_KINDS))) + 2
    t0 = time.perf_counter()
    worlds: list[tuple[PlanningWorld, list[BlockedQuery]]] = []
    try:
        for name in scenes:
            scene = bench_scene(name, scene_seed)
            world = PlanningWorld(scene.spec)
            if scene.board is not None:
                add_board(world, scene.board)
            drawn = draw_queries(world, name, scene.spec.table.height, shelf=scene.board is not None,
                                 per_kind=per_kind, first_seed=sum(len(q) for _, q in worlds))
            worlds.append((world, drawn))
        worlds = _trimmed(worlds, queries)
        draw_s = time.perf_counter() - t0
        if on_drawn is not None:
            on_drawn(sum(len(q) for _, q in worlds))
        records: list[QueryRecord] = []
        for world, drawn in worlds:
            for query in drawn:
                records.append(plan_query(world, query, planner))
                if on_query is not None:
                    on_query(records[-1])
        return BenchSummary(planner, tuple(records), draw_s)
    finally:
        for world, _ in worlds:
            world.close()


def _trimmed(worlds: list[tuple[PlanningWorld, list[BlockedQuery]]],
             wanted: int) -> list[tuple[PlanningWorld, list[BlockedQuery]]]:
    """At most ``wanted`` queries, taken evenly: the first of every (scene, kind), then the second..."""
    ranked = []
    for w, (_, drawn) in enumerate(worlds):
        seen: dict[str, int] = {}
        for query in drawn:
            seen[query.kind] = seen.get(query.kind, -1) + 1
            ranked.append((seen[query.kind], w, QUERY_KINDS.index(query.kind), query.seed))
    keep = {seed for *_, seed in sorted(ranked)[:wanted]}
    return [(world, [q for q in drawn if q.seed in keep]) for world, drawn in worlds]


def plan_query(world: PlanningWorld, query: BlockedQuery, planner: str) -> QueryRecord:
    with query_state(world, query):
        space = world.space(query.arm, query.ignored)
        result = plan_motion(space, query.start, query.goal, planner=planner, time_limit_s=TIME_LIMIT_S,
                             seed=query.seed)
    return QueryRecord(query.scene, query.kind, query.arm.value, query.seed, result.solved, result.time_s,
                       result.validity_checks, result.planner, result.path_length, result.hit_time_limit)

