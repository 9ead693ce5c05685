"""Golden cases: every fixture input with its exact expected output (``NAME.expected`` beside it).

The first line of an expected file is the outcome (``OK`` or the error class), then every problem
as ``file:line:column: key.path: message``, errors first, then warnings.  Rewrite the goldens on
purpose with ``TMP_IDAN_UPDATE_GOLDENS=1 python -m pytest tests/schema``.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Callable

import pytest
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
    expected_file = path.with_suffix(".expected")
    if os.environ.get("TMP_IDAN_UPDATE_GOLDENS") == "1":
        expected_file.write_text(actual, encoding="utf-8")
    assert expected_file.exists(), f"no golden for {path.name}: run with TMP_IDAN_UPDATE_GOLDENS=1"
    assert actual == expected_file.read_text(encoding="utf-8")


@pytest.mark.parametrize("path", [p for p in sorted((FIXTURES / "domains" / "invalid").glob("*.yaml"))],
                         ids=lambda p: p.name)
def test_invalid_domains_fail(path: Path, at_root: Path) -> None:
    # an "invalid" fixture that loads would make its golden a silent OK
    with pytest.raises(InputError):
        load_domain(str(path.relative_to(ROOT)))
