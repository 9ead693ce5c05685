"""Scene perception: the protocol both perceptions implement, their settings and the registry.

``truth`` reads every object from the simulator (the planner knows everything, as in the paper's
experiments); ``camera`` measures what Baxter's head camera sees.  The knowledge base talks to
either through ``Perception``; the registry maps the scenario's ``perception.mode`` to a builder,
and imports the camera's heavy modules only when it is chosen.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Callable, Protocol

if TYPE_CHECKING:
    from tmp_idan_cli.perception.scene_perception import Observation
    from tmp_idan_cli.world.simulation import Simulation
    from tmp_idan_cli.schema.scenario import Scene

# Called with (object id, the observation it was first measured in) when an object enters the knowledge base.
FirstSeen = Callable[[str, Any], None]


@dataclass(frozen=True)
class PerceptionSettings:
    """The scenario's ``perception`` (``mode``, seeded ``depth_noise`` in metres)."""

    mode: str = "truth"
    depth_noise: float = 0.0
    seed: int = 0


class Perception(Protocol):
    mode: str
    scene: Scene

    def observe(self) -> Observation:
        """What is known now: the objects seen so far (all of them, for ``truth``) and the arms."""

    def quality(self) -> dict[str, Any] | None:
        """The measured quality for the run report (``None`` when nothing is measured)."""

    def close(self) -> None: ...


def _truth(sim: Simulation, scene: Scene, settings: PerceptionSettings, first_seen: FirstSeen | None) -> Perception:
    from tmp_idan_cli.perception.scene_perception import ScenePerception

    return ScenePerception(sim, scene)


def _camera(sim: Simulation, scene: Scene, settings: PerceptionSettings, first_seen: FirstSeen | None) -> Perception:
    from tmp_idan_cli.perception.camera_perception import CameraPerception

    return CameraPerception(sim, scene, depth_noise=settings.depth_noise, seed=settings.seed, on_first_seen=first_seen)


PERCEPTIONS: dict[str, Callable[..., Perception]] = {"truth": _truth, "camera": _camera}
DEFAULT_PERCEPTION = "truth"


def make_perception(sim: Simulation, scene: Scene, settings: PerceptionSettings,
                    first_seen: FirstSeen | None = None) -> Perception:
    try:
        build = PERCEPTIONS[settings.mode]
    except KeyError:
        raise ValueError(f"unknown perception mode {settings.mode!r} (expected one of: {', '.join(PERCEPTIONS)})")
    return build(sim, scene, settings, first_seen)
