"""Knowledge base: the blocking relation between objects, and the fewest objects to move to free one.

For every object, each way to take it (an arm and a grasp with IK) has the set of other objects
its approach, grasp and lift pass through.  An object is *free* once, for one of its grasps, every
object of that set is off the table.  The relation is pairwise (an object collides with a motion
or not, whatever else stands on the table), so removing objects only ever shrinks the sets: a set
of objects can be cleared iff some order takes each one when it is free.

Two searches answer "which objects must go before the target can be taken":

- ``fewest_removal``: branch and bound from the target through the grasps' blocker sets, asking the
  geometry lazily, so a 64-object table is asked about the few objects near the best branches.
  Used before every choice of ``--selection fewest``; its order is the one to follow.
- ``exhaustive_minimum``: the reference, every subset of every object by size; independent of
  the first so each checks the other (tests, and the bench's distance from the minimum).

Nothing here touches geometry: the sets come from a ``GraspBlockers`` callable (the TMP interface
computes them on the planning world).  Everything iterates in sorted order, so ties are
deterministic whatever the hash seed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import combinations
from typing import Callable, Iterable, Mapping, Sequence

# Object id → one set per grasp with IK: the objects in the way of that grasp's approach and lift.
GraspBlockers = Callable[[str], Sequence[frozenset[str]]]
# Object id → what asking ``GraspBlockers`` about it would cost (any unit; 0 once cached).
QueryCost = Callable[[str], float]

MAX_SEARCH_NODES = 20_000  # branches one search may open before it settles for its best so far
MAX_EXHAUSTIVE_OBJECTS = 12  # 2^12 subsets: the reference is meant for small scenes only


@dataclass(frozen=True)
class BlockingRelation:
    """What blocks what: each known object's grasps, as the sets of objects in their way."""

    target: str
    grasps: Mapping[str, tuple[frozenset[str], ...]] = field(default_factory=dict)

    def free_given(self, object_id: str, removed: frozenset[str]) -> bool:
        """Whether some grasp of the object is clear once ``removed`` are off the table."""
        return any(s <= removed for s in self.grasps.get(object_id, ()))

    def removal_order(self, chosen: Iterable[str]) -> list[str] | None:
        """An order in which each chosen object is free when its turn comes, or ``None``.

        Greedy is exact here: taking a free object never makes another one less free.
        """
        left, removed, order = sorted(set(chosen)), frozenset[str](), []
        while left:
            ready = next((o for o in left if self.free_given(o, removed)), None)
            if ready is None:
                return None
            order.append(ready)
            left.remove(ready)
            removed = removed | {ready}
        return order

    def frees_target(self, removed: frozenset[str]) -> bool:
        return self.free_given(self.target, removed)

    def edges(self) -> dict[str, list[str]]:
        """Object → the objects in the way of any of its grasps (the relation as a graph)."""
        return {o: sorted(set().union(*sets)) for o, sets in sorted(self.grasps.items())}


def explore(target: str, blockers_of: GraspBlockers, on_table: Iterable[str]) -> BlockingRelation:
    """The relation over the target and every object transitively in its way (and nothing else)."""
    table = frozenset(on_table)
    grasps: dict[str, tuple[frozenset[str], ...]] = {}
    todo = [target]
    while todo:
        o = todo.pop()
        if o not in grasps:
            grasps[o] = _useful(o, target, blockers_of(o), table)
            todo.extend(sorted(set().union(*grasps[o]) - grasps.keys(), reverse=True))
    return BlockingRelation(target, grasps)


def complete(target: str, blockers_of: GraspBlockers, on_table: Iterable[str]) -> BlockingRelation:
    """The relation over every object on the table (what the exhaustive reference needs)."""
    table = frozenset(on_table) | {target}
    return BlockingRelation(target, {o: _useful(o, target, blockers_of(o), table) for o in sorted(table)})


def fewest_removal(target: str, blockers_of: GraspBlockers, on_table: Iterable[str],
                   max_nodes: int = MAX_SEARCH_NODES, cost_of: QueryCost | None = None,
                   extra_asks: int | None = None) -> list[str] | None:
    """The shortest removal sequence by picks (``_fewest``).  If none exists (the blockers of the
    target block each other in a cycle, or need the target gone), every object is taken to be
    pushable aside with nothing in its way (pushes are the domain's other way, on a packed table the
    only one for some objects): the answer is then the target's least obstructed grasp's blockers.

    Whether picks can free the target at all is settled first where a short proof exists
    (``_picks_cannot_free``, cheapest objects asked first, ``cost_of``: what asking the geometry
    about an object costs, 0 once cached): on a packed table with side grasps that is the common
    case, and the search for the shortest sequence would otherwise ask about every object near the
    target to find that nothing works.

    ``extra_asks`` bounds the objects the search for a shorter sequence may ask about once it has
    one (``None``: no bound, the exact minimum): asking the geometry about an object costs IK of
    every grasp, and on a 64-object table the branches shorter than the first answer pass through
    dozens of objects.  With a bound the answer is still a removal order that frees the target,
    maybe longer than the minimum."""
    known: dict[str, tuple[frozenset[str], ...]] = {}
    table = frozenset(on_table)

    def grasps(o: str) -> tuple[frozenset[str], ...]:
        if o not in known:
            known[o] = _useful(o, target, blockers_of(o), table)
        return known[o]

    if _picks_cannot_free(target, grasps, cost_of):
        by_picks = None
    else:
        by_picks = _fewest(target, grasps, max_nodes, pushes=False,
                           may_ask=None if extra_asks is None else _AskBudget(known, extra_asks))
    return by_picks if by_picks is not None else _fewest(target, grasps, max_nodes, pushes=True)


class _AskBudget:
    """Whether the search may ask about one more object: always until it has an answer, then
    ``extra`` more times (objects already known are free)."""

    def __init__(self, known: Mapping[str, object], extra: int):
        self.known, self.left, self.answered = known, extra, False

    def __call__(self, o: str) -> bool:
        if o in self.known or not self.answered:
            return True
        if self.left > 0:
            self.left -= 1
            return True
        return False


def _fewest(target: str, useful_grasps: Callable[[str], tuple[frozenset[str], ...]], max_nodes: int,
            pushes: bool, may_ask: _AskBudget | None = None) -> list[str] | None:
    """The objects to remove, in a feasible order, on a shortest sequence that frees the target.

    ``[]``: the target is free now; ``None``: no set found frees it.  A branch-and-bound search:
    each object still to be freed (the target first) picks one of its grasps, whose blockers then
    need freeing in turn; a branch ends when nothing is left to free and its set can be ordered.
    Grasps adding the fewest new objects are tried first, so the first answer is the greedy one,
    and branches no smaller than the best so far are cut.  Only objects on a tried branch are asked
    about.  Past ``max_nodes`` the best found so far is returned (then maybe above the minimum).
    A branch through an object known to have no grasp left is cut before it is entered (it holds
    no answer, so no answer changes); so is one through an object ``may_ask`` refuses to ask about.
    """
    known: dict[str, tuple[frozenset[str], ...]] = {}

    def grasps(o: str) -> tuple[frozenset[str], ...]:
        if o not in known:
            # Pushed aside with nothing in the way: the geometry need not be asked.
            known[o] = (frozenset(),) if pushes and o != target else useful_grasps(o)
        return known[o]

    best: list[str] | None = None
    nodes = 0

    def search(chosen: frozenset[str], pending: tuple[str, ...]) -> None:
        nonlocal best, nodes
        nodes += 1
        if nodes > max_nodes:
            return
        if not pending:
            order = BlockingRelation(target, known).removal_order(chosen)
            if order is not None and (best is None or len(order) < len(best)):
                best = order
                if may_ask is not None:
                    may_ask.answered = True
            return
        x, rest = pending[0], pending[1:]
        if may_ask is not None and x not in known and not may_ask(x):
            return
        options = grasps(x)
        if any(s <= chosen for s in options):  # already cleared by what is chosen
            search(chosen, rest)
            return
        for s in sorted(options, key=lambda s: (len(s - chosen), sorted(s))):
            bigger = chosen | s
            if best is not None and len(bigger) >= len(best):
                continue
            if any(o in known and not known[o] for o in s):
                continue
            search(bigger, rest + tuple(sorted(s - chosen)))

    search(frozenset(), (target,))
    return best


MAX_PROOF_QUERIES = 64  # objects the proof below may ask about before it gives up (the search decides then)


def _picks_cannot_free(target: str, useful_grasps: Callable[[str], tuple[frozenset[str], ...]],
                       cost_of: QueryCost | None) -> bool:
    """True only with a proof that no sequence of picks frees the target.

    The proof is a *trap*: a set of objects each of whose grasps passes through a member of the set
    (an object without any grasp left is one on its own).  None of them can ever go first, so none
    can go at all; a target in a trap cannot be freed.  The objects asked about grow one at a time,
    the cheapest to ask first among those in the way of an object not yet known to be pickable, and
    the largest trap among them is worked out after each; the proof stops as soon as the target is
    in one, or is known pickable (some grasp's blockers all pickable), or after
    ``MAX_PROOF_QUERIES``.  With every object in the target's way asked, one of the two holds.
    """
    grasps: dict[str, tuple[frozenset[str], ...]] = {}
    pickable: set[str] = set()
    order = 0
    first_seen: dict[str, int] = {target: 0}

    def cost(o: str, rank: Mapping[str, int]) -> tuple[int, float, int, str]:
        return (rank.get(o, 0), cost_of(o) if cost_of is not None else 0.0, first_seen[o], o)

    while len(grasps) < MAX_PROOF_QUERIES:
        waiting = [o for o in first_seen if o not in grasps]
        if not waiting:
            break
        rank = _branch_rank(grasps, pickable)
        o = min(waiting, key=lambda w: cost(w, rank))
        grasps[o] = useful_grasps(o)
        _grow_pickable(grasps, pickable)
        if target in pickable:
            return False
        if target in _largest_trap(grasps):
            return True
        in_the_way = {x for y, sets in grasps.items() if y not in pickable for s in sets for x in s}
        for x in sorted(in_the_way):
            if x not in first_seen:
                order += 1
                first_seen[x] = order
    return False


def _branch_rank(grasps: Mapping[str, tuple[frozenset[str], ...]], pickable: set[str]) -> dict[str, int]:
    """Object → the fewest objects not yet known pickable on a grasp it is in the way of.

    The proof asks along the most promising grasps first, depth first: asking every object in the
    way of every grasp, level by level, asked 50 of 64 objects on a columns table before the
    target was known pickable (16 s of IK), where the grasps with the fewest blockers needed 13.
    """
    rank: dict[str, int] = {}
    for y, sets in grasps.items():
        if y in pickable:
            continue
        for s in sets:
            size = len(s - pickable)
            for x in s:
                rank[x] = min(rank.get(x, size), size)
    return rank


def _grow_pickable(grasps: Mapping[str, tuple[frozenset[str], ...]], pickable: set[str]) -> None:
    """Add every asked object with a grasp whose blockers are all pickable, until nothing changes."""
    changed = True
    while changed:
        changed = False
        for o, sets in grasps.items():
            if o not in pickable and any(s <= pickable for s in sets):
                pickable.add(o)
                changed = True


def _largest_trap(grasps: Mapping[str, tuple[frozenset[str], ...]]) -> set[str]:
    """The asked objects each of whose grasps passes through another of them (objects not asked
    might be pickable, so they trap nothing): start from all, drop the escapes until none is left."""
    trap = set(grasps)
    changed = True
    while changed:
        changed = False
        for o in sorted(trap):
            if any(trap.isdisjoint(s) for s in grasps[o]):
                trap.discard(o)
                changed = True
    return trap


def _useful(o: str, target: str, sets: Sequence[frozenset[str]], table: frozenset[str]) -> tuple[frozenset[str], ...]:
    """An object's grasp sets restricted to the table, without those needing the target gone first
    (it is the last to go) and without supersets of another (they never help), smallest first.

    An object other than the target without any grasp with IK is taken to go by a push (the
    domain's other way to clear one), with nothing in its way.
    """
    if not sets and o != target:
        return (frozenset(),)  # (a push's room is not modelled)
    found = {frozenset(s & table) - {o} for s in sets}
    if o != target:
        found = {s for s in found if target not in s}
    ordered = sorted(found, key=lambda s: (len(s), sorted(s)))
    return tuple(s for i, s in enumerate(ordered) if not any(t < s for t in ordered[:i]))


def exhaustive_minimum(relation: BlockingRelation) -> list[str] | None:
    """The reference: the smallest subset (sorted order first among equals) that frees the target
    and can itself be cleared, as a removal order; ``None`` if none does."""
    others = sorted(o for o in relation.grasps if o != relation.target)
    if len(others) > MAX_EXHAUSTIVE_OBJECTS:
        raise ValueError(f"the exhaustive minimum is for scenes of at most {MAX_EXHAUSTIVE_OBJECTS + 1} objects "
                         f"(this one has {len(others) + 1})")
    for k in range(len(others) + 1):
        for subset in combinations(others, k):
            if relation.frees_target(frozenset(subset)):
                order = relation.removal_order(subset)
                if order is not None:
                    return order
    return None
