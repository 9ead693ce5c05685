# side-only-64: the paper's setting on the table: 64 cylinders and cuboids scattered around the
# target, and side grasps only (the authors' system grasps with one horizontal side approach per
# arm), so objects that a top-down grasp would lift from between their neighbours must be moved.
#
# Redefined 2026-12-21 (issue 7; README, "Dense runs"): on the default table (x 0.45..0.80) with
# the scatter's 1 cm between objects the run went idle from G18 with the target still ringed by
# neighbours ~1 cm away.  Probed in that final state: no push of any of the 49 objects left, in
# any direction (toward the robot too), had a clear stroke; a grasp pose alone was clear for 28 of
# them at some heading (every 15 degrees all round, both rolls, both arms, 0..65 degrees down), but
# with its approach 5 mm clear of the neighbours and its lift, only obj30's at 65 degrees down, far
# from the target: 1 cm is narrower than a finger (13.5 mm thick, 5 mm off the object pre-shaped).
# Two settings changed, nothing else:
domain: ../domains/baxter-clutter.yaml
seed: 164                           # planner seed (OMPL's RNG): runs reproduce
description: Retrieve a target from 64 objects with side grasps only (the paper's setting).
# 5,000 checks end each query (1 s idle), the clock only a net 10x wider, so load cannot change the run
limits: {depth: 30, motion_time_s: 10.0, motion_checks: 5000}  # 30 graphs bound the wait
grasps: [side]                      # the paper's grasps: horizontal (or descending), from the side
# 10 cm deeper than the default (x 0.45..0.90, front edge unchanged): the scatter at 2 cm does not
# fit 64 objects on the default table (at 1.8 cm: placed 63).  Reach map of side grasps on an empty
# table (a 3.5 cm cylinder, x 0.50..0.90 by 5 cm, y -0.45..0.45): every spot has a full pick (grasp,
# pre-grasp, approach, lift) by at least one arm; past the default table's edge (x 0.85, 0.90)
# mostly descending ones.
table: {center: [0.675, 0.0], size: [0.45, 0.90], height: -0.10}
clutter:
  count: 64
  seed: 164
  cylinders_fraction: 0.5
  # at least a pre-shaped finger between neighbours (5 mm slack + 13.5 mm finger = 18.5 mm).
  # Measured with 5,000-check queries: 1.5 cm (default table) idle from G27 after 23 moved, the
  # target's neighbours 1.5-2.4 cm away and no grasp of them clear; 1.8 cm (this table) 24 moved,
  # 3 fallen, depth limit; 2 cm solved at d 9, 8 moved, nothing fallen.  The target (front of the
  # clutter, drawn by the seed) has no clear pick at the start.
  clearance: 0.02
