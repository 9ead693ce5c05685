"""Fixtures for the schema-layer tests."""

from __future__ import annotations

from pathlib import Path

import pytest
from schema_paths import ROOT


@pytest.fixture
def at_root(monkeypatch: pytest.MonkeyPatch) -> Path:
    """Run from the repository root so that relative paths print as in the goldens."""
    monkeypatch.chdir(ROOT)
    return ROOT
