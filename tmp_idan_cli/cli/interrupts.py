"""CLI layer: Ctrl-C and SIGTERM end a command the same way — a report of what was done, then exit.

SIGTERM (what ``kill``, systemd and CI runners send) is treated as Ctrl-C: it raises ``Terminated``,
a ``KeyboardInterrupt``, so every ``except KeyboardInterrupt`` that saves finished work saves it for
SIGTERM too; the error boundary exits 143 (128 + SIGTERM) instead of 130.  A long run
(``plan``/``trace``) installs ``stop_on_signals`` instead: the first signal only sets a flag the
planner polls between motion queries, so the partial report is still printed; a second one stops
at once.
"""

from __future__ import annotations

import os
import signal
import threading
from contextlib import contextmanager
from typing import Any, Callable, Iterator


# the signal that stopped this process's command, if any (exit 130 or 143 follows from it)
_received: list[int] = []


class Terminated(KeyboardInterrupt):
    """SIGTERM arrived: handled like Ctrl-C, reported with exit status 143."""


def _in_main_thread() -> bool:
    return threading.current_thread() is threading.main_thread()


def stop_signal() -> int:
    """The first stop signal received (``signal.SIGINT`` when none was recorded, e.g. a bare Ctrl-C)."""
    return _received[0] if _received else signal.SIGINT


def exit_status(error: BaseException | None = None) -> int:
    """130 for Ctrl-C, 143 for SIGTERM: 128 + the signal, as shells report it."""
    if isinstance(error, Terminated) or (error is None and stop_signal() == signal.SIGTERM):
        return 128 + signal.SIGTERM
    return 128 + signal.SIGINT


def _raise_terminated(signum: int, frame: Any) -> None:
    _received.append(signum)
    raise Terminated()


@contextmanager
def sigterm_as_interrupt() -> Iterator[None]:
    """While a command runs, SIGTERM raises ``Terminated`` (only the main thread may set handlers)."""
    _received.clear()
    if not _in_main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _raise_terminated)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


class Cancel:
    """A flag the planner polls between tasks, and a motion query's check budget polls on every
    validity check, so even OMPL's solve() stops within one check."""

    def __init__(self) -> None:
        self.flag = threading.Event()

    def __call__(self) -> bool:
        return self.flag.is_set()


@contextmanager
def stop_on_signals(cancel: Cancel, notice: Callable[[], None] | None = None) -> Iterator[None]:
    """The first Ctrl-C or SIGTERM sets ``cancel``; a second one raises at once."""
    if not _in_main_thread():
        yield
        return
    previous = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}

    def on_signal(signum: int, frame: Any) -> None:
        if cancel.flag.is_set():  # a second signal: stop at once
            for s, handler in previous.items():
                signal.signal(s, handler)
            raise Terminated() if signum == signal.SIGTERM else KeyboardInterrupt()
        _received.append(signum)
        cancel.flag.set()
        if notice is not None:
            notice()

    for s in previous:
        signal.signal(s, on_signal)
    try:
        yield
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


_STOPPING = b"\ntmp-idan: stopping after the current motion query (Ctrl-C again to abort)\n"


def stopping_notice() -> None:
    # A signal handler may run in the middle of an import (pybullet's of numpy, at start-up): one
    # that imports anything itself breaks the import lock of the one it interrupted, so the notice
    # is one plain write to the standard error's descriptor.
    try:
        os.write(2, _STOPPING)
    except OSError:
        pass  # a closed stderr must not turn a clean stop into an error
