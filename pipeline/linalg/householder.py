"""Householder QR of an (m, n) matrix with m ≥ n, and least squares min ‖A x − b‖₂, compiled.

Storage: the factor works on Aᵀ (n, m) row-major so that every column of A is a contiguous
row. After factorization row k holds R[:k, k] in its first k entries and the Householder
vector v_k (H_k = I − β_k v_k v_kᵀ acting on rows k… of A) from entry k on; the diagonal of R is
kept apart (``rdiag``). Hence the strict lower triangle of the storage is Rᵀ, and R x = c is
solved by :func:`~pipeline.linalg.triangular.solve_lower_transposed`.

Besides the least-squares solution, :meth:`HouseholderQR.residual` returns b − A x directly from
Q (the projection of b onto the orthogonal complement of range(A)), which the Karmarkar
projection step needs.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..errors import SolverError
from .checks import as_dense, as_rhs, check_matrix
from .triangular import solve_lower_transposed


@njit(cache=True)
def householder_inplace(At: np.ndarray, rdiag: np.ndarray, beta: np.ndarray) -> None:
    """Factor A = Q R in place on At = Aᵀ (n, m); fills rdiag (n,) and beta (n,)."""
    n, m = At.shape
    for k in range(n):
        s2 = 0.0
        for i in range(k, m):
            s2 += At[k, i] * At[k, i]
        normx = np.sqrt(s2)
        if normx == 0.0:
            rdiag[k] = 0.0
            beta[k] = 0.0
            continue
        x0 = At[k, k]
        alpha = -normx if x0 >= 0.0 else normx
        v0 = x0 - alpha
        At[k, k] = v0
        vtv = s2 - x0 * x0 + v0 * v0
        b = 2.0 / vtv
        beta[k] = b
        rdiag[k] = alpha
        for j in range(k + 1, n):
            s = 0.0
            for i in range(k, m):
                s += At[k, i] * At[j, i]
            s *= b
            for i in range(k, m):
                At[j, i] -= s * At[k, i]


@njit(cache=True)
def apply_reflectors(At: np.ndarray, beta: np.ndarray, B: np.ndarray, transpose: bool) -> None:
    """B ← Qᵀ B (``transpose``) or B ← Q B, B (m, k) row-major, from the stored reflectors."""
    n, m = At.shape
    kk = B.shape[1]
    s = np.empty(kk)
    for step in range(n):
        k = step if transpose else n - 1 - step
        if beta[k] == 0.0:
            continue
        s[:] = 0.0
        for i in range(k, m):
            v = At[k, i]
            for r in range(kk):
                s[r] += v * B[i, r]
        for r in range(kk):
            s[r] *= beta[k]
        for i in range(k, m):
            v = At[k, i]
            for r in range(kk):
                B[i, r] -= s[r] * v


class HouseholderQR:
    """A = Q R of an (m, n) matrix, m ≥ n, full column rank (checked).

    Args:
        A: (m, n) dense ndarray or scipy.sparse matrix (densified).
        rank_tol: refuse when |R_kk| ≤ rank_tol·‖A[:, k]‖ for some k (rank deficiency).
        name: solver name used in error messages.
    """

    def __init__(self, A, rank_tol: float = 1e-12, name: str = "qr") -> None:
        self.rank_tol = float(rank_tol)
        self.name = name
        self.refactorize(A)

    @property
    def shape(self) -> tuple[int, int]:
        return self.m, self.n

    @property
    def r_diagonal(self) -> np.ndarray:
        """(n,) diagonal of R (signs as computed)."""
        return self._rdiag.copy()

    def refactorize(self, A) -> "HouseholderQR":
        """Factor a new matrix (buffers reused when the shape is unchanged); returns self."""
        m, n = check_matrix(A, self.name, square=False)
        if m < n:
            raise SolverError(
                f"{self.name}: the system is under-determined ({m} equations, {n} unknowns); "
                "Householder QR here solves square and over-determined systems only. Add "
                "equations (or supports), or solve the minimum-norm problem with QR of Aᵀ.")
        At = np.ascontiguousarray(as_dense(A, self.name).T)
        colnorm = np.sqrt(np.einsum("ij,ij->i", At, At))
        rdiag, beta = np.empty(n), np.empty(n)
        householder_inplace(At, rdiag, beta)
        bad = np.flatnonzero(np.abs(rdiag) <= self.rank_tol * colnorm)
        if bad.size:
            k = int(bad[0])
            raise SolverError(
                f"{self.name}: the matrix is rank deficient: column {k} is (nearly) a linear "
                f"combination of the previous columns (|R_kk| = {abs(rdiag[k]):.3g}, column "
                f"norm {colnorm[k]:.3g}). For a square stiffness-like matrix this means it is "
                "singular (missing supports, a DOF without stiffness): add supports. For least "
                "squares remove the dependent unknowns or use an SVD-based minimum-norm solver "
                "(numpy.linalg.lstsq).")
        self.m, self.n = m, n
        self._At, self._rdiag, self._beta = At, rdiag, beta
        return self

    def _qt_b(self, b) -> tuple[np.ndarray, bool]:
        B, was_1d = as_rhs(b, self.m, self.name)
        apply_reflectors(self._At, self._beta, B, True)
        return B, was_1d

    def solve(self, b) -> np.ndarray:
        """Least-squares (exact for square A) solution x (n,) or (n, k) of A x ≈ b, b (m,)/(m, k)."""
        B, was_1d = self._qt_b(b)
        X = np.ascontiguousarray(B[:self.n])
        solve_lower_transposed(self._At, self._rdiag, X)
        return X[:, 0] if was_1d else X

    def residual(self, b) -> np.ndarray:
        """b − A x for the least-squares x, shaped like b (computed from Q, not from A x)."""
        B, was_1d = self._qt_b(b)
        B[:self.n] = 0.0
        apply_reflectors(self._At, self._beta, B, False)
        return B[:, 0] if was_1d else B
