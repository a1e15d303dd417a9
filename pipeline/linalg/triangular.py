"""Compiled triangular solves on full (row-major) storage, in place on B (n, k).

A lower-triangular factor is read from the strict lower triangle of ``L`` (n, n) with its
diagonal given separately in ``diag`` (n,) — ones for a unit triangle — so that LDLᵀ,
Cholesky and QR (whose Rᵀ sits in the transposed reflector storage) share these kernels.
All loops run over contiguous rows.
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def solve_lower(L: np.ndarray, diag: np.ndarray, B: np.ndarray) -> None:
    """B ← (tril(L, -1) + diag(diag))⁻¹ B."""
    n, k = B.shape
    for i in range(n):
        for p in range(i):
            lip = L[i, p]
            if lip != 0.0:
                for r in range(k):
                    B[i, r] -= lip * B[p, r]
        inv = 1.0 / diag[i]
        for r in range(k):
            B[i, r] *= inv


@njit(cache=True)
def solve_lower_transposed(L: np.ndarray, diag: np.ndarray, B: np.ndarray) -> None:
    """B ← (tril(L, -1) + diag(diag))⁻ᵀ B."""
    n, k = B.shape
    for i in range(n - 1, -1, -1):
        inv = 1.0 / diag[i]
        for r in range(k):
            B[i, r] *= inv
        for p in range(i):
            lip = L[i, p]
            if lip != 0.0:
                for r in range(k):
                    B[p, r] -= lip * B[i, r]


@njit(cache=True)
def scale_rows(B: np.ndarray, d: np.ndarray) -> None:
    """B ← diag(d)⁻¹ B."""
    n, k = B.shape
    for i in range(n):
        inv = 1.0 / d[i]
        for r in range(k):
            B[i, r] *= inv
