"""Benchmarks: where runs execute — local worker processes or a Dask distributed cluster.

Each executor takes the runs still to do and yields ``(spec, row)`` as runs finish, in completion
order; the sweep stores them as they come.  Rows depend on the run's spec alone (its seed fixes
the scenario and the planner's random numbers), so every executor gives the same rows, timings
aside.  Registry: ``EXECUTORS`` (name → function), which feeds the CLI's ``--executor`` choices.

* ``process``: a ``ProcessPoolExecutor`` of ``--workers`` processes started by ``spawn`` (no
  PyBullet or OMPL state is inherited), one fresh process per run so that a run's peak memory is
  its own.  Serial sweeps use it too, with one worker.
* ``dask``: ``distributed.Client`` on ``--scheduler ADDRESS``, or on a ``LocalCluster`` of
  ``--workers`` single-threaded worker processes when no address is given.  A remote cluster's
  workers must have tmp-idan installed; their peak memory is the worker process's peak so far.
"""

from __future__ import annotations

import multiprocessing
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from typing import Any, Callable, Iterator, Sequence

from tmp_idan_cli.bench.runs import RunSpec
from tmp_idan_cli.bench.worker import execute_run

Finished = Iterator[tuple[RunSpec, dict[str, Any]]]


def run_in_processes(specs: Sequence[RunSpec], workers: int = 1, scheduler: str | None = None) -> Finished:
    context = multiprocessing.get_context("spawn")
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context, max_tasks_per_child=1)
    try:
        pending = {pool.submit(execute_run, spec): spec for spec in specs}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                yield pending.pop(future), future.result()
    finally:
        # On Ctrl-C or an abandoned generator: drop the queued runs, let the running ones end.
        pool.shutdown(wait=False, cancel_futures=True)


def run_on_dask(specs: Sequence[RunSpec], workers: int = 1, scheduler: str | None = None) -> Finished:
    from distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler is None:
        # Single-threaded workers: one run at a time per process, as the geometry timer assumes.
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=40)
    client = Client(scheduler if scheduler is not None else cluster)
    try:
        # pure=False: two runs with equal specs are still two runs (a resumed sweep never has them).
        futures = {client.submit(execute_run, spec, pure=False): spec for spec in specs}
        for future in as_completed(futures):
            yield futures[future], future.result()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


EXECUTORS: dict[str, Callable[..., Finished]] = {
    "process": run_in_processes,
    "dask": run_on_dask,
}
