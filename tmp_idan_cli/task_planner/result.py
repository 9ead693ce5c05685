"""Task planner: the typed outcome of a planning run (status, network, moved objects, counts)."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Any

from tmp_idan_cli.andor.augmented import GraphStatus
from tmp_idan_cli.andor.network import GraphNetwork
from tmp_idan_cli.schema.domain import Arm


class PlanStatus(str, Enum):
    SOLVED = "solved"  # a graph reached the success terminal
    DEPTH_LIMIT = "depth_limit"  # the network reached ``limits.depth`` graphs unsolved
    TARGET_UNREACHABLE = "target_unreachable"  # no arm could reach the target even on a clear table
    # limits.idle_retries + 1 graphs in a row on one configuration had no candidate left
    NO_FEASIBLE_STATE = "no_feasible_state"
    STORAGE_FULL = "storage_full"  # an object found no room in storage nor on the table's buffers
    INTERRUPTED = "interrupted"  # cancelled (Ctrl-C); the result holds what was done so far
    TARGET_LOST = "target_lost"  # the target fell off the table or over: no skill can take it now
    TARGET_NOT_SEEN = "target_not_seen"  # perception: camera never saw the target, even with the table cleared


@dataclass(frozen=True)
class MovedObject:
    """An object moved in one graph and the arms that moved it, in order of first use."""

    object_id: str
    arms: tuple[Arm, ...]
    graph: int

    def to_json(self) -> dict[str, Any]:
        return {"object": self.object_id, "arms": [a.value for a in self.arms], "graph": self.graph}


@dataclass(frozen=True)
class PlanCounts:
    graphs: int = 0
    candidates_evaluated: int = 0  # candidates returned by NextFeasibleStates, summed over calls
    states_chosen: int = 0
    tasks_sent: int = 0
    motion_attempts: int = 0  # motion-planner queries, summed from the acknowledgements
    motion_solved: int = 0
    motion_cut_by_clock: int = 0  # of them, ended by the wall clock before their check budget
    executions: int = 0  # trajectories executed, summed from the acknowledgements
    motion_planning_s: float = 0.0
    execution_s: float = 0.0
    scene_query_s: float = 0.0  # answering the engine's knowledge-base queries (reachability runs IK)

    def to_json(self) -> dict[str, Any]:
        return dict(self.__dict__)


@dataclass(frozen=True)
class PlanResult:
    """What a run of Algorithm 1 produced; ``task_planning_s`` is engine time only.

    Engine time excludes the executor's calls (motion planning, execution), the observer's, and the
    time the scene takes to answer queries (``counts.scene_query_s``), so it is the paper's "task
    planning time": building graphs, evaluating conditions and costs, choosing states.
    """

    status: PlanStatus
    network: GraphNetwork
    moved: tuple[MovedObject, ...]
    counts: PlanCounts
    task_planning_s: float
    target: str
    message: str = ""
    pushed: tuple[str, ...] = ()  # objects pushed aside, in order (once per successful push)
    faults_injected: dict[str, int] = field(default_factory=dict)  # injected failure kind → count

    @property
    def solved(self) -> bool:
        return self.status is PlanStatus.SOLVED

    @property
    def depth(self) -> int:
        return self.network.depth

    @property
    def rearranged(self) -> tuple[MovedObject, ...]:
        """The re-arrangements the clutter required: objects other than the target whose graph
        ended at a failure terminal (the object reached storage, a table buffer, or was pushed
        aside), each once.

        ``moved`` is the full log; it also holds objects that were picked and then put back when a
        later task of their graph failed, which re-arranged nothing.
        """
        graphs = self.network.graphs
        done: dict[str, MovedObject] = {}
        for m in self.moved:
            ended_stored = m.graph < len(graphs) and graphs[m.graph].status is GraphStatus.FAILED
            if m.object_id != self.target and ended_stored and m.object_id not in done:
                done[m.object_id] = m
        return tuple(done.values())

    def to_json(self) -> dict[str, Any]:
        return {
            "status": self.status.value,
            "message": self.message,
            "target": self.target,
            "depth": self.depth,
            "moved": [m.to_json() for m in self.moved],
            "counts": self.counts.to_json(),
            "pushed": list(self.pushed),
            "faults_injected": dict(self.faults_injected),
            "task_planning_s": self.task_planning_s,
            "network": self.network.to_json(),
        }
