# side-only-64: the paper's setting on the table: 64 cylinders and cuboids scattered around the
# target, and side grasps only (the authors' system grasps with one horizontal side approach per
# arm), so objects that a top-down grasp would lift from between their neighbours must be moved.
domain: ../domains/baxter-clutter.yaml
seed: 164                           # planner seed (OMPL's RNG): runs reproduce
description: Retrieve a target from 64 objects with side grasps only (the paper's setting).
limits: {depth: 30, motion_time_s: 1.0}  # not solved yet (README, "Dense runs"): 30 graphs bound the wait
grasps: [side]                      # the paper's grasps: horizontal, from the side
clutter:
  count: 64
  seed: 164
  cylinders_fraction: 0.5
