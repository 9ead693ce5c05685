"""Schema layer: which arm holds the bound object along a domain's paths (a semantic check).

Each node gets the set of possible holders (``left``, ``right`` or nobody) when it is achieved,
starting from "nobody" at the virtual node (or the leaves), to a fixpoint.  What each skill needs
and leaves (``pick`` needs the object on the table and makes its arm the holder, ``handover`` passes
it on, ``place`` and ``push`` leave it with nobody) is read from ``schema/skill_catalogue.py``.  A
hyper-arc guarded by ``held_left`` / ``held_right`` binds the object that hand holds already.  An
action wrong on every path is an error; wrong on some, a warning.
"""

from __future__ import annotations

from tmp_idan_cli.errors import Problem, Severity
from tmp_idan_cli.schema.domain import Action, Arm, Condition, Domain, HyperArc
from tmp_idan_cli.schema.locator import Locator
from tmp_idan_cli.schema.skill_catalogue import SKILL_CATALOGUE, After, Needs

Holder = Arm | None


def _step(action: Action, holder: Holder) -> tuple[Holder, bool]:
    """The holder after the action, and whether the action is wrong in state ``holder``."""
    spec = SKILL_CATALOGUE.get(action.skill)
    if spec is None:
        return holder, False  # unknown skills are reported elsewhere
    wrong = holder is not None if spec.needs is Needs.EMPTY else holder is not action.arm
    if spec.after is After.ACTING_ARM:
        return action.arm, wrong
    if spec.after is After.RECEIVING_ARM:
        return (action.to if isinstance(action.to, Arm) else holder), wrong
    return None, wrong


_HELD_BY = {Condition.HELD_LEFT: Arm.LEFT, Condition.HELD_RIGHT: Arm.RIGHT}


def _entering(arc: HyperArc, holders: set[Holder]) -> set[Holder]:
    """The holders as the arc's actions begin: a ``held_*`` guard says who holds the object."""
    guarded = {_HELD_BY[c] for c in arc.when if c in _HELD_BY}
    return set(guarded) if guarded else holders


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
            current = _entering(arc, set().union(*(state[c] for c in arc.children)))
            for action in arc.actions:
                current = {_step(action, h)[0] for h in current}
            known = state.setdefault(arc.parent, set())
            if not current <= known:
                known |= current
                changed = True
    return state


def check_arms(domain: Domain, at: Locator) -> list[Problem]:
    """Actions whose arm cannot (error) or may not (warning) hold the object when they run."""
    state = holders(domain)
    out: list[Problem] = []
    for name, arc in domain.hyper_arcs.items():
        if not all(c in state for c in arc.children):
            continue  # never fires: the reachability check says so
        current: set[Holder] = _entering(arc, set().union(*(state[c] for c in arc.children)))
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
