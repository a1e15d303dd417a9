"""Shared helpers of the FE tests: a SciPy linear-solver adapter and small builders."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla
import yaml

CONFIGS = Path(__file__).resolve().parents[1] / "configs"


class SciPySolver:
    """LinearSolver adapter: SuperLU for sparse input, LAPACK LU for dense input."""

    def factorize(self, A):
        if sp.issparse(A):
            return spla.splu(sp.csc_matrix(A))
        lu = la.lu_factor(np.asarray(A, float))
        return type("DenseLU", (), {"solve": lambda self, b: la.lu_solve(lu, b)})()


def structure_config(name: str) -> dict:
    """The plain dict of ``configs/structure/<name>.yaml``."""
    return yaml.safe_load((CONFIGS / "structure" / f"{name}.yaml").read_text())


def beam_config(L=2.0, n_elements=20, b=0.05, h=0.1, E=2.0e11, rho=7800.0, nu=0.3,
                supports=None, masses=None) -> dict:
    """A straight frame beam along global X (cantilever by default)."""
    return {"kind": "frame", "name": "beam",
            "materials": {"m": {"E": E, "rho": rho, "nu": nu}},
            "sections": {"s": {"shape": "solid_rectangle", "b": b, "h": h}},
            "nodes": {"root": [0, 0, 0], "tip": [L, 0, 0]},
            "members": [{"name": "beam", "from": "root", "to": "tip", "section": "s",
                         "material": "m", "n_elements": n_elements}],
            "supports": {"root": "all"} if supports is None else supports,
            "masses": masses or []}


def mode_family(phi: np.ndarray, M, free_dofs: np.ndarray) -> np.ndarray:
    """Dominant global DOF type (0…5 = u, v, w, θx, θy, θz) of each mode by kinetic energy."""
    energy = phi * (M @ phi)
    kind = free_dofs % 6
    share = np.array([energy[kind == k].sum(axis=0) for k in range(6)])
    trans = share[:3].sum(axis=0)
    # bending modes carry rotations too; classify by translation unless it is torsion
    return np.where(share[3] > trans, 3, np.argmax(share[:3], axis=0))
