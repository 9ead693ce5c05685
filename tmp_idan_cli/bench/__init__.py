"""Benchmarks: measured figures of the engine and the planner (``tmp-idan bench-*``)."""

from tmp_idan_cli.bench.engine import EngineBenchResult, run_engine_benchmark

__all__ = ["EngineBenchResult", "run_engine_benchmark"]
