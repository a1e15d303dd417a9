"""Conformance of every rate plugin and qp backend: exact, redundant, over-determined, singular."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize as so
from hypothesis import given, settings
from hypothesis import strategies as st

from flexarm.pipeline.errors import SolverError
from flexarm.pipeline.protocols import RateProblem, RateSolver
from flexarm.pipeline.rates.problem import RateOptions, task_jacobian
from flexarm.pipeline.robot.kinematics import make_data, tool_jacobian
from tests.test_rates_support import (FREE, QP_BACKENDS, all_solvers, arm3, bounded_solvers,
                                      problems_at)
from flexarm.plugins.rates.qp import QPRateSolver

SOLVERS = all_solvers()
IDS = [s[0] for s in SOLVERS]
LP_IDS = ["simplex", "karmarkar"]   # L1 solvers: vertex answers, checked against HiGHS


# every qp backend, own or qpsolvers (the latter finished by the shared active-set polish), ends
# at the exact KKT point: errors ≤ 3e-13 on the square cases, ≤ 2e-10 against pinv and ≤ 5e-11
# against the own solver on the redundant and singular ones (measured); the bounds below keep a
# margin of ~5–30× over those figures
EXACT = 1e-11      # square, non-singular: x against J⁻¹b
AGREE = 1e-9       # redundant / singular / constrained: x against pinv or the own solver
BASE = {"t3r3": [0, 30, -60, 0, 40, 0], "puma560": [0, -45, 135, 0, 45, 0],
        "cesar7": [20, -30, 20, 60, 10, -40, 30], "t3r3_arm": [0, 30, -60]}


def _generic_state(robot, seed):
    """A well-conditioned configuration near the robot's base pose, random rates."""
    rng = np.random.default_rng(seed)
    q = np.radians(rng.uniform(-15, 15, robot.n) + BASE[robot.name])
    return q, rng.uniform(-1, 1, robot.n), rng.uniform(-3, 3, robot.n)


@pytest.mark.parametrize("sid", IDS)
@pytest.mark.parametrize("case", ["t3r3-pose", "puma560-pose", "arm3-position"])
def test_square_nonsingular_returns_inverse(robots, case, sid):
    solver = dict(SOLVERS)[sid]
    tol = EXACT
    name, kind = case.split("-")
    robot = arm3() if name == "arm3" else robots[name]
    dim = 6 if kind == "pose" else 3
    q, qd, qdd = _generic_state(robot, 1)
    pv, pa = problems_at(robot, q, qd, qdd, dim)
    assert np.linalg.cond(pv.J) < 100
    rv, ra = solver.solve(pv), solver.solve(pa)
    assert isinstance(solver, RateSolver)
    assert rv.success and ra.success, (rv.message, ra.message)
    np.testing.assert_allclose(rv.x, np.linalg.solve(pv.J, pv.b), rtol=0, atol=tol)
    np.testing.assert_allclose(rv.x, qd, rtol=0, atol=tol)
    np.testing.assert_allclose(ra.x, qdd, rtol=0, atol=tol)
    assert rv.residual < 1e-9 and ra.residual < 1e-9


@pytest.mark.parametrize("solver", [s[1] for s in SOLVERS], ids=IDS)
def test_square_with_inactive_bounds(robots, solver):
    robot = robots["t3r3"]
    q, qd, qdd = _generic_state(robot, 2)
    qd, qdd = 0.3 * qd * robot.max_velocity, 0.3 * qdd * robot.max_acceleration / 3
    pv, pa = problems_at(robot, q, qd, qdd, 6, RateOptions(), dt=0.01)
    assert np.all(np.isfinite(pv.lower))
    rv, ra = solver.solve(pv), solver.solve(pa)
    np.testing.assert_allclose(rv.x, qd, rtol=0, atol=EXACT)
    np.testing.assert_allclose(ra.x, qdd, rtol=0, atol=EXACT)


@pytest.mark.parametrize("sid", [i for i in IDS if i not in LP_IDS])
@pytest.mark.parametrize("case", ["cesar7-pose", "t3r3-position"])
def test_redundant_unconstrained_is_minimum_norm(robots, case, sid):
    solver = dict(SOLVERS)[sid]
    name, kind = case.split("-")
    robot = robots[name]
    q, qd, qdd = _generic_state(robot, 3)
    pv, _ = problems_at(robot, q, qd, qdd, 6 if kind == "pose" else 3)
    assert pv.J.shape[0] < pv.J.shape[1]
    r = solver.solve(pv)
    assert r.success, r.message
    np.testing.assert_allclose(r.x, np.linalg.pinv(pv.J) @ pv.b, rtol=0, atol=AGREE)


@pytest.mark.parametrize("sid", LP_IDS)
def test_redundant_lp_solves_with_few_moving_joints(robots, sid):
    robot = robots["cesar7"]
    q, qd, qdd = _generic_state(robot, 3)
    pv, _ = problems_at(robot, q, qd, qdd, 6)
    r = dict(SOLVERS)[sid].solve(pv)
    assert r.success and r.residual < 1e-9
    assert np.sum(np.abs(r.x) > 1e-12) <= 6   # a vertex: at most rank(J) joints move


def _redundant_constrained(robots):
    """cesar7 pose problem whose minimum-norm solution breaks tight bounds and one row."""
    robot = robots["cesar7"]
    q, qd, _ = _generic_state(robot, 4)
    data = make_data(robot)
    J = task_jacobian(tool_jacobian(robot, data, q), 6)
    b = J @ qd
    x_mn = np.linalg.pinv(J) @ b
    bound = 0.6 * np.abs(x_mn).max()
    row = np.ones(7)
    return RateProblem(J=J, b=b, lower=np.full(7, -bound), upper=np.full(7, bound),
                       A_ub=row[None, :], b_ub=np.array([0.5 * abs(row @ x_mn)]))


def test_redundant_constrained_qp_backends_agree_and_hold_constraints(robots):
    p = _redundant_constrained(robots)
    # the optimal residual is unique: compare with SciPy (SLSQP on the same constraints)
    ref = so.minimize(lambda x: np.sum((p.J @ x - p.b) ** 2), np.zeros(7),
                      jac=lambda x: 2 * p.J.T @ (p.J @ x - p.b), method="SLSQP",
                      bounds=list(zip(p.lower, p.upper)),
                      constraints=[{"type": "ineq", "fun": lambda x: p.b_ub - p.A_ub @ x,
                                    "jac": lambda x: -p.A_ub}],
                      options={"ftol": 1e-20, "maxiter": 1000})
    ref_res = np.linalg.norm(p.J @ ref.x - p.b)
    assert ref_res > 1e-3   # the constraints really bind
    xs = {}
    for b in QP_BACKENDS:
        r = QPRateSolver(backend=b).solve(p)
        assert np.all(r.x >= p.lower - 1e-8) and np.all(r.x <= p.upper + 1e-8)
        assert p.A_ub @ r.x <= p.b_ub + 1e-8
        assert r.residual == pytest.approx(ref_res, rel=1e-6)
        assert not r.success and "not removed" in r.message
        xs[b] = r.x
    for b, x in xs.items():
        np.testing.assert_allclose(x, xs["active_set"], rtol=0, atol=AGREE, err_msg=b)


@pytest.mark.parametrize("sid", ["simplex", "karmarkar", "sla"])
def test_redundant_constrained_other_bounded_solvers(robots, sid):
    p = _redundant_constrained(robots)
    r = dict(SOLVERS)[sid].solve(p)
    assert np.all(r.x >= p.lower - 1e-8) and np.all(r.x <= p.upper + 1e-8)
    assert p.A_ub @ r.x <= p.b_ub + 1e-8
    if sid == "sla":
        assert r.residual == pytest.approx(QPRateSolver().solve(p).residual, rel=1e-9)


def _l1_reference(p) -> float:
    """min ‖J x − b‖₁ under the bounds, built independently for scipy's HiGHS."""
    m, n = p.J.shape
    c = np.concatenate([np.zeros(n), np.ones(2 * m)])
    A_eq = np.hstack([p.J, -np.eye(m), np.eye(m)])
    bounds = list(zip(p.lower, p.upper)) + [(0, None)] * (2 * m)
    res = so.linprog(c, A_eq=A_eq, b_eq=p.b, bounds=bounds, method="highs")
    return res.fun


def test_overdetermined_least_squares_and_l1():
    robot = arm3()
    q, qd, _ = _generic_state(robot, 5)
    data = make_data(robot)
    J = tool_jacobian(robot, data, q)          # 6 × 3 (pose rows of a 3-joint arm)
    b = J @ qd + np.array([0.01, -0.02, 0.03, 0.1, -0.05, 0.02])
    p = RateProblem(J=J, b=b, lower=np.full(3, -10.0), upper=np.full(3, 10.0))
    x_ls = np.linalg.lstsq(J, b, rcond=None)[0]
    for sid, solver in SOLVERS:
        r = solver.solve(p)
        assert np.isfinite(r.residual) and not r.success   # residual cannot be removed
        if sid in LP_IDS:
            assert np.abs(J @ r.x - b).sum() == pytest.approx(_l1_reference(p), rel=1e-9)
        else:
            np.testing.assert_allclose(r.x, x_ls, atol=1e-8, err_msg=sid)


def _stretched_t3r3(robots, q3):
    robot = robots["t3r3"]
    q = np.array([0.0, 0.0, q3, 0.0, 0.6, 0.0])   # arm stretched along x (θ2 = θ3 = 0)
    data = make_data(robot)
    J = task_jacobian(tool_jacobian(robot, data, q), 3)
    b = np.array([-0.5, 0.3, 0.2])                 # a radial component the arm cannot give
    opts = RateOptions()
    from flexarm.pipeline.rates.problem import velocity_problem
    return robot, velocity_problem(robot, J, b, q, 0.01, opts)


@pytest.mark.parametrize("q3", [0.0, 1e-7])
@pytest.mark.parametrize("solver", [s[1] for s in bounded_solvers()],
                         ids=[s[0] for s in bounded_solvers()])
def test_singular_t3r3_rates_stay_bounded(robots, q3, solver):
    robot, p = _stretched_t3r3(robots, q3)
    r = solver.solve(p)
    assert np.all(np.isfinite(r.x))
    assert np.all(np.abs(r.x) <= robot.max_velocity + 1e-9)
    assert r.residual > 0.1 and not r.success          # the unremoved residual is reported
    # the tangential part is realised: the residual is (nearly) the radial component only
    assert r.residual <= 0.5 + 1e-3
    if isinstance(solver, QPRateSolver):   # every backend follows the own solver's path
        np.testing.assert_allclose(r.x, QPRateSolver().solve(p).x, rtol=0, atol=AGREE)


def test_singular_lsm_reports_failure_or_violation(robots):
    for q3 in (0.0, 1e-7):
        _, p = _stretched_t3r3(robots, q3)
        r = dict(SOLVERS)["lsm"].solve(p)
        assert not r.success and np.all(np.isfinite(r.x))


@pytest.mark.parametrize("solver", [s[1] for s in bounded_solvers()],
                         ids=[s[0] for s in bounded_solvers()])
def test_puma_wrist_singularity_bounded(robots, solver):
    robot = robots["puma560"]
    q = np.radians([10.0, -40.0, 150.0, 20.0, 0.0, 30.0])   # θ5 = 0: axes 4 and 6 aligned
    data = make_data(robot)
    J = tool_jacobian(robot, data, q)
    assert np.linalg.matrix_rank(J, tol=1e-9) == 5
    from flexarm.pipeline.rates.problem import velocity_problem
    p = velocity_problem(robot, J, np.array([0.1, 0.0, 0.05, 0.0, 1.0, 0.3]), q, 0.01,
                         RateOptions())
    r = solver.solve(p)
    assert np.all(np.isfinite(r.x))
    assert np.all(np.abs(r.x) <= robot.max_velocity + 1e-9)
    assert r.residual > 1e-3 and not r.success   # rotation about the lost axis is impossible
    if isinstance(solver, QPRateSolver):
        own = QPRateSolver().solve(p)
        assert r.residual == pytest.approx(own.residual, rel=1e-9)
        np.testing.assert_allclose(r.x, own.x, rtol=0, atol=AGREE)


@pytest.mark.parametrize("solver", [s[1] for s in SOLVERS], ids=IDS)
def test_malformed_problem_raises_solver_error(solver):
    J = np.eye(3)
    with pytest.raises(SolverError, match="NaN"):
        solver.solve(RateProblem(J=J * np.nan, b=np.ones(3), lower=-np.ones(3),
                                 upper=np.ones(3)))
    with pytest.raises(SolverError, match="shape"):
        solver.solve(RateProblem(J=J, b=np.ones(4), lower=-np.ones(3), upper=np.ones(3)))
    with pytest.raises(SolverError, match="joint 2"):
        solver.solve(RateProblem(J=J, b=np.ones(3), lower=np.array([0, 2.0, 0]),
                                 upper=np.ones(3)))


@pytest.mark.parametrize("solver", [s[1] for s in SOLVERS], ids=IDS)
def test_deterministic(robots, solver):
    q, qd, qdd = _generic_state(robots["cesar7"], 6)
    pv, _ = problems_at(robots["cesar7"], q, qd, qdd, 6, FREE)
    np.testing.assert_array_equal(solver.solve(pv).x, solver.solve(pv).x)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), m=st.sampled_from([3, 6]), n=st.integers(2, 8))
def test_bounded_least_squares_property(seed, m, n):
    """Random J, b and bounds around 0: the own qp reaches SciPy's bounded least-squares optimum
    (lsq_linear, an independent method); the simplex and Karmarkar reach HiGHS's L1 optimum."""
    rng = np.random.default_rng(seed)
    J, b = rng.normal(size=(m, n)), rng.normal(size=m) * 2
    lower, upper = -rng.uniform(0.05, 1.0, n), rng.uniform(0.05, 1.0, n)
    p = RateProblem(J=J, b=b, lower=lower, upper=upper)
    r = QPRateSolver().solve(p)
    assert np.all(r.x >= lower - 1e-12) and np.all(r.x <= upper + 1e-12)
    ref = so.lsq_linear(J, b, bounds=(lower, upper), tol=1e-14, method="bvls")
    assert r.residual <= np.linalg.norm(J @ ref.x - b) + 1e-9
    assert r.residual == pytest.approx(np.linalg.norm(J @ ref.x - b), rel=1e-7, abs=1e-9)
    for sid in LP_IDS:
        s = dict(SOLVERS)[sid].solve(p)
        assert np.abs(J @ s.x - b).sum() == pytest.approx(_l1_reference(p), rel=1e-8, abs=1e-9)
