"""PDDL baseline: the clutter problem in PDDL, solved by Fast Downward in an observation-replanning loop.

The paper's introduction argues that a PDDL planner needs observation-based replanning to retrieve
a target from clutter, since the objects to re-arrange are not known in advance.  This package
builds that baseline for ``tmp-idan bench``: ``domain`` (pick, handover, place and the paper's
predicates), ``relations`` (the blocking relations our geometry reports), ``problem`` (one PDDL
problem per observation), ``planner_call`` (a timed Fast Downward / pyperplan call) and
``replanning`` (observe → encode → solve → execute the first action → observe again).
"""
