"""The push, table buffers, a full storage and injected faults on the real robot model, read back from the simulator."""

from __future__ import annotations

import math

from interface_scenes import FREE
from scene_objects import cylinder, region

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm, Place
from tmp_idan_cli.schema.scenario import Faults
from tmp_idan_cli.task_planner.protocol import AckStatus, Task
from tmp_idan_cli.tmp_interface.interface import TmpInterface
from tmp_idan_cli.tmp_interface.push import MIN_TRAVEL


def _xy(tmpi: TmpInterface, oid: str) -> tuple[float, float]:
    (x, y, _), _ = tmpi.sim.object_pose(oid)
    return x, y


def test_push_slides_an_object_away_from_the_target_and_leaves_it_upright(free_scene) -> None:  # type: ignore[no-untyped-def]
    red, before = _xy(free_scene, "red"), _xy(free_scene, "b1")
    ack = free_scene.execute(Task("push", "b1", Arm.RIGHT))
    assert ack.status is AckStatus.SUCCESS, ack.message
    after = _xy(free_scene, "b1")
    assert math.dist(before, after) >= MIN_TRAVEL
    assert math.dist(after, red) > math.dist(before, red)
    assert free_scene.knowledge.location("b1") is Location.TABLE  # upright, on the table
    assert free_scene.sim.holding(Arm.RIGHT) is None
    assert math.dist(_xy(free_scene, "red"), red) < 0.005  # the target was not disturbed


def test_a_held_object_goes_to_a_table_buffer_away_from_the_target(free_scene) -> None:  # type: ignore[no-untyped-def]
    assert free_scene.execute(Task("pick", "g1", Arm.LEFT)).ok
    ack = free_scene.execute(Task("place", "g1", Arm.LEFT, Place.TABLE))
    assert ack.status is AckStatus.SUCCESS, ack.message
    assert free_scene.knowledge.location("g1") is Location.TABLE
    assert math.dist(_xy(free_scene, "g1"), _xy(free_scene, "red")) >= 0.15
    assert free_scene.sim.holding(Arm.LEFT) is None


def test_a_full_storage_answers_no_room_and_keeps_the_object_for_a_buffer() -> None:
    # A storage of one slot, already taken: the object stays in the hand for the table buffer.
    tiny = region((0.50, -0.62), (0.05, 0.05), -0.10)
    scene = FREE.model_copy(update={"storage": tiny, "objects": FREE.objects + (cylinder("s1", (0.50, -0.62)),)})
    with TmpInterface(scene) as tmpi:
        assert tmpi.knowledge.location("s1") is Location.STORAGE
        assert tmpi.execute(Task("pick", "red", Arm.RIGHT)).ok
        full = tmpi.execute(Task("place", "red", Arm.RIGHT, Place.STORAGE))
        assert full.status is AckStatus.NO_ROOM and full.executions == 0
        assert tmpi.sim.holding(Arm.RIGHT) == "red"
        buffered = tmpi.execute(Task("place", "red", Arm.RIGHT, Place.TABLE))
        assert buffered.status is AckStatus.SUCCESS, buffered.message
        assert tmpi.knowledge.location("red") is Location.TABLE and tmpi.sim.holding(Arm.RIGHT) is None


def test_an_injected_grasp_miss_leaves_the_object_and_an_empty_hand() -> None:
    with TmpInterface(FREE.model_copy(update={"faults": Faults(grasp_miss=1.0, seed=7)})) as tmpi:
        before = _xy(tmpi, "red")
        ack = tmpi.execute(Task("pick", "red", Arm.RIGHT))
        assert ack.status is AckStatus.EXECUTION_FAILED and ack.faults == ("grasp_miss",)
        assert ack.executions > 0  # the robot moved: the next graph grows on this configuration
        assert tmpi.sim.holding(Arm.RIGHT) is None and tmpi.knowledge.location("red") is Location.TABLE
        assert math.dist(_xy(tmpi, "red"), before) < 0.01


def test_an_injected_slip_drops_the_carried_object() -> None:
    with TmpInterface(FREE.model_copy(update={"faults": Faults(slip=1.0, seed=7)})) as tmpi:
        assert tmpi.execute(Task("pick", "red", Arm.RIGHT)).ok  # a slip strikes while carrying only
        ack = tmpi.execute(Task("place", "red", Arm.RIGHT, Place.STORAGE))
        assert ack.status is AckStatus.EXECUTION_FAILED and ack.faults == ("slip",)
        assert tmpi.sim.holding(Arm.RIGHT) is None
        assert tmpi.knowledge.location("red") is not Location.STORAGE


def test_faults_are_drawn_from_their_own_seed() -> None:
    from tmp_idan_cli.tmp_interface.faults import FaultInjector

    injectors = [FaultInjector(Faults(grasp_miss=0.3), s) for s in (7, 7, 8)]
    draws = [[f.strikes("grasp_miss") for _ in range(50)] for f in injectors]
    assert draws[0] == draws[1] and draws[0] != draws[2]
    assert 5 <= sum(draws[0]) <= 25
    assert not any(FaultInjector(Faults(), 7).strikes("slip") for _ in range(50))


def test_adding_slips_leaves_the_grasp_miss_draws_as_they_were() -> None:
    from tmp_idan_cli.tmp_interface.faults import FaultInjector

    alone, mixed = FaultInjector(Faults(grasp_miss=0.3), 7), FaultInjector(Faults(grasp_miss=0.3, slip=0.5), 7)
    misses_alone = [alone.strikes("grasp_miss") for _ in range(30)]
    misses_mixed = []
    for _ in range(30):
        misses_mixed.append(mixed.strikes("grasp_miss"))
        mixed.strikes("slip")
    assert misses_alone == misses_mixed
