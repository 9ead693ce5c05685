"""Robot descriptions: one module of plain facts per robot (``baxter.py``), read by every layer.

A module here imports nothing of the package, so the schema's bounds, the world backend, the TMP
interface's grasps and the benchmarks all read the same numbers; a second robot is one new
module here plus its URDF (and choosing it where ``baxter`` is imported today).
"""
