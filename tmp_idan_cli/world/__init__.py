"""World backend: the PyBullet Baxter world, its planning copy and execution."""
