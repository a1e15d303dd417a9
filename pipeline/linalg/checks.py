"""Cheap input checks shared by the linear solvers (shapes, finiteness, symmetry, right-hand sides).

Every failure raises :class:`~pipeline.errors.SolverError` whose message names the solver,
the problem and what to use instead.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from ..errors import SolverError

#: relative tolerance of the symmetry check: max|A − Aᵀ| ≤ SYMMETRY_RTOL · max|A|
SYMMETRY_RTOL = 1e-10


def is_sparse(A: object) -> bool:
    """Whether ``A`` is a scipy.sparse matrix or array."""
    return sp.issparse(A)


def check_matrix(A: object, solver: str, square: bool = True) -> tuple[int, int]:
    """Check that ``A`` is a 2-D finite real matrix (square when ``square``); returns its shape.

    ``A`` may be a dense ndarray (or anything ``np.asarray`` accepts) or a scipy.sparse matrix.
    """
    if is_sparse(A):
        shape, data = A.shape, A.data
    else:
        arr = np.asarray(A)
        shape, data = arr.shape, arr
    if len(shape) != 2:
        raise SolverError(f"{solver}: expected a 2-D matrix, got an array of shape {shape}. "
                          "Pass the system matrix as an (n, n) array or a scipy.sparse matrix.")
    if not np.issubdtype(np.asarray(data).dtype, np.number) or np.iscomplexobj(data):
        raise SolverError(f"{solver}: expected a real numeric matrix, got dtype "
                          f"{np.asarray(data).dtype}. Convert the matrix to float64.")
    if square and shape[0] != shape[1]:
        raise SolverError(f"{solver}: the matrix must be square, got shape {shape}. For an "
                          "over-determined system (more rows than unknowns) use the qr solver "
                          "(least squares).")
    if shape[0] == 0 or shape[1] == 0:
        raise SolverError(f"{solver}: the matrix is empty (shape {shape}); there is nothing to "
                          "solve. Check that the model has free degrees of freedom.")
    if not np.all(np.isfinite(data)):
        raise SolverError(f"{solver}: the matrix contains NaN or inf entries. Check the model "
                          "data (zero lengths, zero masses or divisions by zero upstream).")
    return int(shape[0]), int(shape[1])


def check_symmetric(A: object, solver: str, rtol: float = SYMMETRY_RTOL) -> None:
    """Refuse a matrix that is not symmetric to ``rtol`` relative to its largest entry.

    Costs O(n²) for dense and O(nnz) for sparse input (cheap beside the factorization).
    """
    if is_sparse(A):
        A = sp.csr_array(A)
        scale = abs(A).max() if A.nnz else 0.0
        asym = abs(A - A.T).max() if A.nnz else 0.0
    else:
        A = np.asarray(A, dtype=float)
        scale = np.abs(A).max()
        asym = np.abs(A - A.T).max()
    if asym > rtol * scale:
        raise SolverError(f"{solver}: the matrix is not symmetric (max |A - Aᵀ| = {asym:.3g}, "
                          f"max |A| = {scale:.3g}). This solver assumes symmetry; for a general "
                          "square matrix use qr or scipy_lapack.")


def as_rhs(b: object, n: int, solver: str) -> tuple[np.ndarray, bool]:
    """The right-hand side as a C-contiguous float64 copy of shape (n, k), and whether it was 1-D.

    Accepts b of shape (n,) or (n, k); raises SolverError otherwise.
    """
    arr = np.asarray(b, dtype=float)
    if arr.ndim == 1 and arr.shape[0] == n:
        return np.ascontiguousarray(arr.reshape(n, 1)).copy(), True
    if arr.ndim == 2 and arr.shape[0] == n:
        return np.array(arr, dtype=float, order="C"), False
    raise SolverError(f"{solver}: the right-hand side has shape {arr.shape} but the matrix has "
                      f"{n} rows. Pass b of shape ({n},) or ({n}, k).")


def as_dense(A: object, solver: str, max_bytes: float = 2e9) -> np.ndarray:
    """A dense C-contiguous float64 copy of ``A``; refuses a sparse matrix too large to densify."""
    if is_sparse(A):
        m, n = A.shape
        if 8.0 * m * n > max_bytes:
            raise SolverError(f"{solver}: works on full storage, and the {m}×{n} sparse matrix "
                              f"would need {8.0 * m * n / 1e9:.1f} GB dense. Use skyline_ldlt "
                              "(profile storage) or scipy_lapack (sparse LU) for large sparse "
                              "systems.")
        return np.ascontiguousarray(A.toarray(), dtype=float)
    return np.array(A, dtype=float, order="C")


def singular_message(solver: str, index: int, pivot: float, diag: float, alternative: str) -> str:
    """The message for a zero/near-zero pivot at ``index`` (0-based DOF)."""
    return (f"{solver}: the matrix is singular or nearly so (pivot {pivot:.3g} at DOF {index}, "
            f"whose diagonal entry is {diag:.3g}). For a stiffness matrix this usually means "
            "missing supports (a rigid-body motion) or a DOF with no stiffness: add supports or "
            f"remove the DOF. {alternative}")


def solve_columns(b: object, n: int, solver: str, kernel) -> np.ndarray:
    """Apply the in-place ``kernel(B)`` (B (n, k) row-major) to a copy of b; returns b's shape."""
    B, was_1d = as_rhs(b, n, solver)
    kernel(B)
    return B[:, 0] if was_1d else B


def symmetric_dense_copy(A: object, solver: str, check_symmetry: bool) -> np.ndarray:
    """Checked dense float64 copy of a square (and, if ``check_symmetry``, symmetric) matrix."""
    check_matrix(A, solver)
    if check_symmetry:
        check_symmetric(A, solver)
    return as_dense(A, solver)
