"""CLI layer: ``tmp-idan schema`` prints the JSON Schema of a file format for editors."""

from __future__ import annotations

import click

from tmp_idan_cli.cli.error_boundary import debug_option
from tmp_idan_cli.cli.output import echo_json


@click.command()
@click.argument("kind", type=click.Choice(["domain", "scenario"]))
@debug_option
def schema(kind: str) -> None:
    """Print the JSON Schema of a domain or scenario file.

    Point your editor's YAML language server at it to get checking and completion while typing.

    \b
    Example:
      tmp-idan schema domain > domain.schema.json
    """
    from tmp_idan_cli.schema.validate import domain_json_schema, scenario_json_schema

    echo_json(domain_json_schema() if kind == "domain" else scenario_json_schema())
