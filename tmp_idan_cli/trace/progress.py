"""Trace: live progress of a planning run (depth, current task and arm, attempts) on one status line."""

from __future__ import annotations

from typing import Any

from tmp_idan_cli.task_planner import events as ev


class LiveProgress:
    """An observer that keeps a rich status line up to date; use it as a context manager.

    Rich draws the line only on a terminal, so piped output and CI logs stay clean.
    """

    def __init__(self, console: Any, scenario: str, depth_limit: int | None):
        self.console = console
        self.scenario = scenario
        self.depth_limit = depth_limit
        self.graph = 0
        self.task = "starting the simulator"
        self.attempts = 0
        self.moved = 0
        self._status: Any = None

    def __enter__(self) -> "LiveProgress":
        self._status = self.console.status(self._text())
        self._status.__enter__()
        return self

    def __exit__(self, *exc: object) -> None:
        if self._status is not None:
            self._status.__exit__(*exc)
            self._status = None

    def _text(self) -> str:
        limit = f"/{self.depth_limit}" if self.depth_limit else ""
        return (
            f"{self.scenario}: depth {self.graph}{limit} · {self.task} · "
            f"{self.attempts} motion attempts · {self.moved} moved"
        )

    def note(self, text: str) -> None:
        self.task = text
        if self._status is not None:
            self._status.update(self._text())

    def __call__(self, event: ev.PlanEvent) -> None:
        if isinstance(event, ev.GraphGrown):
            self.graph = (event.graph or 0) + 1
            self.task = f"{event.label}: choosing the next state"
        elif isinstance(event, ev.TaskSent):
            t = event.task
            self.task = f"{t.skill} {t.object_id} with the {t.arm.value} arm"
        elif isinstance(event, ev.Acknowledged):
            self.attempts += len(event.ack.attempts)
        elif isinstance(event, ev.GraphEnded) and event.terminal is not None:
            self.moved += 1
        self.note(self.task)
