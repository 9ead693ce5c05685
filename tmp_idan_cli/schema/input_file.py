"""Schema layer: reading an input file whole, within documented limits, before any parsing.

Every domain, scenario and ANDOR file is read here.  What is not a regular file (a directory, a
FIFO that would block forever, ``/dev/zero`` that never ends) is refused before it is opened for
reading, and a regular file is read at most ``MAX_INPUT_BYTES`` (+1 to tell that it is longer):
the shipped files are a few kilobytes, so the limit is generous and keeps memory bounded.
Control characters are refused with their position, as the YAML reader would, but for every
format alike.
"""

from __future__ import annotations

import os
import stat

from tmp_idan_cli.errors import FileMissingError, InputSyntaxError, Problem

# 1 MiB: the largest shipped file is 4 KB; a generated 10,000-node ANDOR graph is about 300 KB
MAX_INPUT_BYTES = 1024 * 1024

# C0 controls but tab, newline and carriage return, plus DEL: YAML forbids them in a document
# (they are never meaningful in our formats and print as garbage in an error message)
_CONTROL_NAMES = {0: "NUL", 7: "BEL", 8: "BS", 11: "VT", 12: "FF", 27: "ESC", 127: "DEL"}
_ALLOWED_CONTROLS = {"\t", "\n", "\r"}


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a named pipe (FIFO)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def _refuse(path: str, message: str) -> FileMissingError:
    return FileMissingError([Problem(path, 1, 1, "", message)])


def require_regular_file(path: str, *, what: str = "file") -> None:
    """Raise ``FileMissingError`` unless ``path`` names an existing regular file (or a link to one)."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise _refuse(path, f"{what} not found") from None
    except NotADirectoryError:
        raise _refuse(path, f"{what} not found (a part of the path is a file, not a folder)") from None
    except OSError as exc:
        raise _refuse(path, f"{what} {exc.strerror or 'cannot be read'}") from None
    if not stat.S_ISREG(mode):
        raise _refuse(path, f"{what} is {_kind(mode)}: expected a regular file")


def read_input_bytes(path: str, *, what: str = "file") -> bytes:
    """The bytes of a regular file of at most ``MAX_INPUT_BYTES``; anything else raises ``FileMissingError``."""
    require_regular_file(path, what=what)
    try:
        # O_NONBLOCK: should the path be swapped for a FIFO after the check, open() must not block
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        with os.fdopen(fd, "rb") as handle:
            if not stat.S_ISREG(os.fstat(handle.fileno()).st_mode):
                raise _refuse(path, f"{what} is not a regular file")
            data = handle.read(MAX_INPUT_BYTES + 1)
    except OSError as exc:
        raise _refuse(path, f"{what} {exc.strerror or 'cannot be read'}") from None
    if len(data) > MAX_INPUT_BYTES:
        raise _refuse(path, f"{what} is larger than {MAX_INPUT_BYTES:,} bytes (1 MiB), the limit for an "
                      "input file")
    return data


def _position(text: str, index: int) -> tuple[int, int]:
    line = text.count("\n", 0, index) + 1
    return line, index - (text.rfind("\n", 0, index) + 1) + 1


def control_character_problem(text: str, file: str) -> Problem | None:
    """The first forbidden control character of ``text``, with its line and column."""
    for index, char in enumerate(text):
        code = ord(char)
        if (code < 32 and char not in _ALLOWED_CONTROLS) or code == 127 or (0x80 <= code < 0xA0 and code != 0x85):
            name = _CONTROL_NAMES.get(code, "a control character")
            line, column = _position(text, index)
            return Problem(file, line, column, "", f"control character U+{code:04X} ({name}) is not allowed "
                           "in an input file")
    return None


def read_text(path: str, *, what: str = "file") -> str:
    """Read a UTF-8 input file within the limits above; a problem raises an ``InputError``."""
    data = read_input_bytes(path, what=what)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        before = data[: exc.start].decode("utf-8", "replace")
        line, column = _position(before, len(before))
        raise InputSyntaxError([Problem(path, line, column, "", f"not UTF-8 text ({exc.reason})")]) from None
    text = text.removeprefix("\ufeff")  # a byte-order mark some editors write
    problem = control_character_problem(text, path)
    if problem is not None:
        raise InputSyntaxError([problem])
    return text
