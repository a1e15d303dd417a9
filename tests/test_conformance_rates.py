"""One conformance suite for every rate solver (configs/rates/*.yaml, each installed QP backend
of ``rates=qp``, and entry points).

Contract, each part checked against a solver the plugins do not use: a square nonsingular
J x = b gives x = J⁻¹b (numpy); a redundant one gives J x = b with the solution the plugin's
objective selects — the minimum-norm one for least-squares plugins (numpy's pinv), the minimum
L1 norm for the L1 plugins (HiGHS LP through scipy); an over-determined inconsistent one gives
the least-squares minimiser (numpy) or the least-absolute-residual optimum (HiGHS) and says
success=False; under active bounds and rows every plugin that solves the constrained problem
returns a point the certificate module (:mod:`pipeline.optim.certificate`, duals recovered by
itself) certifies optimal for its objective, at the optimum of PIQP / scipy's lsq_linear /
HiGHS; bounds that exclude J x = b are respected or the result says success=False; NaN input or
empty bounds raise SolverError naming the problem; the same input gives the same output.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
import qpsolvers
from scipy.optimize import linprog, lsq_linear

from flexarm.pipeline.optim import certificate as cert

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


@functools.cache
def traits(name: str) -> type:
    """The plugin's class: it declares what the suite checks it against (``residual_norm``,
    ``reaches_kkt_point``, ``selects_among_exact``, ``accuracy``; pipeline.protocols
    .RateSolverDefaults), so a copy under a new name is checked as the original."""
    solver, _ = build_rates(node(name), builtin_robot("puma560"))
    return type(solver)


def tol(name: str) -> float:
    return traits(name).accuracy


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


def is_l1(name: str) -> bool:
    return traits(name).residual_norm == "l1"


def highs_l1(J, b, A_ub=None, b_ub=None, lower=None, upper=None, minimise_x=False):
    """HiGHS (scipy.optimize.linprog) on min ‖J x − b‖₁ under the bounds and rows, or with
    ``minimise_x`` on min ‖x‖₁ s.t. J x = b. Returns (x, optimum)."""
    m, n = J.shape
    lo = np.full(n, -np.inf) if lower is None else lower
    hi = np.full(n, np.inf) if upper is None else upper
    if minimise_x:   # x = s⁺ − s⁻
        res = linprog(np.ones(2 * n), A_eq=np.hstack([J, -J]), b_eq=b, bounds=(0, None),
                      method="highs")
        return res.x[:n] - res.x[n:], res.fun
    A_eq = np.hstack([J, -np.eye(m), np.eye(m)])
    G = None if A_ub is None else np.hstack([A_ub, np.zeros((A_ub.shape[0], 2 * m))])
    res = linprog(np.r_[np.zeros(n), np.ones(2 * m)], A_ub=G, b_ub=b_ub, A_eq=A_eq, b_eq=b,
                  bounds=list(zip(lo, hi)) + [(0, None)] * (2 * m), method="highs")
    assert res.status == 0, res.message
    return res.x[:n], res.fun


@pytest.mark.parametrize("name", NAMES)
def test_redundant_system_gives_the_solution_its_objective_selects(name, robot):
    J = robot_jacobian(robot, 2)[:3]  # 3 equations, 6 unknowns
    b = np.array([0.1, -0.2, 0.05])
    res = make(name, robot).solve(RateProblem(J, b, *free(6)))
    assert res.success, res.message
    assert np.linalg.norm(J @ res.x - b) < tol(name)
    if not traits(name).selects_among_exact:
        return
    if is_l1(name):   # the δ‖x‖₁ term: the exact solution of least L1 norm (HiGHS)
        _, best = highs_l1(J, b, minimise_x=True)
        assert np.abs(res.x).sum() == pytest.approx(best, rel=1e-7)
    else:             # the minimum-norm solution (numpy)
        ref = np.linalg.pinv(J) @ b
        np.testing.assert_allclose(res.x, ref, rtol=0, atol=tol(name) * (1 + np.abs(ref).max()))


@pytest.mark.parametrize("name", NAMES)
def test_overdetermined_gives_the_optimum_of_its_objective(name, robot):
    rng = np.random.default_rng(9)
    J = rng.standard_normal((6, 3))
    b = rng.standard_normal(6)
    res = make(name, robot).solve(RateProblem(J, b, *free(3)))
    assert np.all(np.isfinite(res.x))
    assert not res.success and res.residual > 0.1  # it says what it could not remove
    if is_l1(name):
        _, best = highs_l1(J, b)
        assert np.abs(J @ res.x - b).sum() == pytest.approx(best, rel=1e-8)
    else:
        ref = np.linalg.lstsq(J, b, rcond=None)[0]
        np.testing.assert_allclose(res.x, ref, rtol=0, atol=tol(name) * (1 + np.abs(ref).max()))


def constrained_problem(robot, rows: bool) -> RateProblem:
    """Large rates asked within ±0.1 (most bounds active), optionally a general row too."""
    J = robot_jacobian(robot, 3)
    b = np.array([1.0, -0.5, 0.8, 0.3, -0.6, 0.4])
    lo, hi = np.full(6, -0.1), np.full(6, 0.1)
    if not rows:
        return RateProblem(J, b, lo, hi)
    return RateProblem(J, b, lo, hi, np.array([[1.0, 1.0, 1.0, 0.0, 0.0, 0.0]]),
                       np.array([0.0]))


def objective_certificate(name: str, p: RateProblem, x: np.ndarray) -> cert.Certificate:
    """The certificate module's check of x on the plugin's own problem (duals it recovers)."""
    J, b, lo, hi, A, c = p.J, p.b, p.lower, p.upper, p.A_ub, p.b_ub
    A = np.zeros((0, 6)) if A.size == 0 else A
    c = np.zeros(0) if A.shape[0] == 0 else c
    if not is_l1(name):
        return cert.certify_qp(J.T @ J, -J.T @ b, x, A, c, np.zeros((0, 6)), np.zeros(0), lo, hi)
    m = J.shape[0]   # min Σ(r⁺ + r⁻) s.t. J x − r⁺ + r⁻ = b over [x, r⁺, r⁻]
    r = J @ x - b
    z = np.r_[x, np.maximum(r, 0.0), np.maximum(-r, 0.0)]
    g = np.r_[np.zeros(6), np.ones(2 * m)]
    A_eq = np.hstack([J, -np.eye(m), np.eye(m)])
    G = np.hstack([A, np.zeros((A.shape[0], 2 * m))])
    zl, zu = np.r_[lo, np.zeros(2 * m)], np.r_[hi, np.full(2 * m, np.inf)]
    y_ub, y_eq = cert.recover_duals(g, z, G, c, A_eq, b, zl, zu)
    return cert.check_optimal(g, z, G, c, A_eq, b, zl, zu, y_ub, y_eq, float(g @ z))


@pytest.mark.parametrize("rows", [False, True], ids=["box", "box+row"])
@pytest.mark.parametrize("name", NAMES)
def test_constrained_answer_is_certified_and_matches_an_oracle(name, rows, robot):
    p = constrained_problem(robot, rows)
    res = make(name, robot).solve(p)
    c = objective_certificate(name, p, res.x)
    if not traits(name).reaches_kkt_point:
        assert not res.success
        return
    assert c.passed, c.detail
    assert not res.success and "residual" in res.message   # b is out of reach: said so
    if np.isfinite(res.dual_residual):   # the plugin's own certificate, where it measures one
        assert max(res.primal_residual, res.dual_residual, res.gap) <= 1e-7, res.message
    J, b = p.J, p.b
    if is_l1(name):
        _, best = highs_l1(J, b, p.A_ub if rows else None, p.b_ub if rows else None,
                           p.lower, p.upper)
        assert np.abs(J @ res.x - b).sum() == pytest.approx(best, rel=1e-8)
        return
    if rows:
        ref = qpsolvers.solve_qp(J.T @ J, -J.T @ b, p.A_ub, p.b_ub, lb=p.lower, ub=p.upper,
                                 solver="piqp", eps_abs=1e-11, eps_rel=0.0)
    else:
        ref = lsq_linear(J, b, bounds=(p.lower, p.upper), method="bvls", tol=1e-14).x
    assert np.linalg.norm(J @ res.x - b) == pytest.approx(np.linalg.norm(J @ ref - b), rel=1e-8)
    np.testing.assert_allclose(res.x, ref, rtol=0, atol=1e-6)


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
