"""TMP interface: recovery after a failed place or handover: return to empty hands and the home pose.

An object left in a hand would make every later pick by that arm fail, so a failed place or
handover puts the object back, or on any free table spot (``hand_back`` adds handing it to the
other arm first, which needs the handover skill: kept apart so that no module cycle forms).  If even that fails the object stays in
the hand and the domain's ``held_*`` entry hyper-arcs let the next graph resume from it.
"""

from __future__ import annotations

import contextlib
import math
from typing import Iterator

from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.task_planner.protocol import Acknowledgement, AckStatus, Task
from tmp_idan_cli.tmp_interface.motions import Episode, MotionToolkit, acknowledge
from tmp_idan_cli.tmp_interface.grasps import SHELF_EXIT_MARGIN, exit_distance
from tmp_idan_cli.tmp_interface.place_search import HORIZONTAL, PlacePlan, place_plans
from tmp_idan_cli.tmp_interface.placements import lifted, spots_around, table_spots
from tmp_idan_cli.world import baxter_model as bm
from tmp_idan_cli.world.transforms import axis

MAX_PLANNED = 2
RETREAT_HEIGHT = 0.08
RELEASED_REACH = 0.06  # an object whose centre is this close to the gripper may touch its open fingers


def put_back_note(tk: MotionToolkit, oid: str) -> str:
    held = any(tk.kb.held_by(arm) == oid for arm in Arm)
    return "; still held" if held else "; put back where it was picked"


def put_back(tk: MotionToolkit, ep: Episode, arm: Arm, oid: str) -> bool:
    """Return a held object to where it was picked, else to any free table spot; True if the hand is empty.

    False leaves the object in the hand: the next graph then resumes from it (the domain's
    ``held_left``/``held_right`` entry hyper-arcs), so a full hand never blocks the arm for good.
    """
    if tk.kb.held_by(arm) != oid:
        return tk.kb.held_by(arm) is None
    origin = tk.picked_from.get(oid)
    occupied = [(o.position[0], o.position[1], o.spec.footprint_radius)
                for o in tk.kb.observation.objects.values() if o.id != oid]
    radius = tk.kb.obj(oid).spec.footprint_radius
    table = tk.sim.scene.table
    if origin is not None:
        x, y, surface_z = origin
        # Its own spot first; if that is lost or out of reach, the nearest free spots on the table.
        spots = spots_around((x, y), occupied, radius, table)
        if (x, y) not in spots:
            spots.insert(0, (x, y))
        if _set_down(tk, ep, arm, oid, place_plans(tk, arm, oid, spots, surface_z, keep_order=True)):
            return True
        if tk.kb.held_by(arm) != oid:
            return tk.kb.held_by(arm) is None
    # Handed over from the other arm, its spot may be out of this arm's reach (or no path led
    # there): set it down anywhere free on the table, this arm's edge first.
    side = 1.0 if arm is Arm.LEFT else -1.0
    anywhere = place_plans(tk, arm, oid, table_spots(table, occupied, radius, side), table.height, keep_order=True)
    return _set_down(tk, ep, arm, oid, anywhere)


def _set_down(tk: MotionToolkit, ep: Episode, arm: Arm, oid: str, plans: list[PlacePlan]) -> bool:
    for pp in plans[:MAX_PLANNED]:
        path = tk.plan(ep, arm, tk.kb.arm_joints(arm), pp.q_pre, f"put {oid} back")
        if path is None:
            continue
        tk.execute(ep, arm, path)
        tk.execute(ep, arm, pp.lower, slow=True)
        tk.let_go(ep, arm)
        tk.refresh()
        retreat_to_home(tk, ep, arm)
        return tk.kb.held_by(arm) is None
    return False


def retreat_to_home(tk: MotionToolkit, ep: Episode, arm: Arm) -> None:
    """Back the empty hand straight up, then go home so the arm leaves the workspace clear.

    Not reaching home is no failure of the skill: the object is where it should be, and the next
    query simply starts from wherever the arm is.
    """
    _out_from_beneath_board(tk, ep, arm)
    q = tk.kb.arm_joints(arm)
    with _touching_what_it_touches(tk, arm):
        up = tk.line(arm, q, tk.world.gripper_pose(arm), lifted(tk.world.gripper_pose(arm), RETREAT_HEIGHT))
    if up is not None:
        tk.execute(ep, arm, up, slow=True)
        tk.refresh()
    path = tk.plan(ep, arm, tk.kb.arm_joints(arm), bm.home(arm), "return home")
    if path is not None:
        tk.execute(ep, arm, path)
        if not tk.sim.fingers_open(arm):
            # out of the clutter the hand opens fully again: it let go opened only a little
            # (``MotionToolkit.let_go``), and a handover's taker comes with the hand as it is
            tk.timed(ep, lambda: tk.sim.open_gripper(arm))
    tk.refresh()


def _out_from_beneath_board(tk: MotionToolkit, ep: Episode, arm: Arm) -> None:
    """A horizontal hand beneath a shelf board backs out along its approach before anything else.

    Straight up it would meet the board, and a planned path from there rarely threads out; the
    way the hand came in is free, and the open fingers may brush the object they just let go of.
    """
    board = tk.sim.scene.shelf_board
    (x, y, z), orn = tk.world.gripper_pose(arm)
    if board is None or not board.covers(x, y, SHELF_EXIT_MARGIN) or z > board.bottom:
        return
    a = axis(orn, 2)
    h = math.hypot(a[0], a[1])
    if h < HORIZONTAL:
        return
    bx, by = -a[0] / h, -a[1] / h
    d = exit_distance(x, y, bx, by, board, SHELF_EXIT_MARGIN)
    # the object just let go of (or missed) is the one nearest the fingers
    near = min(tk.kb.observation.objects.values(), key=lambda o: math.dist(o.position[:2], (x, y)), default=None)
    with contextlib.ExitStack() as stack:
        if near is not None and math.dist(near.position[:2], (x, y)) < RELEASED_REACH:
            stack.enter_context(tk.world.touching_allowed(arm, near.id))
        stack.enter_context(_touching_what_it_touches(tk, arm))
        back = tk.line(arm, tk.kb.arm_joints(arm), ((x, y, z), orn), ((x + bx * d, y + by * d, z), orn))
    if back is not None:
        tk.execute(ep, arm, back, slow=True)
        tk.refresh()


@contextlib.contextmanager
def _touching_what_it_touches(tk: MotionToolkit, arm: Arm) -> Iterator[None]:
    """Let the open hand touch the objects it is already in, for the moves that take it away.

    An object can come to rest against the fingers as they let go (shelf-30 with the camera: a
    box knocked off the shelf's edge leant on the left hand, 5-8 mm into it in the planning copy):
    from that start every query failed on its first check, and the arm stayed there for the rest
    of the run.  Backing out and up with the contact allowed frees it.
    """
    with tk.world.saved():
        touched = tk.world.touched_by_hand(arm, tk.kb.arm_joints(arm)) or set()
    with contextlib.ExitStack() as stack:
        for oid in sorted(touched):
            stack.enter_context(tk.world.touching_allowed(arm, oid))
        yield


def slipped(tk: MotionToolkit, ep: Episode, task: Task) -> Acknowledgement:
    """The acknowledgement of a carry an injected slip cut short: the hand is empty, the object fell."""
    o = tk.kb.obj(task.object_id)
    return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"{task.object_id} slipped from the {task.arm.value} "
                       f"hand (injected fault) and ended {o.location.value}", faults=("slip",))
