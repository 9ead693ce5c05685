"""Schema layer: the pydantic model of a scenario file (table, areas, limits, objects or clutter).

Positions are in Baxter's base frame (x forward, y left, z up, metres).  ``ScenarioFile`` is the file
as written; ``Scenario`` is what ``load_scenario()`` returns: the same settings with the objects
materialised (clutter generated) and the target resolved.  A ``Scenario`` is a ``Scene``, the one
scene model the world, perception, the knowledge base and the TMP interface are built from.  The
default table is a named constant below; the storage and goal pads are where the robot description
(``robot/baxter.py``) puts them.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Annotated, Any, Literal, Union

from pydantic import BaseModel, ConfigDict, Field, field_validator

from tmp_idan_cli.robot import baxter
from tmp_idan_cli.task_planner.selection import STRATEGIES

Number = Annotated[float, Field(strict=True, allow_inf_nan=False)]
Positive = Annotated[float, Field(strict=True, gt=0, allow_inf_nan=False)]
Fraction = Annotated[float, Field(strict=True, ge=0, le=1)]

# Physical ranges (README, "Limits"): a number outside them cannot describe Baxter's workspace and
# would only fail later, in the physics (a 1e308 kg object, a table 50 m below the floor).
# Baxter's base frame: the floor is at z ≈ -0.93 m, the arms reach about 1.2 m.
Coordinate = Annotated[float, Field(strict=True, ge=-2.0, le=2.0, allow_inf_nan=False)]  # m
XY = tuple[Coordinate, Coordinate]
AreaSide = Annotated[float, Field(strict=True, gt=0, le=4.0, allow_inf_nan=False)]  # m
SurfaceHeight = Annotated[float, Field(strict=True, ge=baxter.FLOOR_Z, le=1.0, allow_inf_nan=False)]  # m, z
ObjectSide = Annotated[float, Field(strict=True, gt=0, le=0.5, allow_inf_nan=False)]  # m
ObjectRadius = Annotated[float, Field(strict=True, gt=0, le=0.25, allow_inf_nan=False)]  # m
Yaw = Annotated[float, Field(strict=True, ge=-6.3, le=6.3, allow_inf_nan=False)]  # rad, about ±2π
Mass = Annotated[float, Field(strict=True, gt=0, le=baxter.PAYLOAD_KG, allow_inf_nan=False)]  # kg: what an arm lifts
Seed = Annotated[int, Field(strict=True, ge=0, le=2**32 - 1)]


class _Frozen(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class Region(_Frozen):
    """An axis-aligned horizontal rectangle at a height: the table top, the storage or goal pad."""

    center: XY = Field(description="x, y of the rectangle's centre in Baxter's base frame, m "
                       "(each in -2..2; x forward, y left)")
    size: tuple[AreaSide, AreaSide] = Field(description="extent along x and y, m (each in 0..4)")
    height: SurfaceHeight = Field(description="z of the top surface objects stand on, m "
                                  "(-0.93..1; the floor is at -0.93)")

    @property
    def x_range(self) -> tuple[float, float]:
        return self.center[0] - self.size[0] / 2, self.center[0] + self.size[0] / 2

    @property
    def y_range(self) -> tuple[float, float]:
        return self.center[1] - self.size[1] / 2, self.center[1] + self.size[1] / 2

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        hx, hy = self.size[0] / 2 - margin, self.size[1] / 2 - margin
        return abs(x - self.center[0]) <= hx and abs(y - self.center[1]) <= hy


class Table(Region):
    """The table top; ``ceiling`` puts a shelf board over all of it (side grasps only beneath it)."""

    ceiling: Annotated[float, Field(strict=True, gt=0, le=1.0, allow_inf_nan=False)] | None = Field(
        default=None, description="height of the shelf board's underside above the table top, metres "
        "(0 < ceiling ≤ 1); null: an open table")

    @property
    def board_bottom(self) -> float | None:
        return None if self.ceiling is None else self.height + self.ceiling


# The table: top at z = -0.10, front edge at x = 0.45 (clears the pedestal), x 0.45..0.80, |y| ≤ 0.45.
DEFAULT_TABLE = Table(center=(0.625, 0.0), size=(0.35, 0.90), height=-0.10)
# Objects stand at least this far behind the table's front edge: x 0.50..0.80 is the usable area
# both arms are known to reach well (docs: /work/shared/notes/baxter-pybullet-ompl.md).
USABLE_FRONT_MARGIN = 0.05
# Storage beside the right arm, the goal beside the left (where the robot description puts them).
DEFAULT_STORAGE = Region(center=baxter.STORAGE_BESIDE_RIGHT_ARM[0], size=baxter.STORAGE_BESIDE_RIGHT_ARM[1],
                         height=baxter.STORAGE_BESIDE_RIGHT_ARM[2])
DEFAULT_GOAL = Region(center=baxter.GOAL_BESIDE_LEFT_ARM[0], size=baxter.GOAL_BESIDE_LEFT_ARM[1],
                      height=baxter.GOAL_BESIDE_LEFT_ARM[2])
# the widest object a hand takes, across some horizontal grasp direction
MAX_GRASP_WIDTH = baxter.MAX_GRASP_WIDTH
# Objects closer than this are reported as overlapping (contact margins, settling in simulation).
OVERLAP_CLEARANCE = 0.002
# Under a shelf board (``table.ceiling``) a carried object first rises this much off the table, then
# slides out horizontally beneath the board before it lifts: the board must clear the tallest
# object by this rise plus a margin for the arm's lag (``tmp_interface/grasps.py`` uses the rise).
SHELF_RISE = 0.02
SHELF_MARGIN = 0.01
SHELF_BOARD_THICKNESS = 0.015


@dataclass(frozen=True)
class ShelfBoard:
    """A horizontal board over the table: its footprint, the z of its underside and its thickness."""

    center: tuple[float, float]
    size: tuple[float, float]
    bottom: float
    thickness: float = SHELF_BOARD_THICKNESS

    def covers(self, x: float, y: float, margin: float = 0.0) -> bool:
        return abs(x - self.center[0]) < self.size[0] / 2 + margin and abs(y - self.center[1]) < self.size[1] / 2 + margin


# the colours an object may be named by; anything else is written [r, g, b]
NAMED_COLORS: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.1, 0.1), "green": (0.1, 0.7, 0.2), "blue": (0.15, 0.3, 0.85),
    "yellow": (0.95, 0.85, 0.1), "orange": (0.95, 0.55, 0.1), "purple": (0.6, 0.2, 0.7),
    "white": (0.95, 0.95, 0.95), "gray": (0.5, 0.5, 0.5), "grey": (0.5, 0.5, 0.5),
    "black": (0.1, 0.1, 0.1), "brown": (0.55, 0.35, 0.2),
}


def usable_area(table: Region) -> tuple[tuple[float, float], tuple[float, float]]:
    """(x range, y range) where objects stand: the table top minus its front margin."""
    (x0, x1), ys = table.x_range, table.y_range
    return (x0 + USABLE_FRONT_MARGIN, x1), ys


class GraspKind(str, Enum):
    """How a hand may take an object: from above (fingers down) or from the side (horizontal)."""

    TOP = "top"
    SIDE = "side"


class Layout(str, Enum):
    """Where generated clutter goes (``schema/clutter.py``)."""

    SCATTER = "scatter"  # random sequential placement around the target
    PACKED = "packed"  # a hexagonal lattice grown outward from the target
    RINGS = "rings"  # ring k of 6k objects around the target, gaps widening outward
    ROWS = "rows"  # rows filling the table from the back
    COLUMNS = "columns"  # columns with finger-wide lanes, the target in the back row


class TargetPlacement(str, Enum):
    """Where a generated target stands: drawn by the seed, at the usable area's centre, at its back."""

    RANDOM = "random"
    CENTER = "center"
    BACK = "back"


class Limits(_Frozen):
    """Bounds of a run: how many graphs, how long each motion query."""

    depth: Annotated[int, Field(strict=True, ge=1, le=10_000)] = Field(
        100, description="augmented graphs grown at most (1..10000)")
    motion_time_s: Annotated[float, Field(strict=True, gt=0, le=600, allow_inf_nan=False)] = Field(
        1.0, description="bound per motion query, s (0..600; the paper's is 1)")
    # validity checks per motion query: ends planning reproducibly (a wall-clock bound never does).
    # None: the motion planner derives it from motion_time_s (``motion/planner.py``'s
    # CHECKS_PER_SECOND), so that the check budget, not the clock, ends a query.
    motion_checks: Annotated[int, Field(strict=True, ge=2, le=100_000_000)] | None = Field(
        None, description="validity checks per motion query (2..1e8); default: derived from motion_time_s")
    # re-executions of a failed trajectory before acknowledging execution_failed
    execution_retries: Annotated[int, Field(strict=True, ge=0, le=100)] = Field(
        0, description="re-executions of a failed trajectory before execution_failed (0..100)")
    idle_retries: Annotated[int, Field(strict=True, ge=0, le=10_000)] | None = Field(
        default=None,
        description="Graphs grown again on a configuration where the last one found no feasible state "
        "(0..10000; their motion queries get doubled check budgets); null retries until limits.depth, the "
        "paper's probabilistic completeness.",
    )


class Faults(_Frozen):
    """Injected failures, drawn from their own seeded generator so that a run reproduces."""

    grasp_miss: Fraction = Field(default=0.0, description="Probability (0..1) that a pick's fingers close on nothing.")
    slip: Fraction = Field(default=0.0, description="Probability (0..1) that a carried object drops from the hand "
                           "during a handover or a place.")
    seed: Seed | None = Field(
        default=None, description="Seed of the fault generator; default: the scenario's seed.")


# How the object to move is chosen.  Built from the selection registry (the one list of names),
# which is light to import: ``validate`` stays free of the simulator.
Selection = Enum("Selection", {name.upper(): name for name in STRATEGIES}, type=str)  # type: ignore[misc]


def _check_color(value: Any) -> Any:
    if isinstance(value, str):
        if value not in NAMED_COLORS:
            raise ValueError(f"unknown color '{value}' (expected one of: {', '.join(NAMED_COLORS)}, "
                             "or [r, g, b] in 0..1)")
        return value
    if isinstance(value, (list, tuple)) and len(value) == 3 and all(
            isinstance(c, (int, float)) and not isinstance(c, bool) and 0 <= c <= 1 for c in value):
        return tuple(float(c) for c in value)
    raise ValueError("a color is a name or [r, g, b] with components in 0..1")


class _ObjectBase(_Frozen):
    id: Annotated[str, Field(min_length=1)] = Field(description="the object's name, unique in the scenario")
    position: XY = Field(description="x, y of the footprint centre, m (each in -2..2); the object stands "
                         "on the table top")
    yaw: Yaw = Field(0.0, description="rotation about z, rad (-6.3..6.3)")
    color: str | tuple[float, float, float] = Field(
        "gray", description=f"a name ({', '.join(NAMED_COLORS)}) or [r, g, b] in 0..1")
    # a friction grasp lifts 0.2 kg cylinders reliably
    mass: Mass = Field(0.2, description="kg (0..2.3, Baxter's rated payload per arm)")

    @field_validator("color", mode="before")
    @classmethod
    def _color(cls, value: Any) -> Any:
        return _check_color(value)

    @property
    def rgb(self) -> tuple[float, float, float]:
        return NAMED_COLORS[self.color] if isinstance(self.color, str) else self.color

    @property
    def rgba(self) -> tuple[float, float, float, float]:
        return (*self.rgb, 1.0)


class Cylinder(_ObjectBase):
    """An upright cylinder."""

    shape: Literal["cylinder"] = Field(description="'cylinder'")
    radius: ObjectRadius = Field(description="m (0..0.25; graspable up to 0.02)")
    height: ObjectSide = Field(description="m (0..0.5)")

    @property
    def grasp_width(self) -> float:
        """The narrowest horizontal width across some grasp direction."""
        return 2 * self.radius

    @property
    def full_height(self) -> float:
        return self.height

    @property
    def footprint_radius(self) -> float:
        """Radius of the smallest vertical cylinder around the object."""
        return self.radius


class Box(_ObjectBase):
    """A cuboid standing on one face."""

    shape: Literal["box"] = Field(description="'box'")
    size: tuple[ObjectSide, ObjectSide, ObjectSide] = Field(
        description="sx, sy, sz before the yaw, m (each 0..0.5; graspable if sx or sy ≤ 0.04)")

    @property
    def height(self) -> float:
        return self.size[2]

    @property
    def grasp_width(self) -> float:
        return min(self.size[0], self.size[1])

    @property
    def full_height(self) -> float:
        return self.size[2]

    @property
    def footprint_radius(self) -> float:
        """Radius of the smallest vertical cylinder around the object."""
        return 0.5 * (self.size[0] ** 2 + self.size[1] ** 2) ** 0.5


# the ``shape`` key picks the model, so an error speaks of the shape the author chose
SceneObject = Annotated[Union[Cylinder, Box], Field(discriminator="shape")]


# surface gaps between lattice neighbours when ``gap`` is not given: about a finger's thickness
DEFAULT_LATTICE_GAP = (0.008, 0.012)


class Clutter(_Frozen):
    """Objects generated deterministically on the usable area; the target is drawn by the seed."""

    count: Annotated[int, Field(strict=True, ge=1, le=200)] = Field(
        description="objects to generate, the target included (1..200)")
    seed: Seed | None = Field(None, description="seed of the layout (0..2^32-1); default: the scenario's seed")
    cylinders_fraction: Fraction = Field(0.5, description="share of cylinders, the rest boxes (0..1)")
    radius: tuple[ObjectRadius, ObjectRadius] = Field(
        (0.015, 0.020), description="cylinders: [min, max] radius, m")
    box_side: tuple[ObjectSide, ObjectSide] = Field(
        (0.025, 0.035), description="boxes: [min, max] footprint side, m")
    height: tuple[ObjectSide, ObjectSide] = Field((0.10, 0.14), description="both: [min, max] height, m")
    # gap kept between objects: 1 cm, about a finger's thickness; at 3-6 mm whole clusters were left
    # with no grasp for either hand (every object boxed in by its neighbours), which only pushing solves
    clearance: Annotated[float, Field(strict=True, ge=0, le=0.2, allow_inf_nan=False)] = Field(
        0.010, description="gap kept between objects, m (0..0.2)")
    # clutter gathers around the target, as on the paper's tables: the others are drawn within
    # this distance of it, the circle widening as it fills; null spreads them over the whole table
    spread: AreaSide | None = Field(0.06, description="radius around the target the others are drawn "
                                    "within, m (0..4, widening as it fills); null: the whole table")
    layout: Layout = Field(default=Layout.SCATTER, description="scatter (random, around the target), "
                           "packed (hexagonal lattice), rings (6k objects in ring k), rows (from the back) "
                           "or columns (the target at the back, lanes between columns)")
    gap: tuple[Annotated[float, Field(strict=True, ge=OVERLAP_CLEARANCE, le=0.2, allow_inf_nan=False)],
               Annotated[float, Field(strict=True, ge=OVERLAP_CLEARANCE, le=0.2, allow_inf_nan=False)]] | None = Field(
        default=None, description="[min, max] surface gap between neighbours in the packed, rings and rows "
        "layouts, metres (0.002..0.2); default [0.008, 0.012]")
    target: TargetPlacement = Field(default=TargetPlacement.RANDOM, description="where the target stands: "
                                    "random (drawn by the seed), center (of the usable area) or back (far rows)")

    @property
    def gap_range(self) -> tuple[float, float]:
        return self.gap if self.gap is not None else DEFAULT_LATTICE_GAP


class PerceptionMode(str, Enum):
    """``truth``: the simulator's state; ``camera``: what Baxter's head camera measures."""

    TRUTH = "truth"
    CAMERA = "camera"


class Perception(_Frozen):
    """How the planner learns the scene; ``perception: camera`` is short for ``{mode: camera}``."""

    mode: PerceptionMode = Field(
        PerceptionMode.TRUTH,
        description="truth (default): every object known exactly from the start, as in the paper's "
        "experiments; camera: objects enter the knowledge base once the head camera sees them, measured")
    depth_noise: Annotated[float, Field(strict=True, ge=0, le=0.05, allow_inf_nan=False)] = Field(
        0.0, description="standard deviation (m) of seeded Gaussian noise added to the camera's depth")
    seed: Seed | None = Field(
        None, description="seed of the depth noise; default: the scenario's seed")


def _mode_or_settings(schema: dict[str, Any]) -> None:
    """The JSON Schema accepts the shorthand too (``perception: camera``), as the loader does."""
    ref = schema.pop("$ref", None) or schema.pop("allOf", [{}])[0].get("$ref")
    schema["anyOf"] = [{"$ref": ref}, {"type": "string", "enum": [m.value for m in PerceptionMode]}]


class _SceneSettings(_Frozen):
    """What a scene shares with the file it comes from: the surfaces, bounds, grasp kinds and faults."""

    seed: Seed = Field(0, description="seed of the motion planner (0..2^32-1)")
    table: Table = Field(DEFAULT_TABLE, description="the table top the objects stand on, and an optional shelf board above it")
    storage: Region = Field(DEFAULT_STORAGE, description="where moved objects are put")
    goal: Region = Field(DEFAULT_GOAL, description="where the target is put")
    limits: Limits = Field(Limits(), description="depth and motion-planning bounds")
    grasps: tuple[GraspKind, ...] = Field(
        default=(GraspKind.TOP, GraspKind.SIDE), min_length=1,
        description="grasp kinds the hands may use: top and/or side; [side] is the paper's setting "
        "(the authors' system grasps with one horizontal side approach per arm)")
    faults: Faults = Field(Faults(), description="injected failures: {grasp_miss, slip} probabilities in [0, 1], seed")


class Scene(_SceneSettings):
    """The scene the world, perception and the TMP interface are built from: one model for all of them.

    ``Scenario`` is one (with the domain and the run's choices besides); tests and benchmarks build
    one directly.  Validated like the file, so an impossible value fails here, not in the physics.
    """

    target: str
    objects: tuple[SceneObject, ...]

    def object(self, object_id: str) -> Cylinder | Box:
        for obj in self.objects:
            if obj.id == object_id:
                return obj
        raise KeyError(object_id)

    @property
    def shelf_board(self) -> ShelfBoard | None:
        if self.table.ceiling is None:
            return None
        return ShelfBoard(self.table.center, self.table.size, self.table.height + self.table.ceiling)

    @property
    def fault_seed(self) -> int:
        """The fault generator's seed: ``faults.seed``, else the scenario's."""
        return self.faults.seed if self.faults.seed is not None else self.seed


class _ScenarioBase(_SceneSettings):
    domain: str = Field(description="the domain YAML file, relative to the scenario file")
    selection: Selection = Field(Selection.PAPER, description="paper: the paper's cost only; "
                                 "blockers: objects obstructing the target's grasp first")
    description: str | None = Field(None, description="free text")
    perception: Perception = Field(Perception(), description="truth | camera, or {mode, depth_noise, seed}",
                                   json_schema_extra=_mode_or_settings)

    @field_validator("perception", mode="before")
    @classmethod
    def _perception_shorthand(cls, value: Any) -> Any:
        return {"mode": value} if isinstance(value, str) else value


class ScenarioFile(_ScenarioBase):
    """A scenario as written: exactly one of ``objects`` and ``clutter``."""

    target: str | None = Field(None, description="id of the object to retrieve; required with objects, "
                               "drawn by the seed with clutter if absent")
    # at most 500: the overlap check compares every pair, and no table holds more
    objects: Annotated[list[SceneObject], Field(max_length=500)] | None = Field(
        None, description="hand-placed objects, at most 500 (or use clutter)")
    clutter: Clutter | None = Field(None, description="generated objects (or use objects)")


class Scenario(_ScenarioBase, Scene):
    """A resolved scenario: objects materialised, the target known, ``domain`` resolved to a path."""

    clutter: Clutter | None = None  # kept to say where the objects came from
