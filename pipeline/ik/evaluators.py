"""Kinematics evaluators of the IK problem: task residual, constraints and their Jacobians.

An evaluator is ``evaluate(params, q) -> (F (m,), J_F (m, n), c (p,), J_c (p, n), equality (p,))``
(see :mod:`pipeline.ik.sla_core`). Three kinds, each with its :class:`Kernels` (evaluator, SLA
loop, LM first phase, restart loop, tracking loop):

- :func:`dh_evaluate` (compiled): DH robots through :mod:`pipeline.robot.dh_numba`, with the
  packed plane/sphere/linear constraints; ``params`` is an :class:`EvalParams` with DH arrays.
- :func:`chain_evaluate` (compiled): URDF robots, through the serial chain Pinocchio loaded
  (:mod:`pipeline.ik.chain`); ``params`` an :class:`EvalParams` with chain arrays.
- :func:`python_evaluate`: any robot through Pinocchio (robots with Python constraint hooks, or
  chains :mod:`pipeline.ik.chain` cannot express); ``params`` is a :class:`PythonParams`.

``rows`` selects the task rows: 1 position, 2 orientation, 3 both (:func:`pipeline.ik.so3.task_residual`).
The task point is the tool point (``tool``); the decoupled wrist solution uses the last link
frame (``tool`` = identity) instead.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from numba import njit

from ..robot.dh_numba import dh_frames, frames_point_jacobian, rigid_mul
from ..robot.model import RobotModel
from .chain import chain_frames, chain_point_jacobian
from .constraints import (LINEAR, ConstraintSet, PackedConstraints, evaluate_python,
                          geometric_value)
from .global_search import global_loop, limit_repair, lm_phase, unpack_search
from .sla_core import bind, bind_loop
from .so3 import task_residual

_LWA = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


class EvalParams(NamedTuple):
    """The ``params`` of the compiled evaluators: kinematics arrays (:class:`DHArrays` for
    :func:`dh_evaluate`, :class:`~pipeline.ik.chain.ChainArrays` for :func:`chain_evaluate`),
    tool (4, 4) in the last link frame, target position (3,) m and rotation (3, 3), task rows
    (1 position, 2 orientation, 3 both) and the packed constraints."""

    kin: tuple
    tool: np.ndarray
    p_target: np.ndarray
    R_target: np.ndarray
    rows: int
    cons: PackedConstraints

    def flat(self) -> tuple:
        """The 15 fields as one flat tuple (kinematics, tool, targets, rows, constraints): what
        the ``*_entry`` kernels take from Python — numba dispatches a flat tuple of arrays about
        3× faster than nested named tuples; the entry rebuilds the named tuples inside."""
        return (*self.kin, self.tool, self.p_target, self.R_target, self.rows, *self.cons)


def eval_params(kinematics: tuple, tool: np.ndarray, p_target: np.ndarray,
                R_target: np.ndarray, rows: int, cs: ConstraintSet) -> EvalParams:
    """The :class:`EvalParams` of a compiled evaluator (``kinematics``: :class:`DHArrays` or
    :class:`~pipeline.ik.chain.ChainArrays`)."""
    return EvalParams(kinematics, np.ascontiguousarray(tool, dtype=float),
                      np.ascontiguousarray(p_target, dtype=float),
                      np.ascontiguousarray(R_target, dtype=float), int(rows), cs.packed)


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
    """Compiled evaluator of a DH robot (``params``: :class:`EvalParams` with DH arrays)."""
    modified, table, prismatic, base = params.kin
    tool, p_t, R_t, rows = params.tool, params.p_target, params.R_target, params.rows
    kind, link, point, vec, scalar, linear, equality = params.cons
    n = table.shape[0]
    frames = dh_frames(modified, table, prismatic, base, q)
    # row counts as int64, not literals: a literal argument compiles a second copy of the callee
    _, jac = frames_point_jacobian(frames, modified, prismatic, n, tool[:3, 3].copy(),
                                   np.int64(6))
    p = kind.shape[0]
    pos = np.empty((p, 3))
    jpos = np.empty((p, 3, n))
    for i in range(p):
        if kind[i] != LINEAR:
            pos[i], jpos[i] = frames_point_jacobian(frames, modified, prismatic, link[i], point[i],
                                                     np.int64(3))
    F, JF, C, JC = _rows(frames[n], tool, jac, q, p_t, R_t, rows, kind, vec, scalar, linear,
                         pos, jpos)
    return F, JF, C, JC, equality


@njit(cache=True)
def chain_evaluate(params, q):
    """Compiled evaluator of a serial chain from a Pinocchio model (``params``:
    :class:`EvalParams` with chain arrays)."""
    placements, axes, prismatic, fplace = params.kin
    tool, p_t, R_t, rows = params.tool, params.p_target, params.R_target, params.rows
    kind, link, point, vec, scalar, linear, equality = params.cons
    n = q.shape[0]
    joints, links = chain_frames(placements, axes, prismatic, fplace, q)
    _, jac = chain_point_jacobian(joints, axes, prismatic, links, n, tool[:3, 3].copy(),
                                  np.int64(6))
    p = kind.shape[0]
    pos = np.empty((p, 3))
    jpos = np.empty((p, 3, n))
    for i in range(p):
        if kind[i] != LINEAR:
            pos[i], jpos[i] = chain_point_jacobian(joints, axes, prismatic, links, link[i],
                                                   point[i], np.int64(3))
    F, JF, C, JC = _rows(links[n], tool, jac, q, p_t, R_t, rows, kind, vec, scalar, linear,
                         pos, jpos)
    return F, JF, C, JC, equality


#: the SLA loop compiled on :func:`chain_evaluate` (URDF robots without Python hooks)
sla_solve_chain = njit(cache=True)(bind_loop(chain_evaluate, "sla_solve_chain"))

#: the SLA loop (:func:`pipeline.ik.sla_core.sla_loop`) compiled on :func:`dh_evaluate`
sla_solve_dh = njit(cache=True)(bind_loop(dh_evaluate, "sla_solve_dh"))


def _bind_global(evaluator, sla_solve, suffix: str, compile_: bool):
    """(lm_phase, global_loop) of :mod:`pipeline.ik.global_search` bound to ``evaluator``."""
    # inlined into their one caller at numba IR level: each compiled function of its own would
    # re-optimise the SLA loop and the simplex linked into it (tens of seconds per first run)
    wrap = njit(cache=True, inline="always") if compile_ else (lambda f: f)
    lm = wrap(bind(lm_phase, f"lm_phase_{suffix}", evaluate=evaluator))
    repair = wrap(bind(limit_repair, f"limit_repair_{suffix}", evaluate=evaluator))
    glob = wrap(bind(global_loop, f"global_solve_{suffix}", evaluate=evaluator,
                     sla_solve=sla_solve, lm_phase=lm, limit_repair=repair))
    return lm, glob


#: LM first phase and the restart loop (cold-start SLA), compiled per evaluator
lm_phase_dh, global_solve_dh = _bind_global(dh_evaluate, sla_solve_dh, "dh", True)
lm_phase_chain, global_solve_chain = _bind_global(chain_evaluate, sla_solve_chain, "chain", True)


def track(flat, positions, rotations, q_start, q_prev, lower, upper, period, active, weights,
          rows, opts, gopts, first, count):
    """The restart loop over a sequence of targets in one compiled call: tracking (each target
    from the last converged solution), a batch of independent solves, or one solve.

    ``search`` (the restart loop of :mod:`pipeline.ik.global_search`) and ``unpack`` are
    globals of the function: use a copy bound to one evaluator (:func:`track_entry_dh`,
    :func:`track_entry_chain`). One compiled entry serves every case: every entry numba
    compiles re-optimises the whole restart loop linked into it, so a second one would double
    the first run's compile time.

    Args:
        flat: :meth:`EvalParams.flat` of the first target (its kinematics, tool, rows and
            constraints are used for every target; its own target is not).
        positions: (N, 3), rotations: (N, 3, 3) targets.
        q_start, q_prev: (S, n) starts (clipped into the limits) and movement references.
            S = 1: tracking — the first target from row 0, each later target from (and referring to) the last converged
            solution; S = N: independent solves, target k from row k.
        period: (n,) 2π for revolute, 0 for prismatic joints.
        opts: the SLA loop's options vector; gopts: :meth:`~pipeline.ik.global_search.
            SearchOptions.vector` of the restart loop's options; ``first``, ``count``: the
            starts tried per target (``0, 1`` = the local solve only, with ``far`` = inf).

    Returns:
        (Q (N, n), status (N,), iterations (N,), θ (N,), violation (N,), index of the start of
        each solution (N,)).
    """
    params = unpack(flat)
    search_opts = unpack_search(gopts)
    N = positions.shape[0]
    n = q_start.shape[1]
    chained = q_start.shape[0] == 1
    Q = np.empty((N, n))
    status = np.empty(N, np.int64)
    iters = np.empty(N, np.int64)
    theta = np.empty(N)
    viol = np.empty(N)
    start = np.empty(N, np.int64)
    qs = np.minimum(np.maximum(q_start[0], lower), upper)  # starts inside the limits
    qp = q_prev[0].copy()
    for k in range(N):
        if not chained:
            qs = np.minimum(np.maximum(q_start[k], lower), upper)
            qp = q_prev[k].copy()
        pk = EvalParams(params.kin, params.tool, np.ascontiguousarray(positions[k]),
                        np.ascontiguousarray(rotations[k]), rows, params.cons)
        q, st, it, th, vi, r = search(pk, qs, qp, lower, upper, period, active, weights, rows,
                                      opts, search_opts, first, count)
        Q[k] = q
        status[k] = st
        iters[k] = it
        theta[k] = th
        viol[k] = vi
        start[k] = r
        if chained and st == 0:
            qs = q.copy()
            qp = q.copy()
    return Q, status, iters, theta, viol, start


search = None  # the restart loop of track; bound per copy


def unpack(flat):
    """The :class:`EvalParams` of :meth:`EvalParams.flat` (inside compiled code; ``KIN``, the
    kinematics named tuple, is a global of the function: use a copy made by :func:`bind`)."""
    return EvalParams(KIN(flat[0], flat[1], flat[2], flat[3]), flat[4], flat[5], flat[6],
                      flat[7], PackedConstraints(flat[8], flat[9], flat[10], flat[11],
                                                 flat[12], flat[13], flat[14]))


def entry(flat, *args):
    """``kernel(EvalParams(...), *args)`` from :meth:`EvalParams.flat` (the Python entry of a
    compiled kernel). ``kernel`` and ``unpack`` (bound to DHArrays or ChainArrays) are globals
    of the function: use a copy made by :func:`bind`."""
    return kernel(unpack(flat), *args)


kernel = None  # the kernel of entry; bound per copy
KIN = None  # the kinematics named tuple of unpack; bound per copy


class Kernels(NamedTuple):
    """The functions of one kind of evaluator: ``evaluate(params, q)``, the SLA loop, the LM
    first phase, the restart loop of :mod:`pipeline.ik.global_search` (these four take
    ``params``) and what Python calls, taking ``pack(params)``: ``sla_entry`` (the SLA loop),
    ``search_entry`` (the restart loop) and ``track_entry`` (:func:`track`; None where there
    is no compiled one)."""

    evaluate: Callable
    sla: Callable
    lm: Callable
    search: Callable
    pack: Callable
    sla_entry: Callable
    search_entry: Callable
    track_entry: Callable | None


def _search_through(track_entry):
    """``search_entry(flat, q_start, q_prev, lower, upper, period, active, weights, rows,
    opts, gopts, first, count)`` — the restart loop for the one target in ``flat`` — as the
    one-target case of the compiled ``track_entry`` (no second compiled entry)."""

    def search_entry(flat, q_start, q_prev, lower, upper, period, active, weights, rows, opts,
                     gopts, first, count):
        Q, status, iters, theta, viol, start = track_entry(
            flat, flat[5][None], flat[6][None], q_start[None], q_prev[None], lower, upper,
            period, active, weights, rows, opts, gopts, first, count)
        return (Q[0], int(status[0]), int(iters[0]), float(theta[0]), float(viol[0]),
                int(start[0]))

    return search_entry


def _compiled_kernels(evaluate, sla, lm, search, kin_type, suffix: str) -> Kernels:
    unpack_ = njit(cache=True, inline="always")(bind(unpack, f"unpack_{suffix}", KIN=kin_type))
    sla_entry = njit(cache=True)(bind(entry, f"sla_entry_{suffix}", kernel=sla, unpack=unpack_))
    track_entry = njit(cache=True)(bind(track, f"track_entry_{suffix}", search=search,
                                        unpack=unpack_))
    return Kernels(evaluate, sla, lm, search, EvalParams.flat, sla_entry,
                   _search_through(track_entry), track_entry)


def _identity(params):
    return params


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
lm_phase_python, global_solve_python = _bind_global(python_evaluate, sla_solve_python, "python",
                                                    False)


def _search_python(params, q_start, q_prev, lower, upper, period, active, weights, rows, opts,
                   gopts, first, count):
    """The restart loop on :func:`python_evaluate`, taking the options vector as the
    compiled entries do."""
    return global_solve_python(params, q_start, q_prev, lower, upper, period, active, weights,
                               rows, opts, unpack_search.py_func(gopts), first, count)


PYTHON_KERNELS = Kernels(python_evaluate, sla_solve_python, lm_phase_python, global_solve_python,
                         _identity, sla_solve_python, _search_python, None)


def _kernels_of_compiled():
    from .chain import ChainArrays
    from .data import DHArrays

    return (_compiled_kernels(dh_evaluate, sla_solve_dh, lm_phase_dh, global_solve_dh,
                              DHArrays, "dh"),
            _compiled_kernels(chain_evaluate, sla_solve_chain, lm_phase_chain,
                              global_solve_chain, ChainArrays, "chain"))


DH_KERNELS, CHAIN_KERNELS = _kernels_of_compiled()
#: the compiled Python entries (module globals: numba's cache and the cache test see them)
sla_entry_dh, track_entry_dh = DH_KERNELS.sla_entry, DH_KERNELS.track_entry
sla_entry_chain, track_entry_chain = CHAIN_KERNELS.sla_entry, CHAIN_KERNELS.track_entry
