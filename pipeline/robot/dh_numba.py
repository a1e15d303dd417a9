"""Compiled DH forward kinematics and point Jacobians for the IK hot loop (numba).

Same conventions as :mod:`pipeline.robot.dh` (standard and modified/Craig); checked against the
Pinocchio model of :mod:`pipeline.robot.kinematics` in the tests. The table is passed as plain
arrays (:class:`~pipeline.robot.model.DHArrays`, see :func:`dh_arrays`) so that other ``@njit`` code can call these functions directly.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .model import DHArrays, RobotModel


def dh_arrays(robot: RobotModel) -> DHArrays:
    """The DH table of ``robot`` for the compiled functions (made with the model).

    Returns:
        (modified, table (n, 4) with columns α, a, d, θ (rad, m), prismatic (n,) bool,
        base (4, 4)).
    """
    if robot.dh_arrays is None:
        raise ValueError(f"robot {robot.name!r} has no DH table (URDF robots use Pinocchio)")
    return robot.dh_arrays


@njit(cache=True)
def rigid_mul(A, B, out):
    """out = A·B for rigid 4×4 transforms (last row 0 0 0 1); ``out`` must not alias A or B
    (no BLAS call: cheaper than ``@`` on 4×4 arrays in compiled code)."""
    for i in range(3):
        for j in range(4):
            out[i, j] = A[i, 0] * B[0, j] + A[i, 1] * B[1, j] + A[i, 2] * B[2, j]
        out[i, 3] += A[i, 3]
    out[3, 0] = 0.0
    out[3, 1] = 0.0
    out[3, 2] = 0.0
    out[3, 3] = 1.0


@njit(cache=True)
def _row_transform(modified, alpha, a, d, theta, out):
    """The 4×4 transform of one DH row into ``out``."""
    ct, st = np.cos(theta), np.sin(theta)
    ca, sa = np.cos(alpha), np.sin(alpha)
    if modified:  # Rx(α)·Tx(a)·Rz(θ)·Tz(d)
        out[0, 0], out[0, 1], out[0, 2], out[0, 3] = ct, -st, 0.0, a
        out[1, 0], out[1, 1], out[1, 2], out[1, 3] = st * ca, ct * ca, -sa, -sa * d
        out[2, 0], out[2, 1], out[2, 2], out[2, 3] = st * sa, ct * sa, ca, ca * d
    else:  # Rz(θ)·Tz(d)·Tx(a)·Rx(α)
        out[0, 0], out[0, 1], out[0, 2], out[0, 3] = ct, -st * ca, st * sa, a * ct
        out[1, 0], out[1, 1], out[1, 2], out[1, 3] = st, ct * ca, -ct * sa, a * st
        out[2, 0], out[2, 1], out[2, 2], out[2, 3] = 0.0, sa, ca, d
    out[3, 0], out[3, 1], out[3, 2], out[3, 3] = 0.0, 0.0, 0.0, 1.0


@njit(cache=True)
def dh_frames(modified, table, prismatic, base, q):
    """World poses (n+1, 4, 4) of links 0…n at ``q`` (n,) (rad / m)."""
    n = table.shape[0]
    frames = np.empty((n + 1, 4, 4))
    frames[0] = base
    row = np.empty((4, 4))
    for i in range(n):
        theta = table[i, 3]
        d = table[i, 2]
        if prismatic[i]:
            d += q[i]
        else:
            theta += q[i]
        _row_transform(modified, table[i, 0], table[i, 1], d, theta, row)
        rigid_mul(frames[i], row, frames[i + 1])
    return frames


@njit(cache=True)
def transform_point(T, point):
    """T·point (3,) for a 4×4 transform T and a point (3,)."""
    p = np.empty(3)
    for i in range(3):
        p[i] = T[i, 0] * point[0] + T[i, 1] * point[1] + T[i, 2] * point[2] + T[i, 3]
    return p


@njit(cache=True)
def joint_column(jac, j, prismatic, wx, wy, wz, ox, oy, oz, p):
    """Column j of the point Jacobian ``jac`` (3 or 6 rows [v; ω]) at point p (3,) of a joint
    with unit axis w and a point o on it (world): w for a prismatic joint, w × (p − o) and w
    for a revolute one."""
    if prismatic:
        jac[0, j], jac[1, j], jac[2, j] = wx, wy, wz
        return
    rx, ry, rz = p[0] - ox, p[1] - oy, p[2] - oz
    jac[0, j] = wy * rz - wz * ry
    jac[1, j] = wz * rx - wx * rz
    jac[2, j] = wx * ry - wy * rx
    if jac.shape[0] == 6:
        jac[3, j], jac[4, j], jac[5, j] = wx, wy, wz


@njit(cache=True)
def frames_point_jacobian(frames, modified, prismatic, link, point, n_rows):
    """Position (3,) and Jacobian (n_rows, n) of ``point`` (3,) fixed in link ``link`` (0…n).

    ``n_rows`` is 3 (linear velocity rows only) or 6 (rows [v; ω]). Joint j (0-based) moves
    along/about z of frame j (standard) or frame j+1 (modified).
    """
    n = prismatic.shape[0]
    p = transform_point(frames[link], point)
    jac = np.zeros((n_rows, n))
    for j in range(min(link, n)):
        A = frames[j + 1] if modified else frames[j]
        joint_column(jac, j, prismatic[j], A[0, 2], A[1, 2], A[2, 2], A[0, 3], A[1, 3], A[2, 3], p)
    return p, jac


@njit(cache=True)
def dh_tool_pose_jacobian(modified, table, prismatic, base, tool, q):
    """Tool pose (4, 4) and its geometric Jacobian (6, n), rows [v; ω] in world axes."""
    frames = dh_frames(modified, table, prismatic, base, q)
    n = table.shape[0]
    T = np.empty((4, 4))
    rigid_mul(frames[n], tool, T)
    _, jac = frames_point_jacobian(frames, modified, prismatic, n, tool[:3, 3].copy(),
                                   np.int64(6))  # int64, not a literal: one compiled copy
    return T, jac
