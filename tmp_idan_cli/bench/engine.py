"""Benchmarks: the geometry-free engine's speed and memory (``tmp-idan bench-engine``).

(a) growing one augmented graph of the clutter domain and choosing its next optimal state against
a fake 64-object scene, per ``SceneView`` flavour (one query per object, or the optional column
queries); (b) memory of the shared graph structure and of one augmented graph for n nodes;
(c) static solving of a generated 10,000-node AND/OR graph.
"""

from __future__ import annotations

import random
import statistics
import time
import tracemalloc
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any, Sequence

from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.andor.network import GraphNetwork, TransitionReason
from tmp_idan_cli.andor.solve import solve
from tmp_idan_cli.schema.domain import Arm, CostTerm, Domain
from tmp_idan_cli.task_planner.feasible import next_feasible_states
from tmp_idan_cli.task_planner.optimal import next_optimal_state

_SHIPPED_CLUTTER = Path(__file__).resolve().parents[2] / "domains" / "baxter-clutter.yaml"


def _pick(arm: str, selector: str, parent: str, cost: Any) -> dict[str, Any]:
    return {"children": ["init"], "parent": parent, "object": selector, "when": ["reachable"],
            "cost": cost, "actions": [{"skill": "pick", "arm": arm}]}


def _held(child: str, parent: str, cost: float, action: dict[str, str]) -> dict[str, Any]:
    return {"children": [child], "parent": parent, "object": "held", "cost": cost, "actions": [action]}


def _other_cost(gripper: str, constant: float = 10) -> dict[str, Any]:
    terms = {"target_distance": 4.0, "base_distance": 0.5, gripper: 0.5, "size": 1.0}
    return {"constant": constant, "terms": terms}


def _resume(selector: str, hand: str, parent: str) -> dict[str, Any]:
    return {"children": ["init"], "parent": parent, "object": selector, "when": [f"held_{hand}"], "cost": 0}


def _push(arm: str) -> dict[str, Any]:
    return {"children": ["init"], "parent": "object_pushed", "object": "other", "when": ["reachable"],
            "cost": _other_cost(f"{arm}_gripper_distance", 12), "actions": [{"skill": "push", "arm": arm}]}


def clutter_domain() -> Domain:
    """The graph of ``domains/baxter-clutter.yaml`` (the paper's Fig. 4), built in code."""
    return Domain.model_validate({
        "name": "baxter-clutter",
        "virtual": "init",
        "nodes": {
            "target_held_left": {}, "target_held_right": {}, "object_held_left": {},
            "object_held_right": {}, "target_retrieved": {"terminal": "success"},
            "object_stored": {"terminal": "failure"}, "object_buffered": {"terminal": "failure"},
            "object_pushed": {"terminal": "failure"},
        },
        "hyper_arcs": {
            # A hand still full from a failed skill: the next graph resumes from what it holds.
            "resume_target_left": _resume("target", "left", "target_held_left"),
            "resume_target_right": _resume("target", "right", "target_held_right"),
            "resume_object_left": _resume("other", "left", "object_held_left"),
            "resume_object_right": _resume("other", "right", "object_held_right"),
            "pick_target_left": _pick("left", "target", "target_held_left",
                                      {"constant": 0, "terms": {"left_gripper_distance": 1.0}}),
            "pick_target_right": _pick("right", "target", "target_held_right",
                                       {"constant": 0, "terms": {"right_gripper_distance": 1.0}}),
            "place_target_left": _held("target_held_left", "target_retrieved", 1,
                                       {"skill": "place", "arm": "left", "to": "goal"}),
            # The goal area is beside the left arm: the right arm hands the target over.
            "hand_target_over": _held("target_held_right", "target_held_left", 2,
                                      {"skill": "handover", "arm": "right", "to": "left"}),
            "pick_other_left": _pick("left", "other", "object_held_left", _other_cost("left_gripper_distance")),
            "pick_other_right": _pick("right", "other", "object_held_right", _other_cost("right_gripper_distance")),
            "hand_over": _held("object_held_left", "object_held_right", 2,
                               {"skill": "handover", "arm": "left", "to": "right"}),
            "store": _held("object_held_right", "object_stored", 1,
                           {"skill": "place", "arm": "right", "to": "storage"}),
            "buffer": _held("object_held_right", "object_buffered", 3,
                            {"skill": "place", "arm": "right", "to": "table"}),
            # No handover for the left arm's object (beneath a shelf board): it buffers it itself.
            "buffer_left": {**_held("object_held_left", "object_buffered", 4,
                                    {"skill": "place", "arm": "left", "to": "table"}), "when": ["held_left"]},
            "push_other_left": _push("left"),
            "push_other_right": _push("right"),
        },
    })


def generated_domain(n: int, seed: int = 0, virtual: bool = False) -> Domain:
    """A random static AND/OR graph of ``n`` nodes (the virtual ``init`` among them if ``virtual``).

    A tenth of the nodes are leaves; every other node has two hyper-arcs (OR) of one to three
    children (AND), drawn mostly from earlier nodes and sometimes from later ones, so the graph has
    cycles.  The goal is the last node.
    """
    rng = random.Random(seed)
    declared = n - 1 if virtual else n
    names = [f"n{i}" for i in range(declared)]
    pool = (["init"] if virtual else []) + names
    leaves = max(1, len(pool) // 10)
    arcs: dict[str, Any] = {}
    for i in range(leaves, len(pool)):
        for alt in range(2):
            width = rng.randint(1, 3)
            children = [pool[rng.randrange(i)] if rng.random() < 0.9 else pool[rng.randrange(len(pool))]
                        for _ in range(width)]
            arcs[f"h{i}_{alt}"] = {"children": children, "parent": pool[i], "cost": rng.randint(1, 5)}
    return Domain.model_validate({
        "name": f"generated-{n}",
        "virtual": "init" if virtual else None,
        "goal": pool[-1],
        "nodes": {name: {"cost": rng.randint(0, 2)} for name in names},
        "hyper_arcs": arcs,
    })


@dataclass(frozen=True)
class GrowTiming:
    scene: str  # "per-object" (SceneView) or "column" (ColumnSceneView)
    median_ms: float
    p95_ms: float
    candidates: int  # per graph


@dataclass(frozen=True)
class MemoryPoint:
    nodes: int
    structure_bytes: int  # the shared AndOrGraph, built once per domain
    graph_bytes: float  # one more augmented graph in the network
    structure_bytes_per_node: float
    graph_bytes_per_node: float


@dataclass(frozen=True)
class SolveTiming:
    nodes: int
    hyper_arcs: int
    compile_s: float
    solve_s: float
    solved: bool
    cost: float | None


@dataclass(frozen=True)
class EngineBenchResult:
    domain: str  # where the clutter domain came from
    objects: int
    repeats: int
    grow: tuple[GrowTiming, ...]
    memory: tuple[MemoryPoint, ...]
    solve: SolveTiming

    def to_json(self) -> dict[str, Any]:
        return asdict(self)


class FakeScene:
    """A knowledge base of ``n`` objects with fixed, varied cost terms, all reachable."""

    def __init__(self, n: int, seed: int = 0):
        rng = random.Random(seed)
        self._objects = [f"obj{i:02d}" for i in range(n)]
        self._values = {t: {o: rng.uniform(0.0, 1.0) for o in self._objects} for t in CostTerm}

    @property
    def target(self) -> str:
        return self._objects[0]

    def movable_objects(self) -> Sequence[str]:
        return self._objects

    def cost_term(self, term: CostTerm, object_id: str) -> float:
        return self._values[term][object_id]

    def reachable(self, object_id: str, arm: Arm) -> bool:
        return True


class FakeColumnScene(FakeScene):
    """The same scene answering whole columns (``ColumnSceneView``), as a vectorized KB would."""

    def cost_column(self, term: CostTerm, object_ids: Sequence[str]) -> Sequence[float]:
        return list(map(self._values[term].__getitem__, object_ids))

    def reachable_column(self, object_ids: Sequence[str], arm: Arm) -> Sequence[bool]:
        return [True] * len(object_ids)


def run_engine_benchmark(
    repeats: int = 2000,
    objects: int = 64,
    memory_nodes: Sequence[int] = (100, 1_000, 10_000),
    solve_nodes: int = 10_000,
) -> EngineBenchResult:
    """Measure (a) grow + choose, ``repeats`` times per scene flavour, (b) memory, (c) static solve."""
    domain, source = _clutter()
    graph = AndOrGraph.from_domain(domain)
    grow = tuple(_time_grow(graph, scene, name, repeats)
                 for name, scene in (("per-object", FakeScene(objects)), ("column", FakeColumnScene(objects))))
    memory = tuple(_memory(n) for n in memory_nodes)
    return EngineBenchResult(source, objects, repeats, grow, memory, _time_solve(solve_nodes))


def _clutter() -> tuple[Domain, str]:
    # The shipped file when run from a checkout; the built-in mirror of it otherwise.
    if _SHIPPED_CLUTTER.is_file():
        from tmp_idan_cli.schema.domain_loader import load_domain

        return load_domain(str(_SHIPPED_CLUTTER)).domain, "domains/baxter-clutter.yaml"
    return clutter_domain(), "built-in mirror of domains/baxter-clutter.yaml"


def _time_grow(graph: AndOrGraph, scene: FakeScene, name: str, repeats: int) -> GrowTiming:
    network = GraphNetwork(graph, None)
    network.grow()
    clock = time.perf_counter
    samples = []
    size = 0
    for _ in range(repeats):
        start = clock()
        g = network.grow(TransitionReason.FAILURE_TERMINAL)
        feasible = next_feasible_states(g, scene)
        chosen = next_optimal_state(feasible, g.excluded)
        samples.append(clock() - start)
        assert chosen is not None
        size = len(feasible)
    samples.sort()
    p95 = samples[min(len(samples) - 1, int(0.95 * len(samples)))]
    return GrowTiming(name, statistics.median(samples) * 1e3, p95 * 1e3, size)


def _memory(n: int, graphs: int = 50) -> MemoryPoint:
    domain = generated_domain(n, seed=1, virtual=True)
    tracemalloc.start()
    try:
        before = tracemalloc.get_traced_memory()[0]
        graph = AndOrGraph.from_domain(domain)
        structure = tracemalloc.get_traced_memory()[0] - before
        network = GraphNetwork(graph, None)
        network.grow()
        before = tracemalloc.get_traced_memory()[0]
        for _ in range(graphs):
            network.grow(TransitionReason.FAILURE_TERMINAL)
        per_graph = (tracemalloc.get_traced_memory()[0] - before) / graphs
    finally:
        tracemalloc.stop()
    return MemoryPoint(n, structure, per_graph, structure / n, per_graph / n)


def _time_solve(n: int) -> SolveTiming:
    domain = generated_domain(n, seed=2)
    start = time.perf_counter()
    graph = AndOrGraph.from_domain(domain)
    compiled = time.perf_counter()
    result = solve(graph)
    done = time.perf_counter()
    return SolveTiming(n, len(graph.arcs), compiled - start, done - compiled, result.solved, result.cost)
