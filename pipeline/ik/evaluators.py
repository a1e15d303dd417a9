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
from . import record
from .chain import ChainArrays, chain_frames, chain_point_jacobian
from .constraints import (LINEAR, ConstraintSet, PackedConstraints, evaluate_python,
                          geometric_value)
from .data import DHArrays
from .global_search import (global_loop, global_loop_from, limit_repair, lm_descent, lm_phase,
                            unpack_search)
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


#: the SLA loop compiled on :func:`chain_evaluate` (URDF robots without Python hooks), and
#: the same loop from an evaluated start (:func:`pipeline.ik.sla_core.sla_loop_from`)
sla_solve_chain, sla_from_chain = bind_loop(chain_evaluate, "sla_solve_chain", njit(cache=True))

#: the SLA loop (:func:`pipeline.ik.sla_core.sla_loop`) compiled on :func:`dh_evaluate`
sla_solve_dh, sla_from_dh = bind_loop(dh_evaluate, "sla_solve_dh", njit(cache=True))


def _bind_global(evaluator, sla_from, suffix: str, compile_: bool):
    """(lm_phase, global_loop, global_loop_from) of :mod:`pipeline.ik.global_search` bound to
    ``evaluator`` (``sla_from``: its :func:`~pipeline.ik.sla_core.sla_loop_from`)."""
    # inlined into their one caller at numba IR level: each compiled function of its own would
    # re-optimise the SLA loop and the simplex linked into it (tens of seconds per first run)
    wrap = njit(cache=True, inline="always") if compile_ else (lambda f: f)
    descent = wrap(bind(lm_descent, f"lm_descent_{suffix}", evaluate=evaluator))
    lm = wrap(bind(lm_phase, f"lm_phase_{suffix}", evaluate=evaluator, lm_descent=descent))
    repair = wrap(bind(limit_repair, f"limit_repair_{suffix}", evaluate=evaluator))
    glob_from = wrap(bind(global_loop_from, f"global_solve_from_{suffix}", evaluate=evaluator,
                          sla_solve_from=sla_from, lm_descent=descent, limit_repair=repair))
    glob = wrap(bind(global_loop, f"global_solve_{suffix}", search_from=glob_from))
    return lm, glob, glob_from


#: LM first phase, the restart loop (cold-start SLA) and the same from an evaluated start,
#: compiled per evaluator
lm_phase_dh, global_solve_dh, global_from_dh = _bind_global(dh_evaluate, sla_from_dh, "dh", True)
lm_phase_chain, global_solve_chain, global_from_chain = _bind_global(chain_evaluate,
                                                                     sla_from_chain, "chain",
                                                                     True)


@njit(cache=True)
def retarget_position(F, p_old, p_new):
    """Rewrite in place the position residual F = T − p_old (3,) of a tool point T (m) as
    T − p_new: bitwise what an evaluation at the same configuration gives for the target
    p_new, since T = F + p_old is recovered exactly where F is exact — |F_i| ≤ |p_old_i|/4
    (Sterbenz: T_i and p_old_i within a factor 2 of each other) or p_old_i = 0 (F_i = T_i).
    At a converged solution |F| ≤ 1e-10 m, so every coordinate of a target not at the origin
    qualifies. Returns false, F unchanged, when a coordinate does not."""
    for i in range(3):
        if p_old[i] != 0.0 and not abs(F[i]) <= 0.25 * abs(p_old[i]) < np.inf:
            return False
    for i in range(3):
        T = F[i] + p_old[i] if p_old[i] != 0.0 else F[i]  # F[i] + 0.0 would lose a −0.0
        F[i] = T - p_new[i]
    return True


def track(rec, positions, rotations, q_start, q_prev, first, count, Q, codes, values):
    """The restart loop over a sequence of targets in one compiled call: tracking (each target
    from the last converged solution), a batch of independent solves, or one solve; results
    written into the caller's arrays.

    ``search`` (:func:`pipeline.ik.global_search.global_loop_from`) and ``unpack_record``
    are globals of the function: use a copy bound to one evaluator (:func:`track_entry_dh`,
    :func:`track_entry_chain`). One compiled entry serves every case: every entry numba
    compiles re-optimises the whole restart loop linked into it, so a second one would double
    the first run's compile time.

    Args:
        rec: :func:`prepared_record` of the robot, tool, constraints, limits and options.
        positions: (N, 3), rotations: (N, 3, 3) targets.
        q_start, q_prev: (S, n) starts (clipped into the limits) and movement references.
            S = 1: tracking — the first target from row 0, each later target from (and
            referring to) the last converged solution; S = N: independent solves, target k
            from row k.
        first, count: the starts tried per target (``0, 1`` = the local solve only, with
            ``far`` = inf).
        Q: (N, n) out: solutions (the best iterate where none converged).
        codes: (N, 3) int64 out: status, iterations, index of the start of each solution.
        values: (N, 2) out: θ and violation of each solution.
    """
    (kin, tool, cons, lower, upper, period, active, weights, rows, opts,
     gopts) = unpack_record(rec)
    search_opts = unpack_search(gopts)
    N = positions.shape[0]
    n = lower.shape[0]
    chained = q_start.shape[0] == 1
    qs = np.minimum(np.maximum(q_start[0], lower), upper)  # starts inside the limits
    qp = q_prev[0].copy()
    # tracking: the kinematics at qs, the last solution, where the search evaluated it there
    # (position rows: retargeted for the next target instead of evaluated again)
    F, C, ceq = np.empty(0), np.empty(0), cons.equality
    JF, JC = np.empty((0, n)), np.empty((0, n))
    known = False
    for k in range(N):
        if not chained:
            qs = np.minimum(np.maximum(q_start[k], lower), upper)
            qp = q_prev[k].copy()
        pk = EvalParams(kin, tool, np.ascontiguousarray(positions[k]),
                        np.ascontiguousarray(rotations[k]), rows, cons)
        known = known and rows == 1 and retarget_position(F, positions[k - 1], positions[k])
        q, st, it, th, vi, r, F, JF, C, JC, ceq, known = search(
            pk, qs, F, JF, C, JC, ceq, known, qp, lower, upper, period, active, weights, rows,
            opts, search_opts, first, count)
        Q[k] = q
        codes[k, 0] = st
        codes[k, 1] = it
        codes[k, 2] = r
        values[k, 0] = th
        values[k, 1] = vi
        if chained and st == 0:
            qs = q.copy()
            qp = q.copy()
        else:
            known = False


#: :func:`record.pack` kinds of the fields after the kinematics: tool, the 7 packed
#: constraint arrays, lower, upper, period, active, weights, rows, opts, gopts
_RECORD_KINDS = ("f2", "i1", "i1", "f2", "f2", "f1", "f2", "f1", "f1", "f1", "f1", "i1", "f1",
                 "i1", "f1", "f1")
#: kinds of the kinematics fields: DHArrays (modified is a bool scalar), ChainArrays
_DH_KINDS = ("b1", "f2", "b1", "f2")
_CHAIN_KINDS = ("f3", "f2", "b1", "f3")


def prepared_record(flat: tuple, lower: np.ndarray, upper: np.ndarray, period: np.ndarray,
                    active: np.ndarray, weights: np.ndarray, rows: int, opts: np.ndarray,
                    gopts: np.ndarray) -> np.ndarray:
    """The one-array record (:mod:`pipeline.ik.record`) that :func:`track` takes: the
    kinematics, tool and constraints of :meth:`EvalParams.flat` ``flat`` (its target is not
    used; DH kinematics start with the bool ``modified``, a chain's with its placements), the
    limits, wrapping periods, moving joints (int64), movement weights (n,), task rows and the
    two options vectors."""
    kinds = _DH_KINDS if isinstance(flat[0], (bool, np.bool_)) else _CHAIN_KINDS
    fields = [*(np.atleast_1d(a) for a in flat[:4]), flat[4], *flat[8:15], lower, upper,
              period, active, weights, np.array([rows], np.int64), opts, gopts]
    return record.pack(fields, kinds + _RECORD_KINDS)


def unpack_record(rec):
    """(kinematics, tool, constraints, lower, upper, period, active, weights, rows, opts,
    gopts) of :func:`prepared_record` (inside compiled code; views of ``rec``, typed as the
    arrays of :meth:`EvalParams.flat`). ``read_kin`` is a global of the function: use a copy
    made by :func:`bind`."""
    cons = PackedConstraints(record.i64_1(rec, 5), record.i64_1(rec, 6), record.f64_2(rec, 7),
                             record.f64_2(rec, 8), record.f64_1(rec, 9), record.f64_2(rec, 10),
                             record.f64_1(rec, 11))
    return (read_kin(rec), record.f64_2(rec, 4), cons, record.f64_1(rec, 12),
            record.f64_1(rec, 13), record.f64_1(rec, 14), record.i64_1(rec, 15),
            record.f64_1(rec, 16), record.i64_1(rec, 17)[0], record.f64_1(rec, 18),
            record.f64_1(rec, 19))


@njit(cache=True, inline="always")
def _dh_kin(rec):
    """The DHArrays of a prepared record."""
    return DHArrays(record.bool_1(rec, 0)[0], record.f64_2(rec, 1), record.bool_1(rec, 2),
                    record.f64_2(rec, 3))


@njit(cache=True, inline="always")
def _chain_kin(rec):
    """The ChainArrays of a prepared record."""
    return ChainArrays(record.f64_3(rec, 0), record.f64_2(rec, 1), record.bool_1(rec, 2),
                       record.f64_3(rec, 3))


read_kin = None  # the kinematics reader of unpack_record; bound per copy


search = None  # the restart loop of track (global_loop_from); bound per copy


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
    one-target case of the compiled ``track_entry`` (no second compiled entry). Returns (q (n,),
    status, iterations, θ, violation, index of the start of q).

    The records are kept by the identity of the arrays they hold (IKData, constraint set and
    plugin options are built once and not changed in place): packing them anew per solve would
    cost more than the call saves (~50 µs on the loaded 2-core EPYC). The robot's joint limits,
    which a user may change in place (its kinematics and tool are fixed when it is built), are
    compared by content on every call (~1 µs)."""
    records: dict = {}  # ids of the packed objects -> (those objects, kept alive; stamp; record)

    def search_entry(flat, q_start, q_prev, lower, upper, period, active, weights, rows, opts,
                     gopts, first, count):
        packed = (*flat[:5], *flat[7:15], lower, upper, period, active, weights, opts, gopts)
        key = tuple(map(id, packed))
        stamp = lower.tobytes() + upper.tobytes()
        hit = records.get(key)
        if hit is None or hit[1] != stamp:
            if len(records) >= 16:
                records.clear()
            hit = records[key] = (packed, stamp, prepared_record(flat, lower, upper, period,
                                                                 active, weights, rows, opts,
                                                                 gopts))
        rec = hit[2]
        Q = np.empty((1, q_start.shape[0]))
        codes = np.empty((1, 3), np.int64)
        values = np.empty((1, 2))
        track_entry(rec, flat[5][None], flat[6][None], q_start[None], q_prev[None], first,
                    count, Q, codes, values)
        status, iters, start = codes[0].tolist()
        theta, viol = values[0].tolist()
        return Q[0], status, iters, theta, viol, start

    return search_entry


def _compiled_kernels(evaluate, sla, lm, search, search_from, kin_type,
                      suffix: str) -> Kernels:
    unpack_ = njit(cache=True, inline="always")(bind(unpack, f"unpack_{suffix}", KIN=kin_type))
    read = _dh_kin if kin_type is DHArrays else _chain_kin
    unpack_rec = njit(cache=True, inline="always")(bind(unpack_record, f"unpack_record_{suffix}",
                                                        read_kin=read))
    sla_entry = njit(cache=True)(bind(entry, f"sla_entry_{suffix}", kernel=sla, unpack=unpack_))
    track_entry = njit(cache=True)(bind(track, f"track_entry_{suffix}", search=search_from,
                                        unpack_record=unpack_rec))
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
sla_solve_python, sla_from_python = bind_loop(python_evaluate, "sla_solve_python")
lm_phase_python, global_solve_python, _ = _bind_global(python_evaluate, sla_from_python,
                                                       "python", False)


def _search_python(params, q_start, q_prev, lower, upper, period, active, weights, rows, opts,
                   gopts, first, count):
    """The restart loop on :func:`python_evaluate`, taking the options vector as the
    compiled entries do."""
    return global_solve_python(params, q_start, q_prev, lower, upper, period, active, weights,
                               rows, opts, unpack_search.py_func(gopts), first, count)


PYTHON_KERNELS = Kernels(python_evaluate, sla_solve_python, lm_phase_python, global_solve_python,
                         _identity, sla_solve_python, _search_python, None)


def _kernels_of_compiled():
    return (_compiled_kernels(dh_evaluate, sla_solve_dh, lm_phase_dh, global_solve_dh,
                              global_from_dh, DHArrays, "dh"),
            _compiled_kernels(chain_evaluate, sla_solve_chain, lm_phase_chain,
                              global_solve_chain, global_from_chain, ChainArrays, "chain"))


DH_KERNELS, CHAIN_KERNELS = _kernels_of_compiled()
#: the compiled Python entries (module globals: numba's cache and the cache test see them)
sla_entry_dh, track_entry_dh = DH_KERNELS.sla_entry, DH_KERNELS.track_entry
sla_entry_chain, track_entry_chain = CHAIN_KERNELS.sla_entry, CHAIN_KERNELS.track_entry
