"""Benchmarks: the sweep's rows on disk — ``runs.json`` and ``runs.csv`` in ``--out``, resumable.

Both files are rewritten atomically after every finished run, so an interrupted sweep keeps every
row it finished and a crash never leaves half a file.  ``runs.json`` is the full record (per-graph
figures, the PDDL baseline's step trace); ``runs.csv`` has the scalar columns, one row per run.
A re-run with the same ``--out`` reads ``runs.json`` back and skips the runs whose key (objects,
run, seed, selection, perception, faults) is already there; rows that ended in ``error`` are run again.

The folder is checked when the store opens, before any run: it must be (or become) a writable
directory, and a ``runs.json`` already there must be a list of rows this module wrote.  Rows hold
no tracebacks: a failed run's traceback goes to ``errors.log`` beside them.
"""

from __future__ import annotations

import csv
import io
import json
import os
import tempfile
from pathlib import Path
from typing import Any, Iterable

from tmp_idan_cli.errors import TmpIdanError
from tmp_idan_cli.files import write_atomically
from tmp_idan_cli.task_planner.events import CLOCK_FIELDS

JSON_NAME = "runs.json"
CSV_NAME = "runs.csv"
ERRORS_NAME = "errors.log"
_KEY_FIELDS = ("objects", "run", "seed", "selection")

# the CSV's columns, in order; the JSON rows have these and the nested lists
CSV_COLUMNS: tuple[str, ...] = (
    "objects", "run", "seed", "selection", "target", "solved", "status", "d", "objects_rearranged",
    "rearranged", "tp_s", "tp_search_s", "tp_geometry_s", "scene_query_s", "tp_graph_median_ms",
    "tp_graph_with_geometry_median_ms",
    "mp_s", "mp_attempts", "mp_attempt_median_ms", "executions", "execution_s", "wall_s", "peak_rss_mb",
    "pddl_status", "pddl_steps", "pddl_search_s", "pddl_translate_s", "pddl_total_s",
    "pddl_step_search_median_ms", "pddl_step_total_median_ms", "pddl_objects_removed", "pddl_removed",
    "pddl_geometry_s", "perception", "perception_position_error_median_mm", "perception_position_error_max_mm",
    "perception_size_error_median_mm", "perception_size_error_max_mm", "perception_seen_at_start",
    "perception_observation_s", "scene", "objects_pushed", "minimum", "from_minimum", "decisions",
    "decision_median_s", "decision_max_s", "error", "cpu_s", "decision_cpu_first_s", "decision_cpu_median_s",
    "decision_cpu_max_s", "mp_cut_by_clock",
)

# fields that measure time or memory: they differ between two runs of the same seed by nature
TIMING_SUFFIXES = ("_s", "_ms", "_mb")


RowKey = tuple[int, int, int, str, str, str, str]


def row_key(row: dict[str, Any]) -> RowKey:
    # Rows written before the camera existed ran with the truth perception; rows written before
    # --faults existed have no "faults": they ran without any.
    return (int(row["objects"]), int(row["run"]), int(row["seed"]), str(row["selection"]),
            str(row.get("perception", "truth")), str(row.get("faults", "")), str(row.get("scene", "")))


def without_timings(value: Any) -> Any:
    """A row (or part of one) with every timing and memory field dropped (and the clock's cuts), for comparing runs."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items()
                if not k.endswith(TIMING_SUFFIXES + ("traceback",)) and k not in CLOCK_FIELDS}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


class RowStore:
    """The rows of one output directory, in sweep order, kept in step with the files."""

    def __init__(self, out: Path):
        self.out = Path(out)
        _prepare_folder(self.out)
        self.rows: dict[RowKey, dict[str, Any]] = {}
        for row in _read_rows(self.out / JSON_NAME):
            if row.get("status") != "error":
                self.rows[row_key(row)] = row

    def has(self, key: RowKey) -> bool:
        return key in self.rows

    def add(self, row: dict[str, Any]) -> None:
        tracebacks = [row.pop(k) for k in ("traceback", "pddl_traceback") if k in row]
        if tracebacks:
            self._log_error(row, tracebacks)
        self.rows[row_key(row)] = row
        self.flush()

    def _log_error(self, row: dict[str, Any], tracebacks: list[Any]) -> None:
        key = ", ".join(f"{k} {row.get(k)}" for k in _KEY_FIELDS)
        try:
            with open(self.out / ERRORS_NAME, "a", encoding="utf-8") as log:
                log.write(f"--- {key}\n" + "".join(str(t) for t in tracebacks) + "\n")
        except OSError as error:
            raise TmpIdanError(f"cannot write {self.out / ERRORS_NAME}: {error.strerror}") from None

    def ordered(self) -> list[dict[str, Any]]:
        return [self.rows[k] for k in sorted(self.rows)]

    def flush(self) -> None:
        rows = self.ordered()
        write_atomically(self.out / JSON_NAME, json.dumps(rows, indent=1) + "\n")
        write_atomically(self.out / CSV_NAME, to_csv(rows))


def _prepare_folder(out: Path) -> None:
    """Create ``out`` if needed and prove it writable, or raise ``TmpIdanError`` saying why."""
    try:
        out.mkdir(parents=True, exist_ok=True)
    except FileExistsError:
        raise TmpIdanError(f"cannot use {out} for the results: it is a file, not a folder") from None
    except NotADirectoryError:
        raise TmpIdanError(f"cannot create {out}: a part of the path is a file, not a folder") from None
    except OSError as error:
        raise TmpIdanError(f"cannot create {out}: {error.strerror}") from None
    try:  # access() is not enough (root, read-only mounts): write a file and remove it
        with tempfile.TemporaryFile(dir=out):
            pass
    except OSError as error:
        raise TmpIdanError(f"cannot write results into {out}: {error.strerror}") from None
    for name in (JSON_NAME, CSV_NAME):
        path = out / name
        if os.path.lexists(path) and not path.is_file():
            raise TmpIdanError(f"cannot write {path}: it is not a regular file")


def _read_rows(path: Path) -> list[dict[str, Any]]:
    """The rows of an earlier sweep in ``path`` (none if absent); a file this module did not write is refused."""
    if not path.is_file():
        return []
    try:
        rows = json.loads(path.read_text(encoding="utf-8"))
    except OSError as error:
        raise TmpIdanError(f"cannot read {path}: {error.strerror}") from None
    except (ValueError, UnicodeDecodeError) as error:  # JSONDecodeError is a ValueError
        raise TmpIdanError(f"{path} is not a results file of tmp-idan bench ({error}): move it away or "
                           "choose another --out") from None
    valid = isinstance(rows, list) and all(
        isinstance(r, dict) and isinstance(r.get("objects"), int) and isinstance(r.get("run"), int)
        and isinstance(r.get("seed"), int) and isinstance(r.get("selection"), str) for r in rows)
    if not valid:
        raise TmpIdanError(f"{path} is not a results file of tmp-idan bench (expected a list of rows with "
                           "objects, run, seed and selection): move it away or choose another --out")
    return rows


def _cell(value: Any) -> Any:
    if isinstance(value, list):
        return " ".join(str(v) for v in value)
    if isinstance(value, float):
        return f"{value:.6g}"
    return "" if value is None else value


def to_csv(rows: Iterable[dict[str, Any]]) -> str:
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for row in rows:
        writer.writerow([_cell(row.get(c)) for c in CSV_COLUMNS])
    return buffer.getvalue()
