"""The pick's memory of objects with no collision-free grasp (``tmp_interface/grasp_memory.py``), on
the real robot model: the answer comes from memory while nothing that decided it moved, and the
planning world is asked again once an obstacle has moved."""

from __future__ import annotations

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.task_planner.protocol import AckStatus, Task


def _counting_ik(tmpi, monkeypatch) -> list[int]:  # type: ignore[no-untyped-def]
    calls = [0]
    solve = tmpi.toolkit.ik

    def ik(*args, **kwargs):  # type: ignore[no-untyped-def]
        calls[0] += 1
        return solve(*args, **kwargs)

    monkeypatch.setattr(tmpi.toolkit, "ik", ik)
    return calls


def test_no_grasp_is_remembered_until_an_obstacle_moves(ringed_scene, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    tmpi = ringed_scene
    calls = _counting_ik(tmpi, monkeypatch)
    first = tmpi.execute(Task("pick", "red", Arm.LEFT))
    assert first.status is AckStatus.NO_IK, first.message
    assert calls[0] > 0
    # what stood in the way is recorded: the ring's cylinders
    entry = tmpi.toolkit.grasp_failures._none[("pick", "red", Arm.LEFT)]
    assert {oid for oid, _ in entry.obstacles} <= {f"n{i}" for i in range(6)} and entry.obstacles

    calls[0] = 0
    again = tmpi.execute(Task("pick", "red", Arm.LEFT))
    assert (again.status, again.message) == (first.status, first.message)
    assert calls[0] == 0 and tmpi.toolkit.grasp_failures.reused == 1

    # the other arm was never asked: its answer is not taken from the left arm's
    assert not tmpi.toolkit.grasp_failures.blocked("red", Arm.RIGHT, "pick")

    # one obstacle taken off the ring (in the simulator): the pick asks the planning world again
    sim = tmpi.sim
    moved = next(oid for oid, _ in entry.obstacles)
    sim.p.resetBasePositionAndOrientation(sim.bodies.objects[moved], (0.55, -0.35, -0.04), (0, 0, 0, 1),
                                          physicsClientId=sim.client)
    sim.step(120)
    calls[0] = 0
    tmpi.execute(Task("pick", "red", Arm.LEFT))
    assert calls[0] > 0 and tmpi.toolkit.grasp_failures.reused == 1


def test_no_clear_push_is_remembered_until_a_neighbour_moves(ringed_scene, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    from tmp_idan_cli.tmp_interface import push

    tmpi = ringed_scene
    searched = [0]
    directions = push.push_directions

    def counted(*args, **kwargs):  # type: ignore[no-untyped-def]
        searched[0] += 1
        return directions(*args, **kwargs)

    monkeypatch.setattr(push, "push_directions", counted)
    first = tmpi.execute(Task("push", "red", Arm.RIGHT))
    assert first.status is AckStatus.NO_IK and first.message == "no clear push of red for the right arm"
    entry = tmpi.toolkit.grasp_failures._none[("push", "red", Arm.RIGHT)]
    assert {f"n{i}" for i in range(6)} <= {oid for oid, _ in entry.obstacles}  # the ring rules out every direction

    searches = searched[0]  # one a stroke length (push.PUSH_DISTANCES)
    again = tmpi.execute(Task("push", "red", Arm.RIGHT))
    assert (again.status, again.message) == (first.status, first.message) and searched[0] == searches

    sim = tmpi.sim
    sim.p.resetBasePositionAndOrientation(sim.bodies.objects["n3"], (0.55, -0.35, -0.04), (0, 0, 0, 1),
                                          physicsClientId=sim.client)
    sim.step(120)
    tmpi.execute(Task("push", "red", Arm.RIGHT))
    assert searched[0] > searches
