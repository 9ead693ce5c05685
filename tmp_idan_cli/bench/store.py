"""Benchmarks: the sweep's rows on disk — ``runs.json`` and ``runs.csv`` in ``--out``, resumable.

Both files are rewritten atomically after every finished run, so an interrupted sweep keeps every
row it finished and a crash never leaves half a file.  ``runs.json`` is the full record (per-graph
figures, the PDDL baseline's step trace); ``runs.csv`` has the scalar columns, one row per run.
A re-run with the same ``--out`` reads ``runs.json`` back and skips the runs whose key (objects,
run, seed, selection, perception) is already there; rows that ended in ``error`` are run again.
"""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import Any, Iterable

from tmp_idan_cli.files import write_atomically

JSON_NAME = "runs.json"
CSV_NAME = "runs.csv"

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
    "decision_median_s", "decision_max_s", "error",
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
    """A row (or part of one) with every timing and memory field dropped, for comparing runs."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items()
                if not k.endswith(TIMING_SUFFIXES + ("traceback",))}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


class RowStore:
    """The rows of one output directory, in sweep order, kept in step with the files."""

    def __init__(self, out: Path):
        self.out = Path(out)
        self.out.mkdir(parents=True, exist_ok=True)
        self.rows: dict[RowKey, dict[str, Any]] = {}
        path = self.out / JSON_NAME
        if path.is_file():
            for row in json.loads(path.read_text(encoding="utf-8")):
                if row.get("status") != "error":
                    self.rows[row_key(row)] = row

    def has(self, key: RowKey) -> bool:
        return key in self.rows

    def add(self, row: dict[str, Any]) -> None:
        self.rows[row_key(row)] = row
        self.flush()

    def ordered(self) -> list[dict[str, Any]]:
        return [self.rows[k] for k in sorted(self.rows)]

    def flush(self) -> None:
        rows = self.ordered()
        write_atomically(self.out / JSON_NAME, json.dumps(rows, indent=1) + "\n")
        write_atomically(self.out / CSV_NAME, to_csv(rows))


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
