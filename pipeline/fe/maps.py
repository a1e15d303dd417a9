"""Scalar stiffness figures of tool compliance maps (for tables, figures and comparisons).

From the tool compliance C (…, 6, 6) of the modal stage (world axes, [δp; δθ] = C·[F; M]):

- :func:`directional_stiffness` — k(d) = 1 / (dᵀ C_tt d) (N/m): the force along the unit
  direction d per metre of tool displacement along d (other wrench components zero);
- :func:`stiffness_summary` — per configuration the axis stiffnesses k_x, k_y, k_z (N/m), the
  weakest and stiffest translational stiffness 1/λ_max(C_tt), 1/λ_min(C_tt) with the weakest
  direction (unit vector), and the rotational stiffnesses about X, Y, Z (N·m/rad).
"""

from __future__ import annotations

import numpy as np


def directional_stiffness(compliance: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """k (…,) in N/m along the world direction (3,) (normalised here) from C (…, 6, 6)."""
    d = np.asarray(direction, float)
    d = d / np.linalg.norm(d)
    return 1.0 / np.einsum("i,...ij,j->...", d, np.asarray(compliance)[..., :3, :3], d)


def stiffness_summary(compliance: np.ndarray) -> dict[str, np.ndarray]:
    """Stiffness figures of C (n, 6, 6): arrays of shape (n,) or (n, 3) (see the module doc)."""
    C = np.asarray(compliance, float)
    lam, vec = np.linalg.eigh(C[:, :3, :3])
    axes = np.diagonal(C, axis1=1, axis2=2)
    return {"k_x": 1 / axes[:, 0], "k_y": 1 / axes[:, 1], "k_z": 1 / axes[:, 2],
            "k_min": 1 / lam[:, 2], "k_max": 1 / lam[:, 0], "weakest_direction": vec[:, :, 2],
            "k_rx": 1 / axes[:, 3], "k_ry": 1 / axes[:, 4], "k_rz": 1 / axes[:, 5]}
