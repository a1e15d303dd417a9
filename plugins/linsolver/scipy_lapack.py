"""Reference wrapper of SciPy/LAPACK: Cholesky (dense SPD), LU (dense general), SuperLU (sparse)."""

from __future__ import annotations

import warnings

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from flexarm.pipeline.protocols import ReusingLinearSolver
from flexarm.pipeline.errors import ConfigError, SolverError
from flexarm.pipeline.linalg.checks import as_dense, check_matrix, check_symmetric, singular_message
from flexarm.pipeline.validate import check_relative_tolerance

NAME = "scipy_lapack"
ASSUME = ("auto", "spd", "general")


class ScipyFactorization:
    """A factorization computed by SciPy; ``solve`` b (n,) or (n, k).

    Attributes:
        method: ``"cho_factor"``, ``"lu_factor"`` or ``"splu"``.
    """

    def __init__(self, assume: str, pivot_tol: float) -> None:
        self.assume = assume
        self.pivot_tol = pivot_tol

    def refactorize(self, A) -> "ScipyFactorization":
        """Factor a new matrix; returns self."""
        n, _ = check_matrix(A, NAME)
        self.n = n
        if sp.issparse(A):
            self._factor_sparse(A)
        else:
            self._factor_dense(as_dense(A, NAME))
        return self

    def _refuse_small_pivots(self, u: np.ndarray, scale: np.ndarray) -> None:
        bad = np.flatnonzero(~np.isfinite(u) | (np.abs(u) <= self.pivot_tol * scale))
        if bad.size:
            j = int(bad[0])
            raise SolverError(singular_message(NAME, j, u[j], scale[j],
                                               "No factorization can solve a singular system."))

    def _factor_sparse(self, A) -> None:
        if self.assume == "spd":
            check_symmetric(A, NAME)
        csc = sp.csc_matrix(A)
        try:
            lu = spla.splu(csc)
        except RuntimeError as exc:   # "Factor is exactly singular"
            raise SolverError(
                f"{NAME}: the matrix is exactly singular (SuperLU: {exc}). For a stiffness "
                "matrix this usually means missing supports (a rigid-body motion) or a DOF with "
                "no stiffness: add supports or remove the DOF.") from None
        scale = np.full(self.n, abs(csc).max())
        self._refuse_small_pivots(lu.U.diagonal(), scale)
        self.method, self._lu = "splu", lu

    def _factor_dense(self, A: np.ndarray) -> None:
        symmetric = self.assume == "spd"
        if self.assume == "spd":
            check_symmetric(A, NAME)
        elif self.assume == "auto":
            symmetric = np.allclose(A, A.T, rtol=0.0, atol=1e-10 * np.abs(A).max())
        if symmetric:
            try:
                c = sla.cho_factor(A, check_finite=False)
            except sla.LinAlgError:
                if self.assume == "spd":
                    raise SolverError(
                        f"{NAME}: the matrix is not positive definite (Cholesky failed). With "
                        "assume=spd only SPD matrices are accepted; use assume=auto or general "
                        "(LU), or ldlt/qr.") from None
            else:
                self._refuse_small_pivots(np.diag(c[0]) ** 2, np.abs(np.diag(A)))
                self.method, self._cho = "cho_factor", c
                return
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", sla.LinAlgWarning)
            lu, piv = sla.lu_factor(A, check_finite=False)
        self._refuse_small_pivots(np.diag(lu), np.full(self.n, np.abs(A).max()))
        self.method, self._lu = "lu_factor", (lu, piv)

    def solve(self, b) -> np.ndarray:
        b = np.asarray(b, dtype=float)
        if b.ndim not in (1, 2) or b.shape[0] != self.n:
            raise SolverError(f"{NAME}: the right-hand side has shape {b.shape} but the matrix "
                              f"has {self.n} rows. Pass b of shape ({self.n},) or ({self.n}, k).")
        if self.method == "splu":
            return self._lu.solve(b)
        if self.method == "cho_factor":
            return sla.cho_solve(self._cho, b, check_finite=False)
        return sla.lu_solve(self._lu, b, check_finite=False)


class ScipyLapack(ReusingLinearSolver):
    """SciPy/LAPACK reference solver.

    Args:
        assume: ``auto`` (dense: Cholesky if symmetric and positive definite, else LU),
            ``spd`` (dense: Cholesky only, refusing other matrices), ``general`` (dense LU).
            Sparse input always goes to SuperLU (``scipy.sparse.linalg.splu``); with ``spd`` its
            symmetry is checked, positive definiteness is not.
        pivot_tol: refuse a pivot ≤ pivot_tol × the matrix scale (singular matrix).
    """

    sparse_input = True

    def __init__(self, assume: str = "auto", pivot_tol: float = 1e-12) -> None:
        self.assume = assume
        self.pivot_tol = pivot_tol

    def validate(self) -> None:
        check_relative_tolerance(self.pivot_tol, "linsolver.pivot_tol")
        if self.assume not in ASSUME:
            raise ConfigError(f"linsolver.assume={self.assume!r} is not known; use one of "
                              f"{', '.join(ASSUME)}.")

    def factorize(self, A) -> ScipyFactorization:
        self.validate()
        return ScipyFactorization(self.assume, float(self.pivot_tol)).refactorize(A)
