# hidden-behind-tall: a row of tall boxes stands between Baxter's head camera and three short
# cylinders, the target among them.  With perception: camera nothing behind the row is known at
# the start; the planner clears what could hide the target (the boxes nearest the table area the
# camera cannot see) and the trace shows each short cylinder seen as the row opens.
domain: ../domains/baxter-clutter.yaml
seed: 3
target: red
description: Short objects, the target among them, hidden from the head camera behind a row of tall boxes.
perception: camera
limits: {depth: 12}
objects:
  - {id: tall1, shape: box, size: [0.035, 0.08, 0.18], position: [0.60, -0.10], color: gray}
  - {id: tall2, shape: box, size: [0.035, 0.08, 0.18], position: [0.60, 0.0], color: white}
  - {id: tall3, shape: box, size: [0.035, 0.08, 0.18], position: [0.60, 0.10], color: gray}
  - {id: red, shape: cylinder, radius: 0.018, height: 0.05, position: [0.665, 0.0], color: red}
  - {id: short1, shape: cylinder, radius: 0.018, height: 0.04, position: [0.665, 0.10], color: yellow}
  - {id: short2, shape: cylinder, radius: 0.018, height: 0.04, position: [0.665, -0.10], color: blue}
  - {id: aside, shape: cylinder, radius: 0.02, height: 0.12, position: [0.55, 0.30], color: green}
