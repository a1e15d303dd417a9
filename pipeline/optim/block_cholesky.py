"""The Cholesky factor of a weighted normal matrix K = A diag(d) Aᵀ, sparse or dense, for one pattern.

:class:`RowsCholesky` does the symbolic work for A (m, n) once and refactors per d (n,) ≥ 0:

- while the factor stays sparse (at most ``SPARSE_FILL`` of a dense one's entries): the sparse
  Cholesky of :mod:`.sparse_cholesky` (minimum-degree ordering; independent blocks of rows stay
  independent in it; pivots of dependent rows replaced, their components 0);
- else a Jacobi-scaled dense LAPACK Cholesky (:func:`jacobi_cholesky`, regularised), kept in the
  same column-compressed form (the lower triangle by columns, diagonal first).

Either way the factor is ``Lp``, ``Li``, ``Lx`` with the order ``perm`` (new position → row) and
the Jacobi ``scale`` (m,): P S K S Pᵀ ≈ L Lᵀ, S = diag(scale), as the compiled kernels of
:mod:`.normal_kernels` take it (R = Lᵀ P S⁻¹ with RᵀR = K whitens D Aᵀ: a preconditioner).
A row without entries gets scale 0 (its component of every solve is 0).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from .sparse_cholesky import NormalCholesky

LARGE_ROWS = 48     # bordered_ls: a single block with more rows may be solved by LSQR
SPARSE_FILL = 0.3   # sparse while L has at most this fraction of a dense factor's entries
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


def index_array(a) -> np.ndarray:
    """``a`` as a contiguous int64 array (the index type the compiled kernels take)."""
    return np.ascontiguousarray(a, dtype=np.int64)


class RowsCholesky:
    """Symbolic analysis of K = A diag(d) Aᵀ for A (m, n) sparse (see the module docstring):
    the pattern ``Lp``, ``Li``, ``perm``; :meth:`factor` gives the numbers per d.

    Attributes:
        sparse: the :class:`.sparse_cholesky.NormalCholesky` used, ``None`` for a dense factor.
    """

    def __init__(self, A) -> None:
        self.A = sp.csr_matrix(A, dtype=float)
        m = self.m = self.A.shape[0]
        chol = NormalCholesky(self.A) if m > 1 else None
        if chol is not None and chol.fill > SPARSE_FILL * m * (m + 1) / 2:
            chol = None
        self.sparse = chol
        self._empty = np.diff(self.A.indptr) == 0
        if chol is not None:
            self.Lp, self.Li, self.perm = chol.Lp, chol.Li, chol.perm
        else:
            cols, rows = np.triu_indices(m)
            self._lower = (rows, cols)
            self.Lp = index_array(np.concatenate([[0], np.cumsum(np.arange(m, 0, -1))]))
            self.Li, self.perm = index_array(rows), index_array(np.arange(m))

    def factor(self, d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(Lx, scale) of A diag(d) Aᵀ for the weights d (n,) ≥ 0."""
        if self.sparse is not None:
            f = self.sparse.factor(d)
            Lx, s = f.Lx, f.scale
        elif self.m:
            K = (self.A.multiply(d) @ self.A.T).toarray()
            s, L = jacobi_cholesky(K[None])
            Lx, s = np.ascontiguousarray(L[0][self._lower]), s[0]
        else:
            return np.zeros(0), np.zeros(0)
        return Lx, np.where(self._empty, 0.0, s)
