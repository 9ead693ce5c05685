"""CLI layer: where results go — rich for people, JSON for programs, progress on the real stderr."""

from __future__ import annotations

import functools
import json
import os
import sys
from typing import Any

import click


@functools.lru_cache(maxsize=1)
def _console_class() -> Any:
    from rich.console import Console

    class PipeSafeConsole(Console):
        """Rich answers a closed pipe with exit status 1, which here means "not solved"; let the
        error boundary end such a run quietly instead."""

        def on_broken_pipe(self) -> None:
            raise BrokenPipeError

    return PipeSafeConsole


def console(stderr: bool = False) -> Any:
    """A rich console bound to click's current streams, so CliRunner captures it too."""
    stream = sys.stderr if stderr else sys.stdout  # swapped by click's test runner too
    return _console_class()(file=stream, highlight=False, soft_wrap=True)


def progress_console() -> Any:
    """A console on a duplicate of the real stderr, which the simulator's fd-level silencing leaves alone."""
    Console = _console_class()
    stream = sys.stderr
    try:
        fd = stream.fileno()
    except (AttributeError, OSError, ValueError):  # click's test runner: no real file behind it
        return Console(file=stream, highlight=False)
    return Console(file=os.fdopen(os.dup(fd), "w", buffering=1), highlight=False)


def echo_json(data: Any) -> None:
    click.echo(json.dumps(data, indent=2, sort_keys=False))
