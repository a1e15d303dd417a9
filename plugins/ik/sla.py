"""``ik=sla``: Successive Linear Approximation position IK (SPEC §4.1, the reference method).

Minimises a_N·‖F‖² + ‖q − q⁰‖² (minimum movement from the previous configuration q⁰) in the
a_N → ∞ limit (the task has priority: its linearised equations are equality rows whenever they
fit the move limits) under the joint limits, adaptive move limits and the extra constraints of
the config, one LP per iteration solved by the shared two-phase simplex
(:mod:`pipeline.ik.sla_core`). For DH robots and serial URDF
chains the whole solve is compiled (numba kinematics + simplex); Python constraint hooks go
through Pinocchio with the same iteration.

Options: ``decoupled=true`` solves a spherical-wrist arm in two steps (arm joints for the wrist
centre, then the wrist joints for the orientation); otherwise all joints are solved together
(any architecture, redundant arms). ``orientation=false`` ignores target rotations.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from flexarm.pipeline.ik.plugin_base import IKPlugin
from flexarm.pipeline.ik.problem import (IKProblem, finish, inside_limits, make_result, position_joints,
                                 wrist_targets)
from flexarm.pipeline.ik.evaluators import sla_track_dh
from flexarm.pipeline.ik.sla_core import CONVERGED, MAX_ITER, STALLED, sla_options
from flexarm.pipeline.protocols import IKResult, PoseTarget
from flexarm.pipeline.robot.model import RobotModel
from flexarm.pipeline.tasks.samples import TaskSamples

_STATUS_TEXT = {CONVERGED: "converged", MAX_ITER: "iteration limit reached",
                STALLED: "stalled (move limit below its minimum)",
                3: "constraints cannot be satisfied from this start"}


@dataclass(kw_only=True, eq=False)
class SLA(IKPlugin):
    """SLA position IK.

    Args:
        tol: residual tolerance (m and rad).
        step_tol: convergence of the minimum-movement part (largest joint step, rad / m).
        move_limit_deg: initial move limit Δ per iteration (deg; m for prismatic joints ÷ 57.3).
        max_move_deg: largest adaptive move limit (deg).
        max_iter: LP iterations per solve (each step of the decoupled solution has its own).
        orientation: use the target rotation when given (SO(3) log residual).
        decoupled: spherical-wrist two-step solution (needs a wrist: joints after
            ``position_joints`` must not move the last frame's origin).
        position_joints: number of arm joints for ``decoupled`` (default: found from the model).
        weights: per-joint weights of the movement term (default 1).
        constraints: extra constraints (a ConstraintSet from build_ik, or the raw config list).
    """

    step_tol: float = 1e-9
    move_limit_deg: float = 11.5
    max_move_deg: float = 23.0
    max_iter: int = 200
    decoupled: bool = False
    position_joints: int | None = None
    weights: Sequence[float] | None = None

    def _options(self) -> np.ndarray:
        """The loop's options vector (built once per set of option values)."""
        key = ("options", self.tol, self.step_tol, self.move_limit_deg, self.max_move_deg,
               self.max_iter)
        opts = self._cache.get(key)
        if opts is None:
            opts = sla_options(tol=float(self.tol) * 0.5, step_tol=float(self.step_tol),
                               delta0=np.radians(float(self.move_limit_deg)),
                               delta_max=np.radians(float(self.max_move_deg)),
                               max_iter=int(self.max_iter))
            self._cache[key] = opts
        return opts

    def _joint_arrays(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """(all joint indices (n,), movement weights (n,)), built once per n and weights."""
        key = ("joints", n, None if self.weights is None else tuple(self.weights))
        hit = self._cache.get(key)
        if hit is None:
            w = np.ones(n) if self.weights is None else np.asarray(self.weights, float)
            hit = (np.arange(n), w)
            self._cache[key] = hit
        return hit

    def _run(self, problem: IKProblem, q: np.ndarray, active: np.ndarray, **override):
        _, params, loop = problem.evaluator(**override)
        robot = problem.robot
        rows = override.get("rows", problem.rows)
        return loop(params, q, problem.q_prev, robot.lower, robot.upper, active,
                    self._joint_arrays(robot.n)[1], rows, self._options())

    def solve(self, robot: RobotModel, target: PoseTarget, q_start: np.ndarray,
              q_previous: np.ndarray | None = None) -> IKResult:
        problem = self.problem(robot, target, q_start, q_previous)
        n = robot.n
        if self.decoupled:
            k = int(self.position_joints or position_joints(robot))
            arm, wrist = np.arange(k), np.arange(k, n)
            if problem.rows == 3 and k < n:
                p_wc, R_n = wrist_targets(problem)
                q, status, it, *_ = self._run(problem, problem.q_start, arm, tool=np.eye(4),
                                              rows=1, p_target=p_wc)
                it_total = it
                if status == CONVERGED:
                    q, status, it, *_ = self._run(problem, q, wrist, tool=np.eye(4), rows=2,
                                                  R_target=R_n)
                    it_total += it
            else:
                q, status, it_total, *_ = self._run(problem, problem.q_start, arm)
        else:
            # all joints on the real task: the loop's own final residual is the check
            q, status, it_total, theta, viol, _ = self._run(problem, problem.q_start,
                                                            self._joint_arrays(n)[0])
            inside = inside_limits(q, robot.lower, robot.upper, 1e-12)
            return make_result(q, theta, viol, inside, it_total, status == CONVERGED,
                               _STATUS_TEXT[int(status)], float(self.tol), problem.notes)
        return finish(problem, q, it_total, status == CONVERGED, _STATUS_TEXT[int(status)],
                      float(self.tol))

    def solve_sequence(self, robot: RobotModel, samples: TaskSamples, first: int,
                       q_start: np.ndarray) -> list[IKResult] | None:
        """Samples ``first``… of a task in one compiled call (each from the last converged
        solution, the first from ``q_start``), or None when this solver/robot needs the
        per-sample path (URDF robots, Python hooks, the decoupled solution)."""
        cs = self.constraint_set(robot)
        if robot.dh is None or self.decoupled or (cs is not None and cs.hooks):
            return None
        problem = self.problem(robot, samples.target(first), q_start)
        _, params, _ = problem.evaluator()
        N = len(samples) - first
        rows = params[7]
        rot = samples.rotation[first:] if samples.rotation is not None and rows == 3 else \
            np.broadcast_to(np.eye(3), (N, 3, 3))
        joints, w = self._joint_arrays(robot.n)
        Q, status, iters, theta, viol = sla_track_dh(
            params[:5], np.ascontiguousarray(samples.position[first:]), np.ascontiguousarray(rot),
            rows, params[8:], problem.q_start, problem.q_start, robot.lower, robot.upper,
            joints, w, self._options())
        tol = float(self.tol)
        inside = np.all((Q >= robot.lower - 1e-12) & (Q <= robot.upper + 1e-12), axis=1)
        # plain Python scalars: no NumPy scalar conversions per sample
        return [make_result(q, th, vi, ins, it, st == CONVERGED, _STATUS_TEXT[st], tol)
                for q, th, vi, ins, it, st in zip(Q, theta.tolist(), viol.tolist(), inside.tolist(),
                                                  iters.tolist(), status.tolist())]
