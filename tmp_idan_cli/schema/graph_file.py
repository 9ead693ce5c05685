"""Schema layer: loading a graph file, a domain YAML or ANDOR text, by ``--format`` or the suffix."""

from __future__ import annotations

from tmp_idan_cli.schema.andor_text import read_andor
from tmp_idan_cli.schema.domain_loader import LoadedDomain, load_domain
from tmp_idan_cli.schema.file_kinds import AUTO, FileKind, forced_kind, is_andor_text


def load_graph_file(path: str, file_format: str | None = AUTO, *, goal_required: bool = True) -> LoadedDomain:
    """A domain YAML or an ANDOR text file (by ``file_format``, else by the suffix); raises ``InputError``."""
    kind = forced_kind(file_format)
    if kind is FileKind.ANDOR or (kind is None and is_andor_text(path)):
        return read_andor(path, goal_required=goal_required)
    return load_domain(path, goal_required=goal_required)
