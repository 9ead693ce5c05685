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

On Ctrl-C (or SIGTERM) the sweep must end within a couple of seconds keeping the rows it has:
local workers ignore SIGINT (the terminal sends it to the whole process group) and are terminated
by the parent, which would otherwise wait for their runs to end; a Dask client closes with short
timeouts.
"""

from __future__ import annotations

import multiprocessing
import signal
import time
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from typing import Any, Callable, Iterable, Iterator, Sequence

from tmp_idan_cli.bench.runs import RunSpec
from tmp_idan_cli.bench.worker import execute_run
from tmp_idan_cli.errors import TmpIdanError

Finished = Iterator[tuple[RunSpec, dict[str, Any]]]
# seconds to reach a Dask scheduler, and to close a client or cluster when the sweep ends
DASK_CONNECT_TIMEOUT_S = 5
DASK_CLOSE_TIMEOUT_S = 2
STOP_TIMEOUT_S = 1.5  # to stop local workers on Ctrl-C


def _ignore_sigint() -> None:
    """In a worker: the parent decides what Ctrl-C means (it terminates the worker)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def _stop(pool: ProcessPoolExecutor, pending: Iterable[Future[Any]]) -> None:
    """Drop the queued runs and end the running ones now, not when they finish.

    The pool has no public way to stop a running task: its worker processes are terminated until
    its manager thread (which the interpreter joins at exit) has seen the pool break and ended,
    for at most ``STOP_TIMEOUT_S``; only then is the pool shut down (shutting it down first races
    with the manager replacing a finished worker, and the manager thread dies with a traceback).
    """
    for future in pending:
        future.cancel()
    manager = getattr(pool, "_executor_manager_thread", None)
    processes: dict[int, Any] = {}
    deadline = time.monotonic() + STOP_TIMEOUT_S
    while True:
        processes.update(getattr(pool, "_processes", None) or {})
        for process in processes.values():
            if process.is_alive():
                process.terminate()
        if manager is None or not manager.is_alive() or time.monotonic() > deadline:
            break
        manager.join(timeout=0.05)
    pool.shutdown(wait=False, cancel_futures=True)
    for process in processes.values():
        process.join(timeout=0.2)


def run_in_processes(specs: Sequence[RunSpec], workers: int = 1, scheduler: str | None = None) -> Finished:
    context = multiprocessing.get_context("spawn")
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context, max_tasks_per_child=1,
                               initializer=_ignore_sigint)
    finished = False
    pending: dict[Future[Any], RunSpec] = {}
    try:
        pending = {pool.submit(execute_run, spec): spec for spec in specs}
        while pending:
            done, _ = wait(pending, return_when=FIRST_COMPLETED)
            for future in done:
                yield pending.pop(future), future.result()
        finished = True
    finally:
        if finished:
            pool.shutdown(wait=True)
        else:  # Ctrl-C, SIGTERM or an abandoned generator
            _stop(pool, pending)


def run_on_dask(specs: Sequence[RunSpec], workers: int = 1, scheduler: str | None = None) -> Finished:
    from distributed import Client, LocalCluster, as_completed

    cluster = None
    if scheduler is None:
        # Single-threaded workers: one run at a time per process, as the geometry timer assumes.
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=40)
    try:
        client = Client(scheduler if scheduler is not None else cluster, timeout=DASK_CONNECT_TIMEOUT_S)
    except (OSError, TimeoutError) as error:  # not a bug of ours: the address is wrong or the host down
        if cluster is not None:
            cluster.close(timeout=DASK_CLOSE_TIMEOUT_S)
        raise TmpIdanError(f"cannot reach the Dask scheduler at {scheduler or 'the local cluster'} within "
                           f"{DASK_CONNECT_TIMEOUT_S} s ({type(error).__name__}): check --scheduler") from None
    try:
        # pure=False: two runs with equal specs are still two runs (a resumed sweep never has them).
        futures = {client.submit(execute_run, spec, pure=False): spec for spec in specs}
        for future in as_completed(futures):
            yield futures[future], future.result()
    finally:
        client.close(timeout=DASK_CLOSE_TIMEOUT_S)
        if cluster is not None:
            cluster.close(timeout=DASK_CLOSE_TIMEOUT_S)


EXECUTORS: dict[str, Callable[..., Finished]] = {
    "process": run_in_processes,
    "dask": run_on_dask,
}
