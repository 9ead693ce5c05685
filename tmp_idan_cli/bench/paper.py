"""Benchmarks: the paper's published figures (TMP-IDAN, Tables I and II), to print beside ours.

Measured on an i7-8700 (12 threads) with CoppeliaSim, MoveIt's RRT in OMPL and a 1 s bound per
motion query; 3 runs per object count, the target's location sampled at random per run.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class TableIIRow:
    objects: int
    d: float  # average network depth
    tp_s: float  # average total task-planning time
    mp_s: float  # average total motion-planning time
    mp_attempts: float
    rearranged: float


TABLE_II: dict[int, TableIIRow] = {
    r.objects: r
    for r in (
        TableIIRow(4, 1.67, 0.018, 1.044, 15.66, 1.33),
        TableIIRow(8, 7.33, 0.068, 4.560, 50.66, 4),
        TableIIRow(15, 14.33, 0.170, 20.893, 177, 7.5),
        TableIIRow(20, 57, 0.422, 61.168, 400, 18),
        TableIIRow(30, 19.66, 0.188, 28.591, 159.66, 9),
        TableIIRow(42, 72, 0.462, 44.148, 384.5, 18.5),
        TableIIRow(49, 26.5, 0.342, 24.265, 201, 10),
        TableIIRow(64, 76, 0.657, 102.575, 693, 29),
    )
}

# Table I: "computation times for different modules", average and standard deviation.  The paper
# labels every row in seconds, though two are counts.  We read the rows as per augmented graph:
# e.g. 64 objects: 693 attempts / d = 76 → 9.1 attempts a graph, against Table I's 9.40.
TABLE_I: dict[str, tuple[float, float]] = {
    "AND/OR graph (s)": (0.0031, 0.0028),
    "Graph network (s)": (0.0104, 0.0048),
    "Motion-planning attempts": (9.3980, 5.6640),
    "Motion executions": (3.3540, 1.9320),
    "Motion-planning time (s)": (0.8010, 0.2170),
    "Motion-execution time (s)": (4.7490, 2.0240),
}
