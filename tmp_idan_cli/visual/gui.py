"""Visual output: the ``--gui`` window, a mirror of the headless simulation framed on table and arms.

In a PyBullet GUI client every API call waits on the window's render loop: a run that takes 3 s
headless took 122 s with the physics in the window (measured under Xvfb).  So the physics stays in
its DIRECT client and the window is a second client that only displays Baxter (collision shapes,
as the snapshots draw it: its meshes take 7 s more to load into the window) and the scene, posed from the simulation every ``MIRROR_EVERY_STEPS`` physics steps (the joints in
one call, then only the objects that moved).  The camera looks like the snapshots' perspective
view, and the side panels (RGB, depth, segmentation previews) and shadows are switched off.
"""

from __future__ import annotations

import contextlib
import math
from typing import Any

from tmp_idan_cli.visual.camera import perspective_camera

MIRROR_EVERY_STEPS = 24  # 10 frames per simulated second
ROBOT_RGBA = (0.82, 0.82, 0.84, 1.0)
MOVED = 1e-4  # metres or quaternion units: smaller changes are not sent to the window


class GuiMirror:
    def __init__(self, sim: Any):
        from tmp_idan_cli.world import baxter_model as bm
        from tmp_idan_cli.world.quiet import quiet
        from tmp_idan_cli.world.scene_builder import build_scene

        self.sim, p = sim, sim.p
        with quiet():
            self.client = p.connect(p.GUI)
            # render only when this client is stepped (once per update): otherwise the window's
            # render loop spins and takes a core from the physics (execution took 6x longer)
            p.configureDebugVisualizer(p.COV_ENABLE_SINGLE_STEP_RENDERING, 1, physicsClientId=self.client)
            for flag in (p.COV_ENABLE_RENDERING, p.COV_ENABLE_GUI, p.COV_ENABLE_SHADOWS,
                         p.COV_ENABLE_RGB_BUFFER_PREVIEW, p.COV_ENABLE_DEPTH_BUFFER_PREVIEW,
                         p.COV_ENABLE_SEGMENTATION_MARK_PREVIEW):
                p.configureDebugVisualizer(flag, 0, physicsClientId=self.client)
            self.robot = p.loadURDF(str(bm.urdf_path()), useFixedBase=True, flags=p.URDF_IGNORE_VISUAL_SHAPES,
                                    physicsClientId=self.client)
            self.bodies = build_scene(p, self.client, sim.scene, dynamic_objects=False, visuals=True)
            # collision shapes, as in the snapshots: the GUI would colour each link at random
            for link in range(-1, p.getNumJoints(self.robot, physicsClientId=self.client)):
                p.changeVisualShape(self.robot, link, rgbaColor=ROBOT_RGBA, physicsClientId=self.client)
        self.joints = [j for j in range(p.getNumJoints(sim.robot, physicsClientId=sim.client))
                       if p.getJointInfo(sim.robot, j, physicsClientId=sim.client)[2] != p.JOINT_FIXED]
        self.shown: dict[str, tuple[float, ...]] = {}
        frame_window(p, self.client, sim.scene)
        self.update()
        sim.add_step_hook(MIRROR_EVERY_STEPS, self.update)

    def update(self) -> None:
        p, sim = self.sim.p, self.sim
        states = p.getJointStates(sim.robot, self.joints, physicsClientId=sim.client)
        p.resetJointStatesMultiDof(self.robot, self.joints, [[s[0]] for s in states], physicsClientId=self.client)
        for oid, body in sim.bodies.objects.items():
            pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=sim.client)
            pose = (*pos, *orn)
            last = self.shown.get(oid)
            if last is None or max(abs(a - b) for a, b in zip(pose, last)) > MOVED:
                p.resetBasePositionAndOrientation(self.bodies.objects[oid], pos, orn, physicsClientId=self.client)
                self.shown[oid] = pose
        p.stepSimulation(physicsClientId=self.client)  # draws one frame (no gravity here: nothing moves)

    def close(self) -> None:
        self.sim.remove_step_hook(self.update)
        with contextlib.suppress(Exception):
            self.sim.p.disconnect(physicsClientId=self.client)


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
