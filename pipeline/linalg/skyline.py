"""Skyline (profile) storage of a symmetric matrix and the active-column LDLᵀ, compiled.

Storage: column j of the upper triangle (= row j of the lower one) is kept from its first
structurally non-zero row ``first[j]`` down to the diagonal, contiguously, in one array ``a``:
entry (i, j) with first[j] ≤ i ≤ j sits at ``a[col_start[j] + i - first[j]]`` and the diagonal
at ``a[col_start[j + 1] - 1]``. Values are loaded from the lower triangle; the upper one goes to
a mirror array that only serves the symmetry check. The factorization A = L D Lᵀ (Bathe's active-column scheme) keeps
the profile: column j of Lᵀ overwrites column j of A and d_j its diagonal, so the storage and
the work are O(Σ heights) and O(Σ heights²) instead of O(n²) and O(n³).

The profile is built from the sparsity pattern (of a dense ndarray or a scipy.sparse matrix)
without densifying sparse input.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from numba import njit


@dataclass(frozen=True)
class SkylineProfile:
    """The symbolic structure: ``first`` (n,) first active row per column, ``col_start`` (n+1,)."""

    first: np.ndarray
    col_start: np.ndarray

    @property
    def n(self) -> int:
        return int(self.first.shape[0])

    @property
    def size(self) -> int:
        """Number of stored entries (the profile)."""
        return int(self.col_start[-1])

    @property
    def diagonal_positions(self) -> np.ndarray:
        """(n,) storage index of each diagonal entry."""
        return self.col_start[1:] - 1

    @classmethod
    def from_first(cls, first: np.ndarray) -> "SkylineProfile":
        heights = np.arange(first.shape[0], dtype=np.int64) - first + 1
        col_start = np.zeros(first.shape[0] + 1, dtype=np.int64)
        np.cumsum(heights, out=col_start[1:])
        return cls(np.ascontiguousarray(first, dtype=np.int64), col_start)

    def fits(self, first: np.ndarray) -> bool:
        """Whether a matrix whose columns start at ``first`` fits into this profile."""
        return first.shape == self.first.shape and bool(np.all(first >= self.first))

    def to_dense(self, a: np.ndarray) -> np.ndarray:
        """The (n, n) upper triangle held in ``a`` (for tests and inspection of small matrices)."""
        out = np.zeros((self.n, self.n))
        for j in range(self.n):
            f = self.first[j]
            out[f:j + 1, j] = a[self.col_start[j]:self.col_start[j + 1]]
        return out


# --------------------------------------------------------------------------- building
@njit(cache=True)
def first_rows_coo(n: int, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """(n,) first active row of each column of the symmetric pattern given by (rows, cols)."""
    first = np.arange(n)
    for e in range(rows.shape[0]):
        r, c = rows[e], cols[e]
        if r > c:
            r, c = c, r
        if r < first[c]:
            first[c] = r
    return first


@njit(cache=True)
def first_rows_dense(A: np.ndarray) -> np.ndarray:
    """(n,) first active row of each column of the symmetric pattern of the dense ``A``."""
    n = A.shape[0]
    first = np.arange(n)
    for j in range(n):
        for i in range(j):
            if A[i, j] != 0.0 or A[j, i] != 0.0:
                first[j] = i
                break
    return first


@njit(cache=True)
def storage_positions(first: np.ndarray, col_start: np.ndarray, rows: np.ndarray,
                      cols: np.ndarray) -> np.ndarray:
    """Storage index of each entry (r, c) mirrored to the upper triangle; -1 outside the profile."""
    pos = np.empty(rows.shape[0], dtype=np.int64)
    for e in range(rows.shape[0]):
        r, c = rows[e], cols[e]
        if r > c:
            r, c = c, r
        pos[e] = col_start[c] + r - first[c] if r >= first[c] else -1
    return pos


@njit(cache=True)
def scatter_coo(pos: np.ndarray, rows: np.ndarray, cols: np.ndarray, values: np.ndarray,
                a: np.ndarray, mirror: np.ndarray, with_mirror: bool) -> bool:
    """Zero the profile arrays and add the entries (r, c, value): those with r ≥ c (the lower
    triangle, whose row r is column r of the profile: contiguous writes for row-sorted input)
    into ``a``, and, if ``with_mirror``, those with r ≤ c into ``mirror`` for the symmetry
    check. Duplicates are summed. Returns whether every value is finite."""
    a[:] = 0.0
    if with_mirror:
        mirror[:] = 0.0
    finite = True
    for e in range(values.shape[0]):
        v = values[e]
        if not np.isfinite(v):
            finite = False
        if rows[e] >= cols[e]:
            a[pos[e]] += v
        if with_mirror and rows[e] <= cols[e]:
            mirror[pos[e]] += v
    return finite


@njit(cache=True)
def asymmetry(a: np.ndarray, mirror: np.ndarray) -> tuple[float, float]:
    """(max |a − mirror|, max(|a|, |mirror|)) over the profile: the symmetry check."""
    asym, scale = 0.0, 0.0
    for p in range(a.shape[0]):
        d = abs(a[p] - mirror[p])
        if d > asym:
            asym = d
        m = max(abs(a[p]), abs(mirror[p]))
        if m > scale:
            scale = m
    return asym, scale


@njit(cache=True)
def gather_dense(A: np.ndarray, first: np.ndarray, col_start: np.ndarray, a: np.ndarray,
                 mirror: np.ndarray, with_mirror: bool) -> None:
    """Copy the profile of the dense ``A`` into ``a`` (A[j, i], row j: contiguous reads) and,
    if ``with_mirror``, into ``mirror`` (A[i, j]) for the symmetry check."""
    n = A.shape[0]
    for j in range(n):
        base = col_start[j] - first[j]
        for i in range(first[j], j + 1):
            a[base + i] = A[j, i]
            if with_mirror:
                mirror[base + i] = A[i, j]


def coo_entries(A: sp.spmatrix | sp.sparray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(rows, cols, values) of the stored entries of a sparse matrix (int64, int64, float64)."""
    coo = sp.coo_array(A)
    return (coo.row.astype(np.int64), coo.col.astype(np.int64),
            np.asarray(coo.data, dtype=float))


# --------------------------------------------------------------------------- factor / solve
@njit(cache=True)
def skyline_ldlt_inplace(a: np.ndarray, first: np.ndarray, col_start: np.ndarray,
                         diag0: np.ndarray, pivot_tol: float) -> int:
    """Active-column LDLᵀ in place on the profile array ``a``.

    Returns -1 on success, else the index j of the first pivot with |d_j| ≤ pivot_tol·|diag0_j|
    or not finite (``diag0`` is the original diagonal).
    """
    n = first.shape[0]
    for j in range(n):
        fj = first[j]
        bj = col_start[j] - fj          # a[bj + i] is entry (i, j)
        # g_ij = a_ij − Σ_k l_ki g_kj for the active rows i of column j
        for i in range(fj + 1, j):
            fi = first[i]
            bi = col_start[i] - fi
            k0 = fi if fi > fj else fj
            s = 0.0
            for k in range(k0, i):
                s += a[bi + k] * a[bj + k]
            a[bj + i] -= s
        # l_ij = g_ij / d_i, d_j = a_jj − Σ l_ij g_ij
        d = a[bj + j]
        for i in range(fj, j):
            g = a[bj + i]
            lij = g / a[col_start[i + 1] - 1]
            d -= lij * g
            a[bj + i] = lij
        a[bj + j] = d
        if not np.isfinite(d) or abs(d) <= pivot_tol * abs(diag0[j]):
            return j
    return -1


@njit(cache=True)
def skyline_solve_vector(a: np.ndarray, first: np.ndarray, col_start: np.ndarray,
                         x: np.ndarray) -> None:
    """x ← A⁻¹ x for one right-hand side (n,), from the factor of :func:`skyline_ldlt_inplace`."""
    n = first.shape[0]
    for j in range(n):                   # L y = b  (column j of Lᵀ: dot product)
        bj = col_start[j] - first[j]
        s = 0.0
        for k in range(first[j], j):
            s += a[bj + k] * x[k]
        x[j] -= s
    for j in range(n):                   # D z = y
        x[j] /= a[col_start[j + 1] - 1]
    for j in range(n - 1, 0, -1):        # Lᵀ x = z  (column j: axpy)
        bj = col_start[j] - first[j]
        xj = x[j]
        for k in range(first[j], j):
            x[k] -= a[bj + k] * xj


@njit(cache=True)
def skyline_solve_matrix(a: np.ndarray, first: np.ndarray, col_start: np.ndarray,
                         X: np.ndarray) -> None:
    """X ← A⁻¹ X for k right-hand sides, X (n, k) row-major."""
    n, m = X.shape
    for j in range(n):
        bj = col_start[j] - first[j]
        for k in range(first[j], j):
            u = a[bj + k]
            for r in range(m):
                X[j, r] -= u * X[k, r]
    for j in range(n):
        inv = 1.0 / a[col_start[j + 1] - 1]
        for r in range(m):
            X[j, r] *= inv
    for j in range(n - 1, 0, -1):
        bj = col_start[j] - first[j]
        for k in range(first[j], j):
            u = a[bj + k]
            for r in range(m):
                X[k, r] -= u * X[j, r]
