"""CLI layer: ``tmp-idan bench-engine`` — the engine's speed and memory figures, measured here."""

from __future__ import annotations

import click

from tmp_idan_cli.cli.error_boundary import debug_option
from tmp_idan_cli.cli.output import console, echo_json


@click.command("bench-engine")
@click.option("--repeats", type=click.IntRange(10), default=2000, show_default=True, help="Graphs grown per timing.")
@click.option("--objects", type=click.IntRange(1), default=64, show_default=True, help="Objects in the fake scene.")
@click.option("--json", "as_json", is_flag=True, help="Print the figures as JSON.")
@debug_option
def bench_engine(repeats: int, objects: int, as_json: bool) -> None:
    """Measure the AND/OR graph engine, free of geometry.

    Times growing one augmented graph of the clutter domain and choosing its next optimal state
    (median and 95th percentile), the memory of a graph per node for growing node counts, and the
    static solve of a generated 10,000-node graph. The paper reports 3.1 ms per AND/OR graph and
    10.4 ms per graph-network step (i7-8700).

    \b
    Example:
      tmp-idan bench-engine --repeats 500
    """
    from rich.table import Table

    from tmp_idan_cli.bench.engine import run_engine_benchmark

    out = console()
    with out.status("measuring the engine"):
        result = run_engine_benchmark(repeats=repeats, objects=objects)
    if as_json:
        echo_json(result.to_json())
        return
    grow = Table(title=f"grow one augmented graph + NextOptimalState ({result.domain}, {objects} objects)",
                 title_justify="left", caption_justify="left",
                 caption="per-object: the scene answers one cost or reachability query per object; column: "
                 "one query per cost term for all objects at once, as a vectorized knowledge base would. "
                 "candidates: feasible states scored per graph.")
    for column in ("scene", "median (ms)", "p95 (ms)", "candidates"):
        grow.add_column(column, justify="right")
    for g in result.grow:
        grow.add_row(g.scene, f"{g.median_ms:.4f}", f"{g.p95_ms:.4f}", str(g.candidates))
    out.print(grow)
    memory = Table(title="memory", title_justify="left", caption_justify="left",
                   caption="structure: the compiled AND/OR graph; one more graph: what each further "
                   "augmented graph of the network adds.")
    for column in ("nodes", "structure (B/node)", "one more graph (B/node)"):
        memory.add_column(column, justify="right")
    for m in result.memory:
        memory.add_row(str(m.nodes), f"{m.structure_bytes_per_node:.1f}", f"{m.graph_bytes_per_node:.2f}")
    out.print(memory)
    s = result.solve
    out.print(
        f"static solve: {s.nodes} nodes, {s.hyper_arcs} hyper-arcs: compile {s.compile_s:.3f} s, "
        f"solve {s.solve_s:.3f} s, {'solved' if s.solved else 'unsolved'}"
    )
