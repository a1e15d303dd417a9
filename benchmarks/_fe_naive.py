"""Plain-loop dense FE assembly (one element at a time, explicit 12×12 products): the reference
of the assembly tests and the baseline of the FE benchmark."""

from __future__ import annotations

import numpy as np

from flexarm.pipeline.fe.element import local_mass, local_stiffness


def naive_dense_assembly(s, R: np.ndarray, L: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Free-DOF dense K, M of the structure ``s`` with the given element frames.

    Args:
        s: a :class:`pipeline.fe.structure.Structure` (elements, sections, point masses, fixed DOF).
        R: (n_el, 3, 3) direction cosines (rows: local x, y, z in global coordinates).
        L: (n_el,) element lengths, m.
    """
    n = 6 * s.n_nodes
    K, M = np.zeros((n, n)), np.zeros((n, n))
    for e, (a, b) in enumerate(s.elements):
        T = np.kron(np.eye(4), R[e])
        sl = slice(e, e + 1)
        kl = local_stiffness(L[sl], s.E[sl], s.G[sl], s.A[sl], s.Iy[sl], s.Iz[sl], s.J[sl])[0]
        ml = local_mass(L[sl], s.rho[sl], s.A[sl], s.Ip[sl])[0]
        d = np.r_[6 * a:6 * a + 6, 6 * b:6 * b + 6]
        K[np.ix_(d, d)] += T.T @ kl @ T
        M[np.ix_(d, d)] += T.T @ ml @ T
    for node, mass in zip(s.mass_nodes, s.masses):
        M[6 * node:6 * node + 3, 6 * node:6 * node + 3] += mass * np.eye(3)
    free = ~s.fixed.ravel()
    return K[np.ix_(free, free)], M[np.ix_(free, free)]
