"""One conformance suite for every rate solver (configs/rates/*.yaml, each installed QP backend
of ``rates=qp``, and entry points).

Contract, checked against numpy's least squares (an independent solver): a square nonsingular
J x = b gives x = J⁻¹b; a redundant one gives J x = b with ‖x‖ no smaller than the minimum-norm
solution; an over-determined inconsistent one cannot beat the least-squares residual; bounds
that exclude J x = b are respected or the result says success=False; NaN input or empty bounds
raise SolverError naming the problem; the same input gives the same output.
"""

from __future__ import annotations

import numpy as np
import pytest

from flexarm.pipeline.errors import SolverError
from flexarm.pipeline.protocols import RateProblem, RateResult, RateSolver
from flexarm.pipeline.rates.config import build_rates
from flexarm.pipeline.robot import kinematics as kin
from flexarm.plugins.rates.qp import installed_backends
from tests._conformance import builtin_robot, plugin_nodes

NODES = plugin_nodes("rates")
VARIANTS = {f"qp:{b}": {**NODES["qp"], "backend": b} for b in installed_backends()} \
    if "qp" in NODES else {}
NAMES = sorted({n for n in NODES if n != "qp"} | set(VARIANTS))
TOL = 1e-8
#: Box's complex method is a derivative-free search that stops at a residual of 1e-7
#: (configs/rates/complex.yaml): its x is as accurate as cond(J) × 1e-7 allows
TOLERANCES = {"complex": 1e-6}


def tol(name: str) -> float:
    return TOLERANCES.get(name, TOL)


@pytest.fixture(scope="module")
def robot():
    return builtin_robot("puma560")


def node(name: str) -> dict:
    return VARIANTS.get(name) or NODES[name]


def make(name: str, robot) -> RateSolver:
    solver, _ = build_rates(node(name), robot)
    return solver


def free(n: int) -> tuple[np.ndarray, np.ndarray]:
    return np.full(n, -np.inf), np.full(n, np.inf)


def test_registry_lists_every_config_and_backend():
    from tests._conformance import ROOT

    on_disk = {p.stem for p in (ROOT / "configs" / "rates").glob("*.yaml")}
    assert on_disk <= set(NODES) and {"qp", "simplex", "sla", "lsm"} <= on_disk
    assert {"qp:active_set", "qp:daqp", "qp:osqp", "qp:piqp", "qp:proxqp"} <= set(NAMES)


@pytest.mark.parametrize("name", NAMES)
def test_config_builds_a_working_plugin(name, robot):
    assert isinstance(make(name, robot), RateSolver)


def robot_jacobian(robot, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    q = rng.uniform(robot.lower / 2, robot.upper / 2)
    return kin.tool_jacobian(robot, kin.make_data(robot), q)


@pytest.mark.parametrize("name", NAMES)
def test_square_system_matches_numpy(name, robot):
    solver = make(name, robot)
    rng = np.random.default_rng(5)
    for J in (robot_jacobian(robot, 1), rng.standard_normal((6, 6)) + 3 * np.eye(6)):
        b = rng.standard_normal(6)
        ref = np.linalg.lstsq(J, b, rcond=None)[0]
        res = solver.solve(RateProblem(J, b, *free(6)))
        assert isinstance(res, RateResult) and res.success, res.message
        np.testing.assert_allclose(res.x, ref, rtol=0, atol=tol(name) * (1 + np.abs(ref).max()))


@pytest.mark.parametrize("name", NAMES)
def test_redundant_system_is_solved_with_no_less_than_minimum_norm(name, robot):
    J = robot_jacobian(robot, 2)[:3]  # 3 equations, 6 unknowns
    b = np.array([0.1, -0.2, 0.05])
    ref = np.linalg.lstsq(J, b, rcond=None)[0]  # the minimum-norm solution
    res = make(name, robot).solve(RateProblem(J, b, *free(6)))
    assert res.success, res.message
    assert np.linalg.norm(J @ res.x - b) < tol(name)
    assert np.linalg.norm(res.x) >= np.linalg.norm(ref) * (1 - 1e-9)


@pytest.mark.parametrize("name", NAMES)
def test_overdetermined_residual_no_better_than_least_squares(name, robot):
    rng = np.random.default_rng(9)
    J = rng.standard_normal((6, 3))
    b = rng.standard_normal(6)
    ref = np.linalg.lstsq(J, b, rcond=None)[0]
    res = make(name, robot).solve(RateProblem(J, b, *free(3)))
    assert np.all(np.isfinite(res.x))
    assert np.linalg.norm(J @ res.x - b) >= np.linalg.norm(J @ ref - b) * (1 - 1e-9)
    assert res.residual > 0.1  # it says what it could not remove


@pytest.mark.parametrize("name", NAMES)
def test_bounds_respected_or_failure_reported(name, robot):
    J = robot_jacobian(robot, 3)
    b = 10 * np.ones(6)  # needs large rates
    lo, hi = np.full(6, -0.1), np.full(6, 0.1)
    res = make(name, robot).solve(RateProblem(J, b, lo, hi))
    inside = bool(np.all(res.x >= lo - 1e-9) and np.all(res.x <= hi + 1e-9))
    assert not res.success and res.message
    assert inside or "violated" in res.message


@pytest.mark.parametrize("name", NAMES)
@pytest.mark.parametrize("bad", ["nan", "crossed-bounds"])
def test_bad_problem_raises_a_clear_error(name, bad, robot):
    J = robot_jacobian(robot, 4)
    b = np.ones(6)
    lo, hi = free(6)
    if bad == "nan":
        J = J.copy()
        J[0, 0] = np.nan
    else:
        lo, hi = np.full(6, 1.0), np.full(6, -1.0)
    with pytest.raises(SolverError, match="NaN|empty"):
        make(name, robot).solve(RateProblem(J, b, lo, hi))


@pytest.mark.parametrize("name", NAMES)
def test_same_input_same_output(name, robot):
    J = robot_jacobian(robot, 6)[:3]
    b = np.array([0.3, 0.1, -0.2])
    lo, hi = np.full(6, -0.5), np.full(6, 0.5)
    a = make(name, robot).solve(RateProblem(J, b, lo, hi))
    c = make(name, robot).solve(RateProblem(J, b, lo, hi))
    assert np.array_equal(a.x, c.x) and a.success == c.success
