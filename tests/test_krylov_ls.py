"""Preconditioned LSQR for the bordered least squares of Karmarkar's method (a large block):
:func:`.krylov_ls.lsqr_columns` against LAPACK, the block Cholesky factors R (RᵀR = A D² Aᵀ)
against the dense product, and :class:`.bordered_ls.BorderedLS` on a large sparse block (its
LSQR path, with dependent rows and weights over many decades) against LAPACK's least squares of
the assembled matrix, and its fallback to QR when LSQR misses the tolerance."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from flexarm.pipeline.optim import bordered_ls
from flexarm.pipeline.optim import normal_kernels as nk
from flexarm.pipeline.optim.block_cholesky import RowsCholesky
from flexarm.pipeline.optim.bordered_ls import BorderedLS, block_groups
from flexarm.pipeline.optim.krylov_ls import lsqr_columns
from flexarm.pipeline.optim.sparse_cholesky import NormalCholesky


def _staircase(m: int, rng) -> np.ndarray:
    """(m, 2m + 2): each row couples two stages, one block whose factor stays sparse."""
    A = np.zeros((m, 2 * m + 2))
    for i in range(m):
        A[i, 2 * i:2 * i + 4] = rng.normal(size=4)
    return A


def test_lsqr_columns_match_lapack():
    rng = np.random.default_rng(0)
    M = rng.normal(size=(40, 12)) @ np.diag(10.0 ** rng.uniform(-1, 1, 12))
    F = np.column_stack([rng.normal(size=40), np.zeros(40), M @ rng.normal(size=12)])
    z, it = lsqr_columns(lambda Z: M @ Z, lambda R: M.T @ R, F, atol=1e-15, max_iter=100)
    ref = np.linalg.lstsq(M, F, rcond=None)[0]
    np.testing.assert_allclose(z, ref, rtol=1e-9, atol=1e-12)
    assert np.all(z[:, 1] == 0.0)               # a zero right-hand side stays zero
    assert 0 < it <= 100


def test_cholesky_halves_compose_to_the_solve():
    rng = np.random.default_rng(1)
    A = sp.csc_matrix(_staircase(70, rng))
    d = rng.uniform(0.5, 2.0, A.shape[1])
    f = NormalCholesky(A).factor(d)
    B = rng.normal(size=(70, 2))
    np.testing.assert_allclose(f.solve_r(f.solve_rt(B)), f.solve(B), rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("kind", ["small blocks", "sparse block", "dense block",
                                  "empty row"])
def test_factor_halves_whiten_the_normal_matrix(kind):
    """R⁻ᵀ (A D² Aᵀ) R⁻¹ = I for the sparse and the dense (LAPACK) factor, and
    half_r(half_rt(G)) = K⁻¹ G; a row without entries gets the component 0."""
    rng = np.random.default_rng(2)
    if kind == "small blocks":
        A = sp.block_diag([rng.normal(size=(3, 6)) for _ in range(10)]).toarray()
    elif kind in ("sparse block", "empty row"):
        A = _staircase(60, rng)
    else:
        A = rng.normal(size=(60, 90))
    if kind == "empty row":
        A[17] = 0.0
    m, n = A.shape
    chol = RowsCholesky(sp.csr_matrix(A))
    assert (chol.sparse is not None) == (kind != "dense block")
    d = 10.0 ** rng.uniform(-4, 0, n)
    K = (A * d) @ A.T
    f = (chol.Lp, chol.Li, *chol.factor(d))
    f = (*f[:3], chol.perm, f[3])
    live = np.flatnonzero(np.abs(A).sum(axis=1) > 0)
    W = nk.half_rt(*f, np.ascontiguousarray(nk.half_rt(*f, K).T))     # R⁻ᵀ K R⁻¹
    at = np.flatnonzero(np.isin(chol.perm, live))     # R⁻ᵀ's rows are in the factor's order
    np.testing.assert_allclose(W[np.ix_(at, at)], np.eye(live.size), atol=1e-8)
    G = rng.normal(size=(m, 2))
    X = nk.half_r(*f, nk.half_rt(*f, G))
    np.testing.assert_allclose(K[np.ix_(live, live)] @ X[live], G[live], rtol=1e-8, atol=1e-8)
    assert np.all(X[np.setdiff1d(np.arange(m), live)] == 0.0)


def _bordered(A: np.ndarray, w: np.ndarray, rng):
    m, n = A.shape
    beta = A @ rng.uniform(0.0, 2.0, n)          # dense rows as Karmarkar's: dependent rows of
    rho = A @ np.ones(n) - beta                  # A stay dependent in M
    M_db = np.vstack([np.zeros(m), -0.3 * beta, -0.2 * rho])
    m_bc, m_dc = w.copy(), np.array([0.1, -n * 0.3, -0.2])
    M = np.block([[np.diag(w) @ A.T, m_bc[:, None]], [M_db, m_dc[:, None]]])
    return BorderedLS(block_groups(sp.csr_matrix(A)), m, w, M_db, m_bc, m_dc), M


def test_cheap_block_stays_qr():
    rng = np.random.default_rng(5)
    A = _staircase(80, rng)                      # n·m² = 1e6: dense QR is the faster
    ls, _ = _bordered(A, rng.uniform(0.1, 1.0, A.shape[1]), rng)
    assert ls.krylov is None


@pytest.mark.parametrize("spread", [0.0, 8.0])
@pytest.mark.parametrize("dependent", [False, True])
def test_large_block_by_lsqr_matches_lapack(spread, dependent, monkeypatch):
    monkeypatch.setattr(bordered_ls, "_KRYLOV_FLOPS", 0.0)     # this block by LSQR too
    rng = np.random.default_rng(3)
    A = _staircase(80, rng)
    A[:, ::7] += rng.normal(size=(80, 1)) * (rng.uniform(size=(80, 1)) < 0.1)
    if dependent:
        A[9] = A[8] - 2.0 * A[10]
    n = A.shape[1]
    w = rng.uniform(0.1, 1.0, n) * 10.0 ** (-spread * rng.uniform(0, 1, n))
    ls, M = _bordered(A, w, rng)
    F = rng.normal(size=(n + 3, 2))
    u, r = ls.solve(F)
    assert ls.krylov is not None and ls.iterations > 0        # the LSQR path answered
    ref = F - M @ np.linalg.lstsq(M, F, rcond=None)[0]
    np.testing.assert_allclose(r, ref, atol=1e-9 * np.abs(F).max())
    size = (np.abs(F) + np.abs(M) @ np.abs(u)).max()       # round-off of F − M u itself
    np.testing.assert_allclose(r, F - M @ u, atol=1e-13 * size)


def test_lsqr_short_of_tolerance_falls_back_to_qr(monkeypatch):
    monkeypatch.setattr(bordered_ls, "_KRYLOV_FLOPS", 0.0)
    monkeypatch.setattr(bordered_ls, "_KRYLOV_ITER", 1)
    rng = np.random.default_rng(4)
    A = _staircase(80, rng)
    n = A.shape[1]
    ls, M = _bordered(A, rng.uniform(0.1, 1.0, n), rng)
    F = rng.normal(size=(n + 3, 2))
    assert ls.krylov is not None
    u, r = ls.solve(F)
    assert ls.krylov is None and ls.iterations == 0           # one step is not enough: QR
    ref = F - M @ np.linalg.lstsq(M, F, rcond=None)[0]
    np.testing.assert_allclose(r, ref, atol=1e-12 * np.abs(F).max())


def _orthogonality(M: np.ndarray, r: np.ndarray, F: np.ndarray) -> float:
    """max |m_iᵀr_c| / (‖m_i‖ ‖f_c‖): the measure of bordered_ls's LSQR test, computed here."""
    return float(np.max(np.abs(M.T @ r) / np.outer(np.linalg.norm(M, axis=0),
                                                   np.linalg.norm(F, axis=0))))


@pytest.mark.parametrize("accept", [1e-7, 1e-30])
def test_lsqr_short_of_target_kept_within_acceptance(accept, monkeypatch):
    # an unreachable target: LSQR's best pass is kept when it meets _KRYLOV_ACCEPT (measured
    # here on the assembled M), else the factorisation falls back to QR
    monkeypatch.setattr(bordered_ls, "_KRYLOV_FLOPS", 0.0)
    monkeypatch.setattr(bordered_ls, "_KRYLOV_TOL", 1e-30)
    monkeypatch.setattr(bordered_ls, "_KRYLOV_ACCEPT", accept)
    rng = np.random.default_rng(5)
    A = _staircase(80, rng)
    n = A.shape[1]
    ls, M = _bordered(A, rng.uniform(0.1, 1.0, n) * 10.0 ** (-4 * rng.uniform(0, 1, n)), rng)
    F = rng.normal(size=(n + 3, 2))
    u, r = ls.solve(F)
    assert (ls.krylov is not None) == (accept > 1e-30)
    assert _orthogonality(M, r, F) <= max(accept, 1e-12)
    ref = F - M @ np.linalg.lstsq(M, F, rcond=None)[0]
    np.testing.assert_allclose(r, ref, atol=1e-9 * np.abs(F).max())
