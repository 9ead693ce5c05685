"""Visual output: the ``--gui`` window, a mirror of the headless simulation framed on table and arms.

In a PyBullet GUI client every API call waits on the window's render loop: a run that takes 3 s
headless took 122 s with the physics in the window (measured under Xvfb).  So the physics stays in
its DIRECT client, and the window is a display-only GUI client in a process of its own.  A mirror
in the same process still cost 2.5-6x the headless wall time: each pose update waited ~0.1 s on the
window (software OpenGL), and the window took 3-6 s to open before the run could start.  Now the
simulation writes its poses (joints, then every object) into shared memory every
``MIRROR_EVERY_STEPS`` physics steps and never waits; the window opens while the run goes on and
draws the latest poses it finds, at most ``MAX_FPS`` times a second.  Closing waits for the final
scene to be drawn (and, after a run quicker than the window's opening, for the window).

PyBullet's GUI client keeps two threads polling without sleeping, and llvmpipe takes ~0.1 s of CPU
a frame, so the window's process lowers its priority once open: on a busy machine the window drops
frames rather than slowing the planner.  It shows Baxter's collision shapes, as the snapshots draw
it (its meshes take 7 s more to load into the window); its camera looks like the snapshots'
perspective view; the side panels (RGB, depth, segmentation previews) and shadows are off.
"""

from __future__ import annotations

import contextlib
import math
import os
import signal
import threading
import time
from typing import Any, Sequence

from tmp_idan_cli.visual.camera import perspective_camera

MIRROR_EVERY_STEPS = 24  # 10 pose updates per simulated second
ROBOT_RGBA = (0.82, 0.82, 0.84, 1.0)
WINDOW_NICENESS = 10  # once open, the window yields the CPU to the planner
OPEN_TIMEOUT_S = 120.0  # a run that ends before the window opened waits this long to show its end
LAST_FRAME_TIMEOUT_S = 5.0
CLOSE_TIMEOUT_S = 5.0
POLL_S = 0.02  # the simulation's side checks on the window 50 times a second while it waits
MAX_FPS = 10  # the window draws at most this often: each frame costs ~0.1 s of CPU in software OpenGL
IDLE_POLL_S = 0.1  # with nothing moving, the window looks for new poses or a dragged view this often
MOVED = 1e-4  # metres or quaternion units: smaller changes are not sent to the window
POSE_SIZE = 7  # position, quaternion


class GuiMirror:
    """The simulation's side: starts the window's process and hands it poses, never waiting on it."""

    def __init__(self, sim: Any):
        import multiprocessing

        from tmp_idan_cli.world import quiet

        self.sim, p = sim, sim.p
        self.joints = [j for j in range(p.getNumJoints(sim.robot, physicsClientId=sim.client))
                       if p.getJointInfo(sim.robot, j, physicsClientId=sim.client)[2] != p.JOINT_FIXED]
        self.object_ids = list(sim.bodies.objects)
        # spawn, not fork: the parent holds pybullet, OMPL and their threads
        ctx = multiprocessing.get_context("spawn")
        self.poses = ctx.Array("d", len(self.joints) + POSE_SIZE * len(self.object_ids))  # under its lock:
        self.written = ctx.RawValue("q", 0)  # the number of the poses in `poses`
        self.shown = ctx.RawValue("q", 0)  # the number of the poses the window last drew (0: not open)
        self.frames = ctx.RawValue("q", 0)  # frames the window drew
        self.update()
        self.process = ctx.Process(
            target=run_window, name="tmp-idan-gui", daemon=True,
            args=(sim.scene, self.joints, self.object_ids, self.poses, self.written, self.shown, self.frames,
                  quiet.DEBUG))
        # Ctrl-C is the planner's (it stops the run, then closes the window): an ignored SIGINT is
        # inherited through exec, so the window's process never sees one, even while it starts
        main = threading.current_thread() is threading.main_thread()
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN) if main else None
        try:
            self.process.start()
        finally:
            if main:
                signal.signal(signal.SIGINT, previous)
        sim.add_step_hook(MIRROR_EVERY_STEPS, self.update)

    def update(self) -> None:
        p, sim = self.sim.p, self.sim
        values = [s[0] for s in p.getJointStates(sim.robot, self.joints, physicsClientId=sim.client)]
        for oid in self.object_ids:
            pos, orn = p.getBasePositionAndOrientation(sim.bodies.objects[oid], physicsClientId=sim.client)
            values.extend(pos)
            values.extend(orn)
        with self.poses.get_lock():
            self.poses[:] = values
            self.written.value += 1

    def close(self) -> None:
        """Show the final scene (opening the window first if the run was quicker), then close it."""
        self.sim.remove_step_hook(self.update)
        self.update()
        last = self.written.value
        self._wait(lambda: self.shown.value >= last, LAST_FRAME_TIMEOUT_S if self.shown.value else OPEN_TIMEOUT_S)
        # it holds nothing to save, and an orderly exit of PyBullet's GUI client took seconds
        self.process.terminate()
        self.process.join(timeout=CLOSE_TIMEOUT_S)

    def _wait(self, done: Any, timeout: float) -> None:
        deadline = time.monotonic() + timeout
        while not done() and self.process.is_alive() and time.monotonic() < deadline:
            time.sleep(POLL_S / 2)


def run_window(scene: Any, joints: Sequence[int], object_ids: Sequence[str], poses: Any, written: Any, shown: Any,
               frames: Any, debug: bool) -> None:
    """The window's process: open PyBullet's GUI client and draw the latest poses until terminated."""
    from tmp_idan_cli.world import baxter_model as bm
    from tmp_idan_cli.world import quiet
    from tmp_idan_cli.world.scene_builder import build_scene

    signal.signal(signal.SIGINT, signal.SIG_IGN)  # as it started (the planner's Ctrl-C), if started off the main thread
    parent = os.getppid()
    quiet.set_debug(debug)
    if not debug:  # the GUI client talks on fds 1 and 2 all its life (GL context, threads)
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 1)
        os.dup2(devnull, 2)
    p = quiet.import_pybullet()
    client = p.connect(p.GUI)
    # render only when this client is stepped: otherwise the window's render loop spins and takes
    # a core from the physics (execution took 6x longer)
    p.configureDebugVisualizer(p.COV_ENABLE_SINGLE_STEP_RENDERING, 1, physicsClientId=client)
    for flag in (p.COV_ENABLE_RENDERING, p.COV_ENABLE_GUI, p.COV_ENABLE_SHADOWS, p.COV_ENABLE_RGB_BUFFER_PREVIEW,
                 p.COV_ENABLE_DEPTH_BUFFER_PREVIEW, p.COV_ENABLE_SEGMENTATION_MARK_PREVIEW):
        p.configureDebugVisualizer(flag, 0, physicsClientId=client)
    robot = p.loadURDF(str(bm.urdf_path()), useFixedBase=True, flags=p.URDF_IGNORE_VISUAL_SHAPES,
                       physicsClientId=client)
    bodies = build_scene(p, client, scene, dynamic_objects=False, visuals=True)
    # collision shapes, as in the snapshots: the GUI would colour each link at random
    for link in sorted({shape[1] for shape in p.getVisualShapeData(robot, physicsClientId=client)}):
        p.changeVisualShape(robot, link, rgbaColor=ROBOT_RGBA, physicsClientId=client)
    objects = [bodies.objects[oid] for oid in object_ids]
    frame_window(p, client, scene)
    with contextlib.suppress(OSError):  # open at the planner's priority, then yield to it
        os.nice(WINDOW_NICENESS)
    sent: list[Sequence[float] | None] = [None] * len(objects)
    drawn, camera, next_frame = 0, None, 0.0
    while os.getppid() == parent and p.isConnected(client):  # until closed by either side
        now = time.monotonic()
        if now < next_frame:
            time.sleep(next_frame - now)
            continue
        with poses.get_lock():
            number, values = written.value, (poses[:] if written.value != drawn else None)
        if values is None and p.getDebugVisualizerCamera(physicsClientId=client)[2] == camera:
            time.sleep(IDLE_POLL_S)  # nothing moved, and nobody dragged the view with the mouse
            continue
        if values is not None:
            show_poses(p, client, robot, joints, objects, values, sent)
        p.stepSimulation(physicsClientId=client)  # draws one frame (no gravity here: nothing moves)
        drawn, camera, next_frame = number, p.getDebugVisualizerCamera(physicsClientId=client)[2], now + 1 / MAX_FPS
        shown.value = number
        frames.value += 1
    os._exit(0)  # no disconnect: shutting the GUI client's threads down took seconds


def show_poses(p: Any, client: int, robot: int, joints: Sequence[int], objects: Sequence[int],
               values: Sequence[float], sent: list[Sequence[float] | None]) -> None:
    """Pose the window's bodies: the joints in one call, then only the objects that moved."""
    n = len(joints)
    p.resetJointStatesMultiDof(robot, list(joints), [[v] for v in values[:n]], physicsClientId=client)
    for i, body in enumerate(objects):
        at = n + POSE_SIZE * i
        pose, last = values[at:at + POSE_SIZE], sent[i]
        if last is not None and max(abs(a - b) for a, b in zip(pose, last)) <= MOVED:
            continue
        p.resetBasePositionAndOrientation(body, pose[:3], pose[3:], physicsClientId=client)
        sent[i] = pose


def frame_window(p: Any, client: int, scene: Any) -> None:
    """Point the window's camera like the snapshots' perspective view, then start rendering."""
    camera = perspective_camera(scene)
    dx, dy, dz = (e - t for e, t in zip(camera.eye, camera.target))
    distance = math.sqrt(dx * dx + dy * dy + dz * dz)
    # pybullet's camera orbits its target: yaw 0 looks along +y, pitch < 0 looks down
    yaw = math.degrees(math.atan2(dy, dx)) + 90.0
    pitch = -math.degrees(math.asin(dz / distance))
    p.resetDebugVisualizerCamera(distance * 0.45,  # the window's field of view is wider than ours
                                yaw, pitch, camera.target, physicsClientId=client)
    p.configureDebugVisualizer(p.COV_ENABLE_RENDERING, 1, physicsClientId=client)
