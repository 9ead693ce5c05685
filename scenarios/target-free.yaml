# target-free: the target stands in the open, so the first graph solves the network (depth 1).
domain: ../domains/baxter-clutter.yaml
seed: 2
target: red
description: Nothing obstructs the target; retrieved at depth 1.
limits: {depth: 5}
objects:
  - {id: red,    shape: cylinder, radius: 0.02, height: 0.12, position: [0.60, 0.15], color: red}
  - {id: blue,   shape: cylinder, radius: 0.018, height: 0.12, position: [0.75, -0.30], color: blue}
  - {id: yellow, shape: box, size: [0.035, 0.035, 0.12], position: [0.72, 0.38], yaw: 0.5, color: yellow}
  - {id: green,  shape: box, size: [0.03, 0.04, 0.10], position: [0.55, -0.35], color: [0.2, 0.7, 0.3]}
