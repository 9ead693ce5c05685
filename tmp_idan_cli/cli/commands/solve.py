"""CLI layer: ``tmp-idan solve`` — the minimum tree-cost solution of a static AND/OR graph."""

from __future__ import annotations

from dataclasses import replace

import click

from tmp_idan_cli.cli.commands.graph_input import echo_warnings, format_option, load_graph_file
from tmp_idan_cli.cli.error_boundary import ExitCode, debug_option, exit_with
from tmp_idan_cli.cli.output import console, echo_json


@click.command()
@click.argument("graph_file", metavar="GRAPH", type=click.Path(dir_okay=False))
@click.option("--goal", help="Node to solve (default: the file's goal, or its success terminal).")
@format_option
@click.option("--json", "as_json", is_flag=True, help="Print the result as JSON.")
@debug_option
def solve(graph_file: str, goal: str | None, file_format: str, as_json: bool) -> None:
    """Solve a static AND/OR graph by tree cost and print the hyper-arcs in execution order.

    A leaf costs its node cost; any other node its node cost plus the cheapest of its hyper-arcs'
    cost plus the costs of that hyper-arc's children. Each printed hyper-arc's children are leaves
    or parents of hyper-arcs printed before it. Exits 1 if the goal cannot be reached.

    \b
    Example:
      tmp-idan solve domains/andor/tmp-benchmark-hanoi.txt --json
    """
    from tmp_idan_cli.andor.graph import AndOrGraph
    from tmp_idan_cli.andor.solve import solve as solve_graph
    from tmp_idan_cli.errors import Problem, SemanticError

    loaded = load_graph_file(graph_file, file_format, goal_required=False)
    echo_warnings(loaded)
    graph = AndOrGraph.from_domain(loaded.domain)
    if goal is not None and goal not in graph.node_index:
        raise SemanticError([Problem(graph_file, 1, 1, "", f"--goal: unknown node '{goal}'")])
    try:
        result = solve_graph(graph, goal)
    except SemanticError as error:  # the solver knows the graph, not the file it came from
        raise SemanticError([replace(p, file=graph_file) for p in error.problems]) from None
    if as_json:
        echo_json(
            {
                "graph": loaded.domain.name,
                "goal": result.goal,
                "solved": result.solved,
                "cost": result.cost,
                "hyper_arcs": list(result.hyper_arcs),
            }
        )
    else:
        out = console()
        if result.solved:
            out.print(f"[bold]{loaded.domain.name}[/]: goal [bold]{result.goal}[/] solved, cost {result.cost:g}")
            for step, name in enumerate(result.hyper_arcs, start=1):
                arc = loaded.domain.hyper_arcs[name]
                out.print(f"{step:>4}. {name}: {' + '.join(arc.children)} → {arc.parent}")
        else:
            out.print(f"[bold]{loaded.domain.name}[/]: goal [bold]{result.goal}[/] [red]cannot be reached[/]")
        if result.ignored_terms:
            out.print(f"note: cost terms ignored in static solving: {', '.join(result.ignored_terms)}")
    if not result.solved:
        exit_with(ExitCode.NOT_SOLVED)
