"""One conformance suite for every position-IK plugin (configs/ik/*.yaml and entry points).

Contract: the plugin is built from its config as a run builds it and implements PositionIK;
FK(IK(x)) = x for targets made by forward kinematics of random configurations (an independent
check: the solver never sees the configuration) on a 6R arm (PUMA-560) and an arm with a
prismatic joint (Stanford), inside the limits; an unreachable target gives success=False with a
message (not an exception, not a "success"); the same input gives the same output.
"""

from __future__ import annotations

import numpy as np
import pytest

from flexarm.pipeline.ik.config import build_ik
from flexarm.pipeline.protocols import IKResult, PoseTarget, PositionIK
from flexarm.pipeline.robot import kinematics as kin
from tests._conformance import builtin_robot, plugin_nodes

NODES = plugin_nodes("ik")
ROBOTS = ("puma560", "stanford")
FK_TOL = 1e-9  # m


@pytest.fixture(scope="module")
def robots():
    return {name: builtin_robot(name) for name in ROBOTS}


def make(name: str, robot) -> PositionIK:
    solver, _ = build_ik(NODES[name], robot)
    return solver


def test_registry_lists_every_config():
    from tests._conformance import ROOT

    on_disk = {p.stem for p in (ROOT / "configs" / "ik").glob("*.yaml")}
    assert on_disk <= set(NODES) and {"sla", "lsm", "complex"} <= on_disk


@pytest.mark.parametrize("name", sorted(NODES))
def test_config_builds_a_working_plugin(name, robots):
    solver = make(name, robots["puma560"])
    assert isinstance(solver, PositionIK), f"ik={name}: {type(solver)} is not a PositionIK"


def targets(robot, count: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(q_true (count, n), tool positions (count, 3)) inside the middle half of the limits."""
    rng = np.random.default_rng(seed)
    lo, hi = robot.lower, robot.upper
    mid, half = (lo + hi) / 2, (hi - lo) / 4
    q = rng.uniform(mid - half, mid + half, size=(count, robot.n))
    data = kin.make_data(robot)
    return q, np.array([kin.tool_pose(robot, data, qk)[:3, 3] for qk in q])


@pytest.mark.parametrize("robot_name", ROBOTS)
@pytest.mark.parametrize("name", sorted(NODES))
def test_fk_of_solution_is_the_target(name, robot_name, robots):
    robot = robots[robot_name]
    solver = make(name, robot)
    data = kin.make_data(robot)
    q_true, x = targets(robot, 5, seed=7)
    rng = np.random.default_rng(11)
    for k in range(len(x)):
        start = np.clip(q_true[k] + rng.uniform(-0.05, 0.05, robot.n), robot.lower, robot.upper)
        res = solver.solve(robot, PoseTarget(x[k]), start)
        assert isinstance(res, IKResult)
        assert res.success, f"ik={name} {robot_name} sample {k}: {res.message}"
        assert robot.within_limits(res.q, tol=1e-9)
        err = np.linalg.norm(kin.tool_pose(robot, data, res.q)[:3, 3] - x[k])
        assert err < FK_TOL, f"ik={name} {robot_name} sample {k}: |FK(q) - x| = {err:.3g} m"
        assert res.residual < 10 * FK_TOL


@pytest.mark.parametrize("name", sorted(NODES))
def test_unreachable_target_is_reported_not_solved(name, robots):
    robot = robots["puma560"]
    start = (robot.lower + robot.upper) / 2
    res = make(name, robot).solve(robot, PoseTarget(np.array([5.0, 0.0, 0.0])), start)
    assert not res.success and res.message
    assert np.all(np.isfinite(res.q)) and robot.within_limits(res.q, tol=1e-9)
    assert res.residual > 1.0  # the error it could not remove, in m


@pytest.mark.parametrize("name", sorted(NODES))
def test_same_input_same_output(name, robots):
    robot = robots["stanford"]
    _, x = targets(robot, 1, seed=3)
    start = (robot.lower + robot.upper) / 2
    a = make(name, robot).solve(robot, PoseTarget(x[0]), start)
    b = make(name, robot).solve(robot, PoseTarget(x[0]), start)
    assert np.array_equal(a.q, b.q) and a.iterations == b.iterations and a.success == b.success
