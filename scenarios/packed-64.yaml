# packed-64: 64 cylinders and cuboids packed on a hexagonal lattice around a target in the middle
# of the table, 6-12 mm between neighbouring surfaces, both grasp kinds allowed: the paper's
# largest object count, packed as densely as the grippers allow.  `tmp-idan validate` lists them.
domain: ../domains/baxter-clutter.yaml
seed: 264                           # planner seed (OMPL's RNG): runs reproduce
description: Retrieve a target from 64 densely packed objects (hexagonal lattice, 6-12 mm gaps).
limits: {depth: 100, motion_time_s: 1.0}
grasps: [top, side]
clutter:
  count: 64
  seed: 264
  layout: packed
  gap: [0.006, 0.012]
  target: center
