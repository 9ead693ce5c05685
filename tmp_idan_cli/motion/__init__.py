"""Motion planner: OMPL planning over a small collision-checking protocol."""
