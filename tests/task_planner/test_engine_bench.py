"""The engine benchmark: its figures are produced, plausible and show linear memory."""

from __future__ import annotations

import json
import subprocess
import sys

from tmp_idan_cli.bench.engine import FakeColumnScene, FakeScene, run_engine_benchmark
from tmp_idan_cli.schema.domain import Arm, CostTerm


def test_engine_benchmark_reports_every_figure() -> None:
    result = run_engine_benchmark(repeats=30, objects=64, memory_nodes=(200, 2_000), solve_nodes=3_000)
    assert result.domain.endswith("baxter-clutter.yaml") and result.repeats == 30
    assert [g.scene for g in result.grow] == ["per-object", "column"]
    for timing in result.grow:
        assert timing.candidates == 2 + 4 * 63  # both target picks; both arms pick or push 63 others
        assert 0 < timing.median_ms <= timing.p95_ms
    small, large = result.memory
    # One byte per node of online state, on top of a small constant per graph.
    assert 0.9 * 1_800 <= large.graph_bytes - small.graph_bytes <= 1.1 * 1_800
    assert large.structure_bytes_per_node < 2 * small.structure_bytes_per_node
    assert result.solve.nodes == 3_000 and result.solve.solved and result.solve.solve_s > 0
    assert json.loads(json.dumps(result.to_json()))["solve"]["nodes"] == 3_000


def test_fake_scenes_agree() -> None:
    plain, column = FakeScene(8), FakeColumnScene(8)
    objects = list(plain.movable_objects())
    assert list(column.cost_column(CostTerm.SIZE, objects)) == [plain.cost_term(CostTerm.SIZE, o) for o in objects]
    assert list(column.reachable_column(objects, Arm.LEFT)) == [True] * 8


def test_the_engine_imports_no_geometry() -> None:
    code = ("import sys, tmp_idan_cli.andor, tmp_idan_cli.task_planner, tmp_idan_cli.bench.engine; "
            "print(sorted(m for m in ('pybullet', 'ompl', 'numpy') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
