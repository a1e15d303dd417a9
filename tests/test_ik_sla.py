"""The SLA machinery: the general NLP solver (docs/method.md §4.1 unit example) and the sla IK plugin on
every built-in robot, the 7-DOF reference task, extra constraints and bad input — checked with
Pinocchio FK and SciPy's SLSQP (independent of the code under test)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.ik.constraints import parse_constraints
from flexarm.pipeline.ik.problem import make_problem
from flexarm.pipeline.ik.sla_core import MAX_ITER, sla_options
from flexarm.pipeline.ik.so3 import so3_log
from flexarm.pipeline.optim.sla import sla_minimize
from flexarm.pipeline.protocols import PoseTarget
from flexarm.pipeline.robot import kinematics
from flexarm.pipeline.robot.build import robot_from_config
from flexarm.plugins.ik.sla import SLA

from .conftest import BUILTIN_ROBOTS, random_q

DEG = np.pi / 180


# ------------------------------------------------------------------ general NLP (unit example)
def _unit_example():
    f = lambda x: -3 * x[0] ** 2 - 2 * x[1] ** 2
    grad = lambda x: np.array([-6 * x[0], -4 * x[1]])
    g = lambda x: np.array([x[0] ** 2 + x[1] ** 2 - 25, 9 * x[0] - x[1] ** 2 - 27])
    jac_g = lambda x: np.array([[2 * x[0], 2 * x[1]], [9.0, -2 * x[1]]])
    h = lambda x: np.array([x[0] ** 2 + 2 * x[0] + x[1] ** 2 - 33])
    jac_h = lambda x: np.array([[2 * x[0] + 2, 2 * x[1]]])
    return f, grad, g, jac_g, h, jac_h


def test_unit_example_of_spec():
    f, grad, g, jac_g, h, jac_h = _unit_example()
    r = sla_minimize(f, grad, g, jac_g, h, jac_h, x0=[1.0, 1.0], lb=[0, 0])
    assert r.success, r.message
    np.testing.assert_allclose(r.x, [4, 3], atol=1e-9)
    assert r.fun == pytest.approx(-66, abs=1e-8)
    ref = minimize(f, [1.0, 1.0], jac=grad, method="SLSQP", bounds=[(0, None)] * 2,
                   constraints=[{"type": "ineq", "fun": lambda x: -g(x)},
                                {"type": "eq", "fun": h}], options={"ftol": 1e-14})
    np.testing.assert_allclose(r.x, ref.x, atol=1e-6)


def test_sla_minimize_reports_infeasible():
    # x ≥ 2 and x ≤ 1 as nonlinear constraints
    r = sla_minimize(lambda x: x[0] ** 2, lambda x: 2 * x, lambda x: np.array([2 - x[0], x[0] - 1]),
                     lambda x: np.array([[-1.0], [1.0]]), x0=[0.0])
    assert not r.success


# ------------------------------------------------------------------ IK on every robot
def _targets(robot, rng, count, pose):
    data = kinematics.make_data(robot)
    for _ in range(count):
        q = random_q(robot, rng)
        T = kinematics.tool_pose(robot, data, q)
        start = np.clip(q + rng.normal(size=robot.n) * 0.05, robot.lower, robot.upper)
        yield PoseTarget(T[:3, 3], T[:3, :3] if pose else None), start


def _check(robot, res, target):
    assert res.success, res.message
    T = kinematics.tool_pose(robot, kinematics.make_data(robot), res.q)
    assert np.linalg.norm(T[:3, 3] - target.position) < 1e-10
    if target.rotation is not None:
        assert np.linalg.norm(so3_log(np.ascontiguousarray(T[:3, :3] @ target.rotation.T))) < 1e-10
    assert robot.within_limits(res.q)


@pytest.mark.slow
@pytest.mark.parametrize("name", BUILTIN_ROBOTS)
@pytest.mark.parametrize("pose", [False, True])
@pytest.mark.parametrize("decoupled", [False, True])
def test_reachable_targets(robots, name, pose, decoupled):
    robot = robots[name]
    solver = SLA(decoupled=decoupled)
    ok = 0
    targets = list(_targets(robot, np.random.default_rng(7), 20, pose))
    for target, start in targets:
        res = solver.solve(robot, target, start)
        if res.success:
            _check(robot, res, target)
            ok += 1
        else:
            assert res.message and res.residual > 0
    # random starts near (not at) the answer: a start on the other side of a singularity
    # (e.g. the PUMA elbow) cannot reach that branch locally and is reported as unreachable
    assert ok >= 18


@pytest.mark.parametrize("source", ["ur5", "panda"])
def test_urdf_robots(source):
    robot = robot_from_config({"kind": "urdf", "source": f"example_robot_data:{source}"})
    solver = SLA()
    for target, start in _targets(robot, np.random.default_rng(8), 10, True):
        _check(robot, solver.solve(robot, target, start), target)


# ------------------------------------------------------------------ 7-DOF reference (docs/method.md §2.4)
CESAR_PREVIOUS = np.array([91.21, -10.99, 16.35, 13.71, 0.5796, -89.81, -63.14]) * DEG
CESAR_TARGET = PoseTarget(np.array([0.20, 0.35, -0.60]),
                          np.array([[0, 1, 0], [1, 0, 0], [0, 0, -1.0]]))


def _slsqp_min_movement(robot, target, q_prev, extra=(), active=None):
    data = kinematics.make_data(robot)
    active = np.arange(robot.n) if active is None else np.asarray(active)

    def full(x):
        q = q_prev.copy()
        q[active] = x
        return q

    def task(x):
        T = kinematics.tool_pose(robot, data, full(x))
        res = [T[:3, 3] - target.position]
        if target.rotation is not None:
            res.append(so3_log(np.ascontiguousarray(T[:3, :3] @ target.rotation.T)))
        return np.concatenate(res)

    cons = [{"type": "eq", "fun": task}] + [{"type": "ineq", "fun": (lambda x, c=c: -c(full(x)))}
                                            for c in extra]
    out = minimize(lambda x: np.sum((x - q_prev[active]) ** 2), q_prev[active],
                   jac=lambda x: 2 * (x - q_prev[active]), method="SLSQP", constraints=cons,
                   bounds=list(zip(robot.lower[active], robot.upper[active])),
                   options={"ftol": 1e-15, "maxiter": 1000})
    assert out.success, out.message
    return full(out.x)


def test_redundant_reference_task_minimum_movement(robots):
    robot = robots["cesar7"]
    res = SLA(restarts=0).solve(robot, CESAR_TARGET, CESAR_PREVIOUS)  # the local method
    _check(robot, res, CESAR_TARGET)
    ref = _slsqp_min_movement(robot, CESAR_TARGET, CESAR_PREVIOUS)
    d_sla = np.linalg.norm(res.q - CESAR_PREVIOUS)
    d_ref = np.linalg.norm(ref - CESAR_PREVIOUS)
    assert d_sla <= d_ref * (1 + 1e-9)
    np.testing.assert_allclose(res.q, ref, atol=1e-5)


def test_redundant_position_only_minimum_movement(robots):
    robot = robots["cesar7"]
    data = kinematics.make_data(robot)
    target = PoseTarget(kinematics.tool_pose(robot, data, CESAR_PREVIOUS)[:3, 3]
                        + np.array([0.05, -0.1, 0.05]))
    res = SLA(restarts=0).solve(robot, target, CESAR_PREVIOUS)  # the local method
    _check(robot, res, target)
    ref = _slsqp_min_movement(robot, target, CESAR_PREVIOUS)
    assert np.linalg.norm(res.q - CESAR_PREVIOUS) <= np.linalg.norm(ref - CESAR_PREVIOUS) * (1 + 1e-8)
    np.testing.assert_allclose(res.q, ref, atol=1e-5)


# ------------------------------------------------------------------ extra constraints
def _cesar_constraint_case(robots, entry):
    robot = robots["cesar7"]
    data = kinematics.make_data(robot)
    target = PoseTarget(kinematics.tool_pose(robot, data, CESAR_PREVIOUS)[:3, 3]
                        + np.array([0.05, -0.1, 0.05]))
    cs = parse_constraints([entry], robot)
    free = SLA(decoupled=True).solve(robot, target, CESAR_PREVIOUS)
    res = SLA(decoupled=True, constraints=cs).solve(robot, target, CESAR_PREVIOUS)
    return robot, data, target, free, res


def test_plane_constraint(robots):
    entry = {"type": "plane", "link": 3, "point": [0, 0, 0], "normal": [0, 1, 0], "offset": -0.15}
    robot, data, target, free, res = _cesar_constraint_case(robots, entry)
    y = lambda q: kinematics.point_position(robot, data, q, 3, np.zeros(3))[1]
    assert y(free.q) < -0.16  # the unconstrained solution violates it
    _check(robot, res, target)
    assert y(res.q) >= -0.15 - 1e-10
    ref = _slsqp_min_movement(robot, target, CESAR_PREVIOUS, [lambda q: -0.15 - y(q)],
                              active=range(4))
    np.testing.assert_allclose(res.q, ref, atol=1e-5)


def test_sphere_constraint(robots):
    robot = robots["cesar7"]
    data = kinematics.make_data(robot)
    _, _, _, free, _ = _cesar_constraint_case(robots, {"type": "linear", "A": [[0] * 7], "b": [1]})
    center = kinematics.point_position(robot, data, free.q, 3, np.zeros(3))
    entry = {"type": "sphere", "link": 3, "center": center.tolist(), "radius": 0.05}
    robot, data, target, free, res = _cesar_constraint_case(robots, entry)
    dist = lambda q: np.linalg.norm(kinematics.point_position(robot, data, q, 3, np.zeros(3)) - center)
    _check(robot, res, target)
    assert dist(res.q) >= 0.05 - 1e-10
    ref = _slsqp_min_movement(robot, target, CESAR_PREVIOUS, [lambda q: 0.05 - dist(q)],
                              active=range(4))
    assert np.linalg.norm(res.q - CESAR_PREVIOUS) <= np.linalg.norm(ref - CESAR_PREVIOUS) + 1e-6


def test_hook_constraint(robots, monkeypatch):
    from . import ik_hooks

    monkeypatch.setenv("FLEXARM_TRUSTED_HOOKS", "tests.ik_hooks")
    robot = robots["t3r3"]
    data = kinematics.make_data(robot)
    q_prev = np.array([0, 30, -60, 0, 0, 0]) * DEG  # elbow at z = 0.51 m: violates the hook
    q_goal = np.array([10, 70, -100, 0, 0, 0]) * DEG  # elbow at z = 0.95 m
    target = PoseTarget(kinematics.tool_pose(robot, data, q_goal)[:3, 3])
    cs = parse_constraints([{"type": "hook", "function": "tests.ik_hooks:elbow_above"}], robot)
    res = SLA(constraints=cs).solve(robot, target, q_prev)
    _check(robot, res, target)
    z = kinematics.point_position(robot, data, res.q, 2, np.zeros(3))[2]
    assert z >= ik_hooks.ELBOW_MIN_Z - 1e-10


def test_untrusted_hook_module_is_refused_before_import(robots, monkeypatch):
    import sys

    monkeypatch.delenv("FLEXARM_TRUSTED_HOOKS", raising=False)
    monkeypatch.delitem(sys.modules, "tests.ik_hooks", raising=False)
    with pytest.raises(ConfigError, match="not trusted"):
        parse_constraints([{"type": "hook", "function": "tests.ik_hooks:elbow_above"}],
                          robots["t3r3"])
    assert "tests.ik_hooks" not in sys.modules
    with pytest.raises(ConfigError, match="not trusted"):
        parse_constraints([{"type": "hook", "function": "os:system"}], robots["t3r3"])


def test_contradictory_linear_constraints_rejected(robots, monkeypatch):
    monkeypatch.setenv("FLEXARM_TRUSTED_HOOKS", "no_such_module")
    with pytest.raises(ConfigError, match="contradict"):
        parse_constraints([{"type": "linear", "A": [[1, 0, 0, 0, 0, 0], [-1, 0, 0, 0, 0, 0]],
                            "b": [10, -20]}], robots["t3r3"])
    with pytest.raises(ConfigError, match="type"):
        parse_constraints([{"type": "cube"}], robots["t3r3"])
    with pytest.raises(ConfigError, match="import"):
        parse_constraints([{"type": "hook", "function": "no_such_module:f"}], robots["t3r3"])


# ------------------------------------------------------------------ bad input
def test_unreachable_target_is_reported(robots):
    robot = robots["t3r3"]
    res = SLA().solve(robot, PoseTarget(np.array([5.0, 0, 0])), np.array([0, 45, -60, 0, 0, 0]) * DEG)
    assert not res.success
    assert res.message.startswith("unreachable")
    assert res.residual == pytest.approx(5.0 - 1.016 - 1.5113, abs=1e-3)


def test_seed_outside_limits_is_clipped_with_note(robots):
    robot = robots["stanford"]
    data = kinematics.make_data(robot)
    q = np.array([30, 40, 0.4, 0, 0, 0]) * np.where(robot.revolute, DEG, 1.0)
    target = PoseTarget(kinematics.tool_pose(robot, data, q)[:3, 3])
    start = q.copy()
    start[2] = 2.0  # d3 beyond 0.635 m
    res = SLA().solve(robot, target, start)
    _check(robot, res, target)
    assert "outside the joint limits" in res.message


def test_singular_start(robots):
    robot = robots["t3r3"]
    data = kinematics.make_data(robot)
    stretched = np.zeros(6)  # arm straight out along x: the Jacobian loses rank
    target = PoseTarget(kinematics.tool_pose(robot, data, stretched)[:3, 3] - [0.3, 0, 0])
    res = SLA().solve(robot, target, stretched)
    _check(robot, res, target)


def test_infeasible_nonlinear_constraint_reported(robots):
    robot = robots["t3r3"]
    data = kinematics.make_data(robot)
    q = np.array([0, 45, -60, 0, 0, 0]) * DEG
    target = PoseTarget(kinematics.tool_pose(robot, data, q)[:3, 3])
    cs = parse_constraints([{"type": "plane", "link": 2, "normal": [0, 0, 1], "offset": 5.0}], robot)
    res = SLA(constraints=cs).solve(robot, target, q)
    assert not res.success
    assert "constraint" in res.message


# PUMA-560 targets within 1° of the stretched-elbow fold (θ3 ≈ 92.7°), seeded a few degrees
# away on the far side: the linearisation has a saddle on the fold (the LP steps onto it and
# then crawls), found among random reachable targets of the benchmark; (q_true, seed) in deg.
FOLD_CASES = [
    ([-25.388, 2.4169, 93.1125, 16.3034, 4.0725, -208.9872],
     [-24.2886, 4.7322, 95.7806, 16.9162, 2.8476, -209.9074]),
    ([-9.5827, 1.5376, 92.5958, 22.3934, -89.4152, 247.3564],
     [-9.788, 5.2036, 93.5076, 21.2664, -90.6804, 253.9688]),
    ([-98.8354, -175.6768, 92.0806, -84.0332, 45.0319, -37.6391],
     [-101.2537, -172.8336, 94.0102, -79.1468, 50.2698, -40.3533]),
]


@pytest.mark.parametrize("q_true, seed", FOLD_CASES)
def test_puma_targets_at_the_elbow_fold(robots, q_true, seed):
    robot = robots["puma560"]
    T = kinematics.tool_pose(robot, kinematics.make_data(robot), np.radians(q_true))
    target = PoseTarget(T[:3, 3], T[:3, :3])
    res = SLA().solve(robot, target, np.radians(seed))
    _check(robot, res, target)
    # the case is a real fold case: without the crawl restart the loop runs out of iterations
    prob = make_problem(robot, target, np.radians(seed), None, None)
    _, params, loop = prob.evaluator()
    opts = sla_options(tol=5e-11, delta0=np.radians(11.5), delta_max=np.radians(23.0),
                       crawl_iters=10**9)
    out = loop(params, prob.q_start, prob.q_prev, robot.lower, robot.upper, np.arange(6),
               np.ones(6), 3, opts)
    assert out[1] == MAX_ITER and out[3] > 1e-8
