# pick-place: the paper's toy example (Fig. 1 and Fig. 2) with Baxter's right arm only.  The red
# target stands boxed in by three blockers; whichever object is cheapest is picked: while the target
# cannot be picked, blockers go to storage and the next graph grows.  (With top grasps allowed,
# the default, the right hand now reaches the target over its blockers, so one graph suffices.)
#
# Also the documented example of the scenario syntax.  Positions are in Baxter's base frame
# (x forward, y left, z up, metres); objects stand on the table top.  Optional keys and defaults:
#   seed: 0                      planner seed (OMPL's RNG), so runs reproduce
#   table: {center: [0.625, 0.0], size: [0.35, 0.90], height: -0.10}    top surface z = height
#   storage: {center: [0.455, -0.68], size: [0.36, 0.42], height: -0.10} beside the right arm (42 slots)
#   goal:    {center: [0.55, 0.58],  size: [0.20, 0.20], height: -0.10} beside the left arm
#   limits: {depth: 100, motion_time_s: 1.0, motion_checks: null, execution_retries: 0, idle_retries: null}
#            (motion_checks null: derived from motion_time_s by the motion planner; idle_retries
#            null: graphs on a configuration with no feasible state are retried until depth)
#   faults: {grasp_miss: 0.0, slip: 0.0, seed: null}   injected failures (seed null: the scenario's)
#   selection: paper             or blockers (move the objects blocking the target first)
#   grasps: [top, side]          grasp kinds allowed; [side] is the paper's setting
#   table: {..., ceiling: 0.18}  a shelf board this far above the table top (default: none)
# Objects: a cylinder has radius and height, a box size [sx, sy, sz]; yaw (radians, default 0),
# color (a name or [r, g, b]) and mass (kg, default 0.2) are optional.  Every object must fit
# Baxter's grippers (at most 0.040 m across at its narrowest) and stand on the table apart from
# the others.  Instead of `objects`, `clutter: {count: N, seed: S}` generates them.

domain: ../domains/pick-place.yaml   # relative to this file
seed: 1
target: red
description: One-arm pick and place (Fig. 2); right arm, three blockers around the target.
# One arm: both areas lie on the right arm's side (the right arm reaches nothing at y ≥ 0.5).
storage: {center: [0.45, -0.60], size: [0.20, 0.20], height: -0.10}
goal:    {center: [0.68, -0.60], size: [0.16, 0.20], height: -0.10}
limits: {depth: 10, motion_time_s: 1.0}
objects:                             # the target boxed in on three sides
  - {id: red,   shape: cylinder, radius: 0.02, height: 0.12, position: [0.68, -0.20], color: red}
  - {id: blue,  shape: box, size: [0.03, 0.03, 0.12], position: [0.639, -0.20], color: blue}
  - {id: green, shape: box, size: [0.03, 0.03, 0.12], position: [0.68, -0.241], color: green}
  - {id: white, shape: box, size: [0.03, 0.03, 0.12], position: [0.68, -0.159], color: white}
  - {id: gray,  shape: box, size: [0.03, 0.04, 0.10], position: [0.55, 0.10], color: gray}
