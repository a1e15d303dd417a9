"""The own QP's statuses are backed by certificates (issue 18, item 3).

Oracles: :mod:`pipeline.optim.certificate` (KKT check with duals it recovers itself, Farkas and
unbounded rays), HiGHS (highspy, its own QP/LP codes) and PIQP for the status and the objective,
closed forms for the proximal-limit case.
"""

from __future__ import annotations

import highspy
import numpy as np
import piqp
import pytest
import qpsolvers
import scipy.sparse as sp

from flexarm.pipeline.optim import certificate as cert
from flexarm.pipeline.optim.qp import (INFEASIBLE, ITERATION_LIMIT, NOT_CONVEX, OPTIMAL,
                                       UNBOUNDED, box_rows, qp_solve_certified, solve_qp)
from flexarm.pipeline.optim.qp_certificate import kkt_residuals, stacked_duals
from flexarm.pipeline.rates.least_squares import least_squares_qp, normal_equations

NO_ROWS = (np.zeros((0, 2)), np.zeros(0))
FREE2 = (np.full(2, -np.inf), np.full(2, np.inf))


def highs_status(H, f, A_ub, b_ub, A_eq, b_eq, lb, ub) -> str:
    """HiGHS's model status of the QP (its QP solver when H ≠ 0)."""
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    n = len(f)
    inf = highspy.kHighsInf
    h.addVars(n, np.where(np.isfinite(lb), lb, -inf), np.where(np.isfinite(ub), ub, inf))
    h.changeColsCost(n, np.arange(n, dtype=np.int32), np.asarray(f, dtype=float))
    for A, lo, hi in ((A_ub, None, b_ub), (A_eq, b_eq, b_eq)):
        for i in range(A.shape[0]):
            idx = np.flatnonzero(A[i]).astype(np.int32)
            h.addRow(-inf if lo is None else lo[i], hi[i], idx.size, idx, A[i, idx])
    Hc = sp.csc_matrix(np.tril(H))
    if Hc.nnz:
        h.passHessian(n, Hc.nnz, 1, Hc.indptr.astype(np.int32), Hc.indices.astype(np.int32),
                      Hc.data)
    h.run()
    return h.modelStatusToString(h.getModelStatus())


def piqp_status(H, f, A_ub, b_ub, A_eq, b_eq, lb, ub) -> str:
    """PIQP's status word (dense interface, piqp ≥ 0.6 argument order): solved,
    primal_infeasible, dual_infeasible, …"""
    s = piqp.DenseSolver()
    s.setup(H, f, A_eq, b_eq, A_ub, None, b_ub, lb, ub)
    return str(s.solve()).split(".")[-1].removeprefix("PIQP_").lower()


def random_psd_problem(seed: int, n: int, rank: int, k: int, n_eq: int, dependent: bool):
    """A feasible convex QP with H of the given rank, rows through a point inside the box;
    ``dependent`` appends a copy of an equality row and a combination of two inequalities."""
    rng = np.random.default_rng(seed)
    M = rng.normal(size=(n, rank))
    H = M @ M.T
    f = rng.normal(size=n)
    lb, ub = -rng.uniform(0.5, 2.0, n), rng.uniform(0.5, 2.0, n)
    x0 = rng.uniform(lb / 2, ub / 2)
    A = rng.normal(size=(k, n))
    b = A @ x0 + rng.uniform(0.0, 0.3, k)
    Aeq = rng.normal(size=(n_eq, n))
    if dependent and n_eq:
        Aeq = np.vstack([Aeq, 2.0 * Aeq[0]])
    if dependent and k >= 2:
        A = np.vstack([A, A[0] + A[1]])
        b = np.append(b, b[0] + b[1])
    return H, f, A, b, Aeq, Aeq @ x0, lb, ub


def test_proximal_rounds_running_out_is_an_iteration_limit():
    # H = [[1,1],[1,1]], f = (−2,−2): one proximal round (ρ = 1) from 0 gives x = (2/3, 2/3),
    # objective −16/9, gradient (−2/3, −2/3); the optimum is −2 on x1 + x2 = 2
    H, f = np.ones((2, 2)), np.array([-2.0, -2.0])
    res = solve_qp(H, f, prox=1.0, max_outer=1)
    assert res.status == ITERATION_LIMIT and not res.success
    assert res.fun == pytest.approx(-16.0 / 9.0, rel=1e-12)
    assert res.dual_residual == pytest.approx((2.0 / 3.0) / (1.0 + 2.0 / 3.0), rel=1e-9)
    full = solve_qp(H, f, prox=1.0)
    assert full.status == OPTIMAL and full.fun == pytest.approx(-2.0, abs=1e-12)
    assert full.dual_residual <= cert.TOL["dual"]


def test_active_set_limit_is_an_iteration_limit():
    H, f, A, b, Aeq, beq, lb, ub = random_psd_problem(1, 8, 8, 30, 0, False)
    f = 50.0 * f   # the unconstrained minimum far outside: many rows must join
    res = solve_qp(H + 0.1 * np.eye(8), f, A, b, lb=lb, ub=ub, max_iter=2)
    assert res.status == ITERATION_LIMIT and not res.success


@pytest.mark.parametrize("seed", range(12))
def test_every_optimal_passes_an_independent_kkt_check(seed):
    rng = np.random.default_rng(100 + seed)
    n = int(rng.integers(2, 15))
    rank = int(rng.integers(1, n + 1))
    k, n_eq = int(rng.integers(0, 3 * n)), int(rng.integers(0, max(1, rank // 2)))
    H, f, A, b, Aeq, beq, lb, ub = random_psd_problem(seed, n, rank, k, n_eq, seed % 2 == 0)
    res = solve_qp(H, f, A, b, Aeq, beq, lb, ub)
    assert res.status == OPTIMAL, res.detail
    # the certificate module's own duals (bounded least squares on the active set), not ours
    c = cert.certify_qp(H, f, res.x, A, b, Aeq, beq, lb, ub)
    assert c.passed, c.detail
    ref = qpsolvers.solve_qp(H, f, A if k else None, b if k else None,
                             Aeq if Aeq.shape[0] else None, beq if Aeq.shape[0] else None,
                             lb, ub, solver="piqp", eps_abs=1e-11, eps_rel=0.0)
    their = 0.5 * ref @ H @ ref + f @ ref
    assert res.fun == pytest.approx(their, abs=1e-8 * (1 + abs(their)))
    assert highs_status(H, f, A, b, Aeq, beq, lb, ub) == "Optimal"


def test_compiled_kkt_measures_equal_the_certificate_module():
    rng = np.random.default_rng(7)
    for seed in range(20):
        H, f, A, b, Aeq, beq, lb, ub = random_psd_problem(seed, 6, 6, 12, 2, False)
        H = H + 0.5 * np.eye(6)
        status, x, lam, *_ = qp_solve_certified(H, f, A, b, Aeq, beq, lb, ub, 0.0, 1, 0, 1e-10,
                                                np.zeros(6))
        assert status == OPTIMAL
        for xt, lt in ((x, lam), (x + 1e-4 * rng.normal(size=6), lam * (1 + 0.1 * rng.normal(
                size=lam.size)))):
            y_ub, y_eq = stacked_duals(lt, 2, lb, ub)
            g = H @ xt + f
            ref = cert.check_optimal(g, xt, A, b, Aeq, beq, lb, ub, y_ub, y_eq,
                                     0.5 * xt @ H @ xt + f @ xt, compiled=False)   # numpy
            got = kkt_residuals(H, f, A, b, Aeq, beq, lb, ub, xt, lt)
            np.testing.assert_allclose(got, (ref.primal_residual, ref.dual_residual, ref.gap),
                                       rtol=1e-9, atol=1e-13)   # summation order


@pytest.mark.parametrize("case", ["crossing rows", "equalities", "rows vs box", "crossed box",
                                  "singular H"])
def test_infeasible_has_a_checked_farkas_ray(case):
    lb, ub = FREE2
    A_ub, b_ub = NO_ROWS
    A_eq, b_eq = NO_ROWS
    H = np.eye(2)
    if case == "crossing rows":      # x1 + x2 ≤ −1 and x1 + x2 ≥ 1
        A_ub, b_ub = np.array([[1.0, 1.0], [-1.0, -1.0]]), np.array([-1.0, -1.0])
    elif case == "equalities":       # x1 + x2 = 1, 2x1 + 2x2 = 3
        A_eq, b_eq = np.array([[1.0, 1.0], [2.0, 2.0]]), np.array([1.0, 3.0])
    elif case == "rows vs box":      # x1 + x2 ≤ −3 inside [−1, 1]²
        A_ub, b_ub = np.array([[1.0, 1.0]]), np.array([-3.0])
        lb, ub = np.full(2, -1.0), np.full(2, 1.0)
    elif case == "crossed box":
        lb, ub = np.array([0.0, 1.0]), np.array([1.0, 0.0])
    else:                            # PSD H, x2 ≥ 1 and x2 ≤ 0 among other rows
        H = np.diag([1.0, 0.0])
        A_ub, b_ub = np.array([[0.0, -1.0], [1.0, 1.0], [0.0, 1.0]]), np.array([-1.0, 5.0, 0.0])
    res = solve_qp(H, np.zeros(2), A_ub, b_ub, A_eq, b_eq, lb, ub)
    assert res.status == INFEASIBLE, res.status_name
    assert highs_status(H, np.zeros(2), A_ub, b_ub, A_eq, b_eq, lb, ub) == "Infeasible"
    if case != "crossed box":   # (PIQP refuses lb > ub at setup)
        assert piqp_status(H, np.zeros(2), A_ub, b_ub, A_eq, b_eq, lb, ub) == "primal_infeasible"
    if case != "crossed box":   # its proof is lb > ub itself
        y_ub, y_eq = stacked_duals(res.multipliers, A_eq.shape[0], lb, ub)
        assert cert.check_infeasible(A_ub, b_ub, A_eq, b_eq, lb, ub, y_ub, y_eq).passed


@pytest.mark.parametrize("case", ["free direction", "along a row", "half box"])
def test_unbounded_singular_hessian(case):
    H = np.diag([1.0, 0.0])
    f = np.array([1.0, -1.0])
    lb, ub = FREE2
    A_ub, b_ub = NO_ROWS
    if case == "along a row":     # −x1 + x2 ≤ 1 does not stop x = t(1, 1), t → ∞
        H = np.array([[1.0, -1.0], [-1.0, 1.0]])
        f = np.array([-1.0, -1.0])
        A_ub, b_ub = np.array([[-1.0, 1.0]]), np.array([1.0])
    elif case == "half box":
        lb = np.array([-1.0, 0.0])
        ub = np.array([1.0, np.inf])
    res = solve_qp(H, f, A_ub, b_ub, *NO_ROWS, lb, ub)
    assert res.status == UNBOUNDED, (res.status_name, res.detail)
    assert piqp_status(H, f, A_ub, b_ub, *NO_ROWS, lb, ub) == "dual_infeasible"
    if case != "along a row":   # HiGHS 1.16's QP solver calls that one "Optimal" (at x = (1, 1))
        assert highs_status(H, f, A_ub, b_ub, *NO_ROWS, lb, ub) == "Unbounded"


def test_bounded_singular_hessian_is_optimal_not_unbounded():
    # same H, the row now stops the descent direction: optimum on the row (HiGHS agrees)
    H, f = np.diag([1.0, 0.0]), np.array([1.0, -1.0])
    A_ub, b_ub = np.array([[0.0, 1.0]]), np.array([2.0])
    res = solve_qp(H, f, A_ub, b_ub)
    assert res.status == OPTIMAL
    assert res.fun == pytest.approx(-0.5 - 2.0, abs=1e-10)
    assert highs_status(H, f, A_ub, b_ub, *NO_ROWS, *FREE2) == "Optimal"
    assert piqp_status(H, f, A_ub, b_ub, *NO_ROWS, *FREE2) == "solved"


def test_indefinite_hessian_is_not_convex():
    assert solve_qp(np.diag([1.0, -1.0]), np.zeros(2)).status == NOT_CONVEX


@pytest.mark.parametrize("seed", range(8))
def test_rate_path_certificate_is_the_module_check_of_the_unregularised_problem(seed):
    rng = np.random.default_rng(seed)
    n, m = 7, int(rng.integers(3, 8))
    J = rng.normal(size=(m, n))
    b = rng.normal(size=m)
    lower, upper = np.full(n, -0.4), np.full(n, 0.4)
    A_ub = rng.normal(size=(3, n))
    b_ub = np.full(3, 0.5)
    status, x, _, _, (primal, dual, gap, _) = least_squares_qp(
        J, b, lower, upper, A_ub, b_ub, np.zeros(n), 1e-6, 10, 1e-10)
    H, f, _ = normal_equations(J, b, 1e-6)
    ref = cert.certify_qp(H, f, x, A_ub, b_ub, np.zeros((0, n)), np.zeros(0), lower, upper)
    assert status == OPTIMAL and ref.passed, ref.detail
    assert max(primal, dual, gap) <= 1e-7


def test_rate_path_rounds_running_out_is_not_optimal():
    # a nearly singular square J: each round shrinks the error by ε/(σ² + ε) ≈ 1/2, so two
    # rounds leave a gradient no certificate accepts
    J = np.diag([1.0, 1e-3])
    b = np.array([1.0, 1.0])
    status, x, *_ = least_squares_qp(J, b, np.full(2, -1e4), np.full(2, 1e4), np.zeros((0, 2)),
                                     np.zeros(0), np.zeros(2), 2e-6, 2, 1e-10)
    assert status == ITERATION_LIMIT
    assert abs(x[1] - 1e3) > 1.0
    status, x, *_ = least_squares_qp(J, b, np.full(2, -1e4), np.full(2, 1e4), np.zeros((0, 2)),
                                     np.zeros(0), np.zeros(2), 2e-6, 200, 1e-10)
    assert status == OPTIMAL and x[1] == pytest.approx(1e3, rel=1e-9)
