"""Golden cases: every fixture input with its exact expected output (``NAME.expected`` beside it).

The first line of an expected file is the outcome (``OK`` or the error class), then every problem
as ``file:line:column: key.path: message``, errors first, then warnings.  Rewrite the goldens on
purpose with ``TMP_IDAN_UPDATE_GOLDENS=1 python -m pytest tests/schema`` (the rewrite fails each test:
review the diff, then rerun); a fixture under ``invalid/`` that loads fails before any rewrite.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any, Callable

import pytest
from golden_files import check_golden
from schema_paths import FIXTURES, ROOT

from tmp_idan_cli.errors import InputError
from tmp_idan_cli.schema.andor_text import read_andor
from tmp_idan_cli.schema.domain_loader import load_domain
from tmp_idan_cli.schema.scenario_loader import load_scenario
from tmp_idan_cli.schema.validate import validate_path

SUITES: list[tuple[str, str, Callable[[str], Any]]] = [
    ("domains/invalid", "*.yaml", load_domain),
    ("domains/valid", "*.yaml", load_domain),
    ("scenarios/invalid", "*.yaml", load_scenario),
    ("andor/invalid", "*.txt", read_andor),
    ("andor/valid", "*.txt", read_andor),  # quirks of real files: loads, with warnings
    # hostile or senseless input of any kind, read as `tmp-idan validate` reads it (issue 12)
    ("inputs", "*.yaml", validate_path),
    ("inputs", "*.txt", validate_path),
]

CASES = [
    pytest.param(path, loader, id=f"{folder}/{path.name}")
    for folder, pattern, loader in SUITES
    for path in sorted((FIXTURES / folder).glob(pattern))
]


def render(loader: Callable[[str], Any], relative: str) -> str:
    try:
        loaded = loader(relative)
    except InputError as exc:
        lines = [type(exc).__name__] + [str(p) for p in exc.problems] + [str(w) for w in exc.warnings]
    else:
        lines = ["OK"] + [str(w) for w in loaded.warnings]
    return "\n".join(lines) + "\n"


def test_every_suite_has_cases() -> None:
    for folder, pattern, _ in SUITES:
        assert list((FIXTURES / folder).glob(pattern)), folder


@pytest.mark.parametrize(("path", "loader"), CASES)
def test_golden(path: Path, loader: Callable[[str], Any], at_root: Path) -> None:
    actual = render(loader, str(path.relative_to(ROOT)))
    if path.parent.name == "invalid":  # checked before any rewrite: an invalid fixture stays invalid
        assert not actual.startswith("OK"), f"{path.name} is meant to be invalid but loads"
    check_golden(path.with_suffix(".expected"), actual)


INVALID_CASES = [case for case in CASES if "/invalid/" in str(case.id)]


@pytest.mark.parametrize(("path", "loader"), INVALID_CASES)
def test_invalid_fixtures_fail(path: Path, loader: Callable[[str], Any], at_root: Path) -> None:
    # an "invalid" fixture that loads would make its golden a silent OK
    with pytest.raises(InputError):
        loader(str(path.relative_to(ROOT)))
