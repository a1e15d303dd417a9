"""Static deflection K u = F of a supported structure (used by the verification suite)."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..errors import ModelError, SolverError
from ..protocols import LinearSolver
from .assembly import FEMatrices
from .structure import Structure


class _SciPyLU:
    """Fallback sparse LU (SuperLU) when no linear-solver plugin is given."""

    def factorize(self, A):
        lu = spla.splu(sp.csc_matrix(A))
        return lu


def check_supported(structure: Structure) -> None:
    """Raise :class:`ModelError` when the supports cannot prevent rigid-body motion."""
    if int(structure.fixed.sum()) < 6:
        raise ModelError(f"structure {structure.name!r} has {int(structure.fixed.sum())} fixed "
                         "DOF: a static solve needs supports that stop all 6 rigid-body motions "
                         "(e.g. supports: {<node>: all}); modal analysis works without them.")


def static_deflection(structure: Structure, matrices: FEMatrices, F: np.ndarray,
                      linsolver: LinearSolver | None = None) -> np.ndarray:
    """Displacements u (n_free,) with K u = F (n_free,) (m, rad).

    Raises:
        ModelError: unsupported structure or a mechanism (K singular).
    """
    check_supported(structure)
    K = matrices.K
    try:
        u = (linsolver or _SciPyLU()).factorize(K).solve(np.asarray(F, float))
    except (RuntimeError, SolverError, np.linalg.LinAlgError) as exc:
        raise ModelError(f"structure {structure.name!r}: K is singular ({exc}); the supports "
                         "leave a mechanism — add supports or connect the members.") from None
    res = np.linalg.norm(K @ u - F)
    if not np.all(np.isfinite(u)) or res > 1e-6 * max(np.linalg.norm(F), 1e-300):
        raise ModelError(f"structure {structure.name!r}: K is (nearly) singular (residual "
                         f"{res:.3g}); the supports leave a mechanism — add supports.")
    return u
