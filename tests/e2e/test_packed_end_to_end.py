"""End to end on the real Baxter: a packed table (the ``packed`` layout's first ring) is cleared and its target retrieved.

The final scene is read back from the simulator (``RunReport.final_scene``): the target in the
goal area, every removed object in storage, the untouched ones where they stood, no hand full.
"""

from __future__ import annotations

import json
import math
import os
from functools import lru_cache
from pathlib import Path

from test_trace_goldens import GOLDENS, normalised

from tmp_idan_cli.planning import PlanOptions, plan_scenario
from tmp_idan_cli.schema.scenario_loader import load_scenario
from tmp_idan_cli.trace.report import RunReport

SCENARIO = Path(__file__).resolve().parents[1] / "fixtures" / "scenarios" / "e2e" / "packed-7.yaml"


@lru_cache(maxsize=None)
def _packed() -> tuple[RunReport, dict[str, tuple[float, float]], str]:
    loaded = load_scenario(str(SCENARIO))
    scenario = loaded.scenario
    return plan_scenario(loaded, PlanOptions()), {o.id: o.position for o in scenario.objects}, scenario.target


def test_a_packed_ring_is_opened_and_its_target_retrieved() -> None:
    report, start, target = _packed()
    r, scene = report.result, report.final_scene
    assert r.solved, r.message
    # the ring's gaps are thinner than a finger: something must move before the target's grasp fits
    moved = sorted(m.object_id for m in r.rearranged)
    assert moved and r.depth == len(moved) + 1 and r.pushed == ()
    assert scene is not None and scene.target_in_goal and scene.held == () and scene.fallen == ()
    assert sorted(scene.in_storage) == moved
    for oid in scene.on_table:  # read from the simulator: the objects not moved still stand where they were
        x, y, _ = scene.positions[oid]
        assert math.dist((x, y), start[oid]) < 0.01, oid
    assert len(scene.on_table) == len(start) - 1 - len(moved)


def test_the_packed_trace_matches_its_golden() -> None:
    # Rewrite on purpose with TMP_IDAN_UPDATE_GOLDENS=1.
    report, _, _ = _packed()
    actual = normalised({k: v for k, v in report.to_json().items() if k != "scenario"})
    golden = GOLDENS / "packed-7.json"
    if os.environ.get("TMP_IDAN_UPDATE_GOLDENS") == "1":
        golden.write_text(json.dumps(actual, indent=1) + "\n", encoding="utf-8")
    assert golden.exists(), "no golden for packed-7: run with TMP_IDAN_UPDATE_GOLDENS=1"
    assert actual == json.loads(golden.read_text(encoding="utf-8"))
