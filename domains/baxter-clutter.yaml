# baxter-clutter: the dual-arm AND/OR graph network of the paper's Fig. 4 (right), used for the
# cluttered table-top experiments: retrieve a target from among cylinders and cuboids.
#
# One augmented graph per work-space configuration ("INIT#k" in the paper).  In each graph:
#  * the target is picked by whichever arm can do it more cheaply and put in the goal area beside
#    the left arm; a target picked by the right arm is handed over to the left arm first (the
#    mirror of the objects' route to storage).  The success terminal `target_retrieved` solves
#    the network;
#  * otherwise one other object is picked – the one closest to the target, by either arm – and
#    stored: objects picked by the left arm are handed over to the right arm, which places them in
#    the storage area beside it.  The failure terminal `object_stored` ends this graph, and the
#    next one grows on the new configuration (the network deepens).
#  * an obstructing object no hand can pick may be pushed instead (the paper's "removed or
#    pushed"): the closed gripper slides it a few centimetres away from the target's approach;
#    the failure terminal `object_pushed` ends the graph like a stored object does;
#  * an object that finds no room in storage goes to free table away from the target (a buffer,
#    `object_buffered`), still in the right hand: a place finding storage full keeps it held;
#    an object the left arm cannot hand over (beneath a shelf board no path leads to the handover
#    pose) goes to the table buffer by the left arm itself (`buffer_left`, dearer than handing
#    over and storing, 4 against 2 + 1, so storage stays the first choice);
#  * a graph that starts with an object still in a hand (a skill failed part-way and could not
#    put it back) resumes from there: the `resume_*` entry hyper-arcs bind what the hand holds.
# Costs: resuming costs nothing and picking the target is the next cheapest hyper-arc (constant 0
# against 10), so they are tried first; when the target's motion planning fails the candidate is
# excluded and the cheapest other object follows (Algorithm 1, "Go to NextOptimalState").  A push
# costs more than a pick of the same object (constant 12 against 10), so an object is pushed
# only when no hand can pick it, or when what can be picked lies much farther from the target.

name: baxter-clutter
description: Retrieve a target from clutter with Baxter's two arms (TMP-IDAN, Fig. 4 right).

virtual: init                              # n^v: the current workspace configuration

nodes:
  target_held_left:   {description: the left gripper holds the target}
  target_held_right:  {description: the right gripper holds the target}
  object_held_left:   {description: the left gripper holds an obstructing object}
  object_held_right:  {description: the right gripper holds an obstructing object}
  target_retrieved:   {terminal: success, description: the target is in the goal area}
  object_stored:      {terminal: failure, description: one obstructing object is in storage}
  object_buffered:    {terminal: failure, description: one obstructing object is on free table away from the target}
  object_pushed:      {terminal: failure, description: one obstructing object was pushed aside}

hyper_arcs:
  # --- a hand still full from a failed skill: carry on from what it holds --------------------
  resume_target_left:
    children: [init]
    parent: target_held_left
    object: target
    when: [held_left]
    cost: 0
  resume_target_right:
    children: [init]
    parent: target_held_right
    object: target
    when: [held_right]
    cost: 0
  resume_object_left:
    children: [init]
    parent: object_held_left
    object: other
    when: [held_left]
    cost: 0
  resume_object_right:
    children: [init]
    parent: object_held_right
    object: other
    when: [held_right]
    cost: 0

  # --- the target: either arm, the cheaper one first ---------------------------------------
  pick_target_left:
    children: [init]
    parent: target_held_left
    object: target                         # binds the target for the rest of this graph
    when: [reachable]                      # skip an arm that could not reach it even unobstructed
    cost: {constant: 0, terms: {left_gripper_distance: 1.0}}
    actions:
      - {skill: pick, arm: left}
  pick_target_right:
    children: [init]
    parent: target_held_right
    object: target
    when: [reachable]
    cost: {constant: 0, terms: {right_gripper_distance: 1.0}}
    actions:
      - {skill: pick, arm: right}
  place_target_left:
    children: [target_held_left]
    parent: target_retrieved
    object: held                           # the object bound above, i.e. the target
    cost: 1
    actions:
      - {skill: place, arm: left, to: goal}
  hand_target_over:                        # the goal area is beside the left arm, out of the right's reach
    children: [target_held_right]
    parent: target_held_left
    object: held
    cost: 2
    actions:
      - {skill: handover, arm: right, to: left}

  # --- another object: the paper's cost (distance to the base, to the gripper, size) plus the
  # distance to the target, weighted highest, so the object closest to the target goes first ---
  pick_other_left:
    children: [init]
    parent: object_held_left
    object: other                          # one candidate per non-target object on the table
    when: [reachable]
    cost:
      constant: 10
      terms: {target_distance: 4.0, base_distance: 0.5, left_gripper_distance: 0.5, size: 1.0}
    actions:
      - {skill: pick, arm: left}
  pick_other_right:
    children: [init]
    parent: object_held_right
    object: other
    when: [reachable]
    cost:
      constant: 10
      terms: {target_distance: 4.0, base_distance: 0.5, right_gripper_distance: 0.5, size: 1.0}
    actions:
      - {skill: pick, arm: right}

  # --- storage is beside the right arm: the left arm hands its object over first -------------
  hand_over:
    children: [object_held_left]
    parent: object_held_right
    object: held
    cost: 2
    actions:
      - {skill: handover, arm: left, to: right}
  store:
    children: [object_held_right]
    parent: object_stored
    object: held
    cost: 1
    actions:
      - {skill: place, arm: right, to: storage}
  buffer:                                  # storage full: free table away from the target
    children: [object_held_right]
    parent: object_buffered
    object: held
    cost: 3
    actions:
      - {skill: place, arm: right, to: table}
  buffer_left:                             # no handover (beneath a shelf board, say): the left
    children: [object_held_left]           # arm sets its object on free table itself
    parent: object_buffered
    object: held
    when: [held_left]                      # not once the object has passed to the right hand
    cost: 4
    actions:
      - {skill: place, arm: left, to: table}

  # --- an object no hand can pick: push it aside with the closed gripper --------------------
  push_other_left:
    children: [init]
    parent: object_pushed
    object: other
    when: [reachable]
    cost:
      constant: 12
      terms: {target_distance: 4.0, base_distance: 0.5, left_gripper_distance: 0.5, size: 1.0}
    actions:
      - {skill: push, arm: left}
  push_other_right:
    children: [init]
    parent: object_pushed
    object: other
    when: [reachable]
    cost:
      constant: 12
      terms: {target_distance: 4.0, base_distance: 0.5, right_gripper_distance: 0.5, size: 1.0}
    actions:
      - {skill: push, arm: right}
