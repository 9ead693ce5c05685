"""TMP interface: one grasp motion's sweep through the table, and whether it still holds after a move.

A sweep's hits (the table objects the densified approach and lift penetrate) are pairwise facts:
whether an object is hit depends on the motion and on where that object stands, not on where the
others do.  So on a new table the hits still hold for every object that has not moved, an object
that has left the table no longer counts, and an object that moved on the table (or appeared on
it) cannot be hit at a configuration where its box is clear of the boxes the motion's moving parts
filled: only the configurations where a moved object's box touches theirs are checked again, and
only for the moved objects.  The sweeping hand must be opened as it was and the robot touching
nothing as it stands (``HandState``), or the motion is swept again in full.

After a pick on a 64-object table the sweeps were two thirds of a decision's CPU time (2.0-2.2 of
2.6 s on a `columns` table, this host): every motion of every object asked was swept again
although only the picked object had moved.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Collection, Mapping, Sequence

import numpy as np

# (location, rounded position and yaw) of one object: a change of either is a move
Placement = tuple[object, ...]
# An axis-aligned box: (min x, min y, min z), (max x, max y, max z)
Box = tuple[Sequence[float], Sequence[float]]
# Added on every side of a moved object's box before the test: the boxes are pybullet's own,
# tight around the shapes (a 15.9 mm cylinder's is 31.8 mm wide), and a hit needs 1 mm of
# penetration (PENETRATION_TOLERANCE), so any margin is safe; 5 mm absorbs rounding in the poses.
BOX_MARGIN = 0.005


@dataclass(frozen=True)
class HandState:
    """What of the robot one arm's sweep depends on besides that arm's joints."""

    fingers: tuple[float, ...]  # the sweeping arm's finger joints in the sweep, rounded
    # Objects the robot (or what it holds) penetrates as it stands: the other arm stands still
    # during a sweep, so what it touches would be in every hit set.  The other arm's load is not
    # reported when the sweeping arm runs into it (robot and load are not table objects).
    touching: frozenset[str]


@dataclass(frozen=True)
class Recheck:
    """What a new table asks of a motion swept before: its hits that still stand, and the
    configurations (indices along the motion) where a moved object may now be in the way."""

    kept: frozenset[str]
    moved: frozenset[str]  # objects on the table that moved (or appeared) since the sweep
    configurations: tuple[int, ...]


@dataclass(frozen=True)
class Sweep:
    """The hits of one motion on the table as it stood, and what is needed to carry them over."""

    hits: frozenset[str]  # objects on the table then that the motion penetrates
    placements: Mapping[str, Placement]  # every object's placement then
    hand: HandState
    boxes: np.ndarray  # (n, 6): the moving parts' boxes along the motion (min xyz, max xyz)
    owners: np.ndarray  # (n,): the configuration (index along the motion) each box belongs to

    def recheck(self, placements: Mapping[str, Placement], on_table: Collection[str], hand: HandState,
                box_of: Callable[[str], Box]) -> Recheck | None:
        """What to check again on the table as it stands now, or ``None`` to sweep it all again."""
        if hand != self.hand or hand.touching:
            return None
        moved = {o for o in (*self.placements, *placements) if self.placements.get(o) != placements.get(o)}
        moved_on_table = moved & set(on_table)
        touched: set[int] = set()
        for o in sorted(moved_on_table):
            touched.update(self.owners[touching(self.boxes, box_of(o))].tolist())
        return Recheck(self.hits - moved, frozenset(moved_on_table), tuple(sorted(touched)))

    def joined(self, then: Sweep) -> Sweep:
        """This sweep followed by ``then`` (its configurations numbered after this one's), on the same table."""
        return Sweep(self.hits | then.hits, self.placements, self.hand, np.vstack([self.boxes, then.boxes]),
                     np.concatenate([self.owners, then.owners]))


def grown(box: Box, distance: float) -> Box:
    """The box with ``distance`` added on every side."""
    lo, hi = box
    return [v - distance for v in lo], [v + distance for v in hi]


def touching(boxes: np.ndarray, box: Box) -> np.ndarray:
    """A mask of the ``boxes`` that ``box``, grown by ``BOX_MARGIN``, overlaps."""
    if len(boxes) == 0:
        return np.zeros(0, dtype=bool)
    lo = np.asarray(box[0], dtype=float) - BOX_MARGIN
    hi = np.asarray(box[1], dtype=float) + BOX_MARGIN
    return np.all(boxes[:, :3] <= hi, axis=1) & np.all(boxes[:, 3:] >= lo, axis=1)


def stacked(boxes: Sequence[Box]) -> np.ndarray:
    """Boxes as the (n, 6) array ``Sweep.boxes`` holds."""
    if not boxes:
        return np.zeros((0, 6))
    return np.array([(*lo, *hi) for lo, hi in boxes], dtype=float)
