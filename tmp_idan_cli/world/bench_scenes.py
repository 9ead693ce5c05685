"""World backend: the motion benchmark's scenes (packed, shelf, scatter) built as real planning worlds.

``packed`` stands cylinders in a hexagonal lattice 4-10 mm apart; ``shelf`` adds a static board
0.25 m above the whole table top (a fixture box of this world only: the scenario schema is
unchanged); ``scatter`` drops cylinders and boxes at random, 6 cm or more apart.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

from tmp_idan_cli.schema.scenario import DEFAULT_TABLE, Box, Cylinder, Scene, SceneObject

SCENE_KINDS = ("packed", "shelf", "scatter")
SHELF_CLEARANCE = 0.25  # board underside above the table top
SHELF_THICKNESS = 0.02
RADIUS = 0.02
HEIGHT = 0.12
PACKED_EMPTY_SHARE = 0.3
COLORS = ("red", "green", "blue", "yellow", "orange", "purple")


@dataclass(frozen=True)
class BenchScene:
    """A scene and, for ``shelf``, the board's (centre, half extents)."""

    name: str
    spec: Scene
    board: tuple[tuple[float, float, float], tuple[float, float, float]] | None = None


def packed_objects(rng: random.Random) -> tuple[SceneObject, ...]:
    """Cylinders in a hexagonal lattice with a random gap of 4-10 mm, over the table's middle.

    A share of the sites is left empty, as on a table a run has begun to clear: with every site
    taken no finger fits beside any object, and no grasp (nor a query near one) could be asked.
    """
    gap = rng.uniform(0.004, 0.010)
    pitch = 2 * RADIUS + gap
    row = pitch * math.sqrt(3) / 2
    out: list[SceneObject] = []
    for i in range(int(0.22 / row) + 1):
        x = 0.54 + i * row
        shift = pitch / 2 if i % 2 else 0.0
        for j in range(int(0.40 / pitch) + 1):
            y = -0.20 + shift + j * pitch
            if rng.random() < PACKED_EMPTY_SHARE:
                continue
            out.append(Cylinder(id=f"p{len(out)}", shape="cylinder", position=(round(x, 5), round(y, 5)),
                                radius=RADIUS, height=HEIGHT, color=COLORS[len(out) % len(COLORS)]))
    return tuple(out)


def scattered_objects(rng: random.Random, count: int) -> tuple[SceneObject, ...]:
    """Upright cylinders and boxes at random on the usable table area, centres 6 cm or more apart."""
    out: list[SceneObject] = []
    while len(out) < count:
        x, y = rng.uniform(0.52, 0.78), rng.uniform(-0.40, 0.40)
        if any(math.dist((x, y), o.position) < 0.06 for o in out):
            continue
        k = len(out)
        if rng.random() < 0.3:
            out.append(Box(id=f"s{k}", shape="box", position=(x, y), size=(0.04, 0.04, HEIGHT),
                           yaw=rng.uniform(0, math.pi)))
        else:
            out.append(Cylinder(id=f"s{k}", shape="cylinder", position=(x, y), radius=RADIUS, height=HEIGHT))
    return tuple(out)


def bench_scene(name: str, seed: int) -> BenchScene:
    """The named scene drawn from ``seed`` (the same seed, the same scene)."""
    rng = random.Random(f"{name}:{seed}")
    if name == "packed":
        objects = packed_objects(rng)
    elif name == "shelf":
        objects = scattered_objects(rng, 12)
    elif name == "scatter":
        objects = scattered_objects(rng, 20)
    else:
        raise ValueError(f"unknown bench scene {name!r}; known: {', '.join(SCENE_KINDS)}")
    spec = Scene(objects=objects, target=objects[0].id, seed=seed)
    board = None
    if name == "shelf":
        t = DEFAULT_TABLE
        z = t.height + SHELF_CLEARANCE + SHELF_THICKNESS / 2
        board = ((t.center[0], t.center[1], z), (t.size[0] / 2, t.size[1] / 2, SHELF_THICKNESS / 2))
    return BenchScene(name, spec, board)


def add_board(world, board: tuple[tuple[float, ...], tuple[float, ...]]) -> int:  # type: ignore[no-untyped-def]
    """A static box in the planning world's client (any fixture the planner must avoid)."""
    p, c = world.p, world.client
    col = p.createCollisionShape(p.GEOM_BOX, halfExtents=list(board[1]), physicsClientId=c)
    return int(p.createMultiBody(0, col, -1, list(board[0]), physicsClientId=c))
