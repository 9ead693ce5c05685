"""Golden files, one rule for every suite: update mode rewrites a golden and fails the test.

``TMP_IDAN_UPDATE_GOLDENS=1`` writes what the code produced now; a test that then compared it with
what it had just written would always pass, so the rewrite itself fails ("review and rerun"): the
diff is reviewed, and the next plain run is the one that checks.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Callable

import pytest

UPDATE_VARIABLE = "TMP_IDAN_UPDATE_GOLDENS"


def updating() -> bool:
    return os.environ.get(UPDATE_VARIABLE) == "1"


def check_golden(golden: Path, actual: str, parse: Callable[[str], Any] = lambda text: text) -> None:
    """Compare ``actual`` (the file's text) with ``golden``; in update mode write it and fail.

    ``parse`` turns both texts into what is compared (JSON goldens written by hand may differ in layout).
    """
    if updating():
        golden.parent.mkdir(parents=True, exist_ok=True)
        golden.write_text(actual, encoding="utf-8")
        pytest.fail(f"golden rewritten: review and rerun ({golden.name})", pytrace=False)
    assert golden.exists(), f"no golden for {golden.name}: run with {UPDATE_VARIABLE}=1, review, rerun"
    assert parse(actual) == parse(golden.read_text(encoding="utf-8"))
