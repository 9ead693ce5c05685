"""World backend: the physics client that stands in for the real robot (position-controlled Baxter)."""

from __future__ import annotations

import contextlib
import math
import os
from typing import Callable, Protocol, Sequence

from tmp_idan_cli.errors import TmpIdanError
from tmp_idan_cli.robot import baxter
from tmp_idan_cli.schema.domain import Arm
from tmp_idan_cli.schema.scenario import Scene
from tmp_idan_cli.world import baxter_model as bm
from tmp_idan_cli.world.client_queries import ClientQueries
from tmp_idan_cli.world.quiet import import_pybullet, quiet
from tmp_idan_cli.world.scene_builder import SceneBodies, build_scene

TIME_STEP = 1.0 / 240.0
JOINT_SPEED = 1.0  # rad/s along a path: slow enough that position control tracks it closely
ARM_FORCE_FLOOR = 150.0  # N m; the URDF's 15-50 N m efforts let the heavy arm sag under gravity
FINGER_FORCE = 40.0
# pybullet's default position gain (0.1) lets the arm lag 0.04 rad behind a 1 rad/s path, 3 cm at
# the gripper, enough to knock over neighbours the planner cleared; 0.3 measured best (0.01 rad).
POSITION_GAIN = 0.3
SETTLE_TOLERANCE = 2e-3  # rad
FINGER_OPEN_TOLERANCE = 1e-3  # m: a finger this close to its open limit is open


class NoDisplayError(TmpIdanError):
    """The PyBullet window was asked for on a machine without a screen."""


def display_available() -> bool:
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


class Window(Protocol):
    """A view of the simulation (the ``--gui`` mirror): it poses itself from the simulation's step
    hooks, and is closed with it."""

    def close(self) -> None: ...


class Simulation(ClientQueries):
    """A DIRECT (or GUI) client with a dynamic scene; Baxter loads with visuals only under GUI.

    No self-collision here: enabling it makes the position-controlled arm drift off target.
    """

    def __init__(self, scene: Scene, *, window: Callable[[Simulation], Window] | None = None):
        """``window``: opens a view of this simulation once it is built (the caller's, so that the
        world never imports what draws it)."""
        if window is not None and not display_available():
            # pybullet's GUI client calls exit() from C when it finds no X server
            raise NoDisplayError("--gui needs a display, and DISPLAY is not set: run without --gui "
                                 "(headless), or under xvfb-run to record a virtual screen")
        self.p = p = import_pybullet()
        self.scene = scene
        # The physics always runs in a DIRECT client: in a GUI client every call waits on the
        # window's render loop (a run took 118 s against 13 s).  --gui shows a mirror of it.
        with quiet():
            self.client = p.connect(p.DIRECT)
            self.robot = p.loadURDF(str(bm.urdf_path()), useFixedBase=True, flags=p.URDF_IGNORE_VISUAL_SHAPES,
                                    physicsClientId=self.client)
        p.setGravity(0, 0, -9.81, physicsClientId=self.client)
        p.setTimeStep(TIME_STEP, physicsClientId=self.client)
        self.ix = bm.read_indices(p, self.client, self.robot)
        self._link_names = {i: n for n, i in self.ix.link_index.items()}
        self.bodies: SceneBodies = build_scene(p, self.client, scene, dynamic_objects=True, visuals=True)
        # Resting objects may sleep: stepping 64 awake objects costs 4.3 ms, asleep 0.4 ms.  Bullet
        # wakes a sleeping body as soon as anything active touches it.
        for body in self.bodies.objects.values():
            p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=self.client)
        self.attached: dict[Arm, tuple[str, int]] = {}
        self.sim_time = 0.0
        self._step_hooks: list[list] = []  # [every, steps left, callback]: video frames, the GUI mirror
        self._targets: dict[int, float] = {}
        self._joints: list[int] = []
        self._forces: list[float] | None = None  # fixed once every joint has a target
        for arm in Arm:
            for j, v in zip(self.ix.arm_joints(arm), bm.home(arm)):
                p.resetJointState(self.robot, j, v, physicsClientId=self.client)
                self._targets[j] = v
            for j, v in zip(self.ix.finger_joints(arm), self._finger_open(arm)):
                p.resetJointState(self.robot, j, v, physicsClientId=self.client)
                self._targets[j] = v
        self._targets[self.ix.joint_index[baxter.HEAD_PAN_JOINT]] = 0.0
        self.window: Window | None = window(self) if window is not None else None
        self.step(60)  # let the objects settle on the table

    def close(self) -> None:
        if self.window is not None:
            self.window.close()
        with contextlib.suppress(Exception):
            self.p.disconnect(physicsClientId=self.client)

    # ----- reading -----------------------------------------------------------------------------------
    def finger_positions(self, arm: Arm) -> tuple[float, float]:
        a, b = self.p.getJointStates(self.robot, self.ix.finger_joints(arm), physicsClientId=self.client)
        return a[0], b[0]

    # ----- acting ---------------------------------------------------------------------------------
    def _command(self) -> None:
        if self._forces is None:
            fingers = {j for arm in Arm for j in self.ix.finger_joints(arm)}
            self._joints = list(self._targets)
            self._forces = [FINGER_FORCE if j in fingers else max(self.ix.max_force[j], ARM_FORCE_FLOOR)
                            for j in self._joints]
        self.p.setJointMotorControlArray(self.robot, self._joints, self.p.POSITION_CONTROL,
                                         targetPositions=[self._targets[j] for j in self._joints], forces=self._forces,
                                         positionGains=[POSITION_GAIN] * len(self._joints), physicsClientId=self.client)

    def add_step_hook(self, every: int, callback: Callable[[], None]) -> None:
        """Call ``callback`` after every ``every`` physics steps (video frames, the GUI mirror)."""
        self._step_hooks.append([every, every, callback])

    def remove_step_hook(self, callback: Callable[[], None]) -> None:
        self._step_hooks = [h for h in self._step_hooks if h[2] != callback]

    def step(self, n: int = 1) -> None:
        self._command()
        if not self._step_hooks:  # the usual case stays a bare loop
            for _ in range(n):
                self.p.stepSimulation(physicsClientId=self.client)
        else:
            for _ in range(n):
                self.p.stepSimulation(physicsClientId=self.client)
                for hook in self._step_hooks:
                    hook[1] -= 1
                    if hook[1] <= 0:
                        hook[1] = hook[0]
                        hook[2]()
        self.sim_time += n * TIME_STEP

    def execute_path(self, arm: Arm, path: Sequence[Sequence[float]], speed: float = JOINT_SPEED) -> float:
        """Track a joint path with position control; returns the simulated seconds it took."""
        start = self.sim_time
        joints = self.ix.arm_joints(arm)
        prev = self.arm_config(arm)
        for q in path:
            delta = max(abs(a - b) for a, b in zip(q, prev)) if prev else 0.0
            n = max(1, math.ceil(delta / (speed * TIME_STEP)))
            for k in range(1, n + 1):
                for j, a, b in zip(joints, prev, q):
                    self._targets[j] = a + (b - a) * k / n
                self.step()
            prev = tuple(q)
        self.settle(arm)
        return self.sim_time - start

    def settle(self, arm: Arm, max_steps: int = 240) -> None:
        joints = self.ix.arm_joints(arm)
        for _ in range(max_steps):
            q = self.arm_config(arm)
            if max(abs(q[i] - self._targets[j]) for i, j in enumerate(joints)) < SETTLE_TOLERANCE:
                return
            self.step()

    def _finger_open(self, arm: Arm) -> tuple[float, float]:
        a, b = self.ix.finger_joints(arm)
        return self.ix.upper[a], self.ix.lower[b]

    def open_gripper(self, arm: Arm, steps: int = 60) -> None:
        self.shape_gripper(arm, self._finger_open(arm), steps)

    def shape_gripper(self, arm: Arm, values: Sequence[float], steps: int = 60) -> None:
        """Command the two finger joints to ``values`` (a pre-shaped, partly open hand)."""
        for j, v in zip(self.ix.finger_joints(arm), values):
            self._targets[j] = v
        self.step(steps)

    def close_gripper(self, arm: Arm, steps: int = 90) -> None:
        """Command both finger joints closed (pybullet ignores the URDF's mimic tag)."""
        for j in self.ix.finger_joints(arm):
            self._targets[j] = 0.0
        self.step(steps)

    def attach(self, arm: Arm, object_id: str) -> None:
        """Fix the object to the gripper where it is now: the robust grasp once the fingers closed."""
        p, c = self.p, self.client
        self.release_constraint(arm)
        body = self.bodies.objects[object_id]
        rel_pos, rel_orn = self.object_in_gripper_frame(arm, object_id)
        cid = p.createConstraint(self.robot, self.ix.gripper_link(arm), body, -1, p.JOINT_FIXED, [0, 0, 0],
                                 rel_pos, [0, 0, 0], parentFrameOrientation=rel_orn, physicsClientId=c)
        p.changeConstraint(cid, maxForce=500, physicsClientId=c)
        # A carried object must never fall asleep while the arm pauses.
        p.changeDynamics(body, -1, activationState=p.ACTIVATION_STATE_WAKE_UP | p.ACTIVATION_STATE_DISABLE_SLEEPING,
                         physicsClientId=c)
        self.attached[arm] = (object_id, cid)

    def release_constraint(self, arm: Arm) -> None:
        held = self.attached.pop(arm, None)
        if held is not None:
            p, c = self.p, self.client
            p.removeConstraint(held[1], physicsClientId=c)
            p.changeDynamics(self.bodies.objects[held[0]], -1,
                             activationState=p.ACTIVATION_STATE_WAKE_UP | p.ACTIVATION_STATE_ENABLE_SLEEPING,
                             physicsClientId=c)

    def release(self, arm: Arm, slack: float | None = None) -> None:
        """Drop the attachment and open the fingers, letting the object settle where it is.

        With ``slack`` each finger opens only that far from the face it holds (None: fully open).
        """
        self.release_constraint(arm)
        self.shape_gripper(arm, self._finger_open(arm) if slack is None else self.fingers_opened_by(arm, slack),
                           steps=90)

    def fingers_opened_by(self, arm: Arm, slack: float) -> tuple[float, float]:
        """The finger joint values ``slack`` farther open than the fingers stand now, within their travel."""
        (a, b), (open_a, open_b) = self.finger_positions(arm), self._finger_open(arm)
        return min(a + slack, open_a), max(b - slack, open_b)  # the left finger opens toward +, the right toward -

    def fingers_open(self, arm: Arm) -> bool:
        return all(abs(v - o) < FINGER_OPEN_TOLERANCE for v, o in zip(self.finger_positions(arm), self._finger_open(arm)))

    def drop(self, arm: Arm) -> None:
        """Let go of the held object wherever the hand is (an injected slip) and let it fall and settle."""
        self.release(arm)
        self.step(240)

    def fingers_touch(self, arm: Arm, object_id: str) -> bool:
        """Whether both fingers of the arm are in contact with the object (a real grasp, not air)."""
        body = self.bodies.objects[object_id]
        prefix = bm.finger_link_prefix(arm)
        sides = {"l": f"{prefix}l_finger", "r": f"{prefix}r_finger"}
        touched = set()
        for cp in self.p.getContactPoints(self.robot, body, physicsClientId=self.client):
            name = self._link_names.get(cp[3], "")
            for side, stem in sides.items():
                if name.startswith(stem):
                    touched.add(side)
        return touched == {"l", "r"}


    def holding(self, arm: Arm) -> str | None:
        held = self.attached.get(arm)
        return held[0] if held else None
