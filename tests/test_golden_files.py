"""Update mode never passes a test: it rewrites the golden, then fails."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from golden_files import UPDATE_VARIABLE, check_golden


def test_update_mode_writes_the_golden_and_fails(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    golden = tmp_path / "sub" / "case.expected"
    golden.parent.mkdir()
    golden.write_text("old\n", encoding="utf-8")
    monkeypatch.setenv(UPDATE_VARIABLE, "1")
    with pytest.raises(pytest.fail.Exception, match="golden rewritten: review and rerun"):
        check_golden(golden, "new\n")
    assert golden.read_text(encoding="utf-8") == "new\n"


def test_a_plain_run_compares_and_never_writes(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(UPDATE_VARIABLE, raising=False)
    golden = tmp_path / "case.expected"
    with pytest.raises(AssertionError, match="no golden"):
        check_golden(golden, "new\n")
    assert not golden.exists()
    golden.write_text("old\n", encoding="utf-8")
    with pytest.raises(AssertionError):
        check_golden(golden, "new\n")
    assert golden.read_text(encoding="utf-8") == "old\n"


def test_parse_compares_meaning_not_layout(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.delenv(UPDATE_VARIABLE, raising=False)
    golden = tmp_path / "case.json"
    golden.write_text('{\n  "a": 1\n}\n', encoding="utf-8")
    check_golden(golden, '{"a": 1}', parse=json.loads)
    with pytest.raises(AssertionError):
        check_golden(golden, '{"a": 2}', parse=json.loads)
