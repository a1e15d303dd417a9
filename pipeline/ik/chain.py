"""Compiled kinematics of a serial chain read from a Pinocchio model (URDF robots in the IK loop).

The chain is what Pinocchio loaded from the URDF: joint i sits at the fixed placement
``model.jointPlacements[i]`` in joint i−1 and turns about / slides along a fixed axis of its own
frame (Pinocchio RX/RY/RZ/PX/PY/PZ joints); link frame i is placed on joint i as in the model.
:func:`chain_arrays` extracts these arrays once; :func:`chain_frames` and
:func:`chain_point_jacobian` are the compiled forward kinematics and point Jacobians, checked
against Pinocchio in the tests.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..robot.dh_numba import joint_column, rigid_mul, transform_point
from ..robot.model import RobotModel

_AXES = {"RX": (0, "R"), "RY": (1, "R"), "RZ": (2, "R"), "PX": (0, "P"), "PY": (1, "P"),
         "PZ": (2, "P")}


def chain_arrays(robot: RobotModel) -> tuple | None:
    """(placements (n, 4, 4), axes (n, 3), prismatic (n,), frame_placements (n+1, 4, 4)) of
    ``robot``'s Pinocchio model, or None when the model is not a plain serial chain of
    axis-aligned 1-DOF joints (then the Pinocchio path is used)."""
    model = robot.pin_model
    n = robot.n
    if model.njoints != n + 1 or any(model.parents[i] != i - 1 for i in range(1, n + 1)):
        return None
    placements = np.empty((n, 4, 4))
    axes = np.zeros((n, 3))
    prismatic = np.zeros(n, np.bool_)
    for i in range(n):
        short = model.joints[i + 1].shortname().removeprefix("JointModel")
        if short not in _AXES:
            return None
        k, kind = _AXES[short]
        axes[i, k] = 1.0
        prismatic[i] = kind == "P"
        placements[i] = model.jointPlacements[i + 1].homogeneous
    fplace = np.empty((n + 1, 4, 4))
    for i, fid in enumerate(robot.link_frame_ids):
        frame = model.frames[fid]
        if frame.parentJoint != i:
            return None
        fplace[i] = frame.placement.homogeneous
    return placements, axes, prismatic, fplace


@njit(cache=True)
def _joint_motion(axis, prismatic, q, M):
    """The 4×4 motion of one joint into ``M``: rotation by q about ``axis`` or translation
    q·axis."""
    x, y, z = axis[0], axis[1], axis[2]
    if prismatic:
        M[0, 0], M[0, 1], M[0, 2], M[0, 3] = 1.0, 0.0, 0.0, q * x
        M[1, 0], M[1, 1], M[1, 2], M[1, 3] = 0.0, 1.0, 0.0, q * y
        M[2, 0], M[2, 1], M[2, 2], M[2, 3] = 0.0, 0.0, 1.0, q * z
    else:
        c, s = np.cos(q), np.sin(q)
        C = 1.0 - c
        M[0, 0], M[0, 1], M[0, 2], M[0, 3] = c + x * x * C, x * y * C - z * s, x * z * C + y * s, 0.0
        M[1, 0], M[1, 1], M[1, 2], M[1, 3] = y * x * C + z * s, c + y * y * C, y * z * C - x * s, 0.0
        M[2, 0], M[2, 1], M[2, 2], M[2, 3] = z * x * C - y * s, z * y * C + x * s, c + z * z * C, 0.0
    M[3, 0], M[3, 1], M[3, 2], M[3, 3] = 0.0, 0.0, 0.0, 1.0


@njit(cache=True)
def chain_frames(placements, axes, prismatic, fplace, q):
    """World poses of the joints (n, 4, 4) and of the links 0…n (n+1, 4, 4) at q (n,)."""
    n = q.shape[0]
    joints = np.empty((n, 4, 4))
    links = np.empty((n + 1, 4, 4))
    links[0] = fplace[0]
    placed = np.empty((4, 4))
    motion = np.empty((4, 4))
    for i in range(n):
        if i == 0:
            placed[:] = placements[0]
        else:
            rigid_mul(joints[i - 1], placements[i], placed)
        _joint_motion(axes[i], prismatic[i], q[i], motion)
        rigid_mul(placed, motion, joints[i])
        rigid_mul(joints[i], fplace[i + 1], links[i + 1])
    return joints, links


@njit(cache=True)
def chain_point_jacobian(joints, axes, prismatic, links, link, point, n_rows):
    """Position (3,) and Jacobian (n_rows, n) ([v; ω] rows) of ``point`` (3,) fixed in link
    ``link`` (0…n)."""
    n = prismatic.shape[0]
    p = transform_point(links[link], point)
    jac = np.zeros((n_rows, n))
    for j in range(min(link, n)):
        A = joints[j]
        w = axes[j]
        joint_column(jac, j, prismatic[j], A[0, 0] * w[0] + A[0, 1] * w[1] + A[0, 2] * w[2],
                     A[1, 0] * w[0] + A[1, 1] * w[1] + A[1, 2] * w[2],
                     A[2, 0] * w[0] + A[2, 1] * w[1] + A[2, 2] * w[2], A[0, 3], A[1, 3], A[2, 3], p)
    return p, jac
