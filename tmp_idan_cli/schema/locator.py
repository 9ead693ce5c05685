"""Schema layer: ``Locator``, what the semantic checks position their problems with.

A ``YamlDocument`` and the ANDOR reader's lines both turn a key path into a ``Problem`` at the
file, line and column it came from; the checks of ``domain_checks`` and ``domain_arms`` take either.
"""

from __future__ import annotations

from typing import Protocol

from tmp_idan_cli.errors import Problem, Severity
from tmp_idan_cli.schema.yaml_positions import KeyPath


class Locator(Protocol):
    """Turns a key path into a positioned problem (a ``YamlDocument``, or the ANDOR reader's lines)."""

    def problem(self, path: KeyPath, message: str, *, at_key: bool = False,
                severity: Severity = Severity.ERROR) -> Problem: ...
