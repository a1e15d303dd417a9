"""The rate part of the kinematics stage: q̇ and q̈ at every task sample.

At sample k (configuration q_k from the position IK) the velocity problem J(q_k) q̇ = Ẋ_k and
then, with the q̇_k found, the acceleration problem J q̈ = Ẍ_k − J̇(q_k, q̇_k) q̇_k are built by
:mod:`pipeline.rates.problem` and handed to the selected :class:`~pipeline.protocols.RateSolver`.
The task rows are 3 (position-only task) or 6 (pose task). The step for the position-derived
bounds is ``options.dt`` or the spacing to the next sample (the previous one at the last sample).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..errors import ConfigError
from ..protocols import RateSolver
from ..robot.kinematics import make_data, tool_bias_acceleration, tool_jacobian
from ..robot.model import RobotModel
from ..tasks.samples import TaskSamples
from .problem import RateOptions, acceleration_problem, task_jacobian, velocity_problem


@dataclass
class RateHistory:
    """Joint rates along a task (SI units).

    Attributes:
        qd, qdd: (N, n) joint velocities and accelerations.
        residual_velocity: (N,) ‖J q̇ − Ẋ‖ left by the solver (m/s; rad/s rows mixed in for pose
            tasks).
        residual_acceleration: (N,) ‖J q̈ + J̇q̇ − Ẍ‖ (m/s², rad/s²).
        success: (N,) both solves succeeded (constraints met, residual removed).
        solve_time_s: (N,) wall time of the velocity + acceleration solver calls (s), without the
            Jacobian evaluation.
        messages: N short solver messages of the failed samples ("" where both succeeded).
    """

    qd: np.ndarray
    qdd: np.ndarray
    residual_velocity: np.ndarray
    residual_acceleration: np.ndarray
    success: np.ndarray
    solve_time_s: np.ndarray
    messages: tuple[str, ...] = ()


def sample_steps(samples: TaskSamples, dt: float | None) -> np.ndarray:
    """(N,) step to the next sample (s) for the position-derived bounds; ``dt`` overrides."""
    n = len(samples)
    if dt is not None:
        return np.full(n, float(dt))
    if n < 2 or not samples.timed:
        return np.zeros(n)
    steps = np.diff(np.asarray(samples.t, float))
    return np.append(steps, steps[-1])


def rate_analysis(robot: RobotModel, solver: RateSolver, samples: TaskSamples, q: np.ndarray,
                  options: RateOptions,
                  progress: Callable[[int, int], None] | None = None) -> RateHistory:
    """Solve velocities then accelerations at every sample.

    Args:
        robot: the robot. solver: a rate-solver plugin. samples: the task (N samples).
        q: (N, n) joint positions from the position IK.
        options: constraints/objective (:class:`~pipeline.rates.problem.RateOptions`).
        progress: optional ``callback(done, total)``.
    """
    q = np.asarray(q, dtype=float)
    N, n = len(samples), robot.n
    if q.shape != (N, n):
        raise ConfigError(f"rate analysis: q must have shape ({N}, {n}) (samples × joints), got "
                          f"{q.shape}.")
    dim = samples.task_dim
    data = make_data(robot)
    steps = sample_steps(samples, options.dt)
    qd, qdd = np.zeros((N, n)), np.zeros((N, n))
    res_v, res_a, times = np.zeros(N), np.zeros(N), np.zeros(N)
    success = np.zeros(N, dtype=bool)
    messages = []
    vel = np.asarray(samples.velocity, float)
    acc = np.asarray(samples.acceleration, float)
    for k in range(N):
        J = task_jacobian(tool_jacobian(robot, data, q[k]), dim)
        pv = velocity_problem(robot, J, vel[k, :dim], q[k], steps[k], options)
        t0 = time.perf_counter()
        rv = solver.solve(pv)
        t1 = time.perf_counter()
        bias = tool_bias_acceleration(robot, data, q[k], rv.x)[:dim]
        pa = acceleration_problem(robot, J, bias, acc[k, :dim], q[k], rv.x, steps[k], options)
        t2 = time.perf_counter()
        ra = solver.solve(pa)
        t3 = time.perf_counter()
        qd[k], qdd[k] = rv.x, ra.x
        res_v[k], res_a[k] = rv.residual, ra.residual
        success[k] = rv.success and ra.success
        times[k] = (t1 - t0) + (t3 - t2)
        messages.append("" if success[k] else f"velocity: {rv.message}; acceleration: {ra.message}")
        if progress is not None:
            progress(k + 1, N)
    return RateHistory(qd, qdd, res_v, res_a, success, times, tuple(messages))
