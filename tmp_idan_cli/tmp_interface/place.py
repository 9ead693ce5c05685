"""TMP interface: the place skill: carry the held object to a free storage slot, the goal or a table buffer."""

from __future__ import annotations

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm, Place
from tmp_idan_cli.task_planner.protocol import Acknowledgement, AckStatus, Task
from tmp_idan_cli.tmp_interface.motions import Episode, MotionToolkit, acknowledge
from tmp_idan_cli.tmp_interface.place_search import PlacePlan, place_plans, spots_in
from tmp_idan_cli.tmp_interface.hand_back import free_the_hand
from tmp_idan_cli.tmp_interface.recovery import put_back_note, retreat_to_home, slipped
from tmp_idan_cli.world.transforms import axis

MAX_PLANNED = 2  # motion queries per place before giving up
DESCENDING_HOLD = 0.2  # a held hand's approach this far below the horizontal (sin) is tilted: 35 deg is 0.57


def place(tk: MotionToolkit, task: Task) -> Acknowledgement:
    ep = Episode()
    arm, oid = task.arm, task.object_id
    where = task.to if isinstance(task.to, Place) else Place.STORAGE
    tk.refresh()
    if tk.kb.held_by(arm) != oid:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the {arm.value} arm does not hold {oid}")
    # storage slots and buffers come in order of preference; goal spots nearest first
    spots, surface_z = spots_in(tk, oid, where, arm)
    if not spots:
        # A full storage keeps the object in the hand: the domain's buffer (to: table) follows, or
        # the next graph resumes from the hand.  Elsewhere the hand is emptied as after any failure.
        if where is not Place.STORAGE:
            free_the_hand(tk, ep, arm, oid)
        return acknowledge(AckStatus.NO_ROOM, task, ep, f"no free spot left in {where.value} for {oid}"
                           + put_back_note(tk, oid))
    plans = place_plans(tk, arm, oid, spots, surface_z, keep_order=where is not Place.GOAL)
    if not plans and where is Place.STORAGE and _held_descending(tk, arm):
        # Held by a descending side grasp, the hand is tilted and the storage beside the right arm may
        # have no IK for it (30-object columns table: the same pick and put-back, 20 graphs running).
        # Kept in the hand as for a full storage, the domain's buffer on the table follows: the table
        # is where that hold picked it from.
        return acknowledge(AckStatus.NO_ROOM, task, ep, f"no spot in storage reachable holding {oid} tilted")
    if not plans:
        free_the_hand(tk, ep, arm, oid)
        return acknowledge(AckStatus.NO_IK, task, ep, f"no reachable free spot in {where.value} for {oid}"
                           + put_back_note(tk, oid))
    start = tk.kb.arm_joints(arm)
    for pp in plans[:MAX_PLANNED]:
        path = tk.plan(ep, arm, start, pp.q_pre, f"carry {oid} to {where.value}")
        if path is not None:
            return _execute(tk, ep, task, where, pp, path)
    free_the_hand(tk, ep, arm, oid)
    return acknowledge(AckStatus.NO_MOTION_PLAN, task, ep, f"no path carrying {oid} to {where.value}"
                       + put_back_note(tk, oid))


def _held_descending(tk: MotionToolkit, arm: Arm) -> bool:
    """Whether the hand holds its object with its approach pointing down (a descending side grasp)."""
    return axis(tk.world.gripper_pose(arm)[1], 2)[2] < -DESCENDING_HOLD


def _execute(tk: MotionToolkit, ep: Episode, task: Task, where: Place, pp: PlacePlan, path) -> Acknowledgement:  # type: ignore[no-untyped-def]
    arm, oid, sim = task.arm, task.object_id, tk.sim
    if not tk.carry(ep, arm, path):
        retreat_to_home(tk, ep, arm)
        return slipped(tk, ep, task)
    tk.execute(ep, arm, pp.lower, slow=True)
    tk.let_go(ep, arm)
    tk.refresh()
    retreat_to_home(tk, ep, arm)
    o = tk.kb.obj(oid)
    expected = {Place.STORAGE: Location.STORAGE, Place.GOAL: Location.GOAL, Place.TABLE: Location.TABLE}[where]
    if o.location is not expected:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep,
                           f"{oid} ended {o.location.value} at ({o.position[0]:.3f}, {o.position[1]:.3f})")
    return acknowledge(AckStatus.SUCCESS, task, ep, f"placed {oid} in {where.value}")

