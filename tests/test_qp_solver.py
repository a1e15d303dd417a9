"""The own dense QP (pipeline.optim.qp) against closed forms, KKT conditions and quadprog."""

from __future__ import annotations

import numpy as np
import pytest
import qpsolvers
from hypothesis import given, settings
from hypothesis import strategies as st

from flexarm.pipeline.optim.qp import INFEASIBLE, NOT_CONVEX, OPTIMAL, box_rows, solve_qp


def _random_problem(seed: int, n: int, k: int, n_eq: int = 0):
    """A strictly convex QP that is feasible by construction (rows pass through a bounded x0)."""
    rng = np.random.default_rng(seed)
    M = rng.normal(size=(n, n))
    H = M @ M.T + 0.1 * np.eye(n)
    f = rng.normal(size=n) * 5
    lb = -rng.uniform(0.1, 1.0, n)
    ub = rng.uniform(0.1, 1.0, n)
    x0 = rng.uniform(lb, ub)
    A = rng.normal(size=(k, n))
    b = A @ x0 + rng.uniform(0.0, 0.5, k)
    Aeq = rng.normal(size=(n_eq, n))
    return H, f, A, b, Aeq, Aeq @ x0, lb, ub


def _kkt_violation(H, f, A, b, Aeq, beq, lb, ub, x, lam) -> float:
    """Largest violation of the KKT conditions with the multipliers in box_rows order."""
    C, d, n_eq = box_rows(lb, ub, A, b, Aeq, beq)
    stationarity = H @ x + f + C.T @ lam
    primal = np.concatenate([np.abs(C[:n_eq] @ x - d[:n_eq]), np.maximum(C[n_eq:] @ x - d[n_eq:], 0)])
    dual = np.maximum(-lam[n_eq:], 0)
    compl = np.abs(lam[n_eq:] * (C[n_eq:] @ x - d[n_eq:]))
    scale = 1 + np.abs(f).max()
    return max(np.abs(stationarity).max() / scale, primal.max(initial=0), dual.max(initial=0),
               compl.max(initial=0) / scale)


def test_unconstrained_is_newton_step():
    rng = np.random.default_rng(0)
    M = rng.normal(size=(5, 5))
    H, f = M @ M.T + np.eye(5), rng.normal(size=5)
    res = solve_qp(H, f)
    assert res.status == OPTIMAL
    np.testing.assert_allclose(res.x, -np.linalg.solve(H, f), rtol=0, atol=1e-12)


def test_equality_constrained_matches_kkt_system():
    H, f, _, _, Aeq, beq, _, _ = _random_problem(3, 6, 0, n_eq=3)
    kkt = np.block([[H, Aeq.T], [Aeq, np.zeros((3, 3))]])
    x_ref = np.linalg.solve(kkt, np.concatenate([-f, beq]))[:6]
    res = solve_qp(H, f, A_eq=Aeq, b_eq=beq)
    assert res.status == OPTIMAL
    np.testing.assert_allclose(res.x, x_ref, atol=1e-11)


def test_box_projection_for_identity_hessian():
    """min ½|x − c|² over a box is the clipped c (closed form)."""
    c = np.array([2.0, -3.0, 0.25, 0.9])
    lb, ub = -np.ones(4), np.ones(4)
    res = solve_qp(np.eye(4), -c, lb=lb, ub=ub)
    np.testing.assert_allclose(res.x, np.clip(c, lb, ub), atol=1e-15)
    assert res.multipliers[0] == pytest.approx(1.0)  # ub of x0 active with multiplier c0 − 1


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(1, 8), k=st.integers(0, 24),
       n_eq=st.integers(0, 2))
def test_random_problems_satisfy_kkt_and_match_quadprog(seed, n, k, n_eq):
    n_eq = min(n_eq, n - 1)
    H, f, A, b, Aeq, beq, lb, ub = _random_problem(seed, n, k, n_eq)
    res = solve_qp(H, f, A, b, Aeq, beq, lb, ub)
    assert res.status == OPTIMAL
    assert _kkt_violation(H, f, A, b, Aeq, beq, lb, ub, res.x, res.multipliers) < 1e-8
    G = np.vstack([A, np.eye(n), -np.eye(n)])
    h = np.concatenate([b, ub, -lb])
    x_ref = qpsolvers.solve_qp(H, f, G, h, Aeq if n_eq else None, beq if n_eq else None,
                               solver="quadprog")
    np.testing.assert_allclose(res.x, x_ref, atol=1e-8)


def test_infeasible_bounds_and_rows_are_reported():
    res = solve_qp(np.eye(2), np.zeros(2), A_ub=[[1.0, 1.0]], b_ub=[-3.0], lb=[-1, -1], ub=[1, 1])
    assert res.status == INFEASIBLE
    assert solve_qp(np.eye(1), [0.0], lb=[1.0], ub=[0.0]).status == INFEASIBLE
    assert solve_qp(np.eye(2), [0.0, 0.0], A_eq=[[1, 1], [2, 2]], b_eq=[1, 3]).status == INFEASIBLE


def test_redundant_equality_is_accepted():
    res = solve_qp(np.eye(2), [0.0, 0.0], A_eq=[[1, 1], [2, 2]], b_eq=[1, 2])
    assert res.status == OPTIMAL
    np.testing.assert_allclose(res.x, [0.5, 0.5], atol=1e-12)


def test_semidefinite_hessian_uses_proximal_rounds():
    """min (x0 − x1)² s.t. x0 + x1 = 2, x0 ≤ 0.5: solution (0.5, 1.5) (H singular)."""
    H = 2 * np.array([[1.0, -1.0], [-1.0, 1.0]])
    res = solve_qp(H, np.zeros(2), A_eq=[[1, 1]], b_eq=[2.0], ub=[0.5, np.inf])
    assert res.status == OPTIMAL
    np.testing.assert_allclose(res.x, [0.5, 1.5], atol=1e-9)
    assert solve_qp(-np.eye(2), np.zeros(2), prox=0.0).status == NOT_CONVEX


def test_shape_errors():
    with pytest.raises(ValueError, match="H must be"):
        solve_qp(np.eye(3), np.zeros(2))
    with pytest.raises(ValueError, match="A_ub"):
        solve_qp(np.eye(2), np.zeros(2), A_ub=np.ones((1, 3)), b_ub=[1.0])
