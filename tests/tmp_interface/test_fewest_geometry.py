"""The blocking relation on the real Baxter world, hand-made scenes with known answers, and
``--selection fewest`` against ``paper`` end to end.

``blocked-target``: the target in a tight ring of four cuboids.  ``front`` (on the robot's side)
has a clear grasp, and its neighbours' grasps pass through the target; the target's grasps all
need two of the ring gone, ``back`` and ``front`` being a pair that can be cleared in order.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tmp_idan_cli.knowledge.blocking import exhaustive_minimum
from tmp_idan_cli.schema.domain_loader import load_domain
from tmp_idan_cli.schema.scenario_loader import load_scenario
from tmp_idan_cli.task_planner.loop import run_plan
from tmp_idan_cli.tmp_interface.interface import TmpInterface

ROOT = Path(__file__).resolve().parents[2]


def _scenario(name: str):  # type: ignore[no-untyped-def]
    return load_scenario(str(ROOT / "scenarios" / f"{name}.yaml")).scenario


@pytest.fixture(scope="module")
def boxed_in():  # type: ignore[no-untyped-def]
    with TmpInterface(_scenario("blocked-target")) as tmpi:
        yield tmpi


def test_the_blocking_relation_of_a_ringed_target(boxed_in) -> None:  # type: ignore[no-untyped-def]
    relation = boxed_in.blocking_relation("red", every_object=True)
    assert relation is not None
    assert relation.free_given("front", frozenset())  # the ring's robot side has a clear grasp
    assert relation.free_given("far", frozenset())  # far from the ring, nothing in its way
    assert not relation.free_given("red", frozenset())
    assert not relation.free_given("red", frozenset({"front"}))  # one gap is not enough for a hand
    assert relation.frees_target(frozenset({"back", "front"}))
    assert all("far" not in s for s in relation.grasps["red"])


def test_the_exhaustive_minimum_and_fewest_agree(boxed_in) -> None:  # type: ignore[no-untyped-def]
    minimum = exhaustive_minimum(boxed_in.blocking_relation("red", every_object=True))
    assert minimum is not None and sorted(minimum) == ["back", "front"]
    order = boxed_in.fewest_order()
    assert order[-1] == "red" and len(order) - 1 == len(minimum)
    assert boxed_in.blocking_relation("red").free_given(order[0], frozenset())  # the first is free now
    decided = len(boxed_in.decisions_s)
    assert boxed_in.fewest_order() == order  # the same table again: looked up, not a decision
    assert len(boxed_in.decisions_s) == decided


def test_fewest_moves_the_minimum_and_no_more_than_paper() -> None:
    domain = load_domain(str(ROOT / "domains" / "baxter-clutter.yaml")).domain
    moved = {}
    for strategy in ("paper", "fewest"):
        with TmpInterface(_scenario("blocked-target")) as tmpi:
            result = run_plan(domain, tmpi.knowledge, tmpi, strategy=strategy)
        assert result.solved, (strategy, result.status)
        moved[strategy] = [m.object_id for m in result.rearranged]
    assert sorted(moved["fewest"]) == ["back", "front"]
    assert len(moved["fewest"]) <= len(moved["paper"])


@pytest.fixture(scope="module")
def columns_20():  # type: ignore[no-untyped-def]
    """The paper-like bench's first 20-object table (columns, side grasps only)."""
    from tmp_idan_cli.bench.profiles import PROFILES
    from tmp_idan_cli.bench.runs import RunSpec, load_run_scenario, run_seed

    spec = RunSpec(20, 0, run_seed(0, 20, 0), "fewest", axes=PROFILES["paper-like"])
    with TmpInterface(load_run_scenario(spec).scenario) as tmpi:
        yield tmpi


def _pick_accepts_a_straight_approach(tmpi: TmpInterface, object_id: str) -> bool:
    """What the pick skill checks before it plans to the pre-grasp: a collision-free grasp and
    pre-grasp, a straight approach (clear of the neighbours when descending) and lift."""
    from tmp_idan_cli.schema.domain import Arm
    from tmp_idan_cli.tmp_interface.pick import approach_and_lift, grasp_plans, preshaped

    tk = tmpi.toolkit
    tk.refresh()
    for arm in Arm:
        for gp in grasp_plans(tk, object_id, arm):
            with preshaped(tk, arm, gp.grasp):
                if approach_and_lift(tk, gp, object_id, arm) is not None:
                    return True
    return False


def test_what_the_relation_calls_free_the_pick_can_approach_and_lift(columns_20) -> None:  # type: ignore[no-untyped-def]
    # Before the relation swept the hand pre-shaped, kept a descending hand the pick's clearance
    # from the neighbours and dropped lifts through the robot itself, 4 of the 8 objects free by
    # the relation here were refused by the pick (obj10's left lifts ran into the right arm).
    target = columns_20.scene.target
    relation = columns_20.blocking_relation(target)
    free = [o for o in relation.grasps if o != target and relation.free_given(o, frozenset())]
    assert free, "the sequence must start somewhere"
    refused = [o for o in free if not _pick_accepts_a_straight_approach(columns_20, o)]
    assert refused == []
