"""Trace: the rich rendering of every planning event, one indented line or block per event."""

from __future__ import annotations

from typing import Any

from tmp_idan_cli.task_planner import events as ev
from tmp_idan_cli.task_planner.feasible import Candidate

_ACK_STYLE = {"success": "green", "no_ik": "yellow", "no_motion_plan": "yellow", "no_room": "yellow",
              "execution_failed": "red"}


def candidate_label(candidate: Candidate) -> str:
    """``hyper_arc(object)``, escaped: rich would read ``[object]`` as markup."""
    from rich.markup import escape

    obj = f"({candidate.object_id})" if candidate.object_id is not None else ""
    return escape(f"{candidate.hyper_arc}{obj}")


def _ms(seconds: float) -> str:
    return f"{seconds * 1000:.1f} ms"


# the candidates listed on a "feasible" line stop at about this many characters
FEASIBLE_LINE_CHARS = 100


class TraceRenderer:
    """An observer for ``run_plan`` that prints each event as it happens (``tmp-idan trace``)."""

    def __init__(self, console: Any, max_candidates: int = 12):
        self.console = console
        self.max_candidates = max_candidates

    def __call__(self, event: ev.PlanEvent) -> None:
        handler = getattr(self, f"_on_{type(event).__name__}", None)
        if handler is not None:
            handler(event)

    def _print(self, text: str, indent: int = 0) -> None:
        self.console.print("  " * indent + text)

    def _on_TargetChecked(self, e: ev.TargetChecked) -> None:
        reach = ", ".join(a.value for a in e.reachable) or "no arm"
        self._print(f"[bold]target[/] {e.target}: reachable by {reach}")

    def _on_GraphGrown(self, e: ev.GraphGrown) -> None:
        why = f"after {e.reason.value.replace('_', ' ')}" if e.reason else "initial configuration"
        self._print(f"\n[bold cyan]G{e.graph}[/]  virtual node [bold]{e.label}[/]  ({why})")

    def _on_FeasibleStates(self, e: ev.FeasibleStates) -> None:
        ranked = sorted(e.candidates, key=lambda c: c.cost)
        labels: list[str] = []
        for c in ranked[: self.max_candidates]:
            label = f"{candidate_label(c)} {c.cost:.3f}"
            # the cheapest few fit one readable line; the rest are counted (--json has them all)
            if labels and sum(len(x) + 2 for x in labels) + len(label) > FEASIBLE_LINE_CHARS:
                break
            labels.append(label)
        more = len(ranked) - len(labels)
        tail = f", … {more} more" if more > 0 else ""
        self._print(f"feasible ({len(ranked)}): {', '.join(labels) or 'none'}{tail}", 1)

    def _on_StateChosen(self, e: ev.StateChosen) -> None:
        self._print(f"[bold]chosen[/] {candidate_label(e.candidate)}  cost {e.cost:.3f}  ({e.strategy})", 1)

    def _on_CandidateExcluded(self, e: ev.CandidateExcluded) -> None:
        self._print(f"[yellow]excluded[/] {candidate_label(e.candidate)}: {e.status}", 1)

    def _on_TaskSent(self, e: ev.TaskSent) -> None:
        t = e.task
        to = f" → {t.to.value}" if t.to is not None else ""
        self._print(f"task {e.step + 1}/{e.steps}: {t.skill} {t.object_id} with {t.arm.value} arm{to}", 2)

    def _on_Acknowledged(self, e: ev.Acknowledged) -> None:
        ack = e.ack
        for a in ack.attempts:
            result = "[green]solved[/]" if a.solved else "[yellow]failed[/]"
            cut = ", [yellow]cut by the clock[/]" if a.cut_by_clock else ""
            self._print(
                f"motion {a.planner} {a.arm.value} {a.purpose}: {result} {_ms(a.time_s)}, {a.validity_checks} checks{cut}",
                3,
            )
        if ack.executions:
            self._print(f"executed {ack.executions} trajectories in {ack.execution_s:.2f} s", 3)
        style = _ACK_STYLE.get(ack.status.value, "white")
        message = f" — {ack.message}" if ack.message else ""
        self._print(f"ack [{style}]{ack.status.value}[/]{message}", 2)

    def _on_ObjectFirstSeen(self, e: Any) -> None:
        x, y, _ = e.position
        size = " × ".join(f"{1000 * v:.0f}" for v in e.size)
        self._print(f"[magenta]seen[/] {e.object_id}: {e.shape} {size} mm at ({x:.3f}, {y:.3f})",
                    1 if e.graph is not None else 0)
    def _on_FaultInjected(self, e: ev.FaultInjected) -> None:
        self._print(f"[magenta]fault injected[/] {e.kind.replace('_', ' ')}: {e.task.skill} {e.task.object_id}", 2)

    def _on_GraphEnded(self, e: ev.GraphEnded) -> None:
        at = f" at {e.terminal}" if e.terminal else ""
        self._print(f"[bold]G{e.graph} {e.status.value}[/]{at}", 1)

    def _on_PlanFinished(self, e: ev.PlanFinished) -> None:
        self._print("")
