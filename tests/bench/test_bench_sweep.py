"""The sweep's bookkeeping without a simulator: seeds, resume after an interruption, aggregation."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Iterator, Sequence

import pytest

from tmp_idan_cli.bench import summary
from tmp_idan_cli.bench.runs import RunSpec, run_seed, sweep_runs
from tmp_idan_cli.bench.sweep import SweepOptions, run_sweep
from tmp_idan_cli.bench.targets import check_targets


def fake_row(spec: RunSpec) -> dict[str, Any]:
    d = spec.objects // 4
    return {"objects": spec.objects, "run": spec.run, "seed": spec.seed, "selection": spec.selection,
            "status": "solved", "solved": True, "d": d, "objects_rearranged": d - 1, "tp_s": 1e-3 * d,
            "tp_search_s": 1e-3 * d, "mp_attempts": 5 * d, "executions": 3 * d, "execution_s": 2.0 * d,
            "mp_s": 0.1 * d, "wall_s": 1.0, "peak_rss_mb": 190.0, "tp_graph_median_ms": 0.5,
            "mp_attempt_median_ms": 12.0,
            "graphs": [{"engine_s": 0.1, "search_s": 1e-3, "geometry_s": 0.099, "attempts": 5, "motion_s": 0.1,
                        "executions": 3, "execution_s": 2.0}] * d}


def interrupted_after(n: int):  # type: ignore[no-untyped-def]
    def executor(specs: Sequence[RunSpec], workers: int = 1, scheduler: str | None = None) -> Iterator[Any]:
        for i, spec in enumerate(specs):
            if i == n:
                raise KeyboardInterrupt
            yield spec, fake_row(spec)
    return executor


def test_seeds_depend_on_base_count_and_run_only() -> None:
    assert run_seed(0, 4, 0) == run_seed(0, 4, 0)
    assert len({run_seed(0, n, r) for n in (4, 8, 64) for r in range(3)}) == 9
    specs = sweep_runs((4, 8), 2, 0, ("paper", "blockers"))
    assert [s.key[:2] for s in specs][:4] == [(4, 0), (4, 0), (4, 1), (4, 1)]
    assert [s.pddl for s in specs][:2] == [True, False]  # the baseline once per scenario


def test_an_interrupted_sweep_keeps_its_rows_and_resumes(tmp_path: Path) -> None:
    options = SweepOptions(objects=(4, 8, 12), runs=1, seed=0, selections=("paper",), out=tmp_path)
    with pytest.raises(KeyboardInterrupt):
        run_sweep(options, executor=interrupted_after(2))
    kept = json.loads((tmp_path / "runs.json").read_text())
    assert [r["objects"] for r in kept] == [4, 8]
    assert (tmp_path / "runs.csv").read_text().count("\n") == 3

    done: list[int] = []

    def record(specs: Sequence[RunSpec], workers: int = 1, scheduler: str | None = None) -> Iterator[Any]:
        for spec in specs:
            done.append(spec.objects)
            yield spec, fake_row(spec)

    result = run_sweep(options, executor=record)
    assert done == [12] and result.skipped == 2 and len(result.rows) == 3


def test_summaries_and_the_linear_fit() -> None:
    rows = [fake_row(s) for s in sweep_runs((4, 8, 12, 64), 1, 0, ("paper",))]
    fit = summary.tp_fit(rows)
    assert fit is not None and fit.r2 == pytest.approx(1.0) and fit.slope == pytest.approx(1e-3)
    table = summary.table_ii(rows)
    assert [c.objects for c in table] == [4, 8, 12, 64] and table[-1].d == 16
    modules = dict((m[0], m[1]) for m in summary.table_i(rows))
    assert modules["Motion-planning attempts"] == pytest.approx(5)
    verdicts = {t.name: t.met for t in check_targets(rows)}
    assert verdicts["total TP linear in d"] is True
    assert verdicts["peak memory of a 64-object run"] is True


def test_a_faulty_sweep_is_keyed_apart_from_a_clean_one() -> None:
    from tmp_idan_cli.bench.runs import sweep_runs
    from tmp_idan_cli.bench.store import row_key

    clean = sweep_runs([4], 2, 0, ["paper"], pddl=False)
    faulty = sweep_runs([4], 2, 0, ["paper"], pddl=False, faults={"slip": 0.05, "grasp_miss": 0.3})
    assert [s.seed for s in clean] == [s.seed for s in faulty]  # the same scenarios
    assert {s.key for s in clean}.isdisjoint({s.key for s in faulty})
    assert faulty[0].key[5] == "grasp_miss=0.3,slip=0.05"
    old_row = {"objects": 4, "run": 0, "seed": clean[0].seed, "selection": "paper"}  # before --faults
    assert row_key(old_row) == clean[0].key
def test_a_failed_run_keeps_its_traceback_out_of_the_rows(tmp_path: Path) -> None:
    def failing(specs: Sequence[RunSpec], workers: int = 1, scheduler: str | None = None) -> Iterator[Any]:
        for spec in specs:
            row = {"objects": spec.objects, "run": spec.run, "seed": spec.seed, "selection": spec.selection,
                   "status": "error", "solved": False, "error": "RuntimeError: boom",
                   "traceback": 'Traceback (most recent call last):\n  File "x.py", line 1\nRuntimeError: boom\n'}
            yield spec, row

    options = SweepOptions(objects=(4,), runs=1, seed=0, selections=("paper",), out=tmp_path)
    run_sweep(options, executor=failing)
    (row,) = json.loads((tmp_path / "runs.json").read_text())
    assert row["error"] == "RuntimeError: boom" and "traceback" not in row
    assert "Traceback" not in (tmp_path / "runs.csv").read_text()
    log = (tmp_path / "errors.log").read_text()
    assert log.startswith("--- objects 4, run 0, seed ") and "RuntimeError: boom" in log
