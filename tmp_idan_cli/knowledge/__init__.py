"""Knowledge base: what the planner knows of objects, poses and the robot configuration."""
