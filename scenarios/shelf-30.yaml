# shelf-30: 30 objects in rows on a shelf, under a board 18 cm above its top, the target in the
# back row (as in Nam et al.'s shelves): no hand fits above the objects, so every grasp is from
# the side, and every carried object leaves horizontally beneath the board before it lifts.  The
# board must clear the tallest object (14.5 cm) by the 2 cm rise and a 1 cm margin, and Baxter's
# hands in their home pose (down to z = 0.106): its top is at z = 0.095.
domain: ../domains/baxter-clutter.yaml
seed: 330                           # planner seed (OMPL's RNG): runs reproduce
description: Retrieve a target from the back rows of a shelf, side grasps only beneath a board.
# Each motion query ends on its 5,000 checks (what 1 s buys idle), the clock only a net 10x wider:
# with the paper's 1 s on the clock, a loaded machine cut queries short and the run went otherwise.
limits: {depth: 30, motion_time_s: 10.0, motion_checks: 5000}  # solved at d = 20 (README, "Dense runs")
grasps: [side]                      # top grasps are impossible beneath the board
# The shelf is shallower and further back than the default table (x 0.66..0.91): a horizontal hand
# reaches x 0.55..0.92 at this height, and must carry objects out past the board's front edge.
table: {center: [0.785, 0.0], size: [0.25, 0.90], height: -0.10, ceiling: 0.18}
clutter:
  count: 30
  seed: 330
  layout: rows                      # rows across the shelf, filled from the back
  gap: [0.025, 0.030]               # a side grasp needs 25 mm between neighbours across it (measured)
  target: back                      # the target in the back row, near the middle
  height: [0.12, 0.145]             # tall enough that a hand taking one from above (a handover)
                                    # clears the fingers holding it from the side
  radius: [0.015, 0.018]            # and slimmer, so that two rows of 15 fill the shelf: a third
  box_side: [0.025, 0.030]          # row at x 0.64 would be too close for a horizontal hand
