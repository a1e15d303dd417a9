"""The one Levenberg–Marquardt descent (:func:`pipeline.ik.global_search.lm_phase`, used by the
SLA restart loop and by ``ik=lsm``) and the typed options of the restart loop.

Checked against what the LM did not produce: Pinocchio forward kinematics of the answer, the
joint limits, and SciPy's MINPACK Levenberg–Marquardt on the same residual."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import least_squares

from flexarm.pipeline.ik.global_search import (LMOptions, SearchOptions, search_options,
                                               unpack_search)
from flexarm.pipeline.ik.problem import make_problem
from flexarm.pipeline.ik.so3 import so3_log
from flexarm.pipeline.protocols import PoseTarget
from flexarm.pipeline.robot import kinematics
from flexarm.plugins.ik.lsm import LSM


def _lm(problem, q0, inside, iters=200, tol=1e-12):
    kern, params = problem.kernels()
    robot = problem.robot
    opts = LMOptions(iters, tol, 1.0, 1e-3, 1e12, iters, inside, np.inf)
    return kern.lm(params, np.asarray(q0, float), robot.lower, robot.upper,
                   np.arange(robot.n), problem.rows, opts)


def test_lm_reaches_a_pose_that_forward_kinematics_confirms(robots):
    robot = robots["puma560"]
    data = kinematics.make_data(robot)
    q_true = np.radians([20.0, -30.0, 40.0, 10.0, -25.0, 35.0])
    T = kinematics.tool_pose(robot, data, q_true)
    problem = make_problem(robot, PoseTarget(T[:3, 3], T[:3, :3]), q_true + 0.2, None, None)
    q, theta, it = _lm(problem, problem.q_start, inside=False)
    T2 = kinematics.tool_pose(robot, data, q)
    assert theta < 1e-12 and 0 < it < 50
    np.testing.assert_allclose(T2, T, atol=1e-11)


def test_lm_matches_minpack_on_the_same_residual(robots):
    """A full pose of the 6-joint PUMA from a start 0.15 rad away (a square, regular system:
    one solution nearby): SciPy's MINPACK LM on [Δp; log(R Rₜᵀ)] finds the same joint values."""
    robot = robots["puma560"]
    data = kinematics.make_data(robot)
    q_true = np.radians([-35.0, -50.0, 20.0, 30.0, 40.0, -20.0])
    T = kinematics.tool_pose(robot, data, q_true)
    q0 = q_true + 0.15 * np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])

    def residual(x):
        T2 = kinematics.tool_pose(robot, data, x)
        return np.concatenate([T2[:3, 3] - T[:3, 3],
                               so3_log(np.ascontiguousarray(T2[:3, :3] @ T[:3, :3].T))])

    problem = make_problem(robot, PoseTarget(T[:3, 3], T[:3, :3]), q0, None, None)
    q, theta, _ = _lm(problem, q0, inside=False)
    ref = least_squares(residual, q0, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15)
    assert theta < 1e-12 and np.linalg.norm(ref.fun) < 1e-10
    np.testing.assert_allclose(q, ref.x, atol=1e-9)
    np.testing.assert_allclose(q, q_true, atol=1e-9)


def test_lm_inside_the_limits_rejects_every_step_that_leaves_them(robots):
    """A target whose nearby solution needs joint 2 beyond its limit: with ``inside`` every
    iterate stays inside (and the solve fails), without it the LM reaches the target."""
    robot = robots["puma560"]
    data = kinematics.make_data(robot)
    q_out = np.clip(np.radians([10.0, 0.0, 30.0, 0.0, 20.0, 0.0]), robot.lower, robot.upper)
    q_out[1] = robot.upper[1] + 0.3
    T = kinematics.tool_pose(robot, data, q_out)
    start = q_out.copy()
    start[1] = robot.upper[1] - 0.05
    problem = make_problem(robot, PoseTarget(T[:3, 3], T[:3, :3]), start, None, None)
    q_in, theta_in, _ = _lm(problem, start, inside=True)
    q_free, theta_free, _ = _lm(problem, start, inside=False)
    assert robot.within_limits(q_in) and theta_in > 1e-6
    assert theta_free < 1e-12 and not robot.within_limits(q_free)


def test_lsm_solution_is_checked_by_forward_kinematics_and_limits(robots):
    robot = robots["puma560"]
    data = kinematics.make_data(robot)
    rng = np.random.default_rng(5)
    for _ in range(5):
        q_true = rng.uniform(robot.lower, robot.upper)
        T = kinematics.tool_pose(robot, data, q_true)
        res = LSM().solve(robot, PoseTarget(T[:3, 3], T[:3, :3]),
                          np.clip(q_true + rng.normal(0, 0.1, robot.n), robot.lower, robot.upper))
        assert res.success, res.message
        assert robot.within_limits(res.q)
        np.testing.assert_allclose(kinematics.tool_pose(robot, data, res.q), T, atol=1e-9)


def test_search_options_round_trip_through_the_vector_the_entries_take():
    opts = search_options(far=np.inf, seed=7, lm_after_local=True, repair_from=3, polish=1e-9)
    assert opts.seed == 7 and isinstance(opts.seed, int) and opts.lm_after_local is True
    assert opts.far == np.inf and opts.lm_iters == SearchOptions().lm_iters
    back = unpack_search.py_func(opts.vector())
    assert back == opts and isinstance(back.lm_iters, int) and bool(back.lm_after_local)
    compiled = unpack_search(opts.vector())  # the compiled unpacking, boxed back
    assert tuple(compiled) == tuple(opts)
    with pytest.raises(TypeError, match="unknown option"):
        search_options(restarts=3)
