"""Build the velocity and acceleration :class:`~pipeline.protocols.RateProblem` of one sample.

Velocity:      J(q) q̇ = Ẋ                    (unknown x = q̇)
Acceleration:  J(q) q̈ = Ẍ − J̇(q, q̇) q̇         (unknown x = q̈)

J is the tool Jacobian [v; ω] (6, n) restricted to the task rows: 3 for position-only tasks, 6
for pose tasks. Bounds per joint (each interval is intersected with the previous ones in the
order listed; when an intersection would be empty the nearest point of the earlier interval is
kept, so a bound never becomes infeasible — the earlier, physical limit wins):

- velocity: ±max_velocity (``use_rate_limits``), then the position limits over the next step,
  (lower − q)/dt ≤ q̇ ≤ (upper − q)/dt (``use_position_limits``);
- acceleration: ±max_acceleration (``use_rate_limits``), then the position limits over the
  next step, q + q̇ dt + ½ q̈ dt² ∈ [lower, upper] (``use_position_limits``), then the velocity
  limit at the end of the step, |q̇ + q̈ dt| ≤ max_velocity (``use_rate_limits``).

General linear rows a·x ≤ b (SI units of x) are added to the problems they apply to. The
optional secondary objective ``mid_range`` sets x_ref = k (q_mid − q) for velocities and its
time derivative −k q̇ for accelerations (joints without finite limits: 0); ``none`` leaves
x_ref = 0 (minimum-norm solution of redundant arms).
The optional joint-speed limit ‖q̇_S‖₂ ≤ L (the study's nonlinear example, S a set of joints) is
attached to velocity problems as g(x) = Σ_{i∈S} x_i² − L² ≤ 0 for the ``sla`` solver.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numba import njit

from ..protocols import RateProblem
from ..robot.model import RobotModel

APPLIES_TO = ("velocity", "acceleration", "both")
SECONDARY = ("none", "mid_range")


@dataclass(frozen=True)
class LinearRow:
    """One general constraint a · x ≤ b on the rates (a (n,), SI units of x)."""

    a: np.ndarray
    b: float
    applies_to: str = "velocity"


@dataclass(frozen=True)
class RateOptions:
    """Constraint and objective options of the rate stage (read from the ``rates`` config).

    Attributes:
        use_rate_limits: bound q̇ by robot.max_velocity and q̈ by robot.max_acceleration.
        use_position_limits: bounds from the joint-position limits over the next step.
        dt: step (s) for the position-derived bounds; None: the task's sample spacing.
        linear_rows: general rows a · x ≤ b.
        secondary: ``none`` (x_ref = 0) or ``mid_range`` (see the module docstring).
        secondary_gain: k of ``mid_range`` (1/s).
        speed_limit: L of the nonlinear joint-speed limit (rad/s or m/s), or None.
        speed_limit_joints: the joints S of that limit (0-based); None: all joints.
    """

    use_rate_limits: bool = True
    use_position_limits: bool = True
    dt: float | None = None
    linear_rows: tuple[LinearRow, ...] = ()
    secondary: str = "none"
    secondary_gain: float = 1.0
    speed_limit: float | None = None
    speed_limit_joints: tuple[int, ...] | None = None


def task_jacobian(J6: np.ndarray, task_dim: int) -> np.ndarray:
    """The task rows (task_dim, n) of a [v; ω] Jacobian J6 (6, n): 3 → linear only, 6 → all."""
    return np.ascontiguousarray(J6[:task_dim])


@njit(cache=True)
def _bounds(lower, upper, vmax, amax, q, qd, dt, use_rate, use_pos, accel):
    """Compiled bounds of :func:`velocity_bounds` (accel False) / :func:`acceleration_bounds`.

    Each new interval is clipped into the current one (empty intersection → nearest point).
    """
    n = q.shape[0]
    lo = np.full(n, -np.inf)
    hi = np.full(n, np.inf)
    step = dt > 0.0
    for i in range(n):
        if accel:
            if use_rate:
                lo[i], hi[i] = -amax[i], amax[i]
            if step and use_pos:
                drift = q[i] + qd[i] * dt
                a = 2.0 * (lower[i] - drift) / (dt * dt)
                b = 2.0 * (upper[i] - drift) / (dt * dt)
                lo[i], hi[i] = min(max(a, lo[i]), hi[i]), min(max(b, lo[i]), hi[i])
            if step and use_rate:
                a = (-vmax[i] - qd[i]) / dt
                b = (vmax[i] - qd[i]) / dt
                lo[i], hi[i] = min(max(a, lo[i]), hi[i]), min(max(b, lo[i]), hi[i])
        else:
            if use_rate:
                lo[i], hi[i] = -vmax[i], vmax[i]
            if step and use_pos:
                a = (lower[i] - q[i]) / dt
                b = (upper[i] - q[i]) / dt
                lo[i], hi[i] = min(max(a, lo[i]), hi[i]), min(max(b, lo[i]), hi[i])
    return lo, hi


def velocity_bounds(robot: RobotModel, q: np.ndarray, dt: float | None,
                    options: RateOptions) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper) (n,) bounds on q̇ at q (n,) for a next step dt (s; None/≤0: no step)."""
    q = np.asarray(q, dtype=float)
    return _bounds(robot.lower, robot.upper, robot.max_velocity, robot.max_acceleration, q, q,
                   0.0 if dt is None else float(dt), options.use_rate_limits,
                   options.use_position_limits, False)


def acceleration_bounds(robot: RobotModel, q: np.ndarray, qd: np.ndarray, dt: float | None,
                        options: RateOptions) -> tuple[np.ndarray, np.ndarray]:
    """(lower, upper) (n,) bounds on q̈ at (q, q̇) for a next step dt (s; None/≤0: no step)."""
    return _bounds(robot.lower, robot.upper, robot.max_velocity, robot.max_acceleration,
                   np.asarray(q, dtype=float), np.asarray(qd, dtype=float),
                   0.0 if dt is None else float(dt), options.use_rate_limits,
                   options.use_position_limits, True)


_NO_ROWS: dict[int, tuple[np.ndarray, np.ndarray]] = {}


def _rows(options: RateOptions, kind: str, n: int) -> tuple[np.ndarray, np.ndarray]:
    rows = [r for r in options.linear_rows if r.applies_to in (kind, "both")]
    if not rows:
        if n not in _NO_ROWS:
            _NO_ROWS[n] = (np.zeros((0, n)), np.zeros(0))
        return _NO_ROWS[n]
    return (np.array([np.asarray(r.a, float) for r in rows]),
            np.array([float(r.b) for r in rows]))


def speed_limit_constraint(n: int, limit: float, joints: tuple[int, ...] | None = None
                           ) -> tuple[Callable[[np.ndarray], np.ndarray],
                                      Callable[[np.ndarray], np.ndarray]]:
    """(g, dg) of Σ_{i∈joints} x_i² − limit² ≤ 0: g(x) (1,), dg(x) (1, n)."""
    mask = np.zeros(n)
    mask[list(range(n) if joints is None else joints)] = 1.0
    lim2 = float(limit) ** 2

    def g(x: np.ndarray) -> np.ndarray:
        return np.array([float(np.sum(mask * x * x)) - lim2])

    def dg(x: np.ndarray) -> np.ndarray:
        return (2.0 * mask * x)[None, :]

    return g, dg


def _mid_range_pull(robot: RobotModel, q: np.ndarray) -> np.ndarray:
    """q_mid − q (n,) for joints with finite limits, 0 for the others."""
    finite = np.isfinite(robot.lower) & np.isfinite(robot.upper)
    pull = np.zeros(robot.n)
    pull[finite] = 0.5 * (robot.lower[finite] + robot.upper[finite]) - np.asarray(q)[finite]
    return pull


def velocity_problem(robot: RobotModel, J: np.ndarray, twist: np.ndarray, q: np.ndarray,
                     dt: float | None, options: RateOptions) -> RateProblem:
    """The velocity problem J q̇ = Ẋ: J (m, n) task rows, twist Ẋ (m,), q (n,), dt (s)."""
    lo, hi = velocity_bounds(robot, q, dt, options)
    A, b = _rows(options, "velocity", robot.n)
    x_ref = None
    if options.secondary == "mid_range":
        x_ref = options.secondary_gain * _mid_range_pull(robot, q)
    nonlinear = ()
    if options.speed_limit is not None:
        nonlinear = speed_limit_constraint(robot.n, options.speed_limit,
                                           options.speed_limit_joints)
    return RateProblem(J=J, b=np.asarray(twist, float), lower=lo, upper=hi, A_ub=A, b_ub=b,
                       x_ref=x_ref, nonlinear=nonlinear)


def acceleration_problem(robot: RobotModel, J: np.ndarray, bias: np.ndarray,
                         acceleration: np.ndarray, q: np.ndarray, qd: np.ndarray,
                         dt: float | None, options: RateOptions) -> RateProblem:
    """The acceleration problem J q̈ = Ẍ − J̇q̇: J (m, n), bias J̇q̇ (m,), Ẍ (m,), q, q̇ (n,)."""
    lo, hi = acceleration_bounds(robot, q, qd, dt, options)
    A, b = _rows(options, "acceleration", robot.n)
    x_ref = None
    if options.secondary == "mid_range":
        x_ref = -options.secondary_gain * np.asarray(qd, float)
    return RateProblem(J=J, b=np.asarray(acceleration, float) - np.asarray(bias, float),
                       lower=lo, upper=hi, A_ub=A, b_ub=b, x_ref=x_ref)
