# boxed-target: the target ringed 6 mm apart by four boxes that no centred grasp can pick: two long
# ones (6.5 cm, wider than either hand opens) in front and behind, two short ones beside it whose
# free faces are blocked by the long ones.  Off-centre top grasps pick the short ones at their free
# outer ends and the front one at its end, past the target, and then the target (d = 4, 3 stored).
# Before off-centre grasps only pushes helped: the front box, then the back one, slid sideways
# along their length (d = 3, 2 pushed; README "Dense clutter").
domain: ../domains/baxter-clutter.yaml
seed: 3
target: t
limits: {depth: 12, idle_retries: 1}
objects:
  - {id: t, shape: cylinder, radius: 0.02, height: 0.12, position: [0.70, 0.0], color: red}
  - {id: front, shape: box, size: [0.04, 0.065, 0.12], position: [0.654, 0.0], color: blue}
  - {id: back, shape: box, size: [0.04, 0.065, 0.12], position: [0.746, 0.0], color: blue}
  - {id: left, shape: box, size: [0.045, 0.04, 0.12], position: [0.70, 0.046], color: green}
  - {id: right, shape: box, size: [0.045, 0.04, 0.12], position: [0.70, -0.046], color: green}
