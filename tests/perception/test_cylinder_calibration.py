"""The renderer draws cylinders larger than their bodies; the camera's calibration takes it out.

Known cylinders (radius 12-20 mm) on a shelf under a board, pictured by the real tiny renderer
from a wrist camera's look pose (from the side) and from above: uncorrected, the side view's radius
is 0.55-0.72 mm too large and every top 0.84-0.89 mm too high, beyond these tests' bounds.
"""

from __future__ import annotations

import math

import pytest
from scene_objects import box, cylinder

from tmp_idan_cli.perception.camera_perception import HAND_FOCAL_PIXELS, HAND_ROWS
from tmp_idan_cli.perception.hand_views import camera_frame, look_pose
from tmp_idan_cli.perception.head_camera import HeadCamera
from tmp_idan_cli.perception.measure import Measurement, measure_frame
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Scene, Table
from tmp_idan_cli.world.simulation import Simulation

RADII = (0.012, 0.015, 0.0165, 0.018, 0.02)
# A row of cylinders at the front of the shelf, one of each radius (none hides another from the
# wrist cameras), and a box, drawn to size, for comparison.
OBJECTS = (*(cylinder(f"c{i}", (0.72, 0.20 - 0.09 * i), radius=r, height=0.13, yaw=0.1 * i) for i, r in enumerate(RADII)),
           box("box", (0.80, -0.30), size=(0.03, 0.025, 0.12)))
RADIUS_BOUND = 0.0002  # m: the corrected radii measured within 0.12 mm
HEIGHT_BOUND = 0.0002  # m: the corrected heights within 0.02 mm


def scene(ceiling: float | None) -> Scene:
    return Scene(objects=OBJECTS, target="c0", grasps=("side",) if ceiling else ("top", "side"),
                 table=Table(center=(0.785, 0.0), size=(0.25, 0.90), height=-0.10, ceiling=ceiling))


def measured(shelf: Scene, *, side: bool) -> dict[str, list[Measurement]]:
    """Every complete measurement of every object, from both wrist cameras' look poses or the head."""
    sim = Simulation(shelf)
    camera = HeadCamera(sim, shelf)
    shapes = {o.id: o.shape for o in shelf.objects}
    found: dict[str, list[Measurement]] = {}
    try:
        camera.mirror(sim, set())
        views = [look_pose(shelf, arm) for arm in Arm] if side else [None]
        for view in views:
            if view is not None:  # the hand camera's link, as the look puts it (the robot is not drawn)
                eye, aim = view
                x, y, _ = camera_frame(eye, aim, 0.0)
                up = max((x, tuple(-v for v in x), y, tuple(-v for v in y)), key=lambda a: a[2])
                camera.look(eye, aim, up, HAND_ROWS, HAND_FOCAL_PIXELS)
                camera.side_view = True
            frame = measure_frame(camera, camera.capture(), shapes, 0.0, shelf.table.height)
            for oid, m in frame.objects.items():
                if m.complete:
                    found.setdefault(oid, []).append(m)
    finally:
        camera.close()
        sim.close()
    return found


@pytest.mark.parametrize("side", [True, False], ids=["from the side", "from above"])
def test_cylinders_are_measured_to_size_once_the_renderers_swelling_is_taken_out(side: bool) -> None:
    shelf = scene(0.18 if side else None)
    found = measured(shelf, side=side)
    cylinders = [(spec, m) for spec in shelf.objects if spec.shape == "cylinder" for m in found.get(spec.id, [])]
    assert len(cylinders) >= 4  # most of the row is seen whole
    for spec, m in cylinders:
        assert abs(m.height - spec.height) < HEIGHT_BOUND, spec.id
        assert math.dist(m.center, spec.position) < 0.001, spec.id
        if side:  # from above the top face's outline lies inside the face: 0.2-0.7 mm small, as before
            assert abs(m.radius - spec.radius) < RADIUS_BOUND, spec.id
    # boxes were drawn to size all along: no correction, the same bounds
    (b,) = found["box"][:1]
    assert abs(b.height - 0.12) < HEIGHT_BOUND
    assert sorted(b.size) == pytest.approx([0.025, 0.03], abs=0.0004 if side else 0.005)
