# unreachable-target: a legal scene whose target no arm can reach, to exercise the planner's
# TARGET_UNREACHABLE stop.  Baxter reaches nothing at x ≥ 0.9 with top-down grasps and, from the
# side, a little beyond 1.0 m; the default table's usable area (x 0.50–0.80, |y| ≤ 0.45) is
# reachable throughout, so the table is moved back: its top spans x 1.20–1.55, out of reach.
domain: ../domains/baxter-clutter.yaml
seed: 3
target: red
description: The target stands on a table beyond both arms' reach; the planner stops at once.
table: {center: [1.375, 0.0], size: [0.35, 0.90], height: -0.10}
limits: {depth: 5}
objects:
  - {id: red,  shape: cylinder, radius: 0.02, height: 0.12, position: [1.40, 0.0], color: red}
  - {id: blue, shape: box, size: [0.035, 0.035, 0.12], position: [1.33, 0.10], yaw: 0.4, color: blue}
