"""World backend: the one place that silences native console noise from pybullet and OMPL."""

from __future__ import annotations

import contextlib
import os
import sys
from typing import Iterator

# TMP_IDAN_DEBUG=1 (inherited by the bench's workers too), or ``tmp-idan plan/trace --debug``
# through ``set_debug``, its one caller: native messages stay visible when diagnosing.
DEBUG = os.environ.get("TMP_IDAN_DEBUG", "") not in ("", "0")


def set_debug(flag: bool) -> None:
    """``plan``/``trace --debug`` (cli/commands/plan.py, the only writer): native output from now on."""
    global DEBUG
    DEBUG = flag


@contextlib.contextmanager
def quiet() -> Iterator[None]:
    """Redirect fds 1 and 2 to /dev/null for the duration.

    pybullet prints its banner and ``b3Warning`` lines from C code straight to the file descriptors,
    bypassing ``sys.stdout``; only ``os.dup2`` catches them.  Python-level streams are flushed first
    so nothing already buffered is lost or reordered.
    """
    if DEBUG:
        yield
        return
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
        yield
    finally:
        # C stdio may still hold buffered bytes aimed at /dev/null; let them go there.
        try:
            import ctypes

            ctypes.CDLL(None).fflush(None)
        except OSError:
            pass
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in (*saved, devnull):
            os.close(fd)


def import_pybullet():  # type: ignore[no-untyped-def]
    """Import pybullet with its build banner silenced; every world module imports it through here."""
    if "pybullet" in sys.modules:
        return sys.modules["pybullet"]
    with quiet():
        import pybullet

    return pybullet
