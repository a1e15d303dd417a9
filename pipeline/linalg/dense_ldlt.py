"""Full-storage LDLᵀ without pivoting (symmetric, possibly indefinite), compiled.

A = L D Lᵀ with L unit lower triangular; the factor overwrites the lower triangle of a copy of A
(L strictly below, D on the diagonal).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .triangular import scale_rows, solve_lower, solve_lower_transposed


@njit(cache=True)
def ldlt_inplace(A: np.ndarray, diag0: np.ndarray, pivot_tol: float) -> int:
    """Factor the (n, n) symmetric ``A`` in place (lower triangle read and written).

    Returns -1 on success, else the index j of the first pivot with |d_j| ≤ pivot_tol·|diag0_j|
    (or not finite); ``diag0`` is the original diagonal.
    """
    n = A.shape[0]
    w = np.empty(n)
    for j in range(n):
        d = A[j, j]
        for k in range(j):
            w[k] = A[j, k] * A[k, k]
            d -= A[j, k] * w[k]
        if not np.isfinite(d) or abs(d) <= pivot_tol * abs(diag0[j]):
            A[j, j] = d
            return j
        A[j, j] = d
        inv = 1.0 / d
        for i in range(j + 1, n):
            s = A[i, j]
            for k in range(j):
                s -= A[i, k] * w[k]
            A[i, j] = s * inv
    return -1


def ldlt_solve_inplace(LD: np.ndarray, d: np.ndarray, ones: np.ndarray, B: np.ndarray) -> None:
    """B ← A⁻¹ B from the factor ``LD`` of :func:`ldlt_inplace`; ``d`` = np.diag(LD),
    ``ones`` = np.ones(n)."""
    solve_lower(LD, ones, B)
    scale_rows(B, d)
    solve_lower_transposed(LD, ones, B)
