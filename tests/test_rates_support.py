"""Helpers of the rate tests (no tests here): robots, every rate plugin/backend, problems."""

from __future__ import annotations

import numpy as np
import qpsolvers

from flexarm.pipeline.rates.problem import RateOptions, acceleration_problem, task_jacobian, velocity_problem
from flexarm.pipeline.robot.build import robot_from_config
from flexarm.pipeline.robot.kinematics import make_data, tool_bias_acceleration, tool_jacobian
from flexarm.plugins.rates.karmarkar import KarmarkarRateSolver
from flexarm.plugins.rates.lsm import LSMRateSolver
from flexarm.plugins.rates.qp import QPRateSolver
from flexarm.plugins.rates.simplex import SimplexRateSolver
from flexarm.plugins.rates.sla import SLARateSolver

FREE = RateOptions(use_rate_limits=False, use_position_limits=False)
QP_BACKENDS = ["active_set"] + sorted(qpsolvers.available_solvers)


def arm3():
    """The 3-joint T3R3 arm (docs/method.md §2.1, wrist removed): square 3×3 position Jacobian."""
    return robot_from_config({
        "name": "t3r3_arm", "kind": "dh", "convention": "standard",
        "dh": [[90, 0, 0, 0], [0, 1.016, 0, 0], [0, 1.5113, 0, 0]],
        "lower": [-170, -60, -170], "upper": [170, 150, 170],
        "max_velocity": [90, 90, 90], "max_acceleration": [450, 450, 450]})


def all_solvers() -> list[tuple[str, object]]:
    """(id, solver) of every rate plugin and every qp backend installed."""
    out = [(f"qp-{b}", QPRateSolver(backend=b)) for b in QP_BACKENDS]
    out += [("simplex", SimplexRateSolver()), ("karmarkar", KarmarkarRateSolver()),
            ("sla", SLARateSolver()), ("lsm", LSMRateSolver())]
    return out


def bounded_solvers() -> list[tuple[str, object]]:
    """The solvers that honour bounds and rows (all but lsm)."""
    return [s for s in all_solvers() if s[0] != "lsm"]


def problems_at(robot, q, qd, qdd, task_dim, options=FREE, dt=None):
    """(velocity problem, acceleration problem) whose exact solutions are qd and qdd."""
    data = make_data(robot)
    J = task_jacobian(tool_jacobian(robot, data, q), task_dim)
    bias = tool_bias_acceleration(robot, data, q, qd)[:task_dim]
    pv = velocity_problem(robot, J, J @ qd, q, dt, options)
    pa = acceleration_problem(robot, J, bias, J @ qdd + bias, q, qd, dt, options)
    return pv, pa


def newton_position_ik(robot, target, q_start, joints=3, tol=1e-14, max_iter=200):
    """Tool position IK by Newton steps on the first ``joints`` joints (the others fixed)."""
    from flexarm.pipeline.robot.kinematics import tool_pose

    data = make_data(robot)
    q = np.array(q_start, dtype=float)
    for _ in range(max_iter):
        err = tool_pose(robot, data, q)[:3, 3] - target
        if np.max(np.abs(err)) < tol:
            return q
        J = tool_jacobian(robot, data, q)[:3, :joints]
        step = np.linalg.lstsq(J, err, rcond=None)[0]
        q[:joints] -= step * min(1.0, 0.2 / max(np.max(np.abs(step)), 1e-300))  # ≤ 0.2 rad
    raise AssertionError(f"test IK did not converge at {target}")


def track(robot, positions, q_seed, joints=3):
    """IK solutions (N, n) along ``positions`` (N, 3), each started from the previous one."""
    out, q = [], np.array(q_seed, dtype=float)
    for p in positions:
        q = newton_position_ik(robot, p, q, joints)
        out.append(q.copy())
    return np.array(out)
