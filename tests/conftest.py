"""Test-suite root: puts ``tests/`` on the import path so every folder shares ``golden_files``; and
``@pytest.mark.alone`` for tests that must not share the machine with another test.

The suite runs one test file per core (pytest-xdist).  A test that measures wall-clock
responsiveness (a signal stops a run within 2 s) would then measure the other worker's load as
well, so an ``alone`` test waits until no other test runs, and no other test starts until it is
done: every test holds a shared lock, an ``alone`` test the exclusive one.  A turnstile, taken
briefly by every test and held by a waiting ``alone`` test, keeps a stream of ordinary tests from
starving it.
"""

from __future__ import annotations

import fcntl
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

import pytest


@contextmanager
def _locked(path: Path, mode: int) -> Iterator[None]:
    with open(path, "a+b") as handle:
        fcntl.flock(handle, mode)
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item: pytest.Item, nextitem: pytest.Item | None) -> Iterator[None]:
    run = os.environ.get("PYTEST_XDIST_TESTRUNUID")  # the same in every worker of one run
    if run is None:  # one process: every test runs alone already
        yield
        return
    shared = Path(tempfile.gettempdir())
    turnstile, room = shared / f"tmp-idan-tests-{run}.turnstile", shared / f"tmp-idan-tests-{run}.lock"
    if item.get_closest_marker("alone"):
        with _locked(turnstile, fcntl.LOCK_EX), _locked(room, fcntl.LOCK_EX):
            yield
        return
    with _locked(turnstile, fcntl.LOCK_EX):
        pass
    with _locked(room, fcntl.LOCK_SH):
        yield
