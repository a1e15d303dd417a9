"""The position-IK problem shared by every IK plugin: start point, task rows, evaluators, checks.

A plugin only implements its numerical core; :func:`make_problem` prepares the start (clipped
into the limits, with a note), the task rows (position, or position + SO(3) orientation) and the
evaluator (compiled for DH robots without Python hooks, Pinocchio otherwise), and
:func:`finish` checks the answer independently of the method (residual with the real tool point,
limits, constraints) and writes the :class:`~pipeline.protocols.IKResult`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..protocols import IKResult, PoseTarget
from ..robot.dh_numba import dh_arrays, dh_frames, frames_point_jacobian
from ..robot.model import RobotModel
from .constraints import ConstraintSet, empty_constraints
from .data import IKData, ik_data
from .evaluators import (CHAIN_KERNELS, DH_KERNELS, PYTHON_KERNELS, Kernels, PythonParams,
                         eval_params)
from .global_search import inside_limits


@dataclass
class IKProblem:
    """One IK solve.

    Attributes:
        robot: the robot. p_target (3,) m, R_target (3, 3) (identity when position only).
        rows: 1 position only, 3 position and orientation.
        constraints: extra constraints. q_start: (n,) start inside the limits; q_prev: (n,)
        minimum-movement reference. notes: remarks for the result message (e.g. clipped seed).
        data: the robot's :class:`~pipeline.ik.data.IKData`.
    """

    robot: RobotModel
    p_target: np.ndarray
    R_target: np.ndarray
    rows: int
    constraints: ConstraintSet
    q_start: np.ndarray
    q_prev: np.ndarray
    notes: list[str] = field(default_factory=list)
    data: IKData | None = None

    def __post_init__(self) -> None:
        if self.data is None or self.data.robot is not self.robot:
            self.data = ik_data(self.robot)

    def kernels(self, tool: np.ndarray | None = None, rows: int | None = None,
                p_target: np.ndarray | None = None, R_target: np.ndarray | None = None
                ) -> tuple[Kernels, object]:
        """(kernels, params) of this problem: compiled for DH robots and serial URDF chains
        without Python hooks, Pinocchio otherwise. Arguments override the task point (``tool``,
        default the robot's), rows and target."""
        robot = self.robot
        tool = robot.tool if tool is None else tool
        rows = self.rows if rows is None else rows
        p_t = self.p_target if p_target is None else p_target
        R_t = self.R_target if R_target is None else R_target
        cs = self.constraints
        data = self.data
        if not cs.hooks:
            if data.dh is not None:
                return DH_KERNELS, eval_params(data.dh, tool, p_t, R_t, rows, cs)
            if data.chain is not None:
                return CHAIN_KERNELS, eval_params(data.chain, tool, p_t, R_t, rows, cs)
        return PYTHON_KERNELS, PythonParams(robot, data.pin_data, tool, p_t, R_t, rows, cs)

    def evaluator(self, tool: np.ndarray | None = None, rows: int | None = None,
                  p_target: np.ndarray | None = None, R_target: np.ndarray | None = None):
        """(evaluate, params, sla_solve) of :meth:`kernels` (same arguments)."""
        kern, params = self.kernels(tool, rows, p_target, R_target)
        return kern.evaluate, params, kern.sla


def make_problem(robot: RobotModel, target: PoseTarget, q_start: np.ndarray,
                 q_previous: np.ndarray | None, constraints: ConstraintSet | None,
                 orientation: bool = True, data: IKData | None = None) -> IKProblem:
    """Prepare a solve; ``orientation=False`` ignores a target rotation (position only);
    ``data``: the robot's IK data (built here when None)."""
    q_clip = np.asarray(q_start, dtype=float).reshape(robot.n)
    notes = []
    if not inside_limits(q_clip, robot.lower, robot.upper, 0.0):
        q0, q_clip = q_clip, np.minimum(np.maximum(q_clip, robot.lower), robot.upper)
        bad = np.flatnonzero(q_clip != q0)
        notes.append(f"start outside the joint limits at joint(s) {', '.join(str(j + 1) for j in bad)}"
                     " (clipped)")
    prev = q_clip if q_previous is None else \
        np.ascontiguousarray(q_previous, dtype=float).reshape(robot.n)
    with_rot = orientation and target.rotation is not None
    R_t = np.eye(3) if target.rotation is None else np.asarray(target.rotation, dtype=float)
    return IKProblem(robot=robot, p_target=np.asarray(target.position, dtype=float).reshape(3),
                     R_target=np.ascontiguousarray(R_t), rows=3 if with_rot else 1,
                     constraints=constraints or empty_constraints(robot.n), q_start=q_clip,
                     q_prev=prev, notes=notes, data=data)


def wrist_targets(problem: IKProblem) -> tuple[np.ndarray, np.ndarray]:
    """Target position (3,) of the last link frame's origin and target rotation (3, 3) of the
    last link frame, from the tool target and the tool offset."""
    tool = problem.robot.tool
    R_n = problem.R_target @ tool[:3, :3].T
    return problem.p_target - R_n @ tool[:3, 3], R_n


def finish(problem: IKProblem, q: np.ndarray, iterations: int, method_ok: bool,
           method_message: str, tol: float) -> IKResult:
    """Check ``q`` against the problem (real tool point, limits, constraints) and build the result.

    ``success`` needs the method's own success, the task residual below ``tol`` (m / rad),
    limits within 1e-12 and the constraints within ``tol``.
    """
    evaluate, params, _ = problem.evaluator()
    F, _, C, _, eq = evaluate(params, q)
    pos = float(np.linalg.norm(F[:3]))
    residual = max(pos, float(np.linalg.norm(F[3:]))) if problem.rows == 3 else pos
    viol = float(max([0.0] + [abs(c) if e else c for c, e in zip(C, eq)]))
    robot = problem.robot
    return make_result(q, residual, viol, inside_limits(q, robot.lower, robot.upper, 1e-12),
                       iterations, method_ok,
                       method_message, tol, problem.notes)


def make_result(q: np.ndarray, residual: float, viol: float, inside: bool, iterations: int,
                method_ok: bool, method_message: str, tol: float,
                notes: list[str] | tuple = ()) -> IKResult:
    """The IKResult of a checked answer (residual m/rad, constraint violation, limits)."""
    ok = method_ok and residual < tol and inside and viol < tol
    parts = []
    if residual >= tol:
        parts.append(f"unreachable: residual {residual:.3g} after {iterations} iterations "
                     "(target outside the workspace, or blocked by the limits/constraints)")
    if not inside:
        parts.append("joint limits violated")
    if viol >= tol:
        parts.append(f"constraints violated by {viol:.3g}")
    if not method_ok or not parts:
        parts.append(method_message)
    return IKResult(q=np.asarray(q, float).copy(), success=bool(ok), residual=float(residual),
                    iterations=int(iterations), message="; ".join(parts + list(notes)))


def link_point_positions(robot: RobotModel, q: np.ndarray, link: int,
                         point: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World position (3,) and position Jacobian (3, n) of a point of a DH robot's link (helper
    for custom constraint hooks)."""
    modified, table, prismatic, base = dh_arrays(robot)
    frames = dh_frames(modified, table, prismatic, base, np.asarray(q, float))
    return frames_point_jacobian(frames, modified, prismatic, link, np.asarray(point, float), 3)
