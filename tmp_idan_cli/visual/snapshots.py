"""Visual output: ``--snapshots DIR``, one PNG of the scene as every augmented graph starts, one at the end.

Files: ``G0.png`` … ``G<d-1>.png`` (the scene when graph G_i was grown, before any of its tasks
ran) and ``final.png`` (after the run): d + 1 files for a network of depth d.  Each shows the
perspective view with the top-down view beside it, the target ringed in amber and, in ``G<i>.png``,
the object G_i went on to move ringed in cyan (known when the graph ends, so each graph's file is
written then).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tmp_idan_cli.task_planner import events as ev
from tmp_idan_cli.visual.frames import NEXT_MARK, TARGET_MARK, Shot, Views, compose, take

WIDTH, HEIGHT = 640, 480


def snapshot_names(depth: int) -> list[str]:
    """The files a run of network depth ``depth`` writes, in order."""
    return [f"G{i}.png" for i in range(depth)] + ["final.png"]


class MovedObjects:
    """Which object each graph moved: the object of its first task the TMP interface carried out."""

    def __init__(self) -> None:
        self.by_graph: dict[int, str] = {}

    def __call__(self, event: ev.PlanEvent) -> None:
        if (isinstance(event, ev.Acknowledged) and event.graph is not None and event.ack.status.value == "success"
                and event.graph not in self.by_graph):
            self.by_graph[event.graph] = event.ack.task.object_id


class SnapshotWriter:
    """A run watcher: give it the simulation with ``start``, every event, then ``finish``."""

    def __init__(self, directory: Path):
        self.directory = Path(directory)
        self.moved = MovedObjects()
        self.pending: dict[int, Shot] = {}
        self.written: list[Path] = []
        self.sim: Any = None
        self.views: Views | None = None
        self.target = ""

    def start(self, sim: Any) -> None:
        self.sim = sim
        self.views = Views.of(sim.scene, WIDTH, HEIGHT)
        self.target = sim.scene.target
        self.directory.mkdir(parents=True, exist_ok=True)

    def __call__(self, event: ev.PlanEvent) -> None:
        self.moved(event)
        if isinstance(event, ev.GraphGrown) and event.graph is not None:
            self.pending[event.graph] = take(self.sim, self.views, f"G{event.graph}  {event.label}  "  # type: ignore[arg-type]
                                             f"({_why(event)})")
        elif isinstance(event, ev.GraphEnded) and event.graph in self.pending:
            outcome = event.terminal or event.status.value
            self._write(event.graph, outcome)  # type: ignore[arg-type]

    def finish(self, solved: bool | None = None) -> list[Path]:
        """Write graphs that never ended (an interrupted run) and ``final.png``; the files, in order."""
        for graph in sorted(self.pending):
            self._write(graph, "unfinished")
        if self.sim is not None:
            verdict = "" if solved is None else ("  target retrieved" if solved else "  not solved")
            shot = take(self.sim, self.views, f"final{verdict}")  # type: ignore[arg-type]
            shot.marks = {self.target: TARGET_MARK}
            path = self.directory / "final.png"
            compose(shot).save(path)
            self.written.append(path)
        return self.written

    def _write(self, graph: int, outcome: str) -> None:
        shot = self.pending.pop(graph)
        shot.marks = {self.target: TARGET_MARK}
        moved = self.moved.by_graph.get(graph)
        if moved is not None and moved != self.target:
            shot.marks[moved] = NEXT_MARK
        action = "" if moved is None else ", takes the target" if moved == self.target else f", moves {moved}"
        shot.caption += f"  -> {outcome}{action}"
        path = self.directory / f"G{graph}.png"
        compose(shot).save(path)
        self.written.append(path)


def _why(event: ev.GraphGrown) -> str:
    return event.reason.value.replace("_", " ") if event.reason else "initial configuration"
