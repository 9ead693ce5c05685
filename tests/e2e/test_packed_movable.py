"""Packed tables end solved, or with nothing left that a hand could pick or push (issue 7).

The issue's criterion: no packed layout with surface gaps of 4 mm or more ends
``no_feasible_state`` while some object in it can still be pushed or picked.  Each run here may end
that way (``idle_retries: 1``); when it does, the final scene is read from the simulator and probed
in a fresh world: for every object still on the table, every arm's grasps (IK, a collision-free
pre-shaped hand, the straight approach and lift) and pushes (a clear sweep, IK all along).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from tmp_idan_cli.planning import PlanOptions, plan_scenario
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Scene
from tmp_idan_cli.schema.scenario_loader import load_scenario
from tmp_idan_cli.task_planner.result import PlanStatus
from tmp_idan_cli.tmp_interface.interface import TmpInterface
from tmp_idan_cli.tmp_interface.pick import approach_and_lift, grasp_plans, preshaped
from tmp_idan_cli.tmp_interface.push import CLOSED_FINGERS, _push_plans
from tmp_idan_cli.world.scene_builder import yaw_of

DOMAIN = Path(__file__).resolve().parents[2] / "domains" / "baxter-clutter.yaml"
# (objects, layout seed, surface gaps in metres, grasp kinds): the tightest gaps the issue names,
# and wider; with side grasps only the ring around the target leaves no grasp nor push at all (a
# side grasp needs 25 mm between neighbours), the case the probe must confirm
# (a ten-object lattice, seed 3, 4-8 mm, was solved too: d = 5, 4 stored; left out for time)
CASES = [(7, 1, (0.004, 0.006), "top, side"), (7, 2, (0.006, 0.012), "top, side"), (7, 5, (0.004, 0.006), "side")]


class _FinalScene:
    """A run watcher that keeps the simulator's final poses (it is closed when the run returns)."""

    def start(self, sim) -> None:  # type: ignore[no-untyped-def]
        self.sim = sim

    def __call__(self, event: object) -> None:
        pass

    def finish(self, solved: bool | None = None) -> None:
        self.poses = {oid: self.sim.object_pose(oid) for oid in self.sim.bodies.objects}


def _movable(scene: Scene, poses: dict, on_table: tuple[str, ...]) -> list[tuple[str, str, str]]:  # type: ignore[type-arg]
    """(object, arm, skill) for every pick or push still possible on the table as it was left."""
    objects = tuple(o.model_copy(update={"position": (poses[o.id][0][0], poses[o.id][0][1]), "yaw": yaw_of(poses[o.id][1])})
                    for o in scene.objects if o.id in on_table)
    found = []
    with TmpInterface(scene.model_copy(update={"objects": objects})) as tmpi:
        tk = tmpi.toolkit
        tk.refresh()
        for oid in on_table:
            for arm in Arm:
                for gp in grasp_plans(tk, oid, arm):
                    with preshaped(tk, arm, gp.grasp):
                        if approach_and_lift(tk, gp, oid, arm) is not None:
                            found.append((oid, arm.value, "pick"))
                            break
                with tk.world.saved():
                    tk.world.set_fingers(arm, CLOSED_FINGERS)
                    if _push_plans(tk, arm, oid, set()):
                        found.append((oid, arm.value, "push"))
    return found


@pytest.mark.parametrize(("count", "seed", "gap", "grasps"), CASES,
                         ids=[f"{c}-seed{s}-gap{g[0] * 1000:.0f}mm-{k.replace(', ', '+')}" for c, s, g, k in CASES])
def test_a_packed_table_ends_solved_or_with_nothing_left_to_move(tmp_path: Path, count: int, seed: int,
                                                                 gap: tuple[float, float], grasps: str) -> None:
    path = tmp_path / "packed.yaml"
    path.write_text(
        f"domain: {DOMAIN}\nseed: {seed}\n"
        "limits: {depth: 12, motion_time_s: 5.0, motion_checks: 5000, idle_retries: 1}\n"
        f"grasps: [{grasps}]\n"
        f"clutter: {{count: {count}, seed: {seed}, layout: packed, gap: [{gap[0]}, {gap[1]}], target: center}}\n",
        encoding="utf-8")
    loaded = load_scenario(str(path))
    watcher = _FinalScene()
    report = plan_scenario(loaded, PlanOptions(), watchers=[watcher])
    r, final = report.result, report.final_scene
    assert final is not None and final.held == ()  # no run leaves an object in a hand
    if r.solved:
        assert final.target_in_goal
        return
    assert r.status is PlanStatus.NO_FEASIBLE_STATE, r.message  # an idle graph, retried once, ends the run
    still = _movable(loaded.scenario, watcher.poses, final.on_table)
    assert still == [], f"{r.message}, but these could still move: {still}"
