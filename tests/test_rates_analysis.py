"""rate_analysis along whole tasks: exact joint trajectories, finite differences of the position
solution, and the plate task of the T3R3 and the PUMA-560."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.rates.analysis import RateHistory, rate_analysis, sample_steps
from flexarm.pipeline.rates.problem import RateOptions
from flexarm.pipeline.robot.kinematics import (make_data, tool_bias_acceleration, tool_jacobian,
                                       tool_pose)
from flexarm.pipeline.tasks.build import task_from_config
from flexarm.pipeline.tasks.samples import TaskSamples
from flexarm.plugins.rates.karmarkar import KarmarkarRateSolver
from flexarm.plugins.rates.lsm import LSMRateSolver
from flexarm.plugins.rates.qp import QPRateSolver
from flexarm.plugins.rates.simplex import SimplexRateSolver
from flexarm.plugins.rates.sla import SLARateSolver
from tests.conftest import CONFIGS, robot_config
from tests.test_rates_support import FREE, arm3, newton_position_ik, track

FAST = [QPRateSolver(), SimplexRateSolver(), KarmarkarRateSolver(), SLARateSolver(),
        LSMRateSolver()]
FAST_IDS = ["qp", "simplex", "karmarkar", "sla", "lsm"]


def _joint_trajectory(robot, q0, amp, omega, t):
    """q, q̇, q̈ (N, n) of q0 + amp·sin(ωt) and the pose task its FK traces (exact twists)."""
    data = make_data(robot)
    q = q0 + amp * np.sin(omega * t)[:, None]
    qd = amp * omega * np.cos(omega * t)[:, None]
    qdd = -amp * omega**2 * np.sin(omega * t)[:, None]
    pos, rot, vel, acc = [], [], [], []
    for k in range(len(t)):
        T = tool_pose(robot, data, q[k])
        J = tool_jacobian(robot, data, q[k])
        pos.append(T[:3, 3])
        rot.append(T[:3, :3])
        vel.append(J @ qd[k])
        acc.append(J @ qdd[k] + tool_bias_acceleration(robot, data, q[k], qd[k]))
    samples = TaskSamples("joint_sine", t, np.array(pos), np.array(vel), np.array(acc),
                          np.array(rot))
    return samples, q, qd, qdd


@pytest.mark.parametrize("solver", FAST, ids=FAST_IDS)
@pytest.mark.parametrize("name", ["t3r3", "puma560"])
def test_exact_joint_trajectory_is_recovered(robots, name, solver):
    robot = robots[name]
    q0 = np.radians([10, 30, -60, 10, 40, 10] if name == "t3r3" else [10, -45, 135, 10, 45, 10])
    t = np.linspace(0.0, 1.0, 21)
    samples, q, qd, qdd = _joint_trajectory(robot, q0, np.radians([8, -6, 5, 7, -9, 4]), 3.0, t)
    # the task itself (independent of the solver): Ẋ matches finite differences of the FK
    fd = np.gradient(samples.position, t, axis=0, edge_order=2)
    assert np.max(np.abs(fd[1:-1] - samples.velocity[1:-1, :3])) < 5e-3
    calls = []
    hist = rate_analysis(robot, solver, samples, q, RateOptions(),
                         progress=lambda done, total: calls.append((done, total)))
    assert isinstance(hist, RateHistory) and hist.success.all(), hist.messages
    np.testing.assert_allclose(hist.qd, qd, atol=1e-9)
    np.testing.assert_allclose(hist.qdd, qdd, atol=1e-9)
    assert hist.residual_velocity.max() < 1e-9 and hist.residual_acceleration.max() < 1e-9
    assert np.all(hist.solve_time_s > 0) and calls[-1] == (21, 21)


def _cycloid_line(p0, p1, T, t):
    """Straight line p0 → p1 in time T with the cycloidal law: position, velocity, acceleration."""
    tau = t / T
    s = tau - np.sin(2 * np.pi * tau) / (2 * np.pi)
    sd = (1 - np.cos(2 * np.pi * tau)) / T
    sdd = 2 * np.pi * np.sin(2 * np.pi * tau) / T**2
    d = np.asarray(p1) - np.asarray(p0)
    return (p0 + s[:, None] * d, sd[:, None] * d, sdd[:, None] * d)


def test_rates_match_finite_differences_of_the_position_solution():
    robot = arm3()
    p0, p1, T = np.array([1.5, -0.2, 0.3]), np.array([1.5, 0.25, 0.7]), 0.354
    t = np.linspace(0.0, T, 11)
    pos, vel, acc = _cycloid_line(p0, p1, T, t)
    seed = np.radians([0.0, 45.0, -60.0])
    q = track(robot, pos, seed)
    samples = TaskSamples("line", t, pos, vel, acc)
    hist = rate_analysis(robot, QPRateSolver(), samples, q, FREE)
    assert hist.success.all(), hist.messages
    h1, h2 = 1e-5, 1e-4
    for k in range(1, len(t) - 1):
        qp1, qm1 = (newton_position_ik(robot, _cycloid_line(p0, p1, T, np.array([t[k] + s]))[0][0],
                                       q[k]) for s in (h1, -h1))
        qp2, qm2 = (newton_position_ik(robot, _cycloid_line(p0, p1, T, np.array([t[k] + s]))[0][0],
                                       q[k]) for s in (h2, -h2))
        np.testing.assert_allclose(hist.qd[k], (qp1 - qm1) / (2 * h1), atol=1e-7)
        np.testing.assert_allclose(hist.qdd[k], (qp2 - 2 * q[k] + qm2) / h2**2, atol=2e-5)


def _hermite_gap(t, q, qd, qdd):
    """Max |q_{k+1} − q_k − ∫q̇| with the two-point Hermite (Euler–Maclaurin) rule, O(dt⁵)."""
    dt = np.diff(t)[:, None]
    integral = dt / 2 * (qd[1:] + qd[:-1]) + dt**2 / 12 * (qdd[:-1] - qdd[1:])
    return np.max(np.abs(np.diff(q, axis=0) - integral))


# test seeds on the branch that stays inside the limits along the plate (deg)
PLATE_SEEDS = {"t3r3": [0, 45, -60, 0, 0, 0], "puma560": [0, 0, 90, 0, 0, 0]}


def _plate(name):
    from flexarm.pipeline.robot.build import robot_from_config

    rcfg = robot_config(name)
    robot = robot_from_config(rcfg)
    tcfg = yaml.safe_load((CONFIGS / "task" / "plate.yaml").read_text())
    tcfg.pop("placement")
    samples = task_from_config(tcfg, rcfg["workpieces"])
    q = track(robot, samples.position, np.radians(PLATE_SEEDS[name]))
    assert all(robot.within_limits(x) for x in q)
    return robot, samples, q


@pytest.mark.parametrize("name", ["t3r3", "puma560"])
def test_plate_task_histories_are_consistent_with_q(name):
    robot, samples, q = _plate(name)
    assert samples.task_dim == 3 and len(samples) >= 40
    hist = rate_analysis(robot, QPRateSolver(), samples, q, FREE)
    assert hist.success.all(), [m for m in hist.messages if m]
    assert hist.residual_velocity.max() < 1e-9 and hist.residual_acceleration.max() < 1e-9
    np.testing.assert_allclose(hist.qd[:, 3:], 0.0, atol=1e-12)   # wrist centre task: wrist still
    # q̇, q̈ integrate to the position solution (Hermite rule, error O(dt⁵))
    assert _hermite_gap(samples.t, q, hist.qd, hist.qdd) < 1e-4
    # and each side starts and ends at rest (rest-to-rest cycloidal sides)
    assert np.abs(hist.qd[0]).max() < 1e-12 and np.abs(hist.qd[-1]).max() < 1e-12


def test_sample_steps_and_dt_override():
    s = TaskSamples("x", np.array([0.0, 0.1, 0.3]), np.zeros((3, 3)), np.zeros((3, 3)),
                    np.zeros((3, 3)))
    np.testing.assert_allclose(sample_steps(s, None), [0.1, 0.2, 0.2])
    np.testing.assert_allclose(sample_steps(s, 0.05), [0.05] * 3)
    untimed = TaskSamples("p", np.zeros(1), np.zeros((1, 3)), np.zeros((1, 3)), np.zeros((1, 3)),
                          timed=False)
    np.testing.assert_allclose(sample_steps(untimed, None), [0.0])


def test_q_shape_is_checked(robots):
    s = TaskSamples("x", np.zeros(2), np.zeros((2, 3)), np.zeros((2, 3)), np.zeros((2, 3)))
    with pytest.raises(ConfigError, match="q must have shape"):
        rate_analysis(robots["t3r3"], QPRateSolver(), s, np.zeros((3, 6)), FREE)


def test_singular_sample_is_flagged_not_fatal(robots):
    """A stretched T3R3 sample among regular ones: finite bounded rates, success false there."""
    robot = robots["t3r3"]
    q = np.array([[0.0, 0.3, -0.6, 0, 0.5, 0], [0.0, 0.0, 0.0, 0, 0.5, 0]])
    vel = np.array([[0.1, 0.1, 0.1], [0.5, 0.1, 0.1]])     # radial speed at the stretched one
    s = TaskSamples("x", np.array([0.0, 0.01]), np.zeros((2, 3)), vel, np.zeros((2, 3)))
    hist = rate_analysis(robot, QPRateSolver(), s, q, RateOptions())
    assert hist.success.tolist() == [True, False]
    assert hist.residual_velocity[1] > 0.4 and np.all(np.isfinite(hist.qd))
    assert np.all(np.abs(hist.qd) <= robot.max_velocity + 1e-12)
    assert "not removed" in hist.messages[1]


@pytest.mark.parametrize("name", ["t3r3", "puma560"])
def test_plate_with_binding_rate_limits_holds_them(name):
    """With limits below what the plate timing (0.354 s per side) asks (80 % of the free
    solution's peaks), the bounded solution keeps every limit and the samples where the task
    cannot be followed are flagged, with their residuals."""
    import dataclasses

    robot, samples, q = _plate(name)
    free = rate_analysis(robot, QPRateSolver(), samples, q, FREE)
    peak_v = np.abs(free.qd).max(0)
    peak_a = np.abs(free.qdd).max(0)
    robot = dataclasses.replace(robot, max_velocity=np.where(peak_v > 0, 0.8 * peak_v, np.inf),
                                max_acceleration=np.where(peak_a > 0, 0.8 * peak_a, np.inf))
    hist = rate_analysis(robot, QPRateSolver(), samples, q, RateOptions())
    assert np.all(np.abs(hist.qd) <= robot.max_velocity * (1 + 1e-12))
    assert np.all(np.abs(hist.qdd) <= robot.max_acceleration * (1 + 1e-12))
    over = (np.abs(free.qd) > robot.max_velocity).any(1) | \
        (np.abs(free.qdd) > robot.max_acceleration).any(1)
    assert over.any()
    assert not hist.success[over].any()
    assert hist.success[~over & (np.arange(len(q)) == 0)].all()


@pytest.mark.parametrize("name", ["t3r3", "puma560"])
def test_plate_within_the_configured_rate_limits(name):
    """The built-in robots' configured limits admit the default plate task: every sample
    succeeds with the limits on."""
    robot, samples, q = _plate(name)
    hist = rate_analysis(robot, QPRateSolver(), samples, q, RateOptions())
    assert hist.success.all(), [m for m in hist.messages if m]