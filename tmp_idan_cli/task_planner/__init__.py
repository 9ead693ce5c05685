"""Task planner: feasible and optimal states, the cost function and the network-growing loop."""
