"""CLI layer: the shared ``--format`` option of the graph commands and their warnings."""

from __future__ import annotations

from typing import Any

import click

from tmp_idan_cli.schema.file_kinds import AUTO, GRAPH_FORMATS
from tmp_idan_cli.schema.graph_file import load_graph_file

__all__ = ["echo_warnings", "format_option", "load_graph_file"]


def format_option(f: Any) -> Any:
    return click.option(
        "--format",
        "file_format",
        type=click.Choice(GRAPH_FORMATS),
        default=AUTO,
        show_default=True,
        help="Input format: a domain YAML, or 'andor', the original C++ system's text format "
             "(auto: ANDOR text by the .txt suffix, any case).",
    )(f)


def echo_warnings(loaded: Any) -> None:
    for warning in loaded.warnings:
        click.echo(str(warning), err=True)
