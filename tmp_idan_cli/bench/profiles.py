"""Benchmarks: the sweep's scene profiles — which tables the runs retrieve their targets from.

``paper-like`` approaches the paper's degree of clutter: its object counts, 3 runs each, the
shipped ``clutter-N.yaml`` tables (objects gathered around the target) with side grasps only, as
the authors' system grasps (one horizontal approach per arm, like ``side-only-64``); it is the
default.  ``scatter`` is the same tables with top and side grasps, which block the target far
less.  A packed lattice with side grasps is no profile: a side grasp needs about 25 mm free on
both sides, so on 8-12 mm gaps no pick frees anything (8 objects: d = 100, nothing moved, 260 s).
``--layout`` and ``--grasps`` override a profile's axes.
"""

from __future__ import annotations

from dataclasses import dataclass

from tmp_idan_cli.schema.scenario import GraspKind, Layout


@dataclass(frozen=True)
class SceneAxes:
    """Overrides of the base scenario's clutter layout and grasp kinds (``None``: the file's)."""

    layout: str | None = None
    grasps: tuple[str, ...] | None = None

    @property
    def label(self) -> str:
        """Part of a row's key: empty for the shipped tables (rows from before the axes existed)."""
        parts = ([f"layout={self.layout}"] if self.layout else []) + (
            [f"grasps={'+'.join(self.grasps)}"] if self.grasps else [])
        return " ".join(parts)


PROFILES: dict[str, SceneAxes] = {
    "paper-like": SceneAxes(grasps=("side",)),
    "scatter": SceneAxes(),
}
DEFAULT_PROFILE = "paper-like"
LAYOUTS = tuple(layout.value for layout in Layout)
GRASP_KINDS = tuple(kind.value for kind in GraspKind)

# The exhaustive minimum is computed for scenes this small (2^(n-1) subsets of collision queries).
MINIMUM_MAX_OBJECTS = 10


def scene_axes(profile: str, layout: str | None = None, grasps: tuple[str, ...] | None = None) -> SceneAxes:
    base = PROFILES[profile]
    return SceneAxes(layout or base.layout, grasps or base.grasps)
