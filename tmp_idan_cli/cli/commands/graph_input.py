"""CLI layer: the shared ``--format`` option and the loading of a graph file (YAML or ANDOR text)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

GRAPH_FORMATS = ("auto", "yaml", "andor")


def format_option(f: Any) -> Any:
    return click.option(
        "--format",
        "file_format",
        type=click.Choice(GRAPH_FORMATS),
        default="auto",
        show_default=True,
        help="Input format: 'andor' is the original C++ system's text format (auto: by the .txt suffix).",
    )(f)


def is_andor(path: str, file_format: str) -> bool:
    return file_format == "andor" or (file_format == "auto" and Path(path).suffix.lower() == ".txt")


def load_graph_file(path: str, file_format: str, *, goal_required: bool = True) -> Any:
    """A ``LoadedDomain`` from a domain YAML or an ANDOR text file; raises ``InputError``."""
    if is_andor(path, file_format):
        from tmp_idan_cli.schema.andor_text import read_andor

        return read_andor(path, goal_required=goal_required)
    from tmp_idan_cli.schema.domain_loader import load_domain

    return load_domain(path, goal_required=goal_required)


def echo_warnings(loaded: Any) -> None:
    for warning in loaded.warnings:
        click.echo(str(warning), err=True)
