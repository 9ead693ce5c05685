"""Paths of the schema-layer test data (a uniquely named module: every test folder has a conftest)."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
FIXTURES = ROOT / "tests" / "fixtures"
SHARED_ANDOR = sorted((FIXTURES / "andor" / "shared").glob("*.txt"))
