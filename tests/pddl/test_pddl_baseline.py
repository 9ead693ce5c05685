"""The replanning baseline end to end on a real scene, against our own planner on the same scene.

The forced case: the target stands in a half ring of three cylinders 6 mm away (no finger fits
between them).  The geometry names exactly one of them (``n4``) in the way of the target's
cheapest grasp, and once it is gone the target can be picked.  Fast Downward then has exactly
one object to remove, and our planner with the ``blockers`` selection moves the reported blocker
first: both must remove ``n4`` and nothing else, then retrieve the target.
"""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from scene_objects import cylinder

from tmp_idan_cli.pddl.relations import observe_relations
from tmp_idan_cli.pddl.replanning import run_baseline
from tmp_idan_cli.schema.domain_loader import load_domain
from tmp_idan_cli.schema.scenario import Limits, Scene
from tmp_idan_cli.task_planner.loop import run_plan
from tmp_idan_cli.tmp_interface.interface import TmpInterface

DOMAIN = Path(__file__).resolve().parents[2] / "domains" / "baxter-clutter.yaml"
_C, _D = (0.68, 0.05), 0.046
HALF_RING = Scene(
    objects=(cylinder("red", _C, color="red"),)
    + tuple(cylinder(f"n{i}", (_C[0] + _D * math.cos(i * math.pi / 3),
                                             _C[1] + _D * math.sin(i * math.pi / 3))) for i in (2, 3, 4)),
    target="red",
    limits=Limits(depth=10, motion_time_s=1.0, motion_checks=8000),
    seed=1,
)


@pytest.fixture
def half_ring():  # type: ignore[no-untyped-def]
    with TmpInterface(HALF_RING) as tmpi:
        yield tmpi


def test_the_geometry_names_one_blocker(half_ring) -> None:  # type: ignore[no-untyped-def]
    relations = observe_relations(half_ring, depth=1)
    assert relations.blockers_of("red") == ["n4"]
    assert relations.queries >= 2  # the target, then its blocker
    assert relations.geometry_s > 0


def test_fast_downward_removes_what_our_planner_removes(half_ring) -> None:  # type: ignore[no-untyped-def]
    baseline = run_baseline(half_ring)
    assert baseline.solved, baseline.status
    assert baseline.removed == ["n4"]
    assert [s.action.split("(")[0] for s in baseline.steps if s.ack == "success"][-1] == "place-goal"
    assert all(s.search_s is not None and s.total_s >= s.search_s for s in baseline.steps)

    with TmpInterface(HALF_RING) as tmpi:
        ours = run_plan(load_domain(str(DOMAIN)).domain, tmpi.knowledge, tmpi, strategy="blockers")
    assert ours.solved
    assert [m.object_id for m in ours.rearranged] == baseline.removed
