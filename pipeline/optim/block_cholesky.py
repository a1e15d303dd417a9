"""Cholesky factors R (RᵀR ≈ A_k D² A_kᵀ) of the blocks of a block-diagonal A, for preconditioning.

For the blocks of :func:`.bordered_ls.block_groups` (rows ``con``, columns ``var``) and weights
d = D² (n,), every block's normal matrix K_k = A_k diag(d) A_kᵀ gets a factor R_k with
R_kᵀR_k = K_k (up to a relative regularisation of its pivots):

- small blocks (a group of several, or of up to ``LARGE_ROWS`` rows): Jacobi-scaled dense
  Cholesky in one batched call (:func:`jacobi_cholesky`), kept as L⁻¹ so that applying R⁻¹ is a
  batched product;
- a large block: the sparse Cholesky of :mod:`.sparse_cholesky` (ordering and symbolic analysis
  once, :class:`BlockCholesky`) while its factor stays sparse, else a dense LAPACK Cholesky of
  its product.

:meth:`BlockFactor.solve_r` / :meth:`BlockFactor.solve_rt` apply R⁻¹ and R⁻ᵀ to (m, p) arrays
(rows in no block get 0): with them M_bb R⁻¹ (M_bb = D Aᵀ) has nearly orthonormal columns.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp

from .sparse_cholesky import CholeskyFactor, NormalCholesky

LARGE_ROWS = 48     # a single block with more rows: a sparse matrix, factored sparse or LAPACK
SPARSE_FILL = 0.3   # ... sparse while L has at most this fraction of a dense factor's entries
_REG = 1e-14        # relative regularisation of the pivots (raised ×10³ while Cholesky fails)
_REG_MAX = 1e-6


def jacobi_cholesky(Kb: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(s (K, k), L (K, k, k)) with diag(s) K_b diag(s) + δI = L Lᵀ for the symmetric positive
    semidefinite K_b (K, k, k); s the inverse square roots of the diagonal (unit diagonal, so δ
    is relative to every pivot's own size), δ = 1e-14, raised ×10³ while a factor fails."""
    k = Kb.shape[1]
    diag = np.einsum("kii->ki", Kb)
    s = 1.0 / np.sqrt(np.maximum(diag, 1e-300 * np.maximum(diag.max(axis=1, keepdims=True),
                                                            1.0)))
    Ks = s[:, :, None] * Kb * s[:, None, :]
    reg, eye = _REG, np.eye(k)
    while True:
        try:
            return s, np.linalg.cholesky(Ks + reg * eye)
        except np.linalg.LinAlgError:
            if reg > _REG_MAX:
                return s, np.linalg.cholesky(Ks + 1e3 * reg * eye)
            reg *= 1e3


class BlockCholesky:
    """The symbolic part for the groups (``con`` (K, m_k), ``var`` (K, n_k), dense ``A``
    (K, m_k, n_k), as from :func:`.bordered_ls.block_groups`) of an (m, n) matrix: which group
    is large, its sparse matrix and sparse symbolic Cholesky."""

    def __init__(self, groups: list, m: int, n: int) -> None:
        self.groups, self.m, self.n = groups, m, n
        self.sparse: list[sp.csr_matrix | None] = []
        self.chol: list[NormalCholesky | None] = []
        rows, cols, vals = [], [], []
        for g in groups:
            K, mk = g.con.shape
            large = K == 1 and mk > LARGE_ROWS
            sub = sp.csr_matrix(g.A[0]) if large else None
            chol = NormalCholesky(sub) if large else None
            if chol is not None and chol.fill > SPARSE_FILL * mk * (mk + 1) / 2:
                chol = None
            self.sparse.append(sub)
            self.chol.append(chol)
            i, j, kk = np.nonzero(g.A)
            rows.append(g.con[i, j])
            cols.append(g.var[i, kk])
            vals.append(g.A[i, j, kk])
        cat = (lambda a: np.concatenate(a)) if groups else (lambda a: np.zeros(0))
        #: the whole matrix (m, n) CSR, and its transpose
        self.A = sp.csr_matrix((cat(vals), (cat(rows).astype(int), cat(cols).astype(int))),
                               shape=(m, n))
        self.AT = self.A.T.tocsr()
        self.A2 = self.A.multiply(self.A).tocsr()     # squared entries: column norms of D Aᵀ

    def factor(self, d: np.ndarray) -> "BlockFactor":
        """The factors of every block for the weights d (n,) ≥ 0."""
        parts = []
        for g, sub, chol in zip(self.groups, self.sparse, self.chol):
            if chol is not None:
                parts.append(chol.factor(d[g.var[0]]))
                continue
            if sub is not None:
                Kb = (sub.multiply(d[g.var[0]]) @ sub.T).toarray()[None]
            else:
                Kb = (g.A * d[g.var][:, None, :]) @ np.swapaxes(g.A, 1, 2)   # batched
            s, L = jacobi_cholesky(Kb)
            if sub is not None:
                parts.append((s, L[0]))
            else:
                eye = np.broadcast_to(np.eye(L.shape[1]), L.shape)
                parts.append((s, np.linalg.solve(L, eye)))     # L⁻¹, batched
        return BlockFactor(self, parts)


class BlockFactor:
    """R⁻¹ and R⁻ᵀ of one :meth:`BlockCholesky.factor` (block k: R_k = L_kᵀ S_k⁻¹, or the
    sparse factor's)."""

    def __init__(self, sym: BlockCholesky, parts: list) -> None:
        self.sym, self.parts = sym, parts

    def solve_rt(self, B: np.ndarray) -> np.ndarray:
        """R⁻ᵀ B for B (m, p)."""
        return self._apply(B, transpose=True)

    def solve_r(self, B: np.ndarray) -> np.ndarray:
        """R⁻¹ B for B (m, p)."""
        return self._apply(B, transpose=False)

    def _apply(self, B: np.ndarray, transpose: bool) -> np.ndarray:
        """R⁻ᵀ B (``transpose``: R⁻ᵀ = L⁻¹ S) or R⁻¹ B (= S L⁻ᵀ), block by block."""
        out = np.zeros_like(B)
        for g, part in zip(self.sym.groups, self.parts):
            if isinstance(part, CholeskyFactor):
                rows = g.con[0]
                out[rows] = part.solve_rt(B[rows]) if transpose else part.solve_r(B[rows])
                continue
            s, L = part
            if L.ndim == 2:                  # one large block, LAPACK factor L
                rows, s = g.con[0], s[0][:, None]
                out[rows] = (sla.solve_triangular(L, s * B[rows], lower=True, check_finite=False)
                             if transpose else
                             s * sla.solve_triangular(L, B[rows], lower=True, trans="T",
                                                      check_finite=False))
            else:                            # L⁻¹ (K, m_k, m_k)
                s = s[:, :, None]
                out[g.con] = (L @ (s * B[g.con]) if transpose
                              else s * (np.swapaxes(L, 1, 2) @ B[g.con]))
        return out
