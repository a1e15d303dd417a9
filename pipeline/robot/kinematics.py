"""Forward kinematics, point Jacobians and J̇·q̇ of a :class:`RobotModel` through Pinocchio.

All functions take the model, a :class:`KinematicsData` workspace (from :func:`make_data`) and
joint values; results are returned as new arrays in world axes (SI units).

- link i is 0…n (0 = base); a *point* is given by its (3,) coordinates in the link's frame;
- Jacobians are (6, n) with rows [v; ω] of that material point (LOCAL_WORLD_ALIGNED);
- :func:`point_bias_acceleration` is J̇(q, q̇)·q̇ of the point, so that its classical
  acceleration is J·q̈ + J̇·q̇.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from .model import RobotModel

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


@dataclass
class KinematicsData:
    """Mutable Pinocchio workspace of one robot (not shared between threads)."""

    pin_data: object


def make_data(robot: RobotModel) -> KinematicsData:
    """A fresh workspace for ``robot``."""
    return KinematicsData(robot.pin_model.createData())


def _skew(r: np.ndarray) -> np.ndarray:
    """The (3, 3) matrix [r]× with [r]× b = r × b (np.cross is slow on tiny inputs)."""
    x, y, z = r.tolist()
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def _check_q(robot: RobotModel, q: np.ndarray) -> np.ndarray:
    q = np.asarray(q, dtype=float)
    if q.shape != (robot.n,):
        raise ValueError(f"q must have shape ({robot.n},), got {q.shape}")
    return q


def link_frames(robot: RobotModel, data: KinematicsData, q: np.ndarray) -> np.ndarray:
    """World poses (n+1, 4, 4) of links 0…n at ``q`` (n,)."""
    model, d = robot.pin_model, data.pin_data
    pin.framesForwardKinematics(model, d, _check_q(robot, q))
    return np.array([d.oMf[f].homogeneous for f in robot.link_frame_ids])


def tool_pose(robot: RobotModel, data: KinematicsData, q: np.ndarray) -> np.ndarray:
    """World pose (4, 4) of the tool point (last link frame · ``robot.tool``)."""
    model, d = robot.pin_model, data.pin_data
    pin.forwardKinematics(model, d, _check_q(robot, q))
    return pin.updateFramePlacement(model, d, robot.tool_frame_id).homogeneous


def point_position(robot: RobotModel, data: KinematicsData, q: np.ndarray, link: int,
                   point: np.ndarray) -> np.ndarray:
    """World position (3,) of ``point`` (3,) fixed in link ``link``."""
    frames = link_frames(robot, data, q)
    return frames[link, :3, :3] @ np.asarray(point, float) + frames[link, :3, 3]


def point_jacobian(robot: RobotModel, data: KinematicsData, q: np.ndarray, link: int,
                   point: np.ndarray) -> np.ndarray:
    """Geometric Jacobian (6, n) of ``point`` (3,) fixed in link ``link`` (0…n)."""
    model, d = robot.pin_model, data.pin_data
    q = _check_q(robot, q)
    if link == 0:
        return np.zeros((6, robot.n))
    f = robot.link_frame_ids[link]
    pin.computeJointJacobians(model, d, q)
    pin.updateFramePlacements(model, d)
    jac = np.array(pin.getFrameJacobian(model, d, f, _LWA)).reshape(6, robot.n)
    r = d.oMf[f].rotation @ np.asarray(point, float)
    jac[:3] -= _skew(r) @ jac[3:]  # v_p = v_o + ω × r = v_o − [r]× ω
    return jac


def point_bias_acceleration(robot: RobotModel, data: KinematicsData, q: np.ndarray,
                            qd: np.ndarray, link: int, point: np.ndarray) -> np.ndarray:
    """J̇(q, q̇)·q̇ (6,) of ``point`` (3,) fixed in link ``link``: [linear; angular] (m/s², rad/s²)."""
    model, d = robot.pin_model, data.pin_data
    q, qd = _check_q(robot, q), _check_q(robot, qd)
    if link == 0:
        return np.zeros(6)
    f = robot.link_frame_ids[link]
    pin.forwardKinematics(model, d, q, qd, np.zeros(robot.n))
    pin.updateFramePlacement(model, d, f)
    acc_o = pin.getFrameClassicalAcceleration(model, d, f, _LWA)
    vel_o = pin.getFrameVelocity(model, d, f, _LWA)
    w, alpha = vel_o.angular, acc_o.angular
    r = d.oMf[f].rotation @ np.asarray(point, float)
    skew_w = _skew(w)
    lin = acc_o.linear - _skew(r) @ alpha + skew_w @ (skew_w @ r)  # + α × r + ω × (ω × r)
    return np.concatenate([lin, alpha])


def tool_jacobian(robot: RobotModel, data: KinematicsData, q: np.ndarray) -> np.ndarray:
    """Geometric Jacobian (6, n) of the tool point, rows [v; ω] in world axes."""
    model, d = robot.pin_model, data.pin_data
    pin.computeJointJacobians(model, d, _check_q(robot, q))
    pin.updateFramePlacement(model, d, robot.tool_frame_id)
    jac = pin.getFrameJacobian(model, d, robot.tool_frame_id, _LWA)
    return np.array(jac).reshape(6, robot.n)


def tool_bias_acceleration(robot: RobotModel, data: KinematicsData, q: np.ndarray,
                           qd: np.ndarray) -> np.ndarray:
    """J̇·q̇ (6,) of the tool point: [linear; angular] (m/s², rad/s²)."""
    model, d = robot.pin_model, data.pin_data
    pin.forwardKinematics(model, d, _check_q(robot, q), _check_q(robot, qd), np.zeros(robot.n))
    pin.updateFramePlacement(model, d, robot.tool_frame_id)
    return pin.getFrameClassicalAcceleration(model, d, robot.tool_frame_id, _LWA).vector
