"""Kinematics evaluators of the IK problem: task residual, constraints and their Jacobians.

An evaluator is ``evaluate(params, q) -> (F (m,), J_F (m, n), c (p,), J_c (p, n), equality (p,))``
(see :mod:`pipeline.ik.sla_core`). Two kinds:

- :func:`dh_evaluate` (compiled): DH robots through :mod:`pipeline.robot.dh_numba`, with the
  packed plane/sphere/linear constraints; its ``params`` tuple comes from :func:`dh_params`.
- :func:`chain_evaluate` (compiled): URDF robots, through the serial chain Pinocchio loaded
  (:mod:`pipeline.ik.chain`); ``params`` from :func:`chain_params`.
- :func:`python_evaluate`: any robot through Pinocchio (robots with Python constraint hooks, or
  chains :mod:`pipeline.ik.chain` cannot express); ``params`` is a :class:`PythonParams`.

``rows`` selects the task rows: 1 position, 2 orientation, 3 both (:func:`pipeline.ik.so3.task_residual`).
The task point is the tool point (``tool``); the decoupled wrist solution uses the last link
frame (``tool`` = identity) instead.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin
from numba import njit

from ..robot.dh_numba import dh_arrays, dh_frames, frames_point_jacobian, rigid_mul
from ..robot.model import RobotModel
from .chain import chain_frames, chain_point_jacobian
from .constraints import LINEAR, ConstraintSet, evaluate_python, geometric_value
from .sla_core import bind_loop
from .so3 import task_residual

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


def _pack(kinematics: tuple, tool: np.ndarray, p_target: np.ndarray, R_target: np.ndarray,
          rows: int, cs: ConstraintSet) -> tuple:
    """The ``params`` tuple of an evaluator: its kinematics arrays, then tool, target, rows and
    the packed constraints (all arrays contiguous, SI units; the equality flags as float 0/1:
    bool arrays do not box back reliably)."""
    return (*kinematics, np.ascontiguousarray(tool, dtype=float),
            np.ascontiguousarray(p_target, dtype=float), np.ascontiguousarray(R_target, dtype=float),
            rows, cs.kind, cs.link, np.ascontiguousarray(cs.point), np.ascontiguousarray(cs.vec),
            cs.scalar, np.ascontiguousarray(cs.linear), cs.equality.astype(np.float64))


def dh_params(robot: RobotModel, tool: np.ndarray, p_target: np.ndarray, R_target: np.ndarray,
              rows: int, cs: ConstraintSet) -> tuple:
    """The ``params`` tuple of :func:`dh_evaluate`: (modified, table, prismatic, base, tool,
    p_t, R_t, rows, kind, link, point, vec, scalar, linear, equality)."""
    return _pack(dh_arrays(robot), tool, p_target, R_target, rows, cs)


def chain_params(arrays: tuple, tool: np.ndarray, p_target: np.ndarray, R_target: np.ndarray,
                 rows: int, cs: ConstraintSet) -> tuple:
    """The ``params`` tuple of :func:`chain_evaluate` from :func:`pipeline.ik.chain.chain_arrays`:
    (placements, axes, prismatic, fplace, tool, p_t, R_t, rows, kind, …, equality)."""
    return _pack(arrays, tool, p_target, R_target, rows, cs)


@njit(cache=True)
def _rows(link_pose, tool, jac, q, p_t, R_t, rows, kind, vec, scalar, linear, pos, jpos):
    """Task residual and constraint rows from the kinematics: last link pose (4, 4), tool
    Jacobian (6, n), and the positions (p, 3) / position Jacobians (p, 3, n) of the geometric
    constraint points (rows of LINEAR constraints unused). Returns (F, J_F, c, J_c)."""
    T = np.empty((4, 4))
    rigid_mul(link_pose, tool, T)
    F, JF = task_residual(T, jac, p_t, R_t, rows)
    p = kind.shape[0]
    n = q.shape[0]
    C = np.empty(p)
    JC = np.empty((p, n))
    for i in range(p):
        if kind[i] == LINEAR:
            C[i] = np.sum(linear[i] * q) - scalar[i]
            JC[i] = linear[i]
        else:
            C[i], JC[i] = geometric_value(kind[i], pos[i], jpos[i], vec[i], scalar[i])
    return F, JF, C, JC


@njit(cache=True)
def dh_evaluate(params, q):
    """Compiled evaluator of a DH robot (``params`` from :func:`dh_params`)."""
    (modified, table, prismatic, base, tool, p_t, R_t, rows,
     kind, link, point, vec, scalar, linear, equality) = params
    n = table.shape[0]
    frames = dh_frames(modified, table, prismatic, base, q)
    _, jac = frames_point_jacobian(frames, modified, prismatic, n, tool[:3, 3].copy(), 6)
    p = kind.shape[0]
    pos = np.empty((p, 3))
    jpos = np.empty((p, 3, n))
    for i in range(p):
        if kind[i] != LINEAR:
            pos[i], jpos[i] = frames_point_jacobian(frames, modified, prismatic, link[i], point[i], 3)
    F, JF, C, JC = _rows(frames[n], tool, jac, q, p_t, R_t, rows, kind, vec, scalar, linear,
                         pos, jpos)
    return F, JF, C, JC, equality


@njit(cache=True)
def chain_evaluate(params, q):
    """Compiled evaluator of a serial chain from a Pinocchio model (``params`` from
    :func:`chain_params`)."""
    (placements, axes, prismatic, fplace, tool, p_t, R_t, rows,
     kind, link, point, vec, scalar, linear, equality) = params
    n = q.shape[0]
    joints, links = chain_frames(placements, axes, prismatic, fplace, q)
    _, jac = chain_point_jacobian(joints, axes, prismatic, links, n, tool[:3, 3].copy(), 6)
    p = kind.shape[0]
    pos = np.empty((p, 3))
    jpos = np.empty((p, 3, n))
    for i in range(p):
        if kind[i] != LINEAR:
            pos[i], jpos[i] = chain_point_jacobian(joints, axes, prismatic, links, link[i],
                                                   point[i], 3)
    F, JF, C, JC = _rows(links[n], tool, jac, q, p_t, R_t, rows, kind, vec, scalar, linear,
                         pos, jpos)
    return F, JF, C, JC, equality


#: the SLA loop compiled on :func:`chain_evaluate` (URDF robots without Python hooks)
sla_solve_chain = njit(cache=True)(bind_loop(chain_evaluate, "sla_solve_chain"))

#: the SLA loop (:func:`pipeline.ik.sla_core.sla_loop`) compiled on :func:`dh_evaluate`
sla_solve_dh = njit(cache=True)(bind_loop(dh_evaluate, "sla_solve_dh"))


@njit(cache=True)
def sla_track_dh(static, positions, rotations, rows, cons, q_start, q_prev, lower, upper, active,
                 weights, opts):
    """SLA along a sequence of targets in one compiled call (tracking of a DH robot).

    Args:
        static: (modified, table, prismatic, base, tool) of :func:`dh_params`.
        positions: (N, 3), rotations: (N, 3, 3) targets. rows: task rows (1 or 3).
        cons: the constraint arrays (kind, link, point, vec, scalar, linear, equality).
        q_start, q_prev: (n,) start and movement reference of the first target; each later
            target starts from (and refers to) the last converged solution.

    Returns:
        (Q (N, n), status (N,), iterations (N,), θ (N,), violation (N,)).
    """
    N = positions.shape[0]
    n = q_start.shape[0]
    Q = np.empty((N, n))
    status = np.empty(N, np.int64)
    iters = np.empty(N, np.int64)
    theta = np.empty(N)
    viol = np.empty(N)
    qs = q_start.copy()
    qp = q_prev.copy()
    for k in range(N):
        params = (static[0], static[1], static[2], static[3], static[4],
                  np.ascontiguousarray(positions[k]), np.ascontiguousarray(rotations[k]), rows,
                  cons[0], cons[1], cons[2], cons[3], cons[4], cons[5], cons[6])
        q, st, it, th, vi, _ = sla_solve_dh(params, qs, qp, lower, upper, active, weights, rows,
                                            opts)
        Q[k] = q
        status[k] = st
        iters[k] = it
        theta[k] = th
        viol[k] = vi
        if st == 0:
            qs = q.copy()
            qp = q.copy()
    return Q, status, iters, theta, viol


@dataclass
class PythonParams:
    """Data of :func:`python_evaluate`: robot, Pinocchio workspace, task point, target, rows,
    constraints."""

    robot: RobotModel
    pin_data: object
    tool: np.ndarray
    p_target: np.ndarray
    R_target: np.ndarray
    rows: int
    constraints: ConstraintSet


def pin_pose_jacobian(robot: RobotModel, pin_data, q: np.ndarray,
                      tool: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pose (4, 4) and geometric Jacobian (6, n) ([v; ω], world axes) of ``tool`` (4, 4, in the
    last link frame) with one Pinocchio pass."""
    model = robot.pin_model
    f = robot.link_frame_ids[-1]
    pin.computeJointJacobians(model, pin_data, q)
    pin.updateFramePlacement(model, pin_data, f)
    jac = np.array(pin.getFrameJacobian(model, pin_data, f, _LWA))
    link = pin_data.oMf[f].homogeneous
    r = link[:3, :3] @ tool[:3, 3]
    jac[:3] += np.cross(jac[3:].T, r).T
    return link @ tool, jac


def python_evaluate(params: PythonParams, q: np.ndarray):
    """Python evaluator (Pinocchio kinematics, constraint hooks allowed)."""
    robot, d = params.robot, params.pin_data
    T, jac = pin_pose_jacobian(robot, d, q, params.tool)
    F, JF = task_residual(T, jac, params.p_target, params.R_target, params.rows)
    cs = params.constraints
    if cs.size == 0 and not cs.hooks:
        return F, JF, np.zeros(0), np.zeros((0, robot.n)), np.zeros(0, np.bool_)

    def point_kinematics(link: int, point: np.ndarray):
        if link == 0:
            base = robot.base if robot.dh is not None else d.oMf[robot.link_frame_ids[0]].homogeneous
            return base[:3, :3] @ point + base[:3, 3], np.zeros((3, robot.n))
        fid = robot.link_frame_ids[link]
        pin.updateFramePlacement(robot.pin_model, d, fid)
        M = d.oMf[fid]
        Jl = np.array(pin.getFrameJacobian(robot.pin_model, d, fid, _LWA))
        r = M.rotation @ point
        return M.translation + r, Jl[:3] + np.cross(Jl[3:].T, r).T

    C, JC, eq = evaluate_python(cs, robot, q, point_kinematics)
    return F, JF, C, JC, eq


#: the SLA loop in plain Python on :func:`python_evaluate` (Pinocchio, constraint hooks)
sla_solve_python = bind_loop(python_evaluate, "sla_solve_python")
