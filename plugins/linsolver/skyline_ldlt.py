"""LDLᵀ in skyline (profile) storage with the active-column scheme — the study's fastest solver.

Works on dense ndarrays and scipy.sparse matrices; the profile is built from the sparsity
pattern, so a sparse 10⁴–10⁵-DOF banded matrix is never densified. ``refactorize(A)`` reuses the
profile (and, for sparse input with the same CSR pattern, the scatter map) — the per-step
K_eff of a configuration-dependent Newmark integration.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from pipeline.errors import SolverError
from pipeline.linalg import skyline as sk
from pipeline.linalg.checks import SYMMETRY_RTOL, check_matrix, singular_message, solve_columns

NAME = "skyline_ldlt"


class SkylineFactorization:
    """A = L D Lᵀ in profile storage; ``solve`` b (n,) or (n, k); ``refactorize`` a new A."""

    def __init__(self, pivot_tol: float, check_symmetry: bool) -> None:
        self.pivot_tol = pivot_tol
        self.check_symmetry = check_symmetry
        self.profile: sk.SkylineProfile | None = None
        self._pattern: tuple[np.ndarray, np.ndarray] | None = None   # CSR (indptr, indices)
        self._coo: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None  # rows, cols, pos

    # ------------------------------------------------------------------ building the profile
    def _use_profile(self, first: np.ndarray) -> bool:
        """Keep the current profile if ``first`` fits into it, else make a new one; returns
        whether a new profile was made."""
        if self.profile is not None and self.profile.fits(first):
            return False
        self.profile = sk.SkylineProfile.from_first(first)
        self._upper = np.empty(self.profile.size)
        self._lower = np.empty(self.profile.size)
        return True

    def _load_sparse(self, A) -> None:
        csr = A if (A.format == "csr" and A.has_canonical_format) else sp.csr_array(A)
        if not csr.has_canonical_format:
            csr = csr.copy()
            csr.sum_duplicates()
        n = csr.shape[0]
        same = (self._pattern is not None and self.profile is not None
                and self.profile.n == n
                and np.array_equal(self._pattern[0], csr.indptr)
                and np.array_equal(self._pattern[1], csr.indices))
        if not same:
            rows = np.repeat(np.arange(n, dtype=np.int64), np.diff(csr.indptr))
            cols = csr.indices.astype(np.int64)
            self._use_profile(sk.first_rows_coo(n, rows, cols))
            pos = sk.storage_positions(self.profile.first, self.profile.col_start, rows, cols)
            self._pattern = (csr.indptr.copy(), csr.indices.copy())
            self._coo = (rows, cols, pos)
        rows, cols, pos = self._coo
        self._upper[:] = 0.0
        self._lower[:] = 0.0
        sk.scatter_coo(pos, rows, cols, np.asarray(csr.data, dtype=float), self._upper,
                       self._lower)

    def _load_dense(self, A) -> None:
        A = np.ascontiguousarray(A, dtype=float)
        self._pattern = None
        self._use_profile(sk.first_rows_dense(A))
        sk.gather_dense(A, self.profile.first, self.profile.col_start, self._upper, self._lower)

    def _check_symmetry(self) -> None:
        asym = np.abs(self._upper - self._lower).max()
        scale = max(np.abs(self._upper).max(), np.abs(self._lower).max())
        if asym > SYMMETRY_RTOL * scale:
            diag = self.profile.diagonal_positions
            one_triangle = (not np.any(np.delete(self._lower, diag))
                            or not np.any(np.delete(self._upper, diag)))
            hint = (" Only one triangle seems to be stored: pass the full symmetric matrix."
                    if one_triangle else "")
            raise SolverError(f"{NAME}: the matrix is not symmetric (max |A - Aᵀ| = {asym:.3g}, "
                              f"max |A| = {scale:.3g}).{hint} LDLᵀ assumes symmetry; for a "
                              "general square matrix use qr or scipy_lapack.")

    # ------------------------------------------------------------------ protocol
    def refactorize(self, A) -> "SkylineFactorization":
        """Factor ``A`` (dense or sparse, symmetric) reusing the profile when it fits; returns self."""
        n, _ = check_matrix(A, NAME)
        if self.profile is not None and self.profile.n != n:
            self.profile, self._pattern = None, None
        if sp.issparse(A):
            self._load_sparse(A)
        else:
            self._load_dense(A)
        if self.check_symmetry:
            self._check_symmetry()
        a, prof = self._upper, self.profile
        diag0 = a[prof.diagonal_positions]
        j = sk.skyline_ldlt_inplace(a, prof.first, prof.col_start, diag0, self.pivot_tol)
        if j >= 0:
            raise SolverError(singular_message(
                NAME, j, a[prof.col_start[j + 1] - 1], diag0[j],
                "LDLᵀ does not pivot: if the matrix is symmetric indefinite but regular, use "
                "scipy_lapack (LU with pivoting) or qr."))
        self.n = n
        return self

    def solve(self, b) -> np.ndarray:
        """x with A x = b, b (n,) or (n, k)."""
        prof = self.profile
        if isinstance(b, np.ndarray) and b.ndim == 1 and b.shape[0] == self.n:
            x = np.array(b, dtype=np.float64)
            sk.skyline_solve_vector(self._upper, prof.first, prof.col_start, x)
            return x
        return solve_columns(b, self.n, NAME, lambda B: sk.skyline_solve_matrix(
            self._upper, prof.first, prof.col_start, B))

    @property
    def d(self) -> np.ndarray:
        """(n,) the pivots D (their signs give the inertia of A)."""
        return self._upper[self.profile.diagonal_positions].copy()


class SkylineLDLT:
    """Skyline (profile) LDLᵀ solver for symmetric matrices, dense or scipy.sparse.

    Args:
        pivot_tol: refuse a pivot |d_j| ≤ pivot_tol·|A_jj| (singular matrix, e.g. missing supports).
        check_symmetry: refuse a non-symmetric matrix (O(profile) check).
    """

    def __init__(self, pivot_tol: float = 1e-12, check_symmetry: bool = True) -> None:
        self.pivot_tol = pivot_tol
        self.check_symmetry = check_symmetry

    def factorize(self, A) -> SkylineFactorization:
        return SkylineFactorization(float(self.pivot_tol),
                                    bool(self.check_symmetry)).refactorize(A)
