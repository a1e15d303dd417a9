"""The Givens-updated core of the dual active set (gi_solve with compressed rows) against DAQP,
the explicit-inverse core and its own factorization invariants (J = L⁻ᵀQ: JᵀHJ = I,
JᵀN = [R; 0])."""

from __future__ import annotations

import numpy as np
import qpsolvers
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from flexarm.pipeline.optim.qp import (OPTIMAL, box_rows, compressed_rows, gi_solve,
                                       inverse_factor, make_workspace, solve_qp, spd_inverse)


def random_qp(seed: int, n: int, k: int, psd: bool = False):
    """A convex QP with n unknowns, k general rows and box bounds, some of them active."""
    rng = np.random.default_rng(seed)
    J = rng.normal(size=(n // 2 if psd else n + 2, n))
    H = J.T @ J + (0.0 if psd else 1e-3 * np.eye(n))
    f = rng.normal(size=n) * 5
    A = rng.normal(size=(k, n))
    b = np.abs(rng.normal(size=k))
    return H, f, A, b, -np.ones(n), np.ones(n)


def factored(H, f, C, d, n_eq, x, lam, work, warm=False):
    """The factored core on (H, f, C, d): (status, iterations); ``work`` keeps its state."""
    JT = np.empty_like(H)
    assert inverse_factor(H, JT)
    return gi_solve(H, JT, f, C, d, n_eq, x, lam, 0, 1e-10, work, compressed_rows(C), warm)


def daqp(H, f, A, b, lb, ub):
    n = len(f)
    G = np.vstack([A, np.eye(n), -np.eye(n)])
    h = np.concatenate([b, ub, -lb])
    return qpsolvers.solve_qp(H, f, G, h, solver="daqp")


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 10_000), n=st.integers(11, 40), k=st.integers(0, 30),
       psd=st.booleans())
def test_matches_daqp(seed, n, k, psd):
    H, f, A, b, lb, ub = random_qp(seed, n, k, psd)
    res = solve_qp(H, f, A, b, lb=lb, ub=ub)
    assert res.status == OPTIMAL
    x = daqp(H, f, A, b, lb, ub)
    obj = lambda z: 0.5 * z @ H @ z + f @ z
    assert abs(res.fun - obj(x)) <= 1e-8 * max(1.0, abs(obj(x)))
    assert np.all(A @ res.x <= b + 1e-9) and np.all(np.abs(res.x) <= 1 + 1e-9)
    if not psd:   # unique minimiser
        np.testing.assert_allclose(res.x, x, atol=1e-6)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(2, 12), k=st.integers(0, 12))
def test_same_solution_as_explicit_inverse_core(seed, n, k):
    H, f, A, b, lb, ub = random_qp(seed, n, k)
    C, d, n_eq = box_rows(lb, ub, A, b, np.zeros((0, n)), np.zeros(0))
    Hinv = np.empty((n, n))
    assert spd_inverse(H, Hinv)
    x1, lam1 = np.zeros(n), np.zeros(C.shape[0])
    s1, _ = gi_solve(H, Hinv, f, C, d, n_eq, x1, lam1, 0, 1e-10, make_workspace(n, C.shape[0]),
                     None, False)
    x2, lam2 = np.zeros(n), np.zeros(C.shape[0])
    s2, _ = factored(H, f, C, d, n_eq, x2, lam2, make_workspace(n, C.shape[0]))
    assert s1 == s2 == OPTIMAL
    np.testing.assert_allclose(x2, x1, atol=1e-9)
    np.testing.assert_allclose(lam2, lam1, atol=1e-7 * max(1.0, np.abs(lam1).max()))


def test_factorization_invariants_and_warm_start():
    H, f, A, b, lb, ub = random_qp(3, 30, 20)
    n = len(f)
    A_eq = np.random.default_rng(4).normal(size=(3, n))
    C, d, n_eq = box_rows(lb, ub, A, b, A_eq, A_eq @ np.full(n, 0.1))
    work = make_workspace(n, C.shape[0])
    JT = np.empty_like(H)
    assert inverse_factor(H, JT)
    rows = compressed_rows(C)
    x, lam = np.zeros(n), np.zeros(C.shape[0])
    assert gi_solve(H, JT, f, C, d, n_eq, x, lam, 0, 1e-10, work, rows, False)[0] == OPTIMAL
    _, active, _, is_active, _, _, _, R, _, _, size = work
    k = size[0]
    assert k > n_eq   # some inequalities are active, so rows were added (and maybe dropped)
    np.testing.assert_allclose(JT @ H @ JT.T, np.eye(n), atol=1e-9)
    N = C[active[:k]].T
    expect = np.vstack([np.triu(R[:k, :k]), np.zeros((n - k, k))])
    np.testing.assert_allclose(JT @ N, expect, atol=1e-9)
    assert sorted(np.flatnonzero(is_active)) == sorted(active[:k])
    # a changed linear term: the warm start (previous working set) reaches the cold solution
    f2 = f + np.random.default_rng(5).normal(size=n)
    xw, lw = np.zeros(n), np.zeros(C.shape[0])
    assert gi_solve(H, JT, f2, C, d, n_eq, xw, lw, 0, 1e-10, work, rows, True)[0] == OPTIMAL
    xc, lc = np.zeros(n), np.zeros(C.shape[0])
    assert factored(H, f2, C, d, n_eq, xc, lc, make_workspace(n, C.shape[0]))[0] == OPTIMAL
    np.testing.assert_allclose(xw, xc, atol=1e-9)
    np.testing.assert_allclose(lw, lc, atol=1e-7 * max(1.0, np.abs(lc).max()))
