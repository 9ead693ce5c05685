"""TMP interface: the place skill: carry the held object to a free storage slot or the goal, release."""

from __future__ import annotations

from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Place
from tmp_idan_cli.task_planner.protocol import Acknowledgement, AckStatus, Task
from tmp_idan_cli.tmp_interface.motions import Episode, MotionToolkit, acknowledge
from tmp_idan_cli.tmp_interface.place_search import PlacePlan, place_plans, spots_in
from tmp_idan_cli.tmp_interface.recovery import free_the_hand, put_back_note, retreat_to_home

MAX_PLANNED = 2  # motion queries per place before giving up


def place(tk: MotionToolkit, task: Task) -> Acknowledgement:
    ep = Episode()
    arm, oid = task.arm, task.object_id
    where = task.to if isinstance(task.to, Place) else Place.STORAGE
    tk.refresh()
    if tk.kb.held_by(arm) != oid:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the {arm.value} arm does not hold {oid}")
    # storage slots come in order of preference (least crowded first); goal spots nearest first
    plans = place_plans(tk, arm, oid, *spots_in(tk, oid, where), keep_order=where is Place.STORAGE)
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


def _execute(tk: MotionToolkit, ep: Episode, task: Task, where: Place, pp: PlacePlan, path) -> Acknowledgement:  # type: ignore[no-untyped-def]
    arm, oid, sim = task.arm, task.object_id, tk.sim
    tk.execute(ep, arm, path)
    tk.execute(ep, arm, pp.lower, slow=True)
    tk.timed(ep, lambda: sim.release(arm))
    tk.refresh()
    retreat_to_home(tk, ep, arm)
    o = tk.kb.obj(oid)
    expected = Location.STORAGE if where is Place.STORAGE else Location.GOAL
    if o.location is not expected:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep,
                           f"{oid} ended {o.location.value} at ({o.position[0]:.3f}, {o.position[1]:.3f})")
    return acknowledge(AckStatus.SUCCESS, task, ep, f"placed {oid} in {where.value}")
