"""Motion planner: the counted validity check that bounds a query by checks, wall time and cancel."""

from __future__ import annotations

import signal
import threading
import time
from contextlib import contextmanager
from enum import Enum
from typing import Callable, Iterator, Sequence

from tmp_idan_cli.motion.protocol import ConfigurationSpace


class StopReason(str, Enum):
    """Why a budget stopped answering checks."""

    CHECKS = "checks"  # the validity-check budget is spent: the reproducible ending
    TIME = "time"  # the wall-clock bound fired first: the run may not reproduce
    CANCELLED = "cancelled"  # the caller's cancel() asked to stop
    ERROR = "error"  # is_valid raised (or Ctrl-C arrived inside it); re-raised after planning


class CheckBudget:
    """Counts calls to ``space.is_valid`` and refuses further checks once a bound is reached.

    Once stopped, ``check`` answers False without asking the space. A planner only ever learns
    "invalid" from that, so no unchecked motion can enter a path; it just stops growing, and the
    termination hook (``on_stop``) tells OMPL to end ``solve()`` at its next iteration. That keeps
    ``count`` at most ``max_checks`` however many checks a planner iteration makes.

    Answers are remembered per configuration for the query (the world does not change during one):
    the dense re-check of a path, its repair and a fallback ask again about the very points checked
    before, and ``count`` counts only the questions put to the space.
    """

    def __init__(
        self,
        space: ConfigurationSpace,
        max_checks: int,
        time_limit_s: float,
        cancel: Callable[[], bool] | None = None,
    ) -> None:
        self._is_valid = space.is_valid
        self.max_checks = max_checks
        self.deadline = time.perf_counter() + time_limit_s
        self._cancel = cancel
        self.count = 0
        self.stopped: StopReason | None = None
        self.error: BaseException | None = None
        self.on_stop: Callable[[], None] | None = None
        self._known: dict[tuple[float, ...], bool] = {}

    def check(self, q: Sequence[float]) -> bool:
        """A budgeted validity check; never raises (an exception stops the budget and is kept)."""
        if self.stopped is not None:
            return False
        try:
            if self.count >= self.max_checks:
                return self._stop(StopReason.CHECKS)
            if time.perf_counter() >= self.deadline:
                return self._stop(StopReason.TIME)
            if self._cancel is not None and self._cancel():
                return self._stop(StopReason.CANCELLED)
            return self._ask(q)
        except BaseException as exc:  # noqa: BLE001 - OMPL's C++ frames must not see it; re-raised later
            self.error = exc
            return self._stop(StopReason.ERROR)

    def interrupt(self) -> None:
        """Ctrl-C arrived: stop now, raise KeyboardInterrupt once OMPL has returned."""
        if self.error is None:
            self.error = KeyboardInterrupt()
        if self.stopped is None:
            self._stop(StopReason.ERROR)

    def extend(self, max_checks: int) -> None:
        """Raise the cap (the simplification's share); a stop on the old cap is lifted."""
        self.max_checks = max(self.max_checks, max_checks)
        if self.stopped is StopReason.CHECKS and self.count < self.max_checks:
            self.stopped = None

    def restart(self, max_checks: int) -> None:
        """A new cap for a further search pass; a stop on the old cap is lifted."""
        self.max_checks = max_checks
        if self.stopped is StopReason.CHECKS and self.count < self.max_checks:
            self.stopped = None

    def unbudgeted(self, q: Sequence[float]) -> bool:
        """A counted check outside the budget: the dense re-check of a path must always run."""
        return self._ask(q)

    def _ask(self, q: Sequence[float]) -> bool:
        """The space's answer for ``q``, asked (and counted) only the first time."""
        key = tuple(q)
        known = self._known.get(key)
        if known is None:
            self.count += 1
            known = self._known[key] = bool(self._is_valid(q))
        return known

    def _stop(self, reason: StopReason) -> bool:
        self.stopped = reason
        if self.on_stop is not None:
            self.on_stop()
        return False

    def raise_error(self) -> None:
        """Re-raise what ``is_valid`` or Ctrl-C raised inside a check, now that OMPL has returned.

        The traceback's frames reach back, through OMPL's callback, to the finished frames of the
        search, whose locals hold OMPL objects: those frames are cleared first, or the exception
        would keep the objects alive and nanobind would report leaked instances at exit.
        """
        if self.error is None:
            return
        error, self.error = self.error, None
        if error.__traceback__ is not None:
            frame = error.__traceback__.tb_frame.f_back
            while frame is not None:
                try:
                    frame.clear()
                except RuntimeError:  # still executing: the live stack from here up is kept
                    break
                frame = frame.f_back
        raise error


@contextmanager
def sigint_stops(budget: CheckBudget) -> Iterator[None]:
    """While OMPL's ``solve()`` runs, Ctrl-C stops the budget instead of raising.

    A KeyboardInterrupt raised inside a Python callback would unwind through OMPL's C++ frames;
    instead the handler ends the search at its next check and ``raise_error`` raises it after.
    Only Python's default handler is replaced, and only on the main thread: a caller with a handler
    of its own passes ``cancel``.
    """
    if threading.current_thread() is not threading.main_thread() or (
        signal.getsignal(signal.SIGINT) is not signal.default_int_handler
    ):
        yield
        return
    previous = signal.signal(signal.SIGINT, lambda signum, frame: budget.interrupt())
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)
