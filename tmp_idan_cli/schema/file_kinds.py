"""Schema layer: the kinds of input file, how a path's kind is told, and loading a graph file.

One vocabulary for every ``--format`` option (``auto`` plus the kinds below) and one rule for ANDOR
text (the ``.txt`` suffix, any case), shared by ``validate``, the graph commands and the drawings.
"""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from tmp_idan_cli.schema.domain_loader import LoadedDomain

AUTO = "auto"
ANDOR_SUFFIX = ".txt"


class FileKind(str, Enum):
    DOMAIN = "domain"
    SCENARIO = "scenario"
    ANDOR = "andor"


# what ``--format`` accepts: every kind for ``validate``; a graph file is a domain or ANDOR text
ALL_FORMATS = (AUTO, *(k.value for k in FileKind))
GRAPH_FORMATS = (AUTO, FileKind.DOMAIN.value, FileKind.ANDOR.value)


def is_andor_text(path: str) -> bool:
    return Path(path).suffix.lower() == ANDOR_SUFFIX


def forced_kind(file_format: str | None) -> FileKind | None:
    """The kind a ``--format`` value forces; ``None`` (or ``auto``) leaves it to the file."""
    return None if file_format in (None, AUTO) else FileKind(file_format)


def load_graph_file(path: str, file_format: str | None = AUTO, *, goal_required: bool = True) -> LoadedDomain:
    """A domain YAML or an ANDOR text file (by ``file_format``, else by the suffix); raises ``InputError``."""
    kind = forced_kind(file_format)
    if kind is FileKind.ANDOR or (kind is None and is_andor_text(path)):
        from tmp_idan_cli.schema.andor_text import read_andor

        return read_andor(path, goal_required=goal_required)
    from tmp_idan_cli.schema.domain_loader import load_domain

    return load_domain(path, goal_required=goal_required)
