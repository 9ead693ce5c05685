"""The head camera on the real PyBullet scene: measured shapes, stable ids, discovery, seeded noise."""

from __future__ import annotations

import math

import pytest

from scene_objects import box, cylinder

from tmp_idan_cli.perception.camera_perception import CameraPerception
from tmp_idan_cli.perception.quality import size_error
from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.scenario import Scene
from tmp_idan_cli.world.simulation import Simulation

# A cylinder and a turned box in the open, and a short cylinder hidden behind a tall box.
SCENE = Scene(
    objects=(
        cylinder("red", (0.66, 0.20), radius=0.019, height=0.11, color="red"),
        box("box", (0.55, -0.25), size=(0.035, 0.025, 0.13), yaw=0.4, color="blue"),
        box("wall", (0.60, 0.0), size=(0.035, 0.08, 0.18), color="gray"),
        cylinder("short", (0.665, 0.0), radius=0.018, height=0.04, color="yellow"),
    ),
    target="red",
)


@pytest.fixture()
def sim():  # type: ignore[no-untyped-def]
    s = Simulation(SCENE)
    yield s
    s.close()


def perceive(sim: Simulation, **kwargs) -> CameraPerception:  # type: ignore[no-untyped-def]
    return CameraPerception(sim, SCENE, **kwargs)


def move(sim: Simulation, object_id: str, xy: tuple[float, float]) -> None:
    """Put an object elsewhere on the table, as a manipulation would, and let it settle."""
    spec = SCENE.object(object_id)
    z = SCENE.table.height + spec.full_height / 2
    sim.p.resetBasePositionAndOrientation(sim.bodies.objects[object_id], (xy[0], xy[1], z), (0, 0, 0, 1),
                                          physicsClientId=sim.client)
    sim.step(30)


def test_known_shapes_are_measured_within_three_millimetres(sim: Simulation) -> None:
    camera = perceive(sim)
    try:
        seen = camera.observe().objects
        for oid in ("red", "box", "wall"):
            o = seen[oid]
            true_pos, _ = sim.object_pose(oid)
            assert math.dist(o.position, true_pos) < 0.003, oid
            assert size_error(o.spec, SCENE.object(oid)) < 0.003, oid
            assert o.location is Location.TABLE
        assert seen["box"].spec.shape == "box" and seen["red"].spec.shape == "cylinder"
        # the box's yaw, modulo its quarter-turn symmetry
        assert math.cos(4 * (seen["box"].yaw - 0.4)) == pytest.approx(1.0, abs=1e-3)
    finally:
        camera.close()


def test_an_object_hidden_behind_a_taller_one_is_discovered_when_it_is_removed(sim: Simulation) -> None:
    first: list[str] = []
    camera = perceive(sim, on_first_seen=lambda oid, obs: first.append(oid))
    try:
        start = camera.observe()
        assert "short" not in start.objects and {"red", "box", "wall"} <= set(start.objects)
        assert camera.quality()["seen_at_start"] == 3
        assert start.hidden == ()  # the target is in view: there is nothing to search for
        move(sim, "wall", (0.52, 0.30))
        after = camera.observe()
        assert "short" in after.objects
        assert math.dist(after.objects["short"].position[:2], (0.665, 0.0)) < 0.003
        assert first == ["red", "box", "wall", "short"]  # each object announced once, in order seen
    finally:
        camera.close()


def test_ids_stay_with_their_objects_across_frames(sim: Simulation) -> None:
    camera = perceive(sim)
    try:
        before = camera.observe().objects
        move(sim, "red", (0.56, 0.12))
        after = camera.observe().objects
        assert set(after) == set(before)
        assert math.dist(after["red"].position[:2], (0.56, 0.12)) < 0.003
        # the others did not move, and keep their ids and estimates
        for oid in ("box", "wall"):
            assert math.dist(after[oid].position, before[oid].position) < 0.001
        assert camera.observations == 2
        camera.observe()  # nothing moved since: the same picture, not a new observation
        assert camera.observations == 2
    finally:
        camera.close()


def test_seeded_depth_noise_is_reproducible_and_moves_the_estimates(sim: Simulation) -> None:
    def estimates(**kwargs) -> dict[str, tuple[float, ...]]:  # type: ignore[no-untyped-def]
        camera = perceive(sim, **kwargs)
        try:
            objects = camera.observe().objects
            return {oid: (*o.position, o.spec.footprint_radius, o.spec.full_height) for oid, o in objects.items()}
        finally:
            camera.close()

    clean = estimates()
    noisy = estimates(depth_noise=0.002, seed=3)
    assert noisy == estimates(depth_noise=0.002, seed=3)
    assert noisy != estimates(depth_noise=0.002, seed=4)
    assert noisy != clean
    for oid, values in noisy.items():  # 2 mm of depth noise still gives estimates within a centimetre
        assert math.dist(values[:3], clean[oid][:3]) < 0.01


def test_an_object_knocked_out_of_view_is_gone_once_its_place_is_seen_empty(sim: Simulation) -> None:
    camera = perceive(sim)
    try:
        camera.observe()
        move(sim, "wall", (0.52, 0.30))
        assert "short" in camera.observe().objects
        # the wall back in front: the short cylinder is hidden again, not gone
        move(sim, "wall", (0.60, 0.0))
        hidden_again = camera.observe()
        assert "short" in hidden_again.objects and hidden_again.gone == frozenset()
        # knocked off the table while hidden: its place cannot be seen, so it is still remembered there
        sim.p.resetBasePositionAndOrientation(sim.bodies.objects["short"], (0.66, 0.62, -0.90), (0, 0, 0, 1),
                                              physicsClientId=sim.client)
        sim.step(30)
        assert "short" in camera.observe().objects
        # the wall moved away again: the camera sees through where it stood
        move(sim, "wall", (0.52, 0.30))
        after = camera.observe()
        assert "short" not in after.objects and after.gone == frozenset({"short"})
        assert {"red", "box", "wall"} <= set(after.objects)
        # seen again on the table, it is known again, at its new place
        move(sim, "short", (0.56, 0.10))
        back = camera.observe()
        assert "short" in back.objects and back.gone == frozenset()
        assert math.dist(back.objects["short"].position[:2], (0.56, 0.10)) < 0.003
    finally:
        camera.close()
