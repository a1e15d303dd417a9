"""The normal-equations projection of Karmarkar's method against LAPACK's least squares on the
assembled matrix D Ãᵀ: block-diagonal A (batched small blocks, one large sparse block), box
rows (eliminated by their Schur complement), dependent rows (regularised pivots, or in a
sparse factor replaced pivots), a block factorised by the sparse Cholesky and iterates spread
over many decades."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from flexarm.pipeline.optim.normal_equations import NormalProjector, NormalStructure


def _with_box_rows(A0: np.ndarray, rng, k: int) -> np.ndarray:
    """A0 (m, n) and k box rows α z_j + γ s = u on its first k columns (new slack columns)."""
    m, n = A0.shape
    box = np.zeros((k, n + k))
    box[np.arange(k), np.arange(k)] = rng.uniform(0.5, 2.0, k)
    box[np.arange(k), n + np.arange(k)] = rng.uniform(0.5, 2.0, k)
    return np.vstack([np.hstack([A0, np.zeros((m, k))]), box])[rng.permutation(m + k)]


def _cases():
    rng = np.random.default_rng(7)
    small = sp.block_diag([rng.normal(size=(3, 6)) for _ in range(5)]
                          + [rng.normal(size=(2, 4))]).toarray()
    large = sp.random(60, 120, density=0.08, random_state=3).toarray() + np.eye(60, 120)
    dependent = large.copy()
    dependent[5] = dependent[1] + 2.0 * dependent[2]
    # a staircase (each row couples two stages): one block whose factor stays sparse
    stair = np.zeros((120, 240))
    for i in range(120):
        stair[i, 2 * i:2 * i + 4] = rng.normal(size=min(4, 240 - 2 * i))
    stair_dependent = stair.copy()
    stair_dependent[7] = stair[6] - stair[8]
    return {"small blocks": small, "large block": large,
            "box rows": _with_box_rows(large, rng, 25), "dependent rows": dependent,
            "sparse block": stair, "sparse block, dependent rows": stair_dependent}


CASES = _cases()


@pytest.mark.parametrize("spread", [0.0, 8.0])
@pytest.mark.parametrize("name", sorted(CASES))
def test_projection_matches_lapack(name, spread):
    rng = np.random.default_rng(11)
    A = sp.csr_matrix(CASES[name])
    m, n = A.shape
    st = NormalStructure(A)
    if name == "box rows":
        assert st.box.size == 25
    if name.startswith("sparse block"):       # the sparse Cholesky path is the one tested
        assert st.chol.sparse is not None
    # as in Karmarkar's canonical form: β = A x₀ (b of a feasible LP), ρ = A e − β, so that a
    # dependent row of A stays dependent in Ã
    beta = A @ rng.uniform(0.0, 2.0, n)
    rho = A @ np.ones(n) - beta
    eta, rho_sigma = 3.0, 0.7
    w = rng.uniform(0.1, 1.0, n + 3) * 10.0 ** (-spread * rng.uniform(0, 1, n + 3))
    proj = NormalProjector(st, beta, rho, eta, rho_sigma, w)
    At = np.block([[A.toarray(), np.zeros((m, 1)), -beta[:, None], -rho[:, None]],
                   [np.ones((1, n)), np.ones((1, 1)), -eta * np.ones((1, 1)),
                    -rho_sigma * np.ones((1, 1))]])
    M = (At * w).T
    F = rng.normal(size=(n + 3, 2))
    u, r = proj.solve(F)
    ref = F - M @ np.linalg.lstsq(M, F, rcond=None)[0]
    scale = np.abs(F).max()
    np.testing.assert_allclose(r, ref, atol=1e-8 * scale)
    np.testing.assert_allclose(r, F - M @ u, atol=1e-8 * scale)      # r is the residual of u
    assert proj.accuracy < 1e-9


def test_choose_factorization_by_size():
    """"auto" picks block QR for a small LP (dense QR cheaper than the normal matrix) and the
    normal equations above; an explicit choice (or an unknown one, refused by the caller) is
    kept."""
    from flexarm.pipeline.optim.normal_equations import choose_factorization

    assert choose_factorization(sp.csr_matrix((27, 51))) == "qr"          # afiro's size
    assert choose_factorization(sp.csr_matrix((300, 600))) == "cholesky"
    assert choose_factorization(sp.csr_matrix((300, 600)), "qr") == "qr"
    assert choose_factorization(sp.csr_matrix((27, 51)), "cholesky") == "cholesky"
    assert choose_factorization(sp.csr_matrix((27, 51)), "lu") == "lu"
