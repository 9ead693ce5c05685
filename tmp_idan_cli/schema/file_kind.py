"""Schema layer: telling a domain from a scenario by its keys, so a file given where the other kind
is expected gets one message naming both kinds instead of a list of unrelated schema errors."""

from __future__ import annotations

from typing import Any

from tmp_idan_cli.errors import SchemaError
from tmp_idan_cli.schema.yaml_positions import YamlDocument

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
    if found is None and doc.file.lower().endswith(".txt") and not isinstance(doc.data, dict):
        raise SchemaError([doc.problem((), f"this is ANDOR text (a static graph for solve and convert), "
                                       f"expected a {expected} YAML file such as {_example(expected)}")])
    if found is None or found == expected:
        return
    keys = DOMAIN_KEYS if found == "domain" else SCENARIO_KEYS
    has = next(k for k in keys if k in doc.data)
    raise SchemaError([doc.problem((), f"this is a {found} file (it has '{has}'), expected a {expected} "
                                   f"file such as {_example(expected)}")])
