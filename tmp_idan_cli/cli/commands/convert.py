"""CLI layer: ``tmp-idan convert`` — an ANDOR text file to the equivalent domain YAML."""

from __future__ import annotations

from pathlib import Path

import click

from tmp_idan_cli.cli.commands.graph_input import echo_warnings
from tmp_idan_cli.cli.error_boundary import debug_option
from tmp_idan_cli.files import write_atomically


@click.command()
@click.argument("andor_file", metavar="FILE.txt", type=click.Path(dir_okay=False))
@click.option(
    "-o", "--output", type=click.Path(dir_okay=False, writable=True), help="Write the YAML here instead of stdout."
)
@debug_option
def convert(andor_file: str, output: str | None) -> None:
    """Convert an AND/OR graph from the original ANDOR text format to tmp-idan's domain YAML.

    Quirks of the file (duplicate hyper-arcs, unreached nodes, trailing blank lines) are reported
    as warnings with their line numbers; a malformed file is an error (exit 2) and writes nothing.

    \b
    Example:
      tmp-idan convert domains/andor/tmp-idan-clutter.txt -o clutter.yaml
    """
    from tmp_idan_cli.schema.andor_text import domain_to_yaml, read_andor

    loaded = read_andor(andor_file)
    echo_warnings(loaded)
    text = domain_to_yaml(loaded.domain, source=andor_file)
    if output is None:
        click.echo(text, nl=False)
    else:
        write_atomically(Path(output), text)
        click.echo(f"wrote {output}", err=True)
