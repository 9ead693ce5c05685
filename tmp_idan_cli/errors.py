"""Error types shared by every layer: library code raises these, only the CLI maps them to exit codes."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum


class Severity(str, Enum):
    ERROR = "error"
    WARNING = "warning"


@dataclass(frozen=True)
class Problem:
    """One finding in an input file, printed as ``file:line:column: key.path: message``.

    ``line`` and ``column`` are 1-based; ``key_path`` is like ``hyper_arcs.pick.children[0]`` and may
    be empty for a problem with the whole file.
    """

    file: str
    line: int
    column: int
    key_path: str
    message: str
    severity: Severity = Severity.ERROR

    def __str__(self) -> str:
        where = f"{self.file}:{self.line}:{self.column}"
        prefix = "warning: " if self.severity is Severity.WARNING else ""
        key = f" {self.key_path}:" if self.key_path else ""
        return f"{where}:{key} {prefix}{self.message}"


class TmpIdanError(Exception):
    """Base of every error tmp-idan raises on purpose."""


class InputError(TmpIdanError):
    """Bad input: the CLI prints the problems and exits 2.  Carries every problem found, not just one."""

    def __init__(self, problems: list[Problem]):
        self.problems = [p for p in problems if p.severity is Severity.ERROR]
        self.warnings = [p for p in problems if p.severity is Severity.WARNING]
        super().__init__("\n".join(str(p) for p in self.problems))


class InputSyntaxError(InputError):
    """The file is not well-formed YAML (or ANDOR text)."""


class SchemaError(InputError):
    """Well-formed, but a key is missing, unknown or of the wrong type or range."""


class SemanticError(InputError):
    """Schema-valid, but the content does not hold together (unknown node, unreachable goal, ...)."""


class FileMissingError(InputError):
    """A file named on the command line or by another file does not exist or cannot be read."""
