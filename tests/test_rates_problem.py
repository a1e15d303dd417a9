"""Rate problems from the robot and the options: bounds, rows, secondary objective, config."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from flexarm.pipeline.errors import ConfigError, PluginNotFound
from flexarm.pipeline.rates.config import OPTION_KEYS, build_rates
from flexarm.pipeline.rates.problem import (LinearRow, RateOptions, acceleration_bounds,
                                    acceleration_problem, task_jacobian, velocity_bounds,
                                    velocity_problem)
from flexarm.plugins.rates.qp import installed_backends

CONFIGS = Path(__file__).resolve().parents[1] / "configs" / "rates"


def test_velocity_bounds_rate_and_position_limits(robots):
    robot = robots["t3r3"]
    q = robot.upper - 0.001                            # 1 mrad below every upper limit
    lo, hi = velocity_bounds(robot, q, 0.01, RateOptions())
    np.testing.assert_allclose(hi, 0.1)                # (upper − q)/dt
    np.testing.assert_allclose(lo, -robot.max_velocity)
    lo, hi = velocity_bounds(robot, q, 0.01, RateOptions(use_position_limits=False))
    np.testing.assert_allclose(hi, robot.max_velocity)
    lo, hi = velocity_bounds(robot, q, None, RateOptions(use_rate_limits=False))
    assert np.all(np.isinf(lo)) and np.all(np.isinf(hi))


def test_acceleration_bounds_keep_position_and_velocity_over_the_step(robots):
    robot = robots["t3r3"]
    dt = 0.01
    q = 0.5 * (robot.lower + robot.upper)
    qd = 0.9 * robot.max_velocity
    lo, hi = acceleration_bounds(robot, q, qd, dt, RateOptions())
    # reaching the velocity limit at the end of the step: (vmax − q̇)/dt
    np.testing.assert_allclose(hi, np.minimum(robot.max_acceleration,
                                              (robot.max_velocity - qd) / dt))
    # every bounded q̈ keeps q + q̇dt + ½q̈dt² inside the position limits
    q_near = robot.upper - 1e-4
    lo, hi = acceleration_bounds(robot, q_near, np.zeros(robot.n), dt, RateOptions())
    assert np.all(q_near + 0.5 * hi * dt**2 <= robot.upper + 1e-15)


def test_empty_intersection_keeps_the_physical_limit(robots):
    robot = robots["t3r3"]
    dt = 0.01
    # moving fast toward the upper limit: stopping in one step needs more than max_acceleration
    q = robot.upper - 1e-4
    qd = robot.max_velocity
    lo, hi = acceleration_bounds(robot, q, qd, dt, RateOptions())
    assert np.all(lo <= hi)
    np.testing.assert_allclose(hi, -robot.max_acceleration)   # brake as hard as allowed


def test_task_rows_and_problem_rhs(robots):
    robot = robots["puma560"]
    J6 = np.arange(36.0).reshape(6, 6)
    assert task_jacobian(J6, 3).shape == (3, 6)
    np.testing.assert_array_equal(task_jacobian(J6, 6), J6)
    q, qd = np.zeros(6), np.ones(6)
    pa = acceleration_problem(robot, J6, np.full(6, 2.0), np.full(6, 5.0), q, qd, None,
                              RateOptions(use_rate_limits=False))
    np.testing.assert_array_equal(pa.b, np.full(6, 3.0))          # Ẍ − J̇q̇


def test_linear_rows_go_to_their_problems(robots):
    robot = robots["t3r3"]
    rows = (LinearRow(np.ones(6), 1.0, "velocity"), LinearRow(np.arange(6.0), 2.0, "both"),
            LinearRow(-np.ones(6), 3.0, "acceleration"))
    opts = RateOptions(linear_rows=rows)
    J = np.eye(6)
    pv = velocity_problem(robot, J, np.zeros(6), np.zeros(6), None, opts)
    pa = acceleration_problem(robot, J, np.zeros(6), np.zeros(6), np.zeros(6), np.zeros(6),
                              None, opts)
    np.testing.assert_array_equal(pv.b_ub, [1.0, 2.0])
    np.testing.assert_array_equal(pa.b_ub, [2.0, 3.0])
    assert pv.A_ub.shape == (2, 6) and pa.A_ub.shape == (2, 6)


def test_mid_range_secondary(robots):
    robot = robots["t3r3"]
    q = np.zeros(6)
    opts = RateOptions(secondary="mid_range", secondary_gain=2.0)
    pv = velocity_problem(robot, np.eye(3, 6), np.zeros(3), q, None, opts)
    np.testing.assert_allclose(pv.x_ref, 2.0 * (0.5 * (robot.lower + robot.upper) - q))
    qd = np.arange(6.0)
    pa = acceleration_problem(robot, np.eye(3, 6), np.zeros(3), np.zeros(3), q, qd, None, opts)
    np.testing.assert_allclose(pa.x_ref, -2.0 * qd)
    assert velocity_problem(robot, np.eye(3, 6), np.zeros(3), q, None, RateOptions()).x_ref is None


def _cfg(name: str, **changes) -> dict:
    cfg = yaml.safe_load((CONFIGS / f"{name}.yaml").read_text())
    cfg.update(changes)
    return cfg


@pytest.mark.parametrize("name", ["qp", "simplex", "karmarkar", "sla", "lsm"])
def test_every_rates_config_builds(robots, name):
    solver, options = build_rates(_cfg(name), robots["t3r3"])
    assert hasattr(solver, "solve") and isinstance(options, RateOptions)
    assert set(OPTION_KEYS) <= set(_cfg(name))        # every option documented in each YAML


@pytest.mark.parametrize("backend", installed_backends())
def test_every_installed_backend_builds(robots, backend):
    solver, _ = build_rates(_cfg("qp", backend=backend), robots["t3r3"])
    assert solver.backend == backend


@pytest.mark.parametrize("changes, match", [
    ({"backend": "gurobi"}, "Installed backends: active_set, wolfe"),
    ({"dt": -0.1}, "rates.dt"),
    ({"use_rate_limits": "yes"}, "use_rate_limits"),
    ({"secondary": "manipulability"}, "secondary"),
    ({"linear_rows": [{"a": [1, 2], "b": 1}]}, r"linear_rows\[0\].a"),
    ({"linear_rows": [{"a": [1] * 6, "b": 1, "applies_to": "jerk"}]}, "applies_to"),
    ({"linear_rows": {"a": [1] * 6}}, "expected a list"),
    ({"speed_limit": 0}, "speed_limit"),
    ({"speed_limit_joints": [0, 9]}, "speed_limit_joints"),
    ({"regularization": 0.0}, "regularization"),
    ({"no_such_argument": 1}, "no_such_argument: unknown key"),
])
def test_config_errors(robots, changes, match):
    with pytest.raises(ConfigError, match=match):
        build_rates(_cfg("qp", **changes), robots["t3r3"])


def test_unknown_plugin_target(robots):
    with pytest.raises(PluginNotFound):
        build_rates({"_target_": "flexarm.plugins.rates.nothing.Nothing"}, robots["t3r3"])


def test_speed_limit_needs_a_nonlinear_solver(robots):
    with pytest.raises(ConfigError, match="rates=sla"):
        build_rates(_cfg("qp", speed_limit=0.02), robots["t3r3"])
    solver, options = build_rates(_cfg("sla", speed_limit=0.02), robots["t3r3"])
    assert options.speed_limit == 0.02


def test_config_rows_reach_the_problem(robots):
    _, options = build_rates(_cfg("sla", linear_rows=[{"a": [1] * 6, "b": 0.5,
                                                       "applies_to": "both"}],
                                  speed_limit=0.02, speed_limit_joints=[0, 1, 2], dt=0.02),
                             robots["t3r3"])
    assert options.dt == 0.02 and options.speed_limit_joints == (0, 1, 2)
    pv = velocity_problem(robots["t3r3"], np.eye(3, 6), np.zeros(3), np.zeros(6), 0.02, options)
    g, dg = pv.nonlinear
    x = np.array([0.01, 0.01, 0.01, 5.0, 5.0, 5.0])
    assert g(x)[0] == pytest.approx(3e-4 - 4e-4)
    np.testing.assert_allclose(dg(x), [[0.02, 0.02, 0.02, 0, 0, 0]])
    np.testing.assert_array_equal(pv.b_ub, [0.5])
