"""World backend: a simplified arm for the broad phase: spheres covering its links, placed in numpy.

The kinematic chain is read from the loaded URDF through PyBullet (each link's frame relative to
its parent's with the arm's joints at zero, and its joint axis), so forward kinematics of many
configurations at once is a few matrix products. Every collision shape of a link that moves with
the arm (and of a carried object) is boxed in its own frame (a mesh by its vertices) and the box is
covered by spheres: the spheres hold the exact geometry, so "no sphere touches anything" implies
"the exact model sees no contact"; the converse is left to the exact model.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np

GEOM_BOX, GEOM_MESH = 3, 5
SEGMENT_FRACTION = 0.5  # a sphere spans at most this share of the box's smaller cross dimension...
MIN_PIECE = 0.02  # ...but no less than 2 cm: thin finger plates would need dozens of tiny spheres


def _matrix(p: Any, pos: Sequence[float], orn: Sequence[float]) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3] = np.array(p.getMatrixFromQuaternion(orn)).reshape(3, 3)
    m[:3, 3] = pos
    return m


def box_spheres(lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Spheres (centres, radii) whose union holds the box [lo, hi]: slices along its longest side."""
    size = hi - lo
    axis = int(np.argmax(size))
    cross = np.delete(size, axis)
    piece = max(SEGMENT_FRACTION * float(cross.min()), MIN_PIECE)
    n = max(1, int(np.ceil(size[axis] / piece)))
    step = size[axis] / n
    centres = np.tile((lo + hi) / 2, (n, 1))
    centres[:, axis] = lo[axis] + step * (np.arange(n) + 0.5)
    half = size / 2
    half[axis] = step / 2
    return centres, np.full(n, float(np.linalg.norm(half)))


def shape_spheres(p: Any, client: int, body: int, link: int) -> tuple[np.ndarray, np.ndarray]:
    """Covering spheres of all collision shapes of one link, in its centre-of-mass frame."""
    centres, radii = [np.zeros((0, 3))], [np.zeros(0)]
    for k, shape in enumerate(p.getCollisionShapeData(body, link, physicsClientId=client)):
        geom, dims, local_pos, local_orn = shape[2], shape[3], shape[5], shape[6]
        if geom == GEOM_BOX:
            frame = _matrix(p, local_pos, local_orn)
            half = np.array(dims) / 2
        else:  # meshes, cylinders, spheres...: pybullet's own vertices, already in the COM frame
            _, vertices = p.getMeshData(body, link, collisionShapeIndex=k, physicsClientId=client)
            v = np.asarray(vertices, dtype=float).reshape(-1, 3)
            if len(v) == 0:
                raise ValueError(f"no vertices for shape {k} of body {body} link {link} (geometry {geom})")
            frame = np.eye(4)
            frame[:3, 3] = (v.min(0) + v.max(0)) / 2
            half = (v.max(0) - v.min(0)) / 2
        c, r = box_spheres(-half, half)
        centres.append(c @ frame[:3, :3].T + frame[:3, 3])
        radii.append(r)
    return np.concatenate(centres), np.concatenate(radii)


def rotations(axis: np.ndarray, angles: np.ndarray) -> np.ndarray:
    """(N, 3, 3) rotations about the unit ``axis`` by ``angles`` (Rodrigues)."""
    x, y, z = axis
    k = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    s, c = np.sin(angles)[:, None, None], np.cos(angles)[:, None, None]
    return np.eye(3) + s * k + (1 - c) * (k @ k)


@dataclass
class _Link:
    index: int
    parent: int  # index into the model's links, -1: the fixed root frame
    offset: np.ndarray  # 4x4: this link's frame in its parent's, with the arm joints at zero
    axis: np.ndarray | None  # the revolute joint's axis in this link's frame, None: fixed here
    slot: int  # which planned joint drives it (-1: none)


class ArmSpheres:
    """Spheres on the links the arm's joints move, as world positions for a batch of configurations.

    ``owner[s]`` is the PyBullet link index (or ``HELD`` for a carried object) of sphere ``s``.
    Built from the world's current state: the other joints (fingers) keep their present values.
    """

    HELD = -2

    def __init__(self, p: Any, client: int, robot: int, arm_joints: Sequence[int],
                 held: tuple[int, np.ndarray, int] | None = None):
        moving = _descendants(p, client, robot, arm_joints[0])
        saved = [s[0] for s in p.getJointStates(robot, list(arm_joints), physicsClientId=client)]
        p.resetJointStatesMultiDof(robot, list(arm_joints), [[0.0]] * len(arm_joints), physicsClientId=client)
        try:
            frames = {j: _link_frame(p, client, robot, j) for j in moving}
            root = p.getJointInfo(robot, arm_joints[0], physicsClientId=client)[16]
            root_frame = _link_frame(p, client, robot, root) if root >= 0 else np.eye(4)
        finally:
            p.resetJointStatesMultiDof(robot, list(arm_joints), [[v] for v in saved], physicsClientId=client)
        self.root = root_frame
        self.links: list[_Link] = []
        position = {}
        centres, radii, owner, carrier = [], [], [], []
        for j in moving:  # pybullet numbers a parent before its children
            info = p.getJointInfo(robot, j, physicsClientId=client)
            parent = info[16]
            parent_frame = frames[parent] if parent in frames else root_frame
            offset = np.linalg.inv(parent_frame) @ frames[j]
            slot = list(arm_joints).index(j) if j in arm_joints else -1
            axis = np.array(info[13], dtype=float) if slot >= 0 else None
            position[j] = len(self.links)
            self.links.append(_Link(j, position.get(parent, -1), offset, axis, slot))
            c, r = shape_spheres(p, client, robot, j)
            if len(r):
                inertial = _matrix(p, *p.getLinkState(robot, j, physicsClientId=client)[2:4])
                centres.append(c @ inertial[:3, :3].T + inertial[:3, 3])
                radii.append(r)
                owner += [j] * len(r)
                carrier += [position[j]] * len(r)
        if held is not None:
            body, grip_to_object, grip_link = held
            c, r = shape_spheres(p, client, body, -1)
            centres.append(c @ grip_to_object[:3, :3].T + grip_to_object[:3, 3])
            radii.append(r)
            owner += [self.HELD] * len(r)
            carrier += [position[grip_link]] * len(r)
        self.local = np.concatenate(centres)  # (S, 3) in the carrying link's frame
        self.radii = np.concatenate(radii)
        self.owner = np.array(owner)
        self.carrier = np.array(carrier)
        self.moving_links = frozenset(moving)
        self._groups = [(k, np.flatnonzero(self.carrier == k)) for k in sorted(set(carrier))]

    def frames(self, qs: np.ndarray) -> np.ndarray:
        """(L, N, 4, 4) world frames of the moving links (``links`` order) at the configurations."""
        n = len(qs)
        frames = np.empty((len(self.links), n, 4, 4))
        for k, link in enumerate(self.links):
            parent = np.broadcast_to(self.root, (n, 4, 4)) if link.parent < 0 else frames[link.parent]
            f = parent @ link.offset
            if link.axis is not None:
                f = f.copy()
                f[:, :3, :3] = f[:, :3, :3] @ rotations(link.axis, qs[:, link.slot])
            frames[k] = f
        return frames

    def centres(self, qs: np.ndarray) -> np.ndarray:
        """(N, S, 3) sphere centres for the (N, 7) configurations ``qs``."""
        frames = self.frames(qs)
        out = np.empty((len(qs), len(self.radii), 3))
        for k, index in self._groups:
            f = frames[k]
            out[:, index] = np.matmul(self.local[index], f[:, :3, :3].transpose(0, 2, 1)) + f[:, None, :3, 3]
        return out


def _link_frame(p: Any, client: int, robot: int, link: int) -> np.ndarray:
    s = p.getLinkState(robot, link, computeForwardKinematics=True, physicsClientId=client)
    return _matrix(p, s[4], s[5])


def _descendants(p: Any, client: int, robot: int, first: int) -> list[int]:
    """The link ``first`` and every link below it, in index order."""
    out = {first}
    for j in range(first + 1, p.getNumJoints(robot, physicsClientId=client)):
        if p.getJointInfo(robot, j, physicsClientId=client)[16] in out:
            out.add(j)
    return sorted(out)
