# pick-place: the paper's Fig. 2 – the AND/OR graph network of the toy pick-and-place scenario,
# for one arm (Baxter's right arm).  This file is also the shortest documented example of the
# domain syntax; domains/baxter-clutter.yaml shows the dual-arm network of Fig. 4.
#
# How the planner reads it (docs/architecture.md, "Online semantics"):
#  * one augmented AND/OR graph is grown per work-space configuration; at its start only the
#    virtual node holds;
#  * a hyper-arc is feasible when all its children hold, its parent does not, its `when`
#    conditions hold and its `object` selector can be satisfied;
#  * the cheapest feasible candidate is executed; reaching the success terminal solves the
#    network, reaching the failure terminal grows the next graph on the new configuration.

name: pick-place
description: >
  Fig. 2 of the TMP-IDAN paper with the right arm: pick the cheapest object; if it is the
  target put it in the goal area (solved), otherwise put it in storage (next graph).

# n^v, the virtual node: "the current configuration".  It is not listed under `nodes`; hyper-arcs
# that have it among their children are the entry hyper-arcs H^v.
virtual: current_configuration

# Node ids → {cost, terminal, description}; every key is optional, `{}` is a plain state.
nodes:
  graspable:      {description: "some object can be grasped (PDDL: clear ?x)"}
  gripper_empty:  {description: "the right gripper holds nothing (PDDL: gripper-empty)"}
  object_picked:  {description: "the right gripper holds the bound object (PDDL: holding ?x)"}
  target_placed:  {terminal: success, description: "the target is in the goal area"}
  object_placed:  {terminal: failure, description: "one obstructing object was moved to storage"}

# Hyper-arc id → {children, parent, cost, object, when, actions}.  Children are in AND; hyper-arcs
# sharing a parent are alternatives (OR).  Declaration order breaks cost ties.
hyper_arcs:
  # Entry hyper-arcs: both states are read off the current configuration; no action is needed.
  observe_graspable:
    children: [current_configuration]
    parent: graspable
  observe_gripper_empty:
    children: [current_configuration]
    parent: gripper_empty

  # The AND hyper-arc of Fig. 2.  `object: any` gives one candidate per object on the table; the
  # cost decides which is picked.  target_distance is 0 for the target itself, so the target is
  # tried first and, failing that, the object closest to it (the paper's choice).
  pick_object:
    children: [graspable, gripper_empty]
    parent: object_picked
    object: any
    when: [reachable]                      # the right arm can reach it were nothing in the way
    cost:
      constant: 1
      terms: {target_distance: 4.0, right_gripper_distance: 0.5, size: 1.0}
    actions:
      - {skill: pick, arm: right}

  # `object: held` acts on the object bound by pick_object; `when` splits the two outcomes.
  place_target:
    children: [object_picked]
    parent: target_placed
    object: held
    when: [object_is_target]
    cost: 1
    actions:
      - {skill: place, arm: right, to: goal}
  place_object:
    children: [object_picked]
    parent: object_placed
    object: held
    when: [object_is_not_target]
    cost: 1
    actions:
      - {skill: place, arm: right, to: storage}
