"""Schema layer: the kinds of input file and how a file's kind is told.

One vocabulary for every ``--format`` option (``auto`` plus the kinds below) and one rule for ANDOR
text (the ``.txt`` suffix, any case), shared by ``validate``, the graph commands and the drawings.
A YAML file's kind is told by its top-level keys, so that a file given where the other kind is
expected gets one message naming both kinds instead of a list of unrelated schema errors.
"""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Any

from tmp_idan_cli.errors import SchemaError
from tmp_idan_cli.schema.yaml_positions import YamlDocument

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


SCENARIO_KEYS = ("objects", "clutter", "target")
DOMAIN_KEYS = ("hyper_arcs", "nodes", "virtual")


def guess_kind(data: Any) -> str | None:
    """``"scenario"``, ``"domain"`` or None (cannot tell) from a document's top-level keys."""
    if not isinstance(data, dict):
        return None
    if any(k in data for k in SCENARIO_KEYS):
        return "scenario"
    if any(k in data for k in DOMAIN_KEYS):
        return "domain"
    return None


def _example(kind: str) -> str:
    return "scenarios/clutter-4.yaml" if kind == "scenario" else "domains/baxter-clutter.yaml"


def require_kind(doc: YamlDocument, expected: str) -> None:
    """Raise ``SchemaError`` if ``doc`` is plainly the other kind of file (a domain given to ``plan``)."""
    found = guess_kind(doc.data)
    if found is None and is_andor_text(doc.file) and not isinstance(doc.data, dict):
        raise SchemaError([doc.problem((), f"this is ANDOR text (a static graph for solve and convert), "
                                       f"expected a {expected} YAML file such as {_example(expected)}")])
    if found is None or found == expected:
        return
    keys = DOMAIN_KEYS if found == "domain" else SCENARIO_KEYS
    has = next(k for k in keys if k in doc.data)
    raise SchemaError([doc.problem((), f"this is a {found} file (it has '{has}'), expected a {expected} "
                                   f"file such as {_example(expected)}")])
