"""The sla rate solver on the study's nonlinear example ‖q̇_{1..3}‖² ≤ 4·10⁻⁴, against SciPy."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize as so

from flexarm.pipeline.protocols import RateProblem
from flexarm.pipeline.rates.problem import RateOptions, speed_limit_constraint, task_jacobian, velocity_problem
from flexarm.pipeline.robot.kinematics import make_data, tool_jacobian
from flexarm.plugins.rates.sla import SLARateSolver
from tests.test_rates_support import arm3

START = np.array([0.0, -4e-3, -1e-3])   # the study's starting point
LIMIT = 0.02                            # √(4·10⁻⁴) rad/s


def _scipy_reference(p, x0):
    g, dg = p.nonlinear
    res = so.minimize(lambda x: 0.5 * np.sum((p.J @ x - p.b) ** 2), x0,
                      jac=lambda x: p.J.T @ (p.J @ x - p.b), method="SLSQP",
                      bounds=list(zip(p.lower, p.upper)),
                      constraints=[{"type": "ineq", "fun": lambda x: -g(x),
                                    "jac": lambda x: -dg(x)}],
                      options={"ftol": 1e-14, "maxiter": 1000})
    return res.x


def _secular_reference(J, b, limit):
    """min ½‖J x − b‖² s.t. ‖x‖ ≤ limit, active: x(μ) = (JᵀJ + μI)⁻¹Jᵀb with ‖x(μ)‖ = limit
    (KKT with multiplier μ/2 > 0), μ found by Brent's method."""
    n = J.shape[1]

    def x_of(mu):
        return np.linalg.solve(J.T @ J + mu * np.eye(n), J.T @ b)

    mu = so.brentq(lambda mu: np.linalg.norm(x_of(mu)) - limit, 0.0, 1e6, xtol=1e-16,
                   rtol=1e-15)
    return x_of(mu)


def _arm_problem(twist):
    robot = arm3()
    q = np.radians([20.0, 35.0, -70.0])
    J = task_jacobian(tool_jacobian(robot, make_data(robot), q), 3)
    opts = RateOptions(speed_limit=LIMIT)
    return velocity_problem(robot, J, np.asarray(twist, float), q, 0.01, opts)


def test_active_speed_limit_matches_scipy():
    p = _arm_problem([0.05, -0.04, 0.03])          # needs ‖q̇‖ > 0.02 to be exact
    r = SLARateSolver(start=list(START)).solve(p)
    g, _ = p.nonlinear
    assert abs(g(r.x)[0]) < 1e-12                   # on the constraint
    np.testing.assert_allclose(r.x, _secular_reference(p.J, p.b, LIMIT), atol=1e-10)
    np.testing.assert_allclose(r.x, _scipy_reference(p, START), atol=1e-6)
    assert r.residual > 1e-3 and not r.success       # residual reported, not removed
    assert "converged" in r.message and r.iterations < 40


def test_inactive_speed_limit_gives_exact_rates():
    p = _arm_problem([0.005, -0.004, 0.003])
    r = SLARateSolver(start=list(START)).solve(p)
    assert r.success, r.message
    np.testing.assert_allclose(r.x, np.linalg.solve(p.J, p.b), atol=1e-12)


def test_plain_linearisation_converges_too():
    p = _arm_problem([0.05, -0.04, 0.03])
    r = SLARateSolver(start=list(START), curvature=False, max_iter=2000, tol=1e-7).solve(p)
    np.testing.assert_allclose(r.x, _secular_reference(p.J, p.b, LIMIT), atol=1e-6)


def test_with_bounds_and_subset_of_joints():
    rng = np.random.default_rng(4)
    J, b = rng.normal(size=(3, 5)), rng.normal(size=3)
    g, dg = speed_limit_constraint(5, 0.3, (0, 2))
    p = RateProblem(J=J, b=b, lower=np.full(5, -0.4), upper=np.full(5, 0.4), nonlinear=(g, dg))
    r = SLARateSolver().solve(p)
    assert g(r.x)[0] <= 1e-12
    assert np.all(np.abs(r.x) <= 0.4 + 1e-12)
    ref = _scipy_reference(p, np.zeros(5))
    # the optimal residual is unique (x need not be, the arm is redundant)
    assert r.residual <= np.linalg.norm(J @ ref - b) * (1 + 1e-9)
    assert r.residual == pytest.approx(np.linalg.norm(J @ ref - b), rel=1e-5)


def test_start_of_wrong_length_is_a_config_error():
    from flexarm.pipeline.errors import ConfigError

    with pytest.raises(ConfigError, match="start"):
        SLARateSolver(start=[0.0, 1.0]).solve(_arm_problem([0.05, -0.04, 0.03]))
