"""CLI layer: ``tmp-idan graph`` — draw a domain's AND/OR graph, or the network a run grew."""

from __future__ import annotations

from pathlib import Path

import click

from tmp_idan_cli.cli.commands.graph_input import echo_warnings, format_option, load_graph_file
from tmp_idan_cli.cli.error_boundary import debug_option

# output suffix -> what is written; .dot and .mmd are text for other tools, .svg and .png drawn by us
GRAPH_OUTPUTS = {".dot": "dot", ".gv": "dot", ".mmd": "mermaid", ".svg": "svg", ".png": "png"}


@click.command()
@click.argument("graph_file", metavar="FILE", required=False, type=click.Path(dir_okay=False))
@click.option("--network", "network_file", metavar="RUN.json", type=click.Path(dir_okay=False),
              help="Draw the network of augmented graphs a run grew, from 'tmp-idan plan --json' output.")
@click.option("--domain", "domain_file", metavar="FILE", type=click.Path(dir_okay=False),
              help="With --network: the run's domain, if the scenario it names cannot be found.")
@click.option("-o", "--output", metavar="OUT", help="Write .dot, .mmd (Mermaid), .svg or .png; default: DOT on stdout.")
@format_option
@debug_option
def graph(graph_file: str | None, network_file: str | None, domain_file: str | None, output: str | None,
          file_format: str) -> None:
    """Draw an AND/OR graph (a domain or an ANDOR file), or a run's graph network.

    A domain's drawing shows its nodes, each hyper-arc as an AND arc joining its children with its
    cost, the success and failure terminals coloured and the virtual node dashed. With --network,
    the graphs G0...Gn of a run in order: in each, the hyper-arcs carried out, the candidates
    excluded and why, and how the graph ended. SVG and PNG are drawn without Graphviz.

    \b
    Examples:
      tmp-idan graph domains/baxter-clutter.yaml -o clutter.svg
      tmp-idan plan scenarios/blocked-target.yaml --json > run.json
      tmp-idan graph --network run.json -o network.png
    """
    from tmp_idan_cli.errors import InputError, Problem
    from tmp_idan_cli.visual.outputs import writable_file

    if (graph_file is None) == (network_file is None):
        raise click.UsageError("give either a graph FILE or --network RUN.json")
    kind = "dot"
    if output is not None:
        problems = writable_file(Path(output), "--output", tuple(GRAPH_OUTPUTS))
        if problems:
            raise InputError(problems)
        kind = GRAPH_OUTPUTS[Path(output).suffix.lower()]
    if network_file is not None:
        from tmp_idan_cli.visual import graph_network as net

        run = net.read_run(Path(network_file))
        parents = net.hyper_arc_parents(run, Path(network_file), domain_file)
        title = Path(str(run.get("scenario", network_file))).stem
        text = {"dot": net.network_dot, "mermaid": net.network_mermaid}.get(kind)
        result = text(run, parents) if text else net.draw_network(run, parents, title)
    else:
        from tmp_idan_cli.visual import graph_domain as dom

        loaded = load_graph_file(graph_file, file_format, goal_required=False)  # type: ignore[arg-type]
        echo_warnings(loaded)
        text = {"dot": dom.domain_dot, "mermaid": dom.domain_mermaid}.get(kind)
        result = text(loaded.domain) if text else dom.draw_domain(loaded.domain)
    if output is None:
        click.echo(result, nl=False)
        return
    if isinstance(result, str):
        Path(output).write_text(result, encoding="utf-8")
    else:
        from tmp_idan_cli.visual.drawing import write_drawing

        try:
            write_drawing(result, Path(output))
        except OSError as error:
            raise InputError([Problem(output, 1, 1, "--output", f"cannot write: {error.strerror}")]) from None
    click.echo(f"wrote {output}", err=True)
