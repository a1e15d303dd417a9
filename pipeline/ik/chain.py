"""Compiled kinematics of a serial chain read from a Pinocchio model (URDF robots in the IK loop).

The chain is what Pinocchio loaded from the URDF: joint i sits at the fixed placement
``model.jointPlacements[i]`` in joint i−1 and turns about / slides along a fixed unit axis of its
own frame — any 1-DOF revolute or prismatic joint: RX/RY/RZ/PX/PY/PZ, RevoluteUnaligned and
PrismaticUnaligned (axes such as (0, −1, 0) or (0.6, 0, 0.8)); continuous joints are loaded as
revolute ones without limits by :mod:`pipeline.robot.urdf`, fixed joints are folded into the
placements by Pinocchio. The axis is read from the joint's motion subspace S = [v; ω] (constant
for these joints). Link frame i is placed on joint i as in the model.
:func:`chain_arrays` extracts these arrays once; :func:`chain_frames` and
:func:`chain_point_jacobian` are the compiled forward kinematics and point Jacobians, checked
against Pinocchio in the tests.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from ..robot.dh_numba import joint_column, rigid_mul, transform_point
from ..robot.model import RobotModel


class ChainArrays(NamedTuple):
    """A serial chain for the compiled kernels: joint placements (n, 4, 4) in the previous
    joint, unit axes (n, 3) in the joint frames, prismatic (n,) bool, link frame placements
    (n+1, 4, 4) on their joints (link 0: in the world)."""

    placements: np.ndarray
    axes: np.ndarray
    prismatic: np.ndarray
    fplace: np.ndarray


def joint_axis(model, data, index: int) -> tuple[np.ndarray, bool] | None:
    """(unit axis (3,), prismatic) of the 1-DOF joint ``index`` of a Pinocchio model from its
    motion subspace (``data`` after forwardKinematics), or None for any other joint."""
    joint = model.joints[index]
    if joint.nv != 1 or "Mimic" in joint.shortname():
        return None
    S = np.asarray(data.joints[index].S, float).reshape(6)
    v, w = S[:3], S[3:]
    if np.linalg.norm(w) > 1e-12 and np.linalg.norm(v) < 1e-12:
        return w / np.linalg.norm(w), False
    if np.linalg.norm(v) > 1e-12 and np.linalg.norm(w) < 1e-12:
        return v / np.linalg.norm(v), True
    return None  # helical and other screw joints


def chain_arrays(robot: RobotModel) -> ChainArrays | None:
    """The :class:`ChainArrays` of ``robot``'s Pinocchio model, or None when the model is not a
    serial chain of 1-DOF revolute/prismatic joints (then the Pinocchio path is used)."""
    import pinocchio as pin

    model = robot.pin_model
    n = robot.n
    if model.njoints != n + 1 or model.nq != n or \
            any(model.parents[i] != i - 1 for i in range(1, n + 1)):
        return None
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    placements = np.empty((n, 4, 4))
    axes = np.zeros((n, 3))
    prismatic = np.zeros(n, np.bool_)
    for i in range(n):
        found = joint_axis(model, data, i + 1)
        if found is None:
            return None
        axes[i], prismatic[i] = found
        placements[i] = model.jointPlacements[i + 1].homogeneous
    fplace = np.empty((n + 1, 4, 4))
    for i, fid in enumerate(robot.link_frame_ids):
        frame = model.frames[fid]
        if frame.parentJoint != i:
            return None
        fplace[i] = frame.placement.homogeneous
    return ChainArrays(placements, axes, prismatic, fplace)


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
