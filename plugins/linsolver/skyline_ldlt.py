"""LDLᵀ in skyline (profile) storage with the active-column scheme — the study's fastest solver.

Works on dense ndarrays and scipy.sparse matrices; the profile is built from the sparsity
pattern, so a sparse 10⁴–10⁵-DOF banded matrix is never densified. ``refactorize(A)`` reuses the
profile (and, for sparse input with the same CSR pattern, the scatter map) — the per-step
K_eff of a configuration-dependent Newmark integration. Optionally the DOF are renumbered by
reverse Cuthill–McKee (``ordering="rcm"``) to shrink the profile of badly numbered models; the
permutation is folded into the scatter map, so it costs nothing per refactorization.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.csgraph import reverse_cuthill_mckee

from flexarm.pipeline.protocols import ReusingLinearSolver
from flexarm.pipeline.errors import ConfigError, SolverError
from flexarm.pipeline.linalg import skyline as sk
from flexarm.pipeline.linalg.checks import SYMMETRY_RTOL, check_matrix, singular_message, solve_columns
from flexarm.pipeline.validate import check_relative_tolerance

NAME = "skyline_ldlt"
ORDERINGS = ("natural", "rcm")


class SkylineFactorization:
    """A = L D Lᵀ in profile storage; ``solve`` b (n,) or (n, k); ``refactorize`` a new A.

    Attributes:
        profile: the :class:`~pipeline.linalg.skyline.SkylineProfile` (of the renumbered
            matrix when ordering is ``rcm``).
        perm: (n,) the renumbering (stored index k holds original DOF perm[k]) or None.
    """

    def __init__(self, pivot_tol: float, check_symmetry: bool, ordering: str) -> None:
        self.pivot_tol = pivot_tol
        self.check_symmetry = check_symmetry
        self.ordering = ordering
        self.profile: sk.SkylineProfile | None = None
        self.perm: np.ndarray | None = None
        self._pattern: tuple[np.ndarray, np.ndarray] | None = None   # CSR (indptr, indices)
        self._coo: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None  # rows, cols, pos

    # ------------------------------------------------------------------ building the profile
    def _use_profile(self, first: np.ndarray) -> None:
        """Keep the current profile if ``first`` fits into it, else make a new one."""
        if self.profile is not None and self.profile.fits(first):
            return
        self.profile = sk.SkylineProfile.from_first(first)
        self._values = np.empty(self.profile.size)
        self._mirror = np.empty(self.profile.size)

    def _same_pattern(self, csr) -> bool:
        n = self.profile.n if self.profile is not None else -1
        if self._pattern is None or csr.shape != (n, n):
            return False
        indptr, indices = self._pattern
        return ((csr.indptr is indptr or np.array_equal(csr.indptr, indptr))
                and (csr.indices is indices or np.array_equal(csr.indices, indices)))

    def _new_pattern(self, csr) -> None:
        """Scatter map (and renumbering) for a new CSR pattern."""
        check_matrix(csr, NAME)
        n = csr.shape[0]
        rows = np.repeat(np.arange(n, dtype=np.int64), np.diff(csr.indptr))
        cols = csr.indices.astype(np.int64)
        if self.ordering == "rcm":
            self.perm = reverse_cuthill_mckee(sp.csr_matrix(csr), symmetric_mode=True)
            self.perm = self.perm.astype(np.int64)
            inverse = np.empty(n, dtype=np.int64)
            inverse[self.perm] = np.arange(n)
            rows, cols = inverse[rows], inverse[cols]
            self.profile = None            # a new numbering: a new profile
        self._use_profile(sk.first_rows_coo(n, rows, cols))
        pos = sk.storage_positions(self.profile.first, self.profile.col_start, rows, cols)
        self._pattern = (csr.indptr.copy(), csr.indices.copy())
        self._coo = (rows, cols, pos)

    def _load_sparse(self, A) -> None:
        """Scatter a sparse matrix into the profile; the scatter map is reused when the CSR
        pattern is the one of the previous call (the checks then run inside the scatter)."""
        csr = A if (A.format == "csr" and A.has_canonical_format) else sp.csr_array(A)
        if not csr.has_canonical_format:
            csr = csr.copy()
            csr.sum_duplicates()
        if not self._same_pattern(csr):
            self._new_pattern(csr)
        elif csr.dtype.kind not in "fiu":
            check_matrix(csr, NAME)        # raises the dtype message
        rows, cols, pos = self._coo
        if not sk.scatter_coo(pos, rows, cols, np.asarray(csr.data, dtype=float), self._values,
                              self._mirror, self.check_symmetry):
            check_matrix(csr, NAME)        # raises the NaN/inf message

    def _load_dense(self, A) -> None:
        check_matrix(A, NAME)
        A = np.ascontiguousarray(A, dtype=float)
        self._pattern, self.perm = None, None
        self._use_profile(sk.first_rows_dense(A))
        sk.gather_dense(A, self.profile.first, self.profile.col_start, self._values, self._mirror,
                        self.check_symmetry)

    def _check_symmetry(self) -> None:
        asym, scale = sk.asymmetry(self._values, self._mirror)
        if asym > SYMMETRY_RTOL * scale:
            diag = self.profile.diagonal_positions
            one_triangle = (not np.any(np.delete(self._mirror, diag))
                            or not np.any(np.delete(self._values, diag)))
            hint = (" Only one triangle seems to be stored: pass the full symmetric matrix."
                    if one_triangle else "")
            raise SolverError(f"{NAME}: the matrix is not symmetric (max |A - Aᵀ| = {asym:.3g}, "
                              f"max |A| = {scale:.3g}).{hint} LDLᵀ assumes symmetry; for a "
                              "general square matrix use qr or scipy_lapack.")

    # ------------------------------------------------------------------ protocol
    def refactorize(self, A) -> "SkylineFactorization":
        """Factor ``A`` (dense or sparse, symmetric), reusing the profile when it fits; returns
        self."""
        shape = np.shape(A) if not sp.issparse(A) else A.shape
        n = int(shape[0]) if len(shape) >= 1 else 0
        if self.profile is not None and self.profile.n != n:
            self.profile, self._pattern = None, None
        if self.ordering == "rcm" and not sp.issparse(A):
            check_matrix(A, NAME)
            A = sp.csr_array(np.asarray(A, dtype=float))
        if sp.issparse(A):
            self._load_sparse(A)
        else:
            self._load_dense(A)
        if self.check_symmetry:
            self._check_symmetry()
        a, prof = self._values, self.profile
        diag0 = a[prof.diagonal_positions]
        j = sk.skyline_ldlt_inplace(a, prof.first, prof.col_start, diag0, self.pivot_tol)
        if j >= 0:
            dof = j if self.perm is None else int(self.perm[j])
            raise SolverError(singular_message(
                NAME, dof, a[prof.col_start[j + 1] - 1], diag0[j],
                "LDLᵀ does not pivot: if the matrix is symmetric indefinite but regular, use "
                "scipy_lapack (LU with pivoting) or qr."))
        self.n = n
        return self

    def solve(self, b) -> np.ndarray:
        """x with A x = b, b (n,) or (n, k)."""
        prof, perm = self.profile, self.perm
        if isinstance(b, np.ndarray) and b.ndim == 1 and b.shape[0] == self.n:
            x = np.array(b, dtype=np.float64) if perm is None else b[perm].astype(np.float64)
            sk.skyline_solve_vector(self._values, prof.first, prof.col_start, x)
            if perm is None:
                return x
            out = np.empty_like(x)
            out[perm] = x
            return out

        def kernel(B: np.ndarray) -> None:
            if perm is not None:
                B[:] = B[perm]
            sk.skyline_solve_matrix(self._values, prof.first, prof.col_start, B)
            if perm is not None:
                B[perm] = B.copy()
        return solve_columns(b, self.n, NAME, kernel)

    @property
    def d(self) -> np.ndarray:
        """(n,) the pivots D in stored order (their signs give the inertia of A)."""
        return self._values[self.profile.diagonal_positions].copy()


class SkylineLDLT(ReusingLinearSolver):
    """Skyline (profile) LDLᵀ solver for symmetric matrices, dense or scipy.sparse.

    Args:
        pivot_tol: refuse a pivot |d_j| ≤ pivot_tol·|A_jj| (singular matrix, e.g. missing supports).
        check_symmetry: refuse a non-symmetric matrix (O(profile) check).
        ordering: ``natural`` (the DOF numbering as given) or ``rcm`` (reverse Cuthill–McKee
            renumbering to reduce the profile).
    """

    sparse_input = True

    def __init__(self, pivot_tol: float = 1e-12, check_symmetry: bool = True,
                 ordering: str = "natural") -> None:
        self.pivot_tol = pivot_tol
        self.check_symmetry = check_symmetry
        self.ordering = ordering

    def validate(self) -> None:
        check_relative_tolerance(self.pivot_tol, "linsolver.pivot_tol")
        if self.ordering not in ORDERINGS:
            raise ConfigError(f"linsolver.ordering={self.ordering!r} is not known; use one of "
                              f"{', '.join(ORDERINGS)}.")

    def factorize(self, A) -> SkylineFactorization:
        self.validate()
        return SkylineFactorization(float(self.pivot_tol), bool(self.check_symmetry),
                                    self.ordering).refactorize(A)
