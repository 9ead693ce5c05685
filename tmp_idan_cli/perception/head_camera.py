"""Scene perception: Baxter's head RGB-D camera, rendered headless by PyBullet's tiny renderer.

The camera sits at the URDF's ``head_camera_link``, the head panned (within ``head_pan``'s
limits) towards the table.  The URDF tilts that link only 10° below the horizon, which frames
the wall behind the table; the camera here is tilted further down so that its optical axis meets
the centre of the table's top, as Baxter's head would nod to watch its workspace.  The
intrinsics are fixed (640×260 pixels, 71° × 33°): the default table fills the image; the storage
and goal pads beside the arms are out of it.

Rendering happens in a camera-only physics client holding the table's top and the objects, whose
poses are copied from the simulation before every picture (no ground, pads or table stand: they
cost two thirds of the render time and are never measured).  The robot is not rendered: its
meshes would cost about 0.2 s a picture, and the arms rest beside the table between actions (on a
real robot they would occlude part of it; here they never do).  Objects held in a gripper are not
rendered either.  ``segmentation`` is PyBullet's mask of body ids: it stands in for a learned
object detector (instance and class); everything metric comes from the depth image.

``look`` points the same renderer from elsewhere: the wrist cameras under a shelf board
(``hand_views.py``) use it with their own link's pose and a wider lens.
"""

from __future__ import annotations

import contextlib
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from tmp_idan_cli.robot import baxter
from tmp_idan_cli.schema.scenario import Scene
from tmp_idan_cli.world.quiet import import_pybullet, quiet
from tmp_idan_cli.world.scene_builder import TABLE_RGBA, build_scene

if TYPE_CHECKING:
    import numpy as np

    from tmp_idan_cli.world.simulation import Simulation

# 640 columns over a 71° horizontal field of view; 260 rows (33° vertically) hold the table top and
# objects up to 0.2 m tall: the rows above and below showed only the wall and the table's front.
WIDTH, HEIGHT = 640, 260
FOCAL_PIXELS = 449.2
NEAR, FAR = 0.2, 2.5  # m: the depth buffer's clipping planes, the camera's range
TABLE_SLAB = 0.02  # m: the table's top, all of the table the camera client holds
PARKED = (0.0, 0.0, -30.0)  # where an object that must not be rendered waits, far below the floor


def _keep_what_the_camera_measures(p: Any, client: int, bodies: Any, scene: Scene) -> None:
    """The ground, the pads and the table's stand are never measured and cost most of the render
    time: the table becomes its top, a 2 cm slab; any other fixture (an occluder) stays."""
    for body in (bodies.ground, bodies.storage, bodies.goal, bodies.table):
        p.removeBody(body, physicsClientId=client)
    table = scene.table
    half = [table.size[0] / 2, table.size[1] / 2, TABLE_SLAB / 2]
    visual = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=TABLE_RGBA, physicsClientId=client)
    bodies.table = p.createMultiBody(0, -1, visual, [table.center[0], table.center[1], table.height - TABLE_SLAB / 2],
                                     physicsClientId=client)


def _panned_eye(eye: np.ndarray, axis: np.ndarray, aim: tuple[float, float, float],
                limit: float) -> tuple[np.ndarray, float]:
    """The camera's position with the head panned towards ``aim`` (within the joint's limit)."""
    import numpy as np

    pan = max(-limit, min(limit, math.atan2(aim[1] - axis[1], aim[0] - axis[0])))
    c, s = math.cos(pan), math.sin(pan)
    dx, dy = eye[0] - axis[0], eye[1] - axis[1]
    return np.array([axis[0] + c * dx - s * dy, axis[1] + s * dx + c * dy, eye[2]]), pan


def _limited_aim(eye: np.ndarray, aim: tuple[float, float, float], pan: float) -> tuple[float, float, float]:
    """Where the axis points: at ``aim`` if the pan reaches it, else as far down the pan's heading."""
    distance = math.hypot(aim[0] - eye[0], aim[1] - eye[1])
    return (eye[0] + distance * math.cos(pan), eye[1] + distance * math.sin(pan), aim[2])


@dataclass(frozen=True)
class Frame:
    """One RGB-D picture: metric depth along the optical axis and the detector's instance mask."""

    rgb: np.ndarray  # H×W×3 uint8
    depth: np.ndarray  # H×W float64, metres along the optical axis (seeded noise included)
    segmentation: np.ndarray  # H×W int: body id of the camera client, -1 for nothing


class HeadCamera:
    """Renders the simulated scene from the head camera; ``rays`` back-project pixels to the base frame."""

    def __init__(self, sim: Simulation, scene: Scene, *, depth_noise: float = 0.0, seed: int = 0):
        import numpy as np

        self.np = np
        self.p = p = import_pybullet()
        link = sim.ix.link_index[baxter.HEAD_CAMERA_LINK]
        state = p.getLinkState(sim.robot, link, computeForwardKinematics=True, physicsClientId=sim.client)
        axis = p.getLinkState(sim.robot, sim.ix.link_index[baxter.HEAD_PAN_LINK], physicsClientId=sim.client)[4]
        aim = (scene.table.center[0], scene.table.center[1], scene.table.height)
        self.eye, self.pan = _panned_eye(np.array(state[4], dtype=float), np.array(axis, dtype=float), aim,
                                         sim.ix.upper[sim.ix.joint_index[baxter.HEAD_PAN_JOINT]])
        with quiet():
            self.client = p.connect(p.DIRECT)
        try:
            self.bodies = build_scene(p, self.client, scene, dynamic_objects=False, visuals=True)
            _keep_what_the_camera_measures(p, self.client, self.bodies, scene)
        except BaseException:
            self.close()
            raise
        self.object_of_body = {b: oid for oid, b in self.bodies.objects.items()}
        self.depth_noise = depth_noise
        self.rng = np.random.default_rng(seed)
        # True while the camera looks from a wrist, nearly horizontally: ``measure`` then fits the
        # footprints to the objects' sides (their top faces are seen edge-on).
        self.side_view = False
        self.aim = _limited_aim(self.eye, aim, self.pan)
        self.look(self.eye, self.aim, (math.cos(self.pan), math.sin(self.pan), 0.0))

    def look(self, eye: Any, aim: Any, up: Any, rows: int = HEIGHT, focal: float = FOCAL_PIXELS) -> None:
        """Point the camera: from ``eye`` towards ``aim``, ``up`` upwards in the image; ``rows`` tall
        and 640 columns wide, ``focal`` pixels from the lens (the head's by default)."""
        np, p = self.np, self.p
        self.eye = np.asarray(eye, dtype=float)
        self.rows = rows
        fov = math.degrees(2 * math.atan(rows / 2 / focal))
        self.view = p.computeViewMatrix(self.eye.tolist(), list(aim), list(up), physicsClientId=self.client)
        self.projection = p.computeProjectionMatrixFOV(fov, WIDTH / rows, NEAR, FAR, physicsClientId=self.client)
        self.view_matrix = np.array(self.view, dtype=float).reshape(4, 4).T  # world → camera (OpenGL)
        self.projection_matrix = np.array(self.projection, dtype=float).reshape(4, 4).T
        self.rays = self._pixel_rays()

    def close(self) -> None:
        with contextlib.suppress(Exception):
            self.p.disconnect(physicsClientId=self.client)

    def _pixel_rays(self) -> np.ndarray:
        """H×W×3 directions in the base frame, scaled so that one unit of depth is one metre along the axis."""
        np = self.np
        # Where the tiny renderer samples a pixel, measured: at 0 of a column and 0.8 of a row, the
        # fitted centres on clutter-64 have no bias left (half a pixel off is a 0.9 mm bias).
        u = np.arange(WIDTH) / WIDTH * 2 - 1
        v = 1 - (np.arange(self.rows) + 0.8) / self.rows * 2
        x = u[None, :] / self.projection_matrix[0, 0]
        y = v[:, None] / self.projection_matrix[1, 1]
        cam = np.stack(np.broadcast_arrays(x, y, -np.ones((self.rows, WIDTH))), axis=-1)
        rotation = self.view_matrix[:3, :3].T  # camera → world
        return cam @ rotation.T

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Pixel column, row and axial depth of base-frame points (N×3)."""
        np = self.np
        homogeneous = np.c_[points, np.ones(len(points))]
        cam = homogeneous @ self.view_matrix.T
        clip = cam @ self.projection_matrix.T
        ndc = clip[:, :2] / clip[:, 3:4]
        col = ((ndc[:, 0] + 1) / 2 * WIDTH).astype(int)
        row = ((1 - ndc[:, 1]) / 2 * self.rows).astype(int)
        return col, row, -cam[:, 2]

    def mirror(self, sim: Simulation, hidden: set[str]) -> None:
        """Copy every object's pose from the simulation; ``hidden`` ones (in a gripper) are parked."""
        p, c = self.p, self.client
        for oid, body in self.bodies.objects.items():
            if oid in hidden:
                p.resetBasePositionAndOrientation(body, PARKED, (0, 0, 0, 1), physicsClientId=c)
            else:
                pos, orn = sim.object_pose(oid)
                p.resetBasePositionAndOrientation(body, pos, orn, physicsClientId=c)

    def capture(self) -> Frame:
        np, p = self.np, self.p
        rows = self.rows
        _, _, rgba, buffer, seg = p.getCameraImage(WIDTH, rows, self.view, self.projection,
                                                   renderer=p.ER_TINY_RENDERER, physicsClientId=self.client)
        d = np.asarray(buffer, dtype=float).reshape(rows, WIDTH)
        depth = FAR * NEAR / (FAR - (FAR - NEAR) * d)  # the non-linear OpenGL buffer, linearized
        if self.depth_noise > 0:
            depth = depth + self.rng.normal(0.0, self.depth_noise, depth.shape)
        rgb = np.asarray(rgba, dtype=np.uint8).reshape(rows, WIDTH, 4)[:, :, :3]
        return Frame(rgb, depth, np.asarray(seg, dtype=np.int64).reshape(rows, WIDTH))

    def points(self, frame: Frame, mask: Any) -> np.ndarray:
        """The base-frame points of the masked pixels (N×3): the point cloud, back-projected."""
        return self.eye + self.rays[mask] * frame.depth[mask][:, None]

    def on_plane(self, mask: Any, z: float) -> np.ndarray:
        """Where the masked pixels' rays meet the horizontal plane at height ``z`` (N×2)."""
        rays = self.rays[mask]
        t = (z - self.eye[2]) / rays[:, 2]
        return self.eye[:2] + rays[:, :2] * t[:, None]
