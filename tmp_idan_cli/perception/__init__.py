"""Scene perception: the simulator's truth, or Baxter's head RGB-D camera (objects known once seen)."""
