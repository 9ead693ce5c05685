"""World backend: plain scene specifications (objects, table, regions, limits), adaptable from a Scenario."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

from tmp_idan_cli.schema import scenario as scenario_defaults

Shape = Literal["cylinder", "box"]

COLORS: dict[str, tuple[float, float, float, float]] = {
    "red": (0.85, 0.1, 0.1, 1.0),
    "green": (0.1, 0.7, 0.2, 1.0),
    "blue": (0.15, 0.3, 0.85, 1.0),
    "yellow": (0.95, 0.85, 0.1, 1.0),
    "orange": (0.95, 0.55, 0.1, 1.0),
    "purple": (0.6, 0.2, 0.7, 1.0),
    "white": (0.95, 0.95, 0.95, 1.0),
    "gray": (0.5, 0.5, 0.5, 1.0),
    "grey": (0.5, 0.5, 0.5, 1.0),
    "black": (0.1, 0.1, 0.1, 1.0),
    "brown": (0.55, 0.35, 0.2, 1.0),
}


def rgba(color: str | tuple[float, ...] | None) -> tuple[float, float, float, float]:
    if color is None:
        return COLORS["blue"]
    if isinstance(color, str):
        return COLORS.get(color.lower(), COLORS["gray"])
    c = tuple(float(v) for v in color)
    return (c[0], c[1], c[2], c[3] if len(c) > 3 else 1.0)


@dataclass(frozen=True)
class ObjectSpec:
    """A cylinder (radius, height) or a box (size) standing upright on the table at ``position``."""

    id: str
    shape: Shape
    position: tuple[float, float]
    radius: float = 0.02
    height: float = 0.12
    size: tuple[float, float, float] | None = None  # boxes: full extents x, y, z
    yaw: float = 0.0
    color: str | tuple[float, ...] | None = None
    mass: float = 0.2

    @property
    def full_height(self) -> float:
        return self.size[2] if self.shape == "box" and self.size else self.height

    @property
    def footprint_radius(self) -> float:
        """Radius of the smallest vertical cylinder around the object."""
        if self.shape == "box" and self.size:
            return 0.5 * (self.size[0] ** 2 + self.size[1] ** 2) ** 0.5
        return self.radius


@dataclass(frozen=True)
class RegionSpec:
    """An axis-aligned rectangle in the base frame at a top height (table, storage, goal)."""

    center: tuple[float, float]
    size: tuple[float, float]
    height: float

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        hx, hy = self.size[0] / 2 - margin, self.size[1] / 2 - margin
        return abs(x - self.center[0]) <= hx and abs(y - self.center[1]) <= hy


@dataclass(frozen=True)
class Limits:
    depth: int = 100
    motion_time_s: float = 1.0
    motion_checks: int | None = None  # None: the motion planner's default for the time bound
    execution_retries: int = 0  # re-runs of a skill whose execution failed before acknowledging it


# The scenario format's defaults (one place: the schema layer), as plain specs.
def _region(r: Any) -> RegionSpec:
    return RegionSpec(center=tuple(r.center), size=tuple(r.size), height=r.height)  # type: ignore[arg-type]


DEFAULT_TABLE = _region(scenario_defaults.DEFAULT_TABLE)
DEFAULT_STORAGE = _region(scenario_defaults.DEFAULT_STORAGE)
DEFAULT_GOAL = _region(scenario_defaults.DEFAULT_GOAL)


GRASP_KINDS = ("top", "side")


@dataclass(frozen=True)
class ShelfBoard:
    """A horizontal board over the table: its footprint, the z of its underside and its thickness."""

    center: tuple[float, float]
    size: tuple[float, float]
    bottom: float
    thickness: float = scenario_defaults.SHELF_BOARD_THICKNESS

    def covers(self, x: float, y: float, margin: float = 0.0) -> bool:
        return abs(x - self.center[0]) < self.size[0] / 2 + margin and abs(y - self.center[1]) < self.size[1] / 2 + margin


@dataclass(frozen=True)
class FaultSpec:
    """Injected failure probabilities (``faults:`` in a scenario); all zero: none."""

    grasp_miss: float = 0.0
    slip: float = 0.0
    seed: int = 0

    @property
    def any(self) -> bool:
        return self.grasp_miss > 0 or self.slip > 0


@dataclass(frozen=True)
class SceneSpec:
    objects: tuple[ObjectSpec, ...]
    target: str
    table: RegionSpec = DEFAULT_TABLE
    storage: RegionSpec = DEFAULT_STORAGE
    goal: RegionSpec = DEFAULT_GOAL
    limits: Limits = field(default_factory=Limits)
    seed: int = 0
    grasps: tuple[str, ...] = GRASP_KINDS  # grasp kinds the hands may use (scenario ``grasps``)
    ceiling: float | None = None  # a shelf board this far above the table top (scenario ``table.ceiling``)
    faults: FaultSpec = FaultSpec()

    @property
    def shelf_board(self) -> ShelfBoard | None:
        if self.ceiling is None:
            return None
        return ShelfBoard(self.table.center, self.table.size, self.table.height + self.ceiling)

    def object(self, object_id: str) -> ObjectSpec:
        for o in self.objects:
            if o.id == object_id:
                return o
        raise KeyError(object_id)


def _get(obj: Any, name: str, default: Any = None) -> Any:
    if obj is None:
        return default
    if isinstance(obj, dict):
        return obj.get(name, default)
    return getattr(obj, name, default)


def _enum_value(v: Any) -> Any:
    return getattr(v, "value", v)


def _region(model: Any, default: RegionSpec) -> RegionSpec:
    if model is None:
        return default
    center = _get(model, "center", default.center)
    size = _get(model, "size", default.size)
    height = _get(model, "height", default.height)
    return RegionSpec(center=(float(center[0]), float(center[1])), size=(float(size[0]), float(size[1])),
                      height=float(height if height is not None else default.height))


def object_spec(model: Any) -> ObjectSpec:
    """One Scenario object (pydantic model or dict) as an ``ObjectSpec``."""
    shape = _enum_value(_get(model, "shape", "cylinder"))
    size = _get(model, "size")
    pos = _get(model, "position")
    kwargs: dict[str, Any] = {}
    for name in ("radius", "height", "yaw", "mass"):
        v = _get(model, name)
        if v is not None:
            kwargs[name] = float(v)
    color = _get(model, "color")
    return ObjectSpec(
        id=str(_get(model, "id")),
        shape="box" if shape == "box" else "cylinder",
        position=(float(pos[0]), float(pos[1])),
        size=tuple(float(s) for s in size) if size is not None else None,  # type: ignore[arg-type]
        color=_enum_value(color) if color is not None else None,
        **kwargs,
    )


def scene_spec(scenario: Any) -> SceneSpec:
    """Adapt the schema's Scenario model (duck-typed, so this layer needs no import of it)."""
    limits = _get(scenario, "limits")
    defaults = Limits()
    lim = Limits(
        depth=int(_get(limits, "depth", defaults.depth) or defaults.depth),
        motion_time_s=float(_get(limits, "motion_time_s", defaults.motion_time_s) or defaults.motion_time_s),
        motion_checks=(int(_get(limits, "motion_checks")) if _get(limits, "motion_checks") else None),
        execution_retries=int(_get(limits, "execution_retries", 0) or 0),
    )
    objects = tuple(object_spec(o) for o in (_get(scenario, "objects") or ()))
    ceiling = _get(_get(scenario, "table"), "ceiling")
    seed = int(_get(scenario, "seed", 0) or 0)
    f = _get(scenario, "faults")
    fault_seed = _get(f, "seed")
    faults = FaultSpec(grasp_miss=float(_get(f, "grasp_miss", 0.0) or 0.0), slip=float(_get(f, "slip", 0.0) or 0.0),
                       seed=int(fault_seed) if fault_seed is not None else seed)
    return SceneSpec(
        objects=objects,
        target=str(_get(scenario, "target")),
        table=_region(_get(scenario, "table"), DEFAULT_TABLE),
        storage=_region(_get(scenario, "storage"), DEFAULT_STORAGE),
        goal=_region(_get(scenario, "goal"), DEFAULT_GOAL),
        limits=lim,
        seed=seed,
        grasps=tuple(str(_enum_value(k)) for k in (_get(scenario, "grasps") or GRASP_KINDS)),
        ceiling=float(ceiling) if ceiling is not None else None,
        faults=faults,
    )
