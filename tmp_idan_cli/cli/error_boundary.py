"""CLI layer: the one place where exceptions become messages and exit codes.

Library code raises; only this boundary exits.  Input errors print every problem and exit 2 with
no traceback, Ctrl-C exits 130 and SIGTERM 143 (``interrupts``), anything unexpected is reported
briefly, its traceback written to a log file the message names (so a long run need not be
repeated with --debug to report the bug).
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
import traceback
from enum import IntEnum
from typing import Any

import click

from tmp_idan_cli.cli.interrupts import Terminated, exit_status, sigterm_as_interrupt
from tmp_idan_cli.errors import InputError, TmpIdanError


class ExitCode(IntEnum):
    DONE = 0
    NOT_SOLVED = 1
    BAD_INPUT = 2
    INTERNAL_ERROR = 3
    INTERRUPTED = 130  # Ctrl-C: 128 + SIGINT
    TERMINATED = 143  # SIGTERM: 128 + SIGTERM


def debug_enabled(ctx: click.Context | None = None) -> bool:
    ctx = ctx or click.get_current_context(silent=True)
    return bool(ctx and ctx.find_root().meta.get("tmp_idan.debug"))


def _set_debug(ctx: click.Context, _param: click.Parameter, value: bool) -> None:
    if value:
        ctx.find_root().meta["tmp_idan.debug"] = True


def debug_option(f: Any) -> Any:
    """``--debug`` on every command (and the group): show tracebacks and native console output."""
    return click.option(
        "--debug",
        is_flag=True,
        expose_value=False,
        is_eager=True,
        callback=_set_debug,
        help="Show tracebacks and the simulator's and OMPL's own console output.",
    )(f)


def print_problems(error: InputError) -> None:
    for problem in error.problems:
        click.echo(str(problem), err=True)
    for warning in error.warnings:
        click.echo(str(warning), err=True)
    count = len(error.problems)
    click.echo(f"tmp-idan: {count} error{'s' if count != 1 else ''}", err=True)


class BoundaryGroup(click.Group):
    """A click group whose invocation maps exceptions to exit codes (see ``ExitCode``)."""

    def invoke(self, ctx: click.Context) -> Any:
        try:
            with sigterm_as_interrupt():
                return super().invoke(ctx)
        except InputError as error:
            print_problems(error)
            ctx.exit(ExitCode.BAD_INPUT)
        except TmpIdanError as error:  # deliberate, not about a file: a request that cannot be met here
            click.echo(f"tmp-idan: {error}", err=True)
            ctx.exit(ExitCode.BAD_INPUT)
        except KeyboardInterrupt as error:
            click.echo(f"tmp-idan: {'terminated' if isinstance(error, Terminated) else 'interrupted'}", err=True)
            ctx.exit(exit_status(error))
        except BrokenPipeError:
            # the reader went away (`| head`): not a failure of ours; keep Python from complaining
            # again when it flushes stdout at exit
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
            ctx.exit(ExitCode.DONE)
        except (click.exceptions.Exit, click.ClickException, click.exceptions.Abort):
            raise
        except Exception as error:  # the boundary: anything else is a bug to report
            if debug_enabled(ctx):
                raise
            log = write_error_log(error, sys.argv)
            where = (f"The traceback is in {log}: please report the bug with that file." if log else
                     "Re-run with --debug to see the traceback and report it.")
            click.echo(f"tmp-idan: internal error: {type(error).__name__}: {_first_line(error)}\n"
                       f"This is a bug. {where}", err=True)
            ctx.exit(ExitCode.INTERNAL_ERROR)


def _first_line(error: BaseException) -> str:
    text = str(error).strip().splitlines()
    return text[0][:300] if text else ""


def write_error_log(error: BaseException, argv: list[str]) -> str | None:
    """Write the traceback and the command line to a new file in the temporary folder; its path.

    None if no file can be written there: the message then points to --debug instead.
    """
    from tmp_idan_cli import __version__

    stamp = time.strftime("%Y%m%d-%H%M%S")
    text = (f"tmp-idan {__version__}, Python {sys.version.split()[0]}\ncommand: {' '.join(argv)}\n\n"
            + "".join(traceback.format_exception(type(error), error, error.__traceback__)))
    try:
        fd, name = tempfile.mkstemp(prefix=f"tmp-idan-error-{stamp}-", suffix=".log")
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
    except OSError:
        return None
    return name


def exit_with(code: int) -> None:
    """End the current command with an exit code (an ``ExitCode`` or 128 + a signal)."""
    click.get_current_context().exit(int(code))
