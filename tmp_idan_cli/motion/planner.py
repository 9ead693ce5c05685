"""Motion planner: ``plan_motion``, one joint-space query from start to goal over the protocol.

Order of work: bounds and validity of start and goal, the straight line (returned as is when
valid), one OMPL search (the default's two planners in turns) whose motions are checked
``COARSE_FACTOR`` times coarser than the space's resolution, simplification, then a dense joint-
space re-check of the path that is returned, at the full resolution; the simplified path falls back
to the raw one if it fails that re-check, and a path that still clips something is repaired segment
by segment by full-resolution searches (if a repair fails, the search from start to goal runs again
``ESCALATION`` times finer, down to the full resolution). Every path returned has passed the dense
re-check against the space's own ``is_valid``. All of it runs on one budget of validity checks
(reproducible; a configuration asked about twice is checked once) and a wall-clock bound (a safety
net).
"""

from __future__ import annotations

import dataclasses
import time
from typing import Any, Callable, Sequence

from tmp_idan_cli.motion.budget import CheckBudget, StopReason, sigint_stops
from tmp_idan_cli.motion.path_check import motion_is_valid, path_is_clear, path_length
from tmp_idan_cli.motion.planners import DEFAULT_PLANNER, get_spec
from tmp_idan_cli.motion.protocol import ConfigurationSpace, dimension, resolution_of, within_bounds
from tmp_idan_cli.motion.result import Config, MotionResult, MotionStatus

# Default budget: validity checks per second of ``time_limit_s``, so that a query normally ends
# on the count (which reproduces) well before the clock (which does not). Measured on this 2-core
# machine under a load of 1-2: the planner adds ~8.5 us a check; the PyBullet world (16 cylinders)
# planned 14,500-15,900 checks/s over random left-arm queries, while its check alone costs
# 110-135 us at uniformly random configurations. At 140 us a check 5,000 checks take 0.7 s,
# leaving room for the +-30 % of load; 8,000 or 12,000 solved no more of those queries (18/20).
CHECKS_PER_SECOND = 5_000

# The share of max_checks kept back from the search for simplifying the path it finds: a raw
# RRT path is several times longer than needed, and a hopeless query may as well stop earlier.
SIMPLIFY_SHARE = 0.2

DIRECT = "direct"

# Lazy edge validation: the search checks its motions this many times coarser than the space's
# resolution, and the path it returns is then checked at the full resolution, segment by segment;
# a segment that clips something is re-planned at the full resolution between its (valid) ends.
# Measured with `tmp-idan bench-motion` (57 blocked queries, RRTConnect): 1 (off) solved 44 with
# a median of 2,158 checks; 16 solved all 57 with a median of 582 (see README, Motion planning).
# On the 60 queries of 2026-12-18 in turns (seeds +0/+1000/+2000/+3000): 16 solved 233/240, 8
# 238/240 (median 356 against 428 checks), 4 and 6 237-238/240; with ESCALATION, 8 solved 240/240.
COARSE_FACTOR = 8.0
REPAIR_DIVISOR = 4  # a clipped segment's re-plan gets this share of the search's checks
# When a segment cannot be repaired (the coarse step jumped through something thin, as a shelf
# board: its ends lie on either side), the whole search runs again this many times finer, in turns
# as the first, until the full resolution (8, then 2, then 1). Measured as above: straight to the
# full resolution solved 238/240, dividing by 4 or by 2 240/240 (RRTConnect alone in those re-searches
# 238/240); in the thin-walled 2-D test world RRTConnect solved 8/8 seeds dividing by 4, 7/8 by 2.
ESCALATION = 4.0

# The planners' step (OMPL's "range") as a fraction of the space's maximum extent (12.4 rad for a
# Baxter arm): 0.04 is half a radian, where OMPL's default 0.2 makes long, rarely valid motions.
RANGE_FRACTION: float | None = 0.04


def default_max_checks(time_limit_s: float) -> int:
    """The check budget that normally ends a query before ``time_limit_s`` does."""
    return max(1, int(CHECKS_PER_SECOND * time_limit_s))


def plan_motion(
    space: ConfigurationSpace,
    start: Sequence[float],
    goal: Sequence[float],
    *,
    planner: str = DEFAULT_PLANNER,
    time_limit_s: float = 1.0,
    max_checks: int | None = None,
    seed: int = 0,
    simplify: bool = True,
    cancel: Callable[[], bool] | None = None,
    try_direct: bool = True,
    anytime: bool = False,
    debug: bool = False,
    coarse: float | None = None,
    range_fraction: float | None = None,
) -> MotionResult:
    """Plan a collision-free joint-space path from ``start`` to ``goal`` in ``space``.

    ``max_checks`` (default: ``default_max_checks(time_limit_s)``) bounds the validity checks of
    the searches (the coarse one, repairs, a fine fallback) and their simplification (the first
    search may use all but ``SIMPLIFY_SHARE`` of it); with the
    same seed the same query gives the same path unless ``time_limit_s`` fires first. The dense
    re-check of the returned path comes on top; ``time_limit_s`` bounds all but that re-check.
    ``anytime`` lets optimizing planners
    spend the whole budget improving their path instead of returning the first one.
    ``coarse`` (default ``COARSE_FACTOR``; 1 turns lazy edge checks off) and ``range_fraction``
    (default ``RANGE_FRACTION``; 0.2 is OMPL's own) tune the search.
    A ``KeyboardInterrupt`` or an exception from ``is_valid`` ends the search and is re-raised.
    Not thread-safe: OMPL's seed is process-wide, so plan one query at a time.
    """
    t0 = time.perf_counter()
    spec = get_spec(planner)
    solo = dataclasses.replace(spec, partner=None)
    coarse = COARSE_FACTOR if coarse is None else coarse
    range_fraction = RANGE_FRACTION if range_fraction is None else range_fraction
    n = dimension(space)
    q0, q1 = _config(start, n, "start"), _config(goal, n, "goal")
    if time_limit_s <= 0:
        raise ValueError(f"time_limit_s must be positive, not {time_limit_s}")
    if not 0 <= seed < 2**32 - 1:
        raise ValueError(f"seed must be in [0, 2**32 - 2], not {seed}")
    checks = default_max_checks(time_limit_s) if max_checks is None else max_checks
    if checks < 2:
        raise ValueError(f"max_checks must be at least 2 (start and goal), not {checks}")
    if not coarse >= 1.0:
        raise ValueError(f"coarse must be at least 1, not {coarse}")
    if not (range_fraction is None or range_fraction > 0):
        raise ValueError(f"range_fraction must be positive, not {range_fraction}")
    step = resolution_of(space)
    search_checks = max(2, checks - int(SIMPLIFY_SHARE * checks))
    budget = CheckBudget(space, search_checks, time_limit_s, cancel)

    def done(
        status: MotionStatus, path: tuple[Config, ...] = (), name: str = planner, msg: str = ""
    ) -> MotionResult:
        budget.raise_error()
        return MotionResult(
            status=status,
            path=path,
            planner=name,
            time_s=time.perf_counter() - t0,
            validity_checks=budget.count,
            path_length=path_length(path) if path else None,
            message=msg,
            hit_time_limit=budget.stopped is StopReason.TIME,
        )

    for q, bad, label in ((q0, MotionStatus.INVALID_START, "start"), (q1, MotionStatus.INVALID_GOAL, "goal")):
        if not within_bounds(space, q):
            return done(bad, msg=f"{label} is outside the joint limits")
        if not budget.check(q):
            if budget.stopped is not None:
                return done(_stopped_status(budget), msg=_stop_message(budget))
            return done(bad, msg=f"{label} is in collision")

    if try_direct:
        if motion_is_valid(budget.check, q0, q1, step):
            return done(MotionStatus.SOLVED, (q0, q1), DIRECT, "straight line is valid")
        if budget.stopped is not None:
            return done(_stopped_status(budget), msg=_stop_message(budget))

    from tmp_idan_cli.motion import ompl_search  # lazily: `tmp-idan validate` never loads OMPL

    ompl_search.set_quiet(debug)
    ompl_search.seed_rng(seed)

    def run(a: Config, b: Config, factor: float, share: int, first: bool = False, alone: bool = False) -> Any:
        """One search from a to b at ``factor`` times the resolution, on ``share`` more checks.

        ``alone``: without the planner's partner, for the repairs of single segments: as good on
        bench-motion (233/240 solved over four seed sets either way) and better through the narrow
        doors of the 2-D test worlds, where turns halve RRTConnect's share. The finer searches from
        start to goal run in turns like the first (240 against 238 of 240 solved alone).

        The first search counts the checks already made (start, goal, straight line) against its
        share, as the single search always did: with ``coarse=1`` results stay as they were. No
        search goes past ``checks`` in all.
        """
        if first:
            budget.restart(search_checks)
            simplify_cap = checks
        else:  # later searches (repairs, the finer ones) live on what is left of the same budget
            budget.restart(min(budget.count + share, checks))
            simplify_cap = min(budget.count + share + int(SIMPLIFY_SHARE * checks), checks)
        with sigint_stops(budget):
            outcome = ompl_search.search(
                space, a, b, solo if alone else spec, budget,
                resolution=step * factor, time_limit_s=time_limit_s, anytime=anytime,
                simplify_max_checks=simplify_cap if simplify else None,
                range_fraction=range_fraction,
            )
        budget.raise_error()
        return outcome

    def dense_valid(candidates: Sequence[tuple[Config, ...] | None], a: Config,
                    b: Config) -> tuple[Config, ...] | None:
        """The first candidate whose every point at the full resolution is valid (ends pinned)."""
        for candidate in candidates:
            if candidate is not None:
                path = _pin_ends(candidate, a, b)
                if path_is_clear(budget.unbudgeted, path, step):
                    return path
        return None

    def repair(path: tuple[Config, ...]) -> tuple[Config, ...] | None:
        """The coarse path with each segment that clips something re-planned at full resolution.

        Every vertex is checked again (cheap insurance: the search checked them already) and a
        segment is kept when its interior is valid at the full resolution, replaced by a fine
        search between its ends otherwise: what comes back passed a full dense check.
        """
        if not budget.unbudgeted(path[0]):
            return None
        out = [path[0]]
        for a, b in zip(path, path[1:]):
            if not budget.unbudgeted(b):
                return None
            if motion_is_valid(budget.unbudgeted, a, b, step):
                out.append(b)
                continue
            sub = run(a, b, 1.0, max(2, search_checks // REPAIR_DIVISOR), alone=True)
            piece = dense_valid((sub.simplified, sub.raw), a, b) if sub.raw is not None else None
            if piece is None:
                return None
            out.extend(piece[1:])
        return tuple(out)

    # The first search ends on the count that the original single pass used (``search_checks``).
    outcome = run(q0, q1, coarse, search_checks, first=True)
    if outcome.raw is None:
        if budget.stopped is not None:
            return done(_stopped_status(budget), msg=_stop_message(budget))
        return done(MotionStatus.NO_PATH, msg=f"{planner} found no path ({outcome.status})")
    # Measured on bench-motion: checking the raw path before repairing the simplified one costs
    # fewer checks (median 582 against 703), raw RRT segments being short enough to rarely clip.
    path = dense_valid((outcome.simplified, outcome.raw), q0, q1)
    factor = coarse
    while path is None and factor > 1.0 and outcome.raw is not None:
        path = repair(_pin_ends(outcome.simplified or outcome.raw, q0, q1))
        if path is None:  # a segment could not be repaired: search again, finer
            factor = max(1.0, factor / ESCALATION)
            outcome = run(q0, q1, factor, search_checks)
            if outcome.raw is not None:
                path = dense_valid((outcome.simplified, outcome.raw), q0, q1)
    if path is not None:
        return done(MotionStatus.SOLVED, path)
    if budget.stopped is not None:
        return done(_stopped_status(budget), msg=_stop_message(budget))
    return done(MotionStatus.NO_PATH, msg=f"{planner}'s path failed the dense re-check")


def _config(q: Sequence[float], n: int, label: str) -> Config:
    if len(q) != n:
        raise ValueError(f"{label} has {len(q)} joint values, the space has {n}")
    return tuple(float(v) for v in q)


def _pin_ends(path: tuple[Config, ...], q0: Config, q1: Config) -> tuple[Config, ...]:
    """The path with its ends exactly the caller's start and goal (OMPL copies them bit for bit,
    but a goal reached within OMPL's threshold may differ in the last digit)."""
    return (q0, *path[1:-1], q1) if len(path) >= 2 else (q0, q1)


def _stopped_status(budget: CheckBudget) -> MotionStatus:
    return MotionStatus.CANCELLED if budget.stopped is StopReason.CANCELLED else MotionStatus.NO_PATH


def _stop_message(budget: CheckBudget) -> str:
    if budget.stopped is StopReason.CHECKS:
        return f"no path within the search's {budget.max_checks} validity checks"
    if budget.stopped is StopReason.TIME:
        return "no path within the time limit"
    return "cancelled"
