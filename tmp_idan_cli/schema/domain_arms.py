"""Schema layer: which arm holds the bound object along a domain's paths (a semantic check).

Each node gets the set of possible holders (``left``, ``right`` or nobody) when it is achieved,
starting from "nobody" at the virtual node (or the leaves), to a fixpoint.  ``pick`` needs empty
grippers and makes its arm the holder, ``handover`` needs the giving arm to hold, ``place`` needs
its arm to hold and empties it.  An action wrong on every path is an error; wrong on some, a warning.
"""

from __future__ import annotations

from typing import Protocol

from tmp_idan_cli.errors import Problem, Severity
from tmp_idan_cli.schema.domain import Action, Arm, Domain

Holder = Arm | None


class _Locator(Protocol):
    def problem(self, path: tuple[str | int, ...], message: str, *, at_key: bool = False,
                severity: Severity = Severity.ERROR) -> Problem: ...


def _step(action: Action, holder: Holder) -> tuple[Holder, bool]:
    """The holder after the action, and whether the action is wrong in state ``holder``."""
    if action.skill == "pick":
        return action.arm, holder is not None
    if action.skill == "handover":
        return (action.to if isinstance(action.to, Arm) else holder), holder is not action.arm
    if action.skill == "place":
        return None, holder is not action.arm
    return holder, False  # unknown skills are reported elsewhere


def _describe(holders: set[Holder]) -> str:
    arms = sorted(h.value for h in holders if h is not None)
    parts = ([f"the {' or '.join(arms)} arm"] if arms else []) + (["no arm"] if None in holders else [])
    return " or ".join(parts)


def holders(domain: Domain) -> dict[str, set[Holder]]:
    """Possible holders of the bound object when each node is achieved (absent: never achieved)."""
    parents = {arc.parent for arc in domain.hyper_arcs.values()}
    starts = [domain.virtual] if domain.virtual else [n for n in domain.nodes if n not in parents]
    state: dict[str, set[Holder]] = {n: {None} for n in starts if n is not None}
    changed = True
    while changed:
        changed = False
        for arc in domain.hyper_arcs.values():
            if not all(c in state for c in arc.children):
                continue
            current = set().union(*(state[c] for c in arc.children))
            for action in arc.actions:
                current = {_step(action, h)[0] for h in current}
            known = state.setdefault(arc.parent, set())
            if not current <= known:
                known |= current
                changed = True
    return state


def check_arms(domain: Domain, at: _Locator) -> list[Problem]:
    """Actions whose arm cannot (error) or may not (warning) hold the object when they run."""
    state = holders(domain)
    out: list[Problem] = []
    for name, arc in domain.hyper_arcs.items():
        if not all(c in state for c in arc.children):
            continue  # never fires: the reachability check says so
        current: set[Holder] = set().union(*(state[c] for c in arc.children))
        for i, action in enumerate(arc.actions):
            wrong = {h for h in current if _step(action, h)[1]}
            if wrong:
                severity = Severity.ERROR if wrong == current else Severity.WARNING
                scope = "" if wrong == current else " on some paths"
                out.append(at.problem(("hyper_arcs", name, "actions", i), f"{action.skill} by the "
                                      f"{action.arm.value} arm, but{scope} {_describe(wrong)} holds the "
                                      f"bound object here", severity=severity))
            current = {_step(action, h)[0] for h in current}
    return out
