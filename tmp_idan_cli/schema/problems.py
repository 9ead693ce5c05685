"""Schema layer: collecting positioned problems of one kind each and raising them all at once."""

from __future__ import annotations

from dataclasses import dataclass, field

from tmp_idan_cli.errors import (
    FileMissingError,
    InputError,
    InputSyntaxError,
    Problem,
    SchemaError,
    SemanticError,
    Severity,
)
from tmp_idan_cli.schema.yaml_positions import YamlDocument, format_path

# the worst kind present decides the exception class (a missing file explains more than a typo)
_ORDER: tuple[type[InputError], ...] = (FileMissingError, InputSyntaxError, SchemaError, SemanticError)


def sort_problems(problems: list[Problem]) -> list[Problem]:
    """File order: by file, line, column (stable for problems at the same place)."""
    return sorted(problems, key=lambda p: (p.file, p.line, p.column))


@dataclass
class Collector:
    """Problems found so far, by the kind of error they would raise."""

    by_kind: dict[type[InputError], list[Problem]] = field(default_factory=dict)
    warnings: list[Problem] = field(default_factory=list)

    def add(self, kind: type[InputError], problems: list[Problem]) -> None:
        for problem in problems:
            if problem.severity is Severity.WARNING:
                self.warnings.append(problem)
            else:
                self.by_kind.setdefault(kind, []).append(problem)

    def absorb(self, error: InputError) -> None:
        """Take over the problems of an error raised by a nested loader (e.g. a scenario's domain)."""
        self.add(type(error), error.problems)
        self.warnings.extend(error.warnings)

    @property
    def has_errors(self) -> bool:
        return any(self.by_kind.values())

    def raise_if_errors(self) -> None:
        if not self.has_errors:
            return
        kind = next((k for k in _ORDER if self.by_kind.get(k)), InputError)
        everything = [p for ps in self.by_kind.values() for p in ps] + self.warnings
        raise kind(sort_problems(everything))

    def sorted_warnings(self) -> tuple[Problem, ...]:
        return tuple(sort_problems(self.warnings))


_DUPLICATE_WHAT = {"nodes": "node id", "hyper_arcs": "hyper-arc id", "objects": "object id"}


def duplicate_problems(doc: YamlDocument) -> list[Problem]:
    """One problem per mapping key written twice, at the second occurrence."""
    out = []
    for dup in doc.duplicates:
        what = _DUPLICATE_WHAT.get(str(dup.path[0]), "key") if len(dup.path) == 2 else "key"
        out.append(Problem(doc.file, dup.mark.line, dup.mark.column, format_path(dup.path),
                           f"duplicate {what} '{dup.path[-1]}' (first defined at line {dup.first.line})"))
    return out
