"""TMP interface: the pick skill: grasp choice, IK, a motion to the pre-grasp, approach, close, lift."""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass
from typing import Callable, Iterator

from tmp_idan_cli.motion.path_check import path_is_valid
from tmp_idan_cli.motion.protocol import resolution_of
from tmp_idan_cli.perception.scene_perception import Location
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.task_planner.protocol import Acknowledgement, AckStatus, Task
from tmp_idan_cli.tmp_interface.grasps import (
    PRESHAPE_CHECK_MARGIN,
    SHORT_BACKOFFS,
    Grasp,
    GraspAccess,
    finger_preshape,
    grasp_candidates,
)
from tmp_idan_cli.tmp_interface.motions import Config, Episode, MotionToolkit, acknowledge, joint_distance
from tmp_idan_cli.tmp_interface.off_centre import off_centre_top_grasps
from tmp_idan_cli.tmp_interface.recovery import retreat_to_home

# A descending hand passes just over the neighbours' tops, and in execution the arm sweeps a little
# off its planned line: at 0.2 mm of planned clearance its fingertip knocked a neighbour over, which
# toppled two more (20-object columns table).  Its approach keeps this far from every other object
# (measured on two 20-object columns tables: 5 mm, both retrieved with nothing fallen; 1 cm, one of
# them ends no_feasible_state after 8 moved).
DESCENT_CLEARANCE = 0.005
MAX_PLANNED_GRASPS = 3  # motion queries per pick before giving up: a blocked object stays blocked
# An object moved farther than this while the arm went to the pre-grasp was brushed by it: the
# approach, checked before, is checked again on the scene as it is now (perception's jitter is < 1 mm).
BRUSHED = 0.003
LIFTED_MARGIN = 0.04  # the object's base must be this far above the table top after the lift


@dataclass(frozen=True)
class GraspPlan:
    grasp: Grasp
    q_grasp: Config
    q_pre: Config

    def fingers(self, arm: Arm) -> tuple[float, float] | None:
        return finger_preshape(arm, self.grasp.width)


@contextlib.contextmanager
def preshaped(tk: MotionToolkit, arm: Arm, grasp: Grasp) -> Iterator[None]:
    """The planning copy's hand opened as the pick will open it (and a margin wider), for the checks inside."""
    fingers = finger_preshape(arm, grasp.width, PRESHAPE_CHECK_MARGIN)
    with tk.world.saved():
        if fingers is not None:
            tk.world.set_fingers(arm, fingers)
        yield


def grasp_plans(tk: MotionToolkit, object_id: str, arm: Arm, *, ignored: frozenset[int] = frozenset(),
                check: bool = True, obstacles: set[str] | None = None) -> list[GraspPlan]:
    """Grasps whose pre-grasp and grasp have IK (collision-free when ``check``), nearest the arm first.

    A pre-grasp without IK or in collision is tried closer in (``SHORT_BACKOFFS``) before the grasp is dropped;
    when no centred grasp is left, the off-centre top grasps of a box are tried (off_centre.py).
    Given ``obstacles``, every object a failed check ran into is added to it.
    """
    o = tk.kb.obj(object_id)
    start = tk.kb.arm_joints(arm)
    plans = []

    def clear(q: Config) -> bool:
        return not check or tk.clear(arm, q, ignored, obstacles)

    def add(candidates: list[Grasp]) -> None:
        for g in candidates:
            q_grasp = tk.ik(arm, g.pose, start)
            if q_grasp is None:
                continue
            with preshaped(tk, arm, g):
                with tk.world.touching_allowed(arm, object_id):
                    if not clear(q_grasp):
                        continue
                for grasp in (g, *(g.backed_off(d) for d in SHORT_BACKOFFS)):
                    q_pre = tk.ik(arm, grasp.pre_pose, q_grasp)
                    if q_pre is not None and clear(q_pre):
                        plans.append(GraspPlan(grasp, q_grasp, q_pre))
                        break

    access = GraspAccess.of(tk.sim.scene)
    add(grasp_candidates(o.spec, o.position, o.yaw, arm, access))
    if not plans and access.top:
        # The pads slid along a face hold less of it: only when no centred grasp is clear.
        add(off_centre_top_grasps(o.spec, o.position, o.yaw, arm))
    # top grasps first, then horizontal side grasps, then descending ones; nearest the arm first among each
    return sorted(plans, key=lambda gp: (gp.grasp.kind != "top", gp.grasp.descent, joint_distance(start, gp.q_pre)))


def approach_and_lift(tk: MotionToolkit, gp: GraspPlan, object_id: str, arm: Arm,
                      ignored: frozenset[int] = frozenset()) -> tuple[list[Config], list[Config]] | None:
    """The straight approach (hand may touch the object) and the lift (object carried).

    The lift is straight up, or under a shelf board straight legs through the grasp's
    ``lift_via`` (a small rise, then out from under the board) before going up.
    """
    with tk.world.touching_allowed(arm, object_id):
        approach = tk.line(arm, gp.q_pre, gp.grasp.pre_pose, gp.grasp.pose, ignored)
    if approach is None or (gp.grasp.descent > 0.0 and not _keeps_clear(tk, arm, approach, object_id)):
        return None
    with tk.world.saved():
        tk.world.set_arm(arm, approach[-1])
        tk.world.attach(arm, object_id)
        lift = [approach[-1]]
        here = gp.grasp.pose
        for pose in gp.grasp.lift_waypoints:
            leg = tk.line(arm, lift[-1], here, pose, ignored)
            if leg is None:
                return None
            lift.extend(leg[1:])
            here = pose
    return approach, lift


def _keeps_clear(tk: MotionToolkit, arm: Arm, approach: list[Config], object_id: str) -> bool:
    """Whether the hand stays ``DESCENT_CLEARANCE`` from every object but the grasped one along the approach."""
    with tk.world.saved():
        return not any(tk.world.objects_within(arm, q, DESCENT_CLEARANCE, (object_id,)) for q in approach)


def _approach_still_clear(tk: MotionToolkit, arm: Arm, approach: list[Config], object_id: str) -> Callable[[], bool]:
    """Asked at the pre-grasp: the scene observed again, whether the approach planned before is still clear.

    The way to the pre-grasp may brush a neighbour into the approach.  Driven in regardless, the hand
    penetrated it and the contact threw four objects, the target among them, a metre off a 20-object
    columns table (two neighbours had moved 12 mm)."""
    before = {oid: o.position for oid, o in tk.kb.observation.objects.items()}

    def still_clear() -> bool:
        tk.refresh()
        now = tk.kb.observation.objects
        if all(math.dist(p, now[oid].position) <= BRUSHED for oid, p in before.items() if oid in now):
            return True
        world = tk.world
        with world.saved(), world.touching_allowed(arm, object_id):
            space = world.space(arm)
            return path_is_valid(space, approach, resolution_of(space))

    return still_clear


def pick(tk: MotionToolkit, task: Task) -> Acknowledgement:
    ep = Episode()
    arm, oid = task.arm, task.object_id
    tk.refresh()
    if tk.kb.held_by(arm) is not None:
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the {arm.value} arm already holds {tk.kb.held_by(arm)}")
    if tk.kb.location(oid) in (Location.HELD, Location.FALLEN):
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"{oid} is {tk.kb.location(oid).value}")
    # Unchanged since the last pick found no collision-free grasp: none again (grasp_memory.py).
    if tk.grasp_failures.blocked(oid, arm, "pick"):
        return acknowledge(AckStatus.NO_IK, task, ep, f"no collision-free grasp of {oid} for the {arm.value} arm")
    obstacles: set[str] = set()
    plans = grasp_plans(tk, oid, arm, obstacles=obstacles)
    if not plans:
        tk.grasp_failures.remember(oid, arm, "pick", obstacles)
        return acknowledge(AckStatus.NO_IK, task, ep, f"no collision-free grasp of {oid} for the {arm.value} arm")
    start = tk.kb.arm_joints(arm)
    tried = 0
    for gp in plans:
        with preshaped(tk, arm, gp.grasp):
            lines = approach_and_lift(tk, gp, oid, arm)
            if lines is None:
                continue
            tried += 1
            path = tk.plan(ep, arm, start, gp.q_pre, f"pre-grasp {oid}")
        if path is not None:
            return _execute(tk, ep, task, gp, path, *lines)
        if tried >= MAX_PLANNED_GRASPS:
            break
    if tried == 0:
        return acknowledge(AckStatus.NO_MOTION_PLAN, task, ep, f"every straight approach to {oid} collides")
    return acknowledge(AckStatus.NO_MOTION_PLAN, task, ep, f"no path to a pre-grasp of {oid}")


def _execute(tk: MotionToolkit, ep: Episode, task: Task, gp: GraspPlan, path, approach, lift) -> Acknowledgement:  # type: ignore[no-untyped-def]
    arm, oid, sim = task.arm, task.object_id, tk.sim
    o = tk.kb.obj(oid)
    tk.picked_from[oid] = (o.position[0], o.position[1], o.position[2] - o.spec.full_height / 2)
    held = tk.approach_and_close(ep, arm, path, approach, oid, gp.fingers(arm),
                                 still_clear=_approach_still_clear(tk, arm, approach, oid))
    if held is None:
        # back the way the arm came: straight up from there, the hand caught the brushed neighbour
        # beside it and knocked it over (the same table)
        tk.execute(ep, arm, list(path)[::-1], slow=True)
        tk.refresh()
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep,
                           f"the way to the pre-grasp of {oid} brushed a neighbour into its approach; not approached")
    if not held:
        # Back out the way the hand came and go home: left among the objects, the arm made every
        # later query of both arms fail (a 20-object columns table: 4 idle graphs, then no_feasible_state).
        tk.execute(ep, arm, approach[::-1], slow=True)
        tk.refresh()
        retreat_to_home(tk, ep, arm)
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the fingers closed on nothing: {oid} moved")
    if tk.faults.strikes("grasp_miss"):
        # Injected: the fingers slid off; the hand opens and backs away, the object stays put.
        tk.timed(ep, lambda: sim.open_gripper(arm))
        tk.refresh()
        retreat_to_home(tk, ep, arm)
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"the grasp of {oid} missed (injected fault)",
                           faults=("grasp_miss",))
    sim.attach(arm, oid)
    tk.execute(ep, arm, lift, slow=True)
    tk.refresh()
    o = tk.kb.obj(oid)
    base = o.position[2] - o.spec.full_height / 2
    if o.location is not Location.HELD or base < tk.sim.scene.table.height + LIFTED_MARGIN:
        tk.let_go(ep, arm)
        tk.refresh()
        return acknowledge(AckStatus.EXECUTION_FAILED, task, ep, f"{oid} was not lifted (base at z={base:.3f})")
    off = f", the pads {abs(gp.grasp.offset) * 1000:.0f} mm off its centre" if gp.grasp.offset else ""
    return acknowledge(AckStatus.SUCCESS, task, ep, f"picked {oid} with a {gp.grasp.kind} grasp{off}")
