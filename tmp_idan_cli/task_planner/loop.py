"""Task planner: Algorithm 1 of the paper — grow augmented graphs until one is solved.

Driven entirely by the domain: which hyper-arcs exist, what they bind, their conditions, costs and
actions all come from the compiled ``AndOrGraph``; nothing here knows about clutter.

    check the target is reachable by some arm at all, else TARGET_UNREACHABLE
    loop: AddNewGraph → NextFeasibleStates → NextOptimalState → tasks → TMP interface
      all tasks succeed   → parent achieved; success terminal: SOLVED; failure terminal: grow
                            (failure_terminal); otherwise NextFeasibleStates again
      no_ik/no_motion_plan → exclude the candidate, NextOptimalState again
      no candidate left    → grow (no_candidates), unless more than ``idle_retries`` graphs in a
                            row made no progress on one configuration: NO_FEASIBLE_STATE (the
                            default, None, retries until the depth limit: each retry's motion
                            queries get a larger check budget, so the search stays complete);
                            if the graph's object found no room in storage nor on the table:
                            STORAGE_FULL
      execution_failed     → grow on the current configuration (execution_failure)
      dead end             → a graph that made progress and then ran out of candidates excludes
                            its first choice from the following graphs until one reaches a terminal
      depth limit          → DEPTH_LIMIT;  cancellation / Ctrl-C → INTERRUPTED
      target lost          → TARGET_LOST: before growing, a target that fell ends the run

A graph "made progress" once any task in it succeeded (the robot changed the configuration); a
hyper-arc of several actions that fails part-way has made progress even though its parent is not
achieved, and the loop carries on with the remaining candidates as Algorithm 1 does.
"""

from __future__ import annotations

import time
from enum import Enum
from typing import Callable

from tmp_idan_cli.andor.augmented import AugmentedGraph, GraphStatus
from tmp_idan_cli.andor.graph import AndOrGraph
from tmp_idan_cli.andor.network import GraphNetwork, TransitionReason
from tmp_idan_cli.schema.domain import Domain, Place, Terminal
from tmp_idan_cli.task_planner import events as ev
from tmp_idan_cli.task_planner.feasible import Candidate, FeasibleSet, next_feasible_states
from tmp_idan_cli.task_planner.optimal import next_optimal_state
from tmp_idan_cli.task_planner.protocol import (Acknowledgement, AckStatus, LossReport, ObjectChoiceHint, SceneView, Task,
                                                TaskExecutor)
from tmp_idan_cli.task_planner.result import PlanResult, PlanStatus
from tmp_idan_cli.task_planner.run_state import RunState, target_arms
from tmp_idan_cli.task_planner.selection import choice_hint, get_strategy

Cancel = Callable[[], bool]


class _Outcome(Enum):
    """How following one graph ended; all but SOLVED and INTERRUPTED grow the next graph."""

    SOLVED = "solved"
    INTERRUPTED = "interrupted"
    FAILURE_TERMINAL = "failure_terminal"
    EXECUTION_FAILURE = "execution_failure"
    NO_CANDIDATES = "no_candidates"


_REASON = {
    _Outcome.FAILURE_TERMINAL: TransitionReason.FAILURE_TERMINAL,
    _Outcome.EXECUTION_FAILURE: TransitionReason.EXECUTION_FAILURE,
    _Outcome.NO_CANDIDATES: TransitionReason.NO_CANDIDATES,
}


def run_plan(
    domain: AndOrGraph | Domain,
    scene: SceneView,
    executor: TaskExecutor,
    *,
    depth_limit: int | None = 100,
    idle_retries: int | None = None,
    strategy: str = "paper",
    observer: ev.Observer | None = None,
    cancel: Cancel | None = None,
) -> PlanResult:
    """Plan and execute until the target is retrieved or the run must stop; never raises on Ctrl-C.

    ``cancel`` is polled between tasks and between graphs; a ``KeyboardInterrupt`` raised inside the
    executor or the observer is caught as well.  Either ends the run with ``INTERRUPTED`` and the
    partial result.
    """
    graph = domain if isinstance(domain, AndOrGraph) else AndOrGraph.from_domain(domain)
    return _Run(graph, scene, executor, depth_limit, strategy, observer, cancel, idle_retries).run()


class _Run:
    def __init__(
        self,
        graph: AndOrGraph,
        scene: SceneView,
        executor: TaskExecutor,
        depth_limit: int | None,
        strategy: str,
        observer: ev.Observer | None,
        cancel: Cancel | None,
        idle_retries: int | None = None,
    ):
        self.graph = graph
        self.idle_retries = idle_retries
        self.no_room: set[Place] = set()  # destinations that reported no free spot in this graph
        self.scene = scene
        self.executor = executor
        self.strategy = get_strategy(strategy)
        self.cancel = cancel or (lambda: False)
        self.network = GraphNetwork(graph, depth_limit)
        self.state = RunState(observer)
        # (hyper-arc, object) → the candidate that led a graph into a dead end; see _remember_dead_end
        self.dead_ends: dict[tuple[str, str | None], Candidate] = {}
        self.first_choice: Candidate | None = None  # the current graph's first successful choice
        self.last_ack: Acknowledgement | None = None

    def run(self) -> PlanResult:
        state = self.state
        state.clock.start()
        try:
            status, message = self._run()
        except KeyboardInterrupt:
            status, message = PlanStatus.INTERRUPTED, "interrupted"
            current = self.network.current
            open_graph = current is not None and current.status is GraphStatus.OPEN
            if current is not None:
                current.abandon()
        else:
            open_graph = False
        result = state.result(status, message, self.network, self.scene.target)
        try:
            if open_graph:
                g = self.network.graphs[-1]
                state.emit(ev.GraphEnded(g.index, g.status, g.terminal, None, g.achieved_nodes()))
            state.emit(ev.PlanFinished(self._graph_index(), result))
        except KeyboardInterrupt:
            pass  # the run is over and its result complete; only its rendering was cut short
        return result

    def _run(self) -> tuple[PlanStatus, str]:
        target = self.scene.target
        arms = target_arms(self.graph)
        start = time.perf_counter()
        reachable = tuple(arm for arm in arms if self.scene.reachable(target, arm))
        self.state.scene_timer.spent_s += time.perf_counter() - start
        self.state.emit(ev.TargetChecked(None, target, arms, reachable))
        if not reachable:
            named = ", ".join(a.value for a in arms) or "no arm (no hyper-arc acts on the target)"
            return PlanStatus.TARGET_UNREACHABLE, f"target {target!r} is out of reach of {named}"
        reason: TransitionReason | None = None
        # Graphs in a row that ended with no candidate left and no progress: each started from
        # the configuration the one before failed on.
        idle_streak = 0
        while True:
            if self.cancel():
                return PlanStatus.INTERRUPTED, "cancelled"
            if reason is not None and isinstance(self.scene, LossReport) and self.scene.lost(target):
                return PlanStatus.TARGET_LOST, f"target {target!r} fell off the table or over: no skill can take it"
            if not self.network.can_grow:
                limit = self.network.depth_limit
                return PlanStatus.DEPTH_LIMIT, f"depth limit {limit} reached with the target not retrieved"
            g = self.network.grow(reason)
            self.state.emit(ev.GraphGrown(g.index, g.label, reason))
            for key, candidate in self.dead_ends.items():
                g.exclude(*key)
                self.state.emit(ev.CandidateExcluded(g.index, candidate, "dead_end"))
            outcome = self._follow(g)
            reason = _REASON.get(outcome)
            self._remember_dead_end(g, outcome)
            self.state.emit(lambda: ev.GraphEnded(g.index, g.status, g.terminal, reason, g.achieved_nodes()))
            if outcome is _Outcome.SOLVED:
                return PlanStatus.SOLVED, f"target {target!r} retrieved at depth {self.network.depth}"
            if outcome is _Outcome.INTERRUPTED:
                return PlanStatus.INTERRUPTED, "cancelled"
            if outcome is _Outcome.NO_CANDIDATES and {Place.STORAGE, Place.TABLE} <= self.no_room:
                return PlanStatus.STORAGE_FULL, "no room left in storage nor on the table for the object removed"
            idle_streak = idle_streak + 1 if outcome is _Outcome.NO_CANDIDATES and not g.progress else 0
            if idle_streak and self.idle_retries is not None and idle_streak > self.idle_retries:
                # Motion planning is randomized and retries get larger budgets: idle_retries says
                # how many times the same configuration is tried again.
                return PlanStatus.NO_FEASIBLE_STATE, f"no feasible state left on configuration {g.label}"

    def _remember_dead_end(self, g: AugmentedGraph, outcome: _Outcome) -> None:
        """A graph that made progress and then ran out of candidates was led astray by its first
        choice; that choice stays excluded until a graph reaches a terminal (the configuration
        really changed).  Without this, a skill that puts the object back would send every new
        graph down the same dead end until the depth limit."""
        if outcome in (_Outcome.FAILURE_TERMINAL, _Outcome.SOLVED):
            self.dead_ends.clear()
        elif outcome is _Outcome.NO_CANDIDATES and g.progress and self.first_choice is not None:
            first = self.first_choice
            self.dead_ends[(first.hyper_arc, first.object_id)] = first

    def _follow(self, g: AugmentedGraph) -> _Outcome:
        self.first_choice = None
        self.no_room = set()
        candidates = self._feasible(g)
        while True:
            hint = self._hint()
            chosen = next_optimal_state(candidates, g.excluded, self.strategy, hint)
            if chosen is None:
                g.abandon()
                return _Outcome.NO_CANDIDATES
            self.state.count_choice()
            self.state.emit(ev.StateChosen(g.index, chosen, chosen.cost, self.strategy.name))
            status = self._execute(g, chosen)
            if status is None:
                return _Outcome.INTERRUPTED
            if status is AckStatus.EXECUTION_FAILED:
                if self.last_ack is not None and self.last_ack.executions == 0 and not g.progress:
                    # Nothing moved (a precondition failed, say a hand still holds something): a
                    # new graph on this same configuration would only repeat it, so choose again.
                    g.exclude(chosen.hyper_arc, chosen.object_id)
                    self.state.emit(ev.CandidateExcluded(g.index, chosen, status.value))
                    continue
                g.abandon()
                return _Outcome.EXECUTION_FAILURE
            if status is not AckStatus.SUCCESS:
                if self.cancel():  # a query cut short by Ctrl-C says nothing about the geometry
                    g.abandon()
                    return _Outcome.INTERRUPTED
                g.exclude(chosen.hyper_arc, chosen.object_id)
                self.state.emit(ev.CandidateExcluded(g.index, chosen, status.value))
                continue  # Algorithm 1: "Go to NextOptimalState" on the same feasible states
            if self.first_choice is None:
                self.first_choice = chosen
            arc = self.graph.arc(chosen.hyper_arc)
            kind = g.achieve(arc.index, chosen.object_id if arc.binds else None)
            if kind is Terminal.SUCCESS:
                return _Outcome.SOLVED
            if kind is Terminal.FAILURE:
                return _Outcome.FAILURE_TERMINAL
            candidates = self._feasible(g)

    def _hint(self) -> ObjectChoiceHint:
        """The blocker report for the ``blockers`` strategy: a geometric query (it plans a motion),
        so it is timed as a scene query, not as task planning."""
        if not self.strategy.uses_hint:
            return ObjectChoiceHint()
        start = time.perf_counter()
        hint = choice_hint(self.scene, self.executor, method=self.strategy.source)
        self.state.scene_timer.spent_s += time.perf_counter() - start
        return hint

    def _feasible(self, g: AugmentedGraph) -> FeasibleSet:
        feasible = next_feasible_states(g, self.scene, self.state.scene_timer)
        self.state.count_candidates(len(feasible))
        if self.state.observing:  # materializing every candidate is worth it only to report them
            self.state.emit(lambda: ev.FeasibleStates(g.index, feasible.candidates()))
        return feasible

    def _execute(self, g: AugmentedGraph, chosen: Candidate) -> AckStatus | None:
        """Send the chosen hyper-arc's tasks in order; the first non-success status, or ``None`` if cancelled."""
        arc = self.graph.arc(chosen.hyper_arc)
        # NextFeasibleStates only offers a hyper-arc with actions together with an object to act on.
        tasks = [Task(a.skill, chosen.object_id or "", a.arm, a.to) for a in arc.actions]
        for step, task in enumerate(tasks):
            if self.cancel():
                g.abandon()
                return None
            self.state.emit(ev.TaskSent(g.index, task, arc.id, step, len(tasks)))
            with self.state.clock.paused():
                ack = self.executor.execute(task)
            self.last_ack = ack
            self.state.count_ack(g.index, ack)
            self.state.emit(ev.Acknowledged(g.index, ack))
            for fault in ack.faults:
                self.state.emit(ev.FaultInjected(g.index, fault, task))
            if ack.status is AckStatus.NO_ROOM and isinstance(task.to, Place):
                self.no_room.add(task.to)
            if not ack.ok:
                return ack.status
            g.progress = True  # the robot did something: the configuration has changed
        return AckStatus.SUCCESS

    def _graph_index(self) -> int | None:
        current = self.network.current
        return current.index if current is not None else None

