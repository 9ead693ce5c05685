"""Small real scenes (Baxter in PyBullet, OMPL) the TMP-interface tests share.

A module of its own, not the conftest: ``from conftest import`` resolves to whichever
conftest is first on the path when several test folders run together."""

from __future__ import annotations

import math

from scene_objects import box, cylinder

from tmp_idan_cli.schema.scenario import Limits, Scene

LIMITS = Limits(depth=10, motion_time_s=1.0, motion_checks=8000)

FREE = Scene(
    objects=(
        cylinder("red", (0.62, -0.12), color="red"),
        box("b1", (0.70, 0.10), size=(0.04, 0.04, 0.12), yaw=0.3, color="blue"),
        cylinder("g1", (0.60, 0.18), color="green"),
    ),
    target="red",
    limits=LIMITS,
    seed=3,
)

_C, _D = (0.68, 0.05), 0.046
# The target ringed by six cylinders 6 mm away: no finger fits between them.
RINGED = Scene(
    objects=(cylinder("red", _C, color="red"),)
    + tuple(cylinder(f"n{i}", (_C[0] + _D * math.cos(i * math.pi / 3), _C[1] + _D * math.sin(i * math.pi / 3)))
            for i in range(6)),
    target="red",
    limits=LIMITS,
    seed=1,
)
