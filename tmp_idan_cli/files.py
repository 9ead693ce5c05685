"""Writing files whole: every output file of tmp-idan appears complete or not at all."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from tmp_idan_cli.errors import TmpIdanError


def write_atomically(path: Path, text: str) -> None:
    """Write all of ``text`` or nothing: a crash or Ctrl-C never leaves half a file behind.

    The file gets the usual mode for new files (0666 less the umask), not ``mkstemp``'s 0600; a
    folder that does not exist or cannot be written is the user's to fix, not a bug.
    """
    path = Path(path)
    try:
        fd, tmp_name = tempfile.mkstemp(dir=path.parent or ".", prefix=f".{path.name}.", suffix=".tmp")
    except OSError as error:
        raise TmpIdanError(f"cannot write {path}: {error.strerror}") from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp_name, 0o666 & ~umask)
        os.replace(tmp_name, path)
    except BaseException as error:
        Path(tmp_name).unlink(missing_ok=True)
        if isinstance(error, OSError):
            raise TmpIdanError(f"cannot write {path}: {error.strerror}") from None
        raise
