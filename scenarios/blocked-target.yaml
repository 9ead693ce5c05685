# blocked-target: the target stands in a tight ring of four cuboids, 6 mm from each, so that no
# gripper fits beside it: some of the ring must go to storage first.  Small and hand-placed, so
# its network depth and the objects moved are known and tested.
domain: ../domains/baxter-clutter.yaml
seed: 5
target: red
description: A target boxed in by four cuboids; the network must deepen before it is retrieved.
limits: {depth: 12}
objects:
  - {id: red,    shape: cylinder, radius: 0.02, height: 0.12, position: [0.65, 0.10], color: red}
  - {id: front,  shape: box, size: [0.03, 0.03, 0.12], position: [0.609, 0.10], color: blue}
  - {id: back,   shape: box, size: [0.03, 0.03, 0.12], position: [0.691, 0.10], color: green}
  - {id: left,   shape: box, size: [0.03, 0.03, 0.12], position: [0.65, 0.141], color: yellow}
  - {id: right,  shape: box, size: [0.03, 0.03, 0.12], position: [0.65, 0.059], color: orange}
  - {id: far,    shape: cylinder, radius: 0.018, height: 0.10, position: [0.55, -0.20], color: purple}
