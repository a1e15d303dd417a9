"""1-D Euler–Bernoulli beam matrices (DOF w, θ per node; standard 4×4 elements, consistent
mass), built independently of the FE and reduction code: test and benchmark models for the
linear solvers and the reductions."""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


def beam_1d(n_el: int, length: float = 1.0, EI: float = 1.0, rhoA: float = 1.0,
            clamped: bool = True, tip_mass: float = 0.0) -> tuple[sp.csr_array, sp.csr_array]:
    """Stiffness and mass (2(n_el + 1) DOF, or 2 n_el when clamped) of a uniform beam.

    Args:
        n_el: elements; length (m), EI (N·m²), rhoA (kg/m): the beam.
        clamped: remove the 2 DOF at x = 0 (else free–free: singular K, two rigid-body modes).
        tip_mass: kg, a point mass on the deflection w of the last node.
    """
    h = length / n_el
    ke = EI / h**3 * np.array([[12, 6 * h, -12, 6 * h], [6 * h, 4 * h * h, -6 * h, 2 * h * h],
                               [-12, -6 * h, 12, -6 * h], [6 * h, 2 * h * h, -6 * h, 4 * h * h]])
    me = rhoA * h / 420 * np.array([[156, 22 * h, 54, -13 * h],
                                    [22 * h, 4 * h * h, 13 * h, -3 * h * h],
                                    [54, 13 * h, 156, -22 * h],
                                    [-13 * h, -3 * h * h, -22 * h, 4 * h * h]])
    N = 2 * (n_el + 1)
    dof = np.arange(4)[None, :] + 2 * np.arange(n_el)[:, None]
    r = np.repeat(dof, 4, axis=1).ravel()
    c = np.tile(dof, (1, 4)).ravel()
    K = sp.csr_array((np.tile(ke.ravel(), n_el), (r, c)), shape=(N, N))
    M = sp.csr_array((np.tile(me.ravel(), n_el), (r, c)), shape=(N, N))
    if tip_mass:
        M = M + sp.csr_array(([tip_mass], ([N - 2], [N - 2])), shape=(N, N))
    if clamped:
        K, M = K[2:][:, 2:], M[2:][:, 2:]
    return sp.csr_array(K), sp.csr_array(M)
