"""The sparse Cholesky of A diag(d) Aᵀ (:mod:`.sparse_cholesky`) against NumPy's dense solves:
full-rank systems, dependent rows (their pivots replaced: the solution of the consistent
system that is 0 on them), many refactorisations of one
symbolic analysis, and a fill no larger than SuperLU's on the same ordering."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from flexarm.pipeline.optim.sparse_cholesky import NormalCholesky


def _staircase(m: int, seed: int) -> sp.csc_matrix:
    """(m, 2m + 2) rows coupling neighbouring stages, plus a few random long-range entries."""
    rng = np.random.default_rng(seed)
    A = np.zeros((m, 2 * m + 2))
    for i in range(m):
        A[i, 2 * i:2 * i + 4] = rng.normal(size=4)
    far = rng.integers(0, m, (m // 5, 2))
    A[far[:, 0], 2 * far[:, 1]] += rng.normal(size=far.shape[0])
    return sp.csc_matrix(A)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_solves_match_numpy(seed):
    rng = np.random.default_rng(seed)
    A = _staircase(80, seed)
    chol = NormalCholesky(A)
    for spread in (0.0, 6.0):              # refactorised for several weights
        d = rng.uniform(0.5, 2.0, A.shape[1]) * 10.0 ** (-spread * rng.uniform(0, 1, A.shape[1]))
        K = (A @ sp.diags(d) @ A.T).toarray()
        B = rng.normal(size=(80, 3))
        X = chol.factor(d).solve(B)
        np.testing.assert_allclose(X, np.linalg.solve(K, B), rtol=1e-7,
                                   atol=1e-9 * np.abs(np.linalg.solve(K, B)).max())
        np.testing.assert_allclose(chol.factor(d).solve(B[:, 0]), X[:, 0])


def test_dependent_rows_get_zero_components():
    rng = np.random.default_rng(5)
    A = _staircase(60, 5).tolil()
    A[10] = A[9] + 2.0 * A[11]                  # row 10 depends on its neighbours
    A = A.tocsc()
    d = rng.uniform(0.5, 2.0, A.shape[1])
    factor = NormalCholesky(A).factor(d)
    assert factor.dropped == 1
    K = (A @ sp.diags(d) @ A.T).toarray()
    b = K @ rng.normal(size=60)                 # consistent right-hand side
    x = factor.solve(b)
    np.testing.assert_allclose(K @ x, b, atol=1e-8 * np.abs(b).max())
    # one of the three dependent rows (which one: the ordering's choice) has its component 0
    assert np.sum(np.abs(x[9:12]) < 1e-12 * np.abs(x).max()) == 1


def test_fill_not_above_superlu():
    A = _staircase(200, 3)
    chol = NormalCholesky(A)
    K = (A @ A.T + sp.identity(200)).tocsc()
    lu = splu(K, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.0,
              options={"SymmetricMode": True})
    assert chol.fill <= lu.L.nnz
    assert chol.fill < 0.2 * 200 * 201 / 2            # far below a dense factor


def test_single_row():
    A = sp.csc_matrix(np.array([[2.0, 0.0, 1.0]]))
    x = NormalCholesky(A).factor(np.array([1.0, 5.0, 4.0])).solve(np.array([8.0]))
    np.testing.assert_allclose(x, [1.0])          # K = 4·1 + 1·4 = 8
