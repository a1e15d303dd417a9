"""Full-storage Cholesky A = L Lᵀ (symmetric positive definite), compiled.

The factor overwrites the lower triangle of a copy of A.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .triangular import solve_lower, solve_lower_transposed


@njit(cache=True)
def cholesky_inplace(A: np.ndarray, diag0: np.ndarray, pivot_tol: float) -> tuple[int, float]:
    """Factor the (n, n) SPD ``A`` in place (lower triangle).

    Returns (-1, 0.0) on success, else (j, s) for the first column whose squared pivot
    s = A_jj − ‖L_j,:j‖² is ≤ pivot_tol·|diag0_j| (not positive definite, or singular).
    """
    n = A.shape[0]
    for j in range(n):
        s = A[j, j]
        for k in range(j):
            s -= A[j, k] * A[j, k]
        if not np.isfinite(s) or s <= pivot_tol * abs(diag0[j]):
            return j, s
        ljj = np.sqrt(s)
        A[j, j] = ljj
        inv = 1.0 / ljj
        for i in range(j + 1, n):
            t = A[i, j]
            for k in range(j):
                t -= A[i, k] * A[j, k]
            A[i, j] = t * inv
    return -1, 0.0


def cholesky_solve_inplace(L: np.ndarray, diag: np.ndarray, B: np.ndarray) -> None:
    """B ← A⁻¹ B from the factor of :func:`cholesky_inplace`; ``diag`` = np.diag(L)."""
    solve_lower(L, diag, B)
    solve_lower_transposed(L, diag, B)
