"""The engine benchmark: its figures are produced, plausible and show linear memory."""

from __future__ import annotations

import json
import subprocess
import sys

from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.andor.network import GraphNetwork, TransitionReason
from tmp_idan_cli.bench.engine import FakeColumnScene, FakeScene, generated_domain, run_engine_benchmark
from tmp_idan_cli.schema.domain import Arm, CostTerm


def test_engine_benchmark_reports_every_figure() -> None:
    result = run_engine_benchmark(repeats=30, objects=64, memory_nodes=(200, 2_000), solve_nodes=3_000)
    assert result.domain.endswith("baxter-clutter.yaml") and result.repeats == 30
    assert [g.scene for g in result.grow] == ["per-object", "column"]
    for timing in result.grow:
        assert timing.candidates == 2 + 4 * 63  # both target picks; both arms pick or push 63 others
    small, large = result.memory
    assert (small.nodes, large.nodes) == (200, 2_000)
    # the measured growth per graph follows the nodes (the exact O(n) claim is checked structurally below)
    assert large.graph_bytes > small.graph_bytes + 1_000
    assert large.structure_bytes_per_node < 2 * small.structure_bytes_per_node
    assert result.solve.nodes == 3_000 and result.solve.solved and result.solve.solve_s > 0
    assert json.loads(json.dumps(result.to_json()))["solve"]["nodes"] == 3_000


def test_each_graph_of_a_network_adds_one_byte_per_node_and_shares_the_structure() -> None:
    graph = AndOrGraph.from_domain(generated_domain(500, seed=1, virtual=True))
    network = GraphNetwork(graph, None)
    first = network.grow()
    second = network.grow(TransitionReason.FAILURE_TERMINAL)
    for g in (first, second):
        assert g.graph is graph and len(g.achieved) == graph.n_nodes
        assert isinstance(g.achieved, bytearray)
    assert first.achieved is not second.achieved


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
