"""Serial and Dask (LocalCluster) sweeps give the same rows, timings aside."""

from __future__ import annotations

from pathlib import Path

from tmp_idan_cli.bench.store import without_timings
from tmp_idan_cli.bench.sweep import SweepOptions, run_sweep


def test_serial_and_dask_rows_are_identical(tmp_path: Path) -> None:
    def sweep(executor: str) -> list[dict]:  # type: ignore[type-arg]
        options = SweepOptions(objects=(4,), runs=1, seed=5, selections=("paper",), out=tmp_path / executor,
                               pddl=False, executor=executor)
        return run_sweep(options).rows

    serial, dask = sweep("process"), sweep("dask")
    assert len(serial) == 1 and serial[0]["status"] != "error", serial[0].get("traceback")
    assert without_timings(serial) == without_timings(dask)
    assert serial[0]["graphs"] and "engine_s" not in without_timings(serial)[0]["graphs"][0]
