"""Build a Pinocchio model from a DH table.

Each DH row is split into the constant transform *before* its joint (along/about the joint
axis) and the one *after* it:

- standard:  pre_i = Rz(θ0_i)·Tz(d0_i),              post_i = Tx(a_i)·Rx(α_i)
- modified:  pre_i = Rx(α_{i-1})·Tx(a_{i-1})·Rz(θ0_i)·Tz(d0_i),  post_i = I

where θ0/d0 are the constant parts of θ/d. Joint i (a Pinocchio RZ or PZ joint) is placed at
post_{i-1}·pre_i relative to joint i-1 (base·pre_1 for the first), and link frame i sits at
post_i on joint i. Rz(θ0) and Tz(d0) commute with the joint motion, so this reproduces the DH
product exactly.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from .dh import DHTable, link_transform


def _pre_post(dh: DHTable, i: int) -> tuple[np.ndarray, np.ndarray]:
    """Constant transforms before and after joint i (0-based) of the table."""
    theta0, d0 = dh.theta[i], dh.d[i]
    along_axis = link_transform("modified", 0.0, 0.0, d0, theta0)  # Rz(θ0)·Tz(d0)
    if dh.convention == "standard":
        return along_axis, link_transform("standard", dh.alpha[i], dh.a[i], 0.0, 0.0)
    return link_transform("modified", dh.alpha[i], dh.a[i], 0.0, 0.0) @ along_axis, np.eye(4)


def _se3(t: np.ndarray) -> pin.SE3:
    return pin.SE3(t[:3, :3].copy(), t[:3, 3].copy())


def build_pinocchio_model(dh: DHTable, names: tuple[str, ...], lower: np.ndarray,
                          upper: np.ndarray, max_velocity: np.ndarray,
                          base: np.ndarray) -> tuple[pin.Model, tuple[int, ...]]:
    """Pinocchio model of a DH chain and the frame ids of links 0…n."""
    model = pin.Model()
    base_frame = model.addFrame(pin.Frame("link0", 0, 0, _se3(base), pin.FrameType.OP_FRAME))
    frame_ids = [base_frame]
    parent, post_prev = 0, base
    big = 1e10
    for i in range(dh.n):
        pre, post = _pre_post(dh, i)
        jm = pin.JointModelPZ() if dh.joint_types[i] == "P" else pin.JointModelRZ()
        vel = np.array([min(max_velocity[i], big)])
        parent = model.addJoint(parent, jm, _se3(post_prev @ pre), names[i], np.array([big]), vel,
                                np.array([max(lower[i], -big)]), np.array([min(upper[i], big)]))
        model.appendBodyToJoint(parent, pin.Inertia.Zero(), pin.SE3.Identity())
        frame_ids.append(model.addFrame(
            pin.Frame(f"link{i + 1}", parent, frame_ids[-1], _se3(post), pin.FrameType.OP_FRAME)))
        post_prev = post
    return model, tuple(frame_ids)
