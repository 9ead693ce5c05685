# faults-20: clutter-20's table with injected grasp failures: three picks in ten close on nothing,
# so graphs grow without a re-arrangement and d exceeds the objects moved + 1, as in the paper's
# Table II.
domain: ../domains/baxter-clutter.yaml
seed: 120                           # planner seed (OMPL's RNG): runs reproduce
description: Retrieve a target from 20 objects while grasps fail (grasp_miss 0.3).
limits: {depth: 100, motion_time_s: 1.0}
clutter:
  count: 20
  seed: 120
  cylinders_fraction: 0.5
faults: {grasp_miss: 0.3, seed: 7}   # a pick's fingers close on nothing 3 times in 10
