"""Denavit–Hartenberg tables and a plain-numpy forward kinematics (the independent test oracle).

Conventions (angles in rad, lengths in m):
- ``standard``:  T_i = Rz(θ_i) · Tz(d_i) · Tx(a_i) · Rx(α_i)
- ``modified`` (Craig): T_i = Rx(α_{i-1}) · Tx(a_{i-1}) · Rz(θ_i) · Tz(d_i)

For a revolute joint θ_i = q_i + theta_i (``theta`` is the offset); for a prismatic joint
d_i = q_i + d_i (``d`` is the offset). In the modified convention row i stores
(α_{i-1}, a_{i-1}, d_i, θ_i), as in Craig's tables.

This module deliberately shares no code with :mod:`pipeline.robot.kinematics` (Pinocchio) so
that the two can check each other.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

CONVENTIONS = ("standard", "modified")


@dataclass(frozen=True)
class DHTable:
    """A DH table of ``n`` rows.

    Attributes:
        convention: ``"standard"`` or ``"modified"``.
        alpha, a, d, theta: (n,) arrays in rad / m (θ and d are offsets for R and P joints).
        joint_types: (n,) string of ``"R"``/``"P"``.
    """

    convention: str
    alpha: np.ndarray
    a: np.ndarray
    d: np.ndarray
    theta: np.ndarray
    joint_types: str

    @property
    def n(self) -> int:
        return len(self.joint_types)

    def as_array(self) -> np.ndarray:
        """(n, 4) array with columns α, a, d, θ (rad, m)."""
        return np.column_stack([self.alpha, self.a, self.d, self.theta])

    def joint_values(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """θ and d of every row for joint vector ``q`` (n,)."""
        prismatic = np.array([t == "P" for t in self.joint_types])
        theta = self.theta + np.where(prismatic, 0.0, q)
        d = self.d + np.where(prismatic, q, 0.0)
        return theta, d


def _rot_x(t: float) -> np.ndarray:
    c, s = np.cos(t), np.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def _rot_z(t: float) -> np.ndarray:
    c, s = np.cos(t), np.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def _trans(x: float, y: float, z: float) -> np.ndarray:
    t = np.eye(4)
    t[:3, 3] = (x, y, z)
    return t


def link_transform(convention: str, alpha: float, a: float, d: float, theta: float) -> np.ndarray:
    """The 4×4 transform of one DH row (rad, m)."""
    if convention == "standard":
        return _rot_z(theta) @ _trans(0, 0, d) @ _trans(a, 0, 0) @ _rot_x(alpha)
    return _rot_x(alpha) @ _trans(a, 0, 0) @ _rot_z(theta) @ _trans(0, 0, d)


def link_frames(dh: DHTable, q: np.ndarray, base: np.ndarray | None = None) -> np.ndarray:
    """World poses of the link frames 0…n.

    Args:
        dh: the table.
        q: (n,) joint values (rad / m).
        base: optional (4, 4) pose of frame 0 in the world.

    Returns:
        (n+1, 4, 4): frame 0 (base) and the frame of every link.
    """
    theta, d = dh.joint_values(np.asarray(q, dtype=float))
    frames = np.empty((dh.n + 1, 4, 4))
    frames[0] = np.eye(4) if base is None else base
    for i in range(dh.n):
        frames[i + 1] = frames[i] @ link_transform(dh.convention, dh.alpha[i], dh.a[i], d[i], theta[i])
    return frames


def joint_axes(dh: DHTable, frames: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Axis directions and points of joints 1…n in world axes: ((n,3), (n,3)).

    Standard DH: joint i moves along/about z_{i-1} through o_{i-1}. Modified DH: joint i moves
    along/about z_i through o_i.
    """
    idx = np.arange(dh.n) if dh.convention == "standard" else np.arange(1, dh.n + 1)
    return frames[idx, :3, 2], frames[idx, :3, 3]


def geometric_jacobian(dh: DHTable, q: np.ndarray, link: int, point: np.ndarray,
                       base: np.ndarray | None = None) -> np.ndarray:
    """Geometric Jacobian (6, n) of a point fixed to ``link`` (1…n), rows [v; ω] in world axes.

    Args:
        point: (3,) coordinates of the point in the link's frame (m).
    """
    frames = link_frames(dh, q, base)
    p = frames[link, :3, :3] @ np.asarray(point, dtype=float) + frames[link, :3, 3]
    z, o = joint_axes(dh, frames)
    jac = np.zeros((6, dh.n))
    for j in range(dh.n):
        if j + 1 > link:  # joint j+1 moves links j+1…n only
            continue
        if dh.joint_types[j] == "P":
            jac[:3, j] = z[j]
        else:
            jac[:3, j] = np.cross(z[j], p - o[j])
            jac[3:, j] = z[j]
    return jac
