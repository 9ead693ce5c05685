"""Scene perception: reads objects, poses and joint states from the simulator."""
