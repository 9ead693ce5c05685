# faults-20: 20 cylinders and cuboids gathered around a target that two of them block (its grasps
# and their approaches pass through them: `objects must move`), with injected grasp failures:
# three picks in ten close on nothing, so graphs grow without a re-arrangement and d exceeds the
# objects moved + 1, as in the paper's Table II.  The fault draws follow the run's seed, so
# `--seed 1..10` meets different faults.
domain: ../domains/baxter-clutter.yaml
seed: 123                           # planner seed (OMPL's RNG) and fault seed: runs reproduce
description: Retrieve a blocked target from 20 objects while grasps fail (grasp_miss 0.3).
limits: {depth: 100, motion_time_s: 1.0}
clutter:
  count: 20
  seed: 123                         # a table whose target is blocked (by obj04 and obj06)
  cylinders_fraction: 0.5
faults: {grasp_miss: 0.3}           # a pick's fingers close on nothing 3 times in 10
