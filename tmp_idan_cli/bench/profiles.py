"""Benchmarks: the sweep's scene profiles — which tables the runs retrieve their targets from.

``paper-like`` approaches the paper's degree of clutter: its object counts, 3 runs each, side
grasps only, as the authors' system grasps (one horizontal approach per arm, like ``side-only-64``),
on ``columns`` tables (``schema/clutter_columns.py``): the target in the back row, the others in
columns in front of it and beside it, finger-wide lanes between the columns, so the objects in
front can be taken from the front and the target after them; the more objects, the more stand in
front (exhaustive minimum, 3 seeds each: 0 at 4 objects, 1 at 8; ``fewest`` plans 6 and 15 at
64 on two seeds).  It is the default.  On the shipped ``clutter-N.yaml`` scatter tables (1 cm between
neighbours all round) side grasps free nothing: no set of picks frees the target in 12 of 12
scenes of 6-10 objects, and at 8 objects often no hand reaches even the target.  ``scatter`` is
those tables with top and side grasps, which block the target far less.  ``--layout`` and
``--grasps`` override a profile's axes.

``idle_retries`` bounds the graphs grown again on a table where the last one found no feasible
state (the scenario's ``limits.idle_retries``).  The shipped files leave it unbounded (the paper's
probabilistic completeness, up to ``limits.depth`` = 100 graphs); with side grasps a run where no
hand reaches anything then grows all 100 (clutter-8, ``paper``: d = 100, no motion query, 30 min
of wall time at load 15-20), which alone would take the sweep past its hour.  ``paper-like`` stops
such a run after 3 retries (``--idle-retries`` overrides); it ends ``no_feasible_state``.
"""

from __future__ import annotations

from dataclasses import dataclass

from tmp_idan_cli.schema.scenario import GraspKind, Layout


@dataclass(frozen=True)
class SceneAxes:
    """Overrides of the base scenario's clutter layout, grasp kinds and idle retries (``None``: the file's)."""

    layout: str | None = None
    grasps: tuple[str, ...] | None = None
    idle_retries: int | None = None
    # CPU seconds one run may take before it is stopped and recorded as ``cpu_cap`` (None: unbounded)
    cpu_cap_s: float | None = None

    @property
    def label(self) -> str:
        """Part of a row's key: empty for the shipped tables (rows from before the axes existed)."""
        parts = ([f"layout={self.layout}"] if self.layout else []) + (
            [f"grasps={'+'.join(self.grasps)}"] if self.grasps else []) + (
            [f"idle_retries={self.idle_retries}"] if self.idle_retries is not None else []) + (
            [f"cpu_cap={self.cpu_cap_s:g}"] if self.cpu_cap_s is not None else [])
        return " ".join(parts)


# 72 runs (3 selections x 24) on 2 workers in 45 min leave 75 s of CPU a run on average.  Measured
# (2026-12-18) a run takes 17 s of CPU at 8 objects, 30-61 s at 20, 29-94 s at 30: with every run
# at 42-64 objects capped at 120 s the sweep is at most (10+17+30+60+94+3*120) * 9 / 2 s = 43 min
PAPER_LIKE_CPU_CAP_S = 120.0

PROFILES: dict[str, SceneAxes] = {
    "paper-like": SceneAxes(layout="columns", grasps=("side",), idle_retries=3, cpu_cap_s=PAPER_LIKE_CPU_CAP_S),
    "scatter": SceneAxes(),
}
DEFAULT_PROFILE = "paper-like"
LAYOUTS = tuple(layout.value for layout in Layout)
GRASP_KINDS = tuple(kind.value for kind in GraspKind)

# The exhaustive minimum is computed for scenes this small (2^(n-1) subsets of collision queries).
MINIMUM_MAX_OBJECTS = 10


def scene_axes(profile: str, layout: str | None = None, grasps: tuple[str, ...] | None = None,
               idle_retries: int | None = None, cpu_cap_s: float | None = None) -> SceneAxes:
    base = PROFILES[profile]
    return SceneAxes(layout or base.layout, grasps or base.grasps,
                     base.idle_retries if idle_retries is None else idle_retries,
                     base.cpu_cap_s if cpu_cap_s is None else (cpu_cap_s or None))
