"""Motion planner: the registry of OMPL geometric planners, by name (it feeds ``--planner``).

Only names live here, so the CLI can list the choices without importing OMPL; ``make_planner``
imports it when a planner is actually built.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

DEFAULT_PLANNER = "RRTConnect+BKPIECE1"


@dataclass(frozen=True)
class PlannerSpec:
    """One registered planner.

    ``optimizing`` planners would refine their path until the budget is spent; ``plan_motion``
    stops them at the first exact solution unless asked to keep improving. ``reproducible`` is
    false for planners whose result depends on thread timing.
    """

    name: str
    ompl_class: str
    summary: str
    optimizing: bool = False
    reproducible: bool = True
    partner: str | None = None  # a second registered planner that takes turns with this one
    turn_checks: int = 0  # validity checks per turn when there is a partner


# Measured on the OMPL 2.0.1 Python bindings: these are the geometric planners they expose
# (EST, BiEST, SBL, STRIDE, LazyPRM, ... are not bound in 2.0.1). FMT and BFMT are left out:
# they draw a fixed batch of 1000 samples and then give up, so they fail narrow passages that the
# others solve, whatever the budget.
PLANNERS: dict[str, PlannerSpec] = {
    spec.name: spec
    for spec in (
        # Measured with `tmp-idan bench-motion` (60 blocked queries, seeds 0, +1000, +2000, +3000):
        # RRTConnect alone solved 56/60 (median 539-801 checks); in turns of 300 checks with
        # BKPIECE1, which finds the shelf carries RRTConnect misses, 57-60/60 (median 391-658).
        # Turns of 100 checks solved 54/60: BKPIECE1 needs a few hundred checks to spread out.
        PlannerSpec("RRTConnect+BKPIECE1", "RRTConnect", "RRTConnect and BKPIECE1 in turns (default)",
                    partner="BKPIECE1", turn_checks=300),
        PlannerSpec("RRTConnect", "RRTConnect", "bidirectional RRT, greedy connect"),
        PlannerSpec("RRT", "RRT", "single-tree RRT with goal bias"),
        PlannerSpec("KPIECE1", "KPIECE1", "projection-grid exploration"),
        PlannerSpec("BKPIECE1", "BKPIECE1", "bidirectional KPIECE"),
        PlannerSpec("LBKPIECE1", "LBKPIECE1", "lazy bidirectional KPIECE"),
        PlannerSpec("PRM", "PRM", "probabilistic roadmap", reproducible=False),
        PlannerSpec(
            "PRMstar", "PRMstar", "asymptotically optimal roadmap", optimizing=True, reproducible=False
        ),
        PlannerSpec("RRTstar", "RRTstar", "asymptotically optimal RRT", optimizing=True),
        PlannerSpec("InformedRRTstar", "InformedRRTstar", "RRT* with informed sampling", optimizing=True),
        PlannerSpec("SORRTstar", "SORRTstar", "sorted informed RRT*", optimizing=True),
        PlannerSpec("BITstar", "BITstar", "batch informed trees", optimizing=True),
        PlannerSpec("AORRTC", "AORRTC", "asymptotically optimal RRT-Connect", optimizing=True),
    )
}


def planner_names() -> tuple[str, ...]:
    """The registered names in a stable order, the default first (the CLI's choices)."""
    return tuple(PLANNERS)


def get_spec(name: str) -> PlannerSpec:
    """The spec of a registered planner; a ValueError names the known ones otherwise."""
    try:
        return PLANNERS[name]
    except KeyError:
        raise ValueError(f"unknown planner {name!r}; known: {', '.join(PLANNERS)}") from None


def make_planner(spec: PlannerSpec, space_information: Any) -> Any:
    """Build the OMPL planner object for ``spec`` on an ``ompl.base.SpaceInformation``."""
    from ompl import geometric as og

    return getattr(og, spec.ompl_class)(space_information)
