"""World backend: small rigid-transform helpers (quaternions x, y, z, w) shared by grasps and placements."""

from __future__ import annotations

import math
from typing import Sequence

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]
Pose = tuple[Vec3, Quat]


def quat_from_axes(x: Sequence[float], y: Sequence[float], z: Sequence[float]) -> Quat:
    """The rotation whose columns are the orthonormal axes x, y, z (Shepperd's method)."""
    m00, m10, m20 = x
    m01, m11, m21 = y
    m02, m12, m22 = z
    tr = m00 + m11 + m22
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        return ((m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s, 0.25 * s)
    if m00 > m11 and m00 > m22:
        s = math.sqrt(1.0 + m00 - m11 - m22) * 2
        return (0.25 * s, (m01 + m10) / s, (m02 + m20) / s, (m21 - m12) / s)
    if m11 > m22:
        s = math.sqrt(1.0 + m11 - m00 - m22) * 2
        return ((m01 + m10) / s, 0.25 * s, (m12 + m21) / s, (m02 - m20) / s)
    s = math.sqrt(1.0 + m22 - m00 - m11) * 2
    return ((m02 + m20) / s, (m12 + m21) / s, 0.25 * s, (m10 - m01) / s)


def rotate(q: Quat, v: Sequence[float]) -> Vec3:
    x, y, z, w = q
    vx, vy, vz = v
    # v' = v + 2w(u x v) + 2u x (u x v), u = (x, y, z)
    cx, cy, cz = y * vz - z * vy, z * vx - x * vz, x * vy - y * vx
    dx, dy, dz = y * cz - z * cy, z * cx - x * cz, x * cy - y * cx
    return (vx + 2 * (w * cx + dx), vy + 2 * (w * cy + dy), vz + 2 * (w * cz + dz))


def quat_mul(a: Quat, b: Quat) -> Quat:
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz)


def quat_inv(q: Quat) -> Quat:
    return (-q[0], -q[1], -q[2], q[3])


def yaw_quat(yaw: float) -> Quat:
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def compose(a: Pose, b: Pose) -> Pose:
    """a * b: the pose b expressed in a's frame, taken to the world."""
    p = rotate(a[1], b[0])
    return ((a[0][0] + p[0], a[0][1] + p[1], a[0][2] + p[2]), quat_mul(a[1], b[1]))


def invert(a: Pose) -> Pose:
    qi = quat_inv(a[1])
    p = rotate(qi, a[0])
    return ((-p[0], -p[1], -p[2]), qi)


def offset(pose: Pose, d: Sequence[float]) -> Pose:
    """The pose translated by world vector d."""
    return ((pose[0][0] + d[0], pose[0][1] + d[1], pose[0][2] + d[2]), pose[1])


def axis(q: Quat, i: int) -> Vec3:
    return rotate(q, [1.0 if k == i else 0.0 for k in range(3)])
