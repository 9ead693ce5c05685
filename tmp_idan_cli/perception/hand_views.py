"""Scene perception: where the wrist cameras look from when a shelf board hides the table from the head.

Each arm holds its hand camera in front of the shelf's opening, just below the board, its optical
axis tilted down along the shelf: the left arm watches the left half (y > 0), the right arm the
right half.  This module only says where the camera should be (``look_pose``) and which view the
camera link gives once the arm is there (``link_view``); moving the arm is the TMP interface's job.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from tmp_idan_cli.schema.domain import Arm

if TYPE_CHECKING:
    from tmp_idan_cli.schema.scenario import Scene

# The camera this far in front of the shelf's front edge: the gripper frame, 14 cm ahead of it along
# the axis, then stays outside the shelf, where no unseen object can stand.
EYE_BEFORE_EDGE = 0.16
EYE_BELOW_BOARD = 0.005  # m: the camera just below the board's underside, as high as it can see from
AIM_ABOVE_TABLE = 0.04  # m: the axis meets the shelf's middle at this height above its top
Vector = tuple[float, float, float]


def look_pose(scene: Scene, arm: Arm) -> tuple[Vector, Vector]:
    """(eye, aim) of the arm's hand camera for the scene's shelf: its half of the opening."""
    table, board = scene.table, scene.shelf_board
    assert board is not None, "a look pose is for a shelf"
    side = 1.0 if arm is Arm.LEFT else -1.0
    y = table.center[1] + side * table.size[1] / 4
    eye = (table.center[0] - table.size[0] / 2 - EYE_BEFORE_EDGE, y, board.bottom - EYE_BELOW_BOARD)
    aim = (table.center[0] + table.size[0] / 4, y, table.height + AIM_ABOVE_TABLE)
    return eye, aim


def camera_frame(eye: Vector, aim: Vector, roll: float) -> tuple[Vector, Vector, Vector]:
    """The camera link's x, y, z axes with +z from ``eye`` to ``aim`` and x turned ``roll`` from the horizontal."""
    d = [a - e for a, e in zip(aim, eye)]
    n = math.sqrt(sum(v * v for v in d))
    z = (d[0] / n, d[1] / n, d[2] / n)
    h = (-z[1], z[0], 0.0)  # horizontal, across the axis
    hn = math.hypot(h[0], h[1])
    h = (h[0] / hn, h[1] / hn, 0.0)
    v = (z[1] * h[2] - z[2] * h[1], z[2] * h[0] - z[0] * h[2], z[0] * h[1] - z[1] * h[0])  # z × h
    c, s = math.cos(roll), math.sin(roll)
    x = tuple(c * a + s * b for a, b in zip(h, v))
    y = (z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0])
    return x, y, z  # type: ignore[return-value]


def link_view(position: Vector, orientation: tuple[float, float, float, float]) -> tuple[Vector, Vector, Vector]:
    """(eye, aim, up) of a camera link's pose: along its +z, read upright (up: its axis nearest the
    world's up, so that the picture's 640 columns lie across the shelf)."""
    from tmp_idan_cli.world.transforms import rotate

    z = rotate(orientation, (0.0, 0.0, 1.0))
    candidates = [rotate(orientation, a) for a in ((1.0, 0, 0), (-1.0, 0, 0), (0, 1.0, 0), (0, -1.0, 0))]
    up = max(candidates, key=lambda a: a[2])
    aim = tuple(p + d for p, d in zip(position, z))
    return tuple(position), aim, up  # type: ignore[return-value]
