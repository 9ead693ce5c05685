"""Golden static solutions of the authors' own ANDOR graphs (expected costs and orders computed by hand).

Each ``tests/fixtures/solve/NAME.json`` names its input graph (relative to ``tests/fixtures``) and
the expected goal, cost and hyper-arc order.  ``TMP_IDAN_UPDATE_GOLDENS=1`` rewrites them from the
solver on purpose (and fails: review, rerun); the checked-in ones were worked out by hand from the files.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from golden_files import check_golden

from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.andor.solve import solve
from tmp_idan_cli.schema.andor_text import read_andor

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"
GOLDENS = sorted((FIXTURES / "solve").glob("*.json"))


def test_every_shared_graph_has_a_golden() -> None:
    shared = {p.stem for p in (FIXTURES / "andor" / "shared").glob("*.txt")}
    assert shared and shared <= {p.stem for p in GOLDENS}


@pytest.mark.parametrize("golden", GOLDENS, ids=lambda p: p.stem)
def test_solve_matches_golden(golden: Path) -> None:
    expected = json.loads(golden.read_text())
    loaded = read_andor(str(FIXTURES / expected["graph"]))
    result = solve(AndOrGraph.from_domain(loaded.domain))
    actual = {"graph": expected["graph"], **result.to_json()}
    del actual["ignored_terms"]  # ANDOR costs are plain numbers
    check_golden(golden, json.dumps(actual, indent=2) + "\n", parse=json.loads)
