"""CLI layer: where results go — rich for people, JSON for programs, files written atomically."""

from __future__ import annotations

import json
import os
import sys
import tempfile
from pathlib import Path
from typing import Any

import click


def console(stderr: bool = False) -> Any:
    """A rich console bound to click's current streams, so CliRunner captures it too."""
    from rich.console import Console

    stream = sys.stderr if stderr else sys.stdout  # swapped by click's test runner too
    return Console(file=stream, highlight=False, soft_wrap=True)


def progress_console() -> Any:
    """A console on a duplicate of the real stderr, which the simulator's fd-level silencing leaves alone."""
    from rich.console import Console

    stream = sys.stderr
    try:
        fd = stream.fileno()
    except (AttributeError, OSError, ValueError):  # click's test runner: no real file behind it
        return Console(file=stream, highlight=False)
    return Console(file=os.fdopen(os.dup(fd), "w", buffering=1), highlight=False)


def echo_json(data: Any) -> None:
    click.echo(json.dumps(data, indent=2, sort_keys=False))


def write_atomically(path: Path, text: str) -> None:
    """Write all of ``text`` or nothing: a crash or Ctrl-C never leaves half a file behind."""
    path = Path(path)
    fd, tmp_name = tempfile.mkstemp(dir=path.parent or ".", prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
        os.replace(tmp_name, path)
    except BaseException:
        Path(tmp_name).unlink(missing_ok=True)
        raise
