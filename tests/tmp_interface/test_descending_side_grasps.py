"""Side grasps deep in columns: a level hand's wrist runs into the neighbouring columns, a descending one rides above.

A hand-made slice of a ``columns`` table (Baxter in PyBullet): the target in the back row with its
own column cleared in front of it, and the columns either side (6.3 cm apart, as the layout puts
them) still full.  A level side grasp holds the 12 cm wrist and the 10 cm gripper base at the
objects' height, 8-33 cm behind the grasp, so every one of them meets a neighbour (or the table,
or has no IK); the grasps descending 35 degrees pass above the neighbours' tops and the pick
lifts the target without moving them.
"""

from __future__ import annotations

import math

from scene_objects import cylinder

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Limits, Scene
from tmp_idan_cli.task_planner.protocol import Task
from tmp_idan_cli.tmp_interface.interface import TmpInterface
from tmp_idan_cli.tmp_interface.pick import approach_and_lift, grasp_plans, preshaped

_PITCH_Y, _PITCH_X = 0.063, 0.057  # the columns layout's pitches for 3.4 cm objects
_TARGET = (0.76, -0.02)
DEEP = Scene(
    objects=(cylinder("t", _TARGET, radius=0.017, height=0.12, color="red"),)
    + tuple(cylinder(f"n{i}", (_TARGET[0] - row * _PITCH_X, _TARGET[1] + side * _PITCH_Y), radius=0.017, height=0.12)
            for i, (row, side) in enumerate((r, s) for r in range(4) for s in (-1, 1))),
    target="t", grasps=("side",), limits=Limits(depth=4, motion_time_s=20.0, motion_checks=8000), seed=3)


def _clear_plans(tmpi: TmpInterface, level: bool) -> int:
    """Grasps of the target with IK, collision-free at the grasp and pre-grasp, and a clear approach and lift."""
    tk = tmpi.toolkit
    tk.refresh()
    found = 0
    for arm in Arm:
        for gp in grasp_plans(tk, "t", arm):
            if (gp.grasp.descent == 0.0) != level:
                continue
            with preshaped(tk, arm, gp.grasp):
                found += approach_and_lift(tk, gp, "t", arm) is not None
    return found


def test_between_full_columns_only_a_descending_side_grasp_reaches_the_back_row_and_it_lifts_the_target() -> None:
    with TmpInterface(DEEP) as tmpi:
        assert _clear_plans(tmpi, level=True) == 0
        assert _clear_plans(tmpi, level=False) > 0
        ack = tmpi.execute(Task("pick", "t", Arm.LEFT))
        if not ack.ok:
            ack = tmpi.execute(Task("pick", "t", Arm.RIGHT))
        assert ack.ok, ack.message
        truth = tmpi.truth.observe()  # the simulator's own scene, not the planner's model
        assert truth.objects["t"].location is Location.HELD
        assert truth.objects["t"].position[2] > DEEP.table.height + 0.10
        for spec in DEEP.objects[1:]:  # the hand came down over the neighbours without touching them
            n = truth.objects[spec.id]
            assert n.location is Location.TABLE
            assert math.dist(n.position[:2], spec.position) < 0.003
