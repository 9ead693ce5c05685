"""Visual output: the ``--snapshots``/``--record``/``--report`` options of a run, checked before planning.

``RunOutputs.check`` raises ``InputError`` naming the file for an unknown suffix or a path that
cannot be written, so a bad option costs nothing and leaves nothing behind.  ``watchers`` are the
run watchers ``plan_scenario`` feeds; ``write_report`` builds the HTML report once the run is over.
A report needs pictures and a video: when ``--snapshots``/``--record`` are not given, they are made
in a temporary directory that is removed afterwards.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from tmp_idan_cli.errors import InputError, Problem

REPORT_SUFFIXES = (".html", ".htm")


def _problem(path: Path, option: str, message: str) -> Problem:
    return Problem(str(path), 1, 1, option, message)


def writable_file(path: Path, option: str, suffixes: tuple[str, ...]) -> list[Problem]:
    """Problems with writing ``path``: its suffix, an existing directory there, its folder."""
    if path.suffix.lower() not in suffixes:
        return [_problem(path, option, f"unknown suffix {path.suffix or '(none)'!r}: expected one of "
                                       + ", ".join(suffixes))]
    if path.is_dir():
        return [_problem(path, option, "is a directory; expected a file name")]
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir():
        return [_problem(path, option, f"cannot write: folder {str(parent)!r} does not exist")]
    if not os.access(parent, os.W_OK) or (path.exists() and not os.access(path, os.W_OK)):
        return [_problem(path, option, "cannot write: permission denied")]
    return []


def writable_dir(path: Path, option: str) -> list[Problem]:
    """Problems with writing files into ``path`` (created if missing, its parent must exist)."""
    if path.exists() and not path.is_dir():
        return [_problem(path, option, "exists and is not a directory")]
    probe = path if path.exists() else path.parent if str(path.parent) else Path(".")
    if not probe.is_dir():
        return [_problem(path, option, f"cannot create: folder {str(probe)!r} does not exist")]
    if not os.access(probe, os.W_OK):
        return [_problem(path, option, "cannot write: permission denied")]
    return []


@dataclass
class RunOutputs:
    snapshots: Path | None = None
    record: Path | None = None
    report: Path | None = None
    watchers: list[Any] = field(default_factory=list)
    _scratch: Path | None = None

    @classmethod
    def check(cls, snapshots: str | None, record: str | None, report: str | None) -> RunOutputs:
        from tmp_idan_cli.visual.recorder import VIDEO_SUFFIXES

        out = cls(Path(snapshots) if snapshots else None, Path(record) if record else None,
                  Path(report) if report else None)
        problems: list[Problem] = []
        if out.snapshots is not None:
            problems += writable_dir(out.snapshots, "--snapshots")
        if out.record is not None:
            problems += writable_file(out.record, "--record", VIDEO_SUFFIXES)
        if out.report is not None:
            problems += writable_file(out.report, "--report", REPORT_SUFFIXES)
        if problems:
            raise InputError(problems)
        return out

    @property
    def wanted(self) -> bool:
        return any(p is not None for p in (self.snapshots, self.record, self.report))

    def make_watchers(self) -> list[Any]:
        """The run watchers, created just before planning (after every check passed)."""
        from tmp_idan_cli.visual.recorder import VideoRecorder
        from tmp_idan_cli.visual.snapshots import SnapshotWriter

        snapshots, record = self.snapshots, self.record
        if self.report is not None and (snapshots is None or record is None):
            self._scratch = Path(tempfile.mkdtemp(prefix="tmp-idan-report-"))
            snapshots = snapshots or self._scratch / "snapshots"
            record = record or self._scratch / "run.mp4"
        self.watchers = []
        if snapshots is not None:
            self.watchers.append(SnapshotWriter(snapshots))
        if record is not None:
            self.watchers.append(VideoRecorder(record))
        return self.watchers

    def write_report(self, run: dict[str, Any]) -> Path | None:
        """The HTML report of a finished run (its ``to_json()``), from the watchers' files."""
        from tmp_idan_cli.visual.recorder import VideoRecorder
        from tmp_idan_cli.visual.snapshots import SnapshotWriter

        if self.report is None:
            return None
        from tmp_idan_cli.visual.html_report import write_html_report

        snapshots = next((w.written for w in self.watchers if isinstance(w, SnapshotWriter)), [])
        video = next((w.path for w in self.watchers if isinstance(w, VideoRecorder)), None)
        write_html_report(self.report, run, snapshots, video)
        return self.report

    def close(self) -> None:
        for watcher in self.watchers:
            abort = getattr(watcher, "abort", None)
            if abort is not None:
                abort()
        if self._scratch is not None:
            shutil.rmtree(self._scratch, ignore_errors=True)
            self._scratch = None
