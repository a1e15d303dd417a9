"""The 3-D Euler–Bernoulli beam element in local axes (docs/method.md §6.1), vectorised over elements.

DOF order per element: node 1 (u, v, w, θx, θy, θz), node 2 (same); local x runs from node 1
to node 2. Bending in the x–y plane (v, θz) uses E·Iz; bending in the x–z plane (w, θy) uses
E·Iy, with the sign flip of θy = −dw/dx. Every function takes arrays of shape (n_el,) and
returns (n_el, 12, 12).
"""

from __future__ import annotations

import numpy as np

_AXIAL = (0, 6)
_TORSION = (3, 9)
_BEND_XY = (1, 5, 7, 11)   # v1, θz1, v2, θz2
_BEND_XZ = (2, 4, 8, 10)   # w1, θy1, w2, θy2
_XZ_SIGN = np.array([1.0, -1.0, 1.0, -1.0])


def _bar(values: np.ndarray, pattern: np.ndarray) -> np.ndarray:
    """(n, 2, 2) = values[:, None, None] · pattern."""
    return values[:, None, None] * pattern


def _bending_stiffness(L: np.ndarray) -> np.ndarray:
    """(n, 4, 4) Hermite bending stiffness / EI (x–y plane sign convention)."""
    one = np.ones_like(L)
    k = np.array([[12 * one, 6 * L, -12 * one, 6 * L],
                  [6 * L, 4 * L**2, -6 * L, 2 * L**2],
                  [-12 * one, -6 * L, 12 * one, -6 * L],
                  [6 * L, 2 * L**2, -6 * L, 4 * L**2]])
    return np.moveaxis(k, 2, 0) / L[:, None, None] ** 3


def _bending_mass(L: np.ndarray) -> np.ndarray:
    """(n, 4, 4) consistent bending mass / (ρA) (x–y plane sign convention)."""
    one = np.ones_like(L)
    m = np.array([[156 * one, 22 * L, 54 * one, -13 * L],
                  [22 * L, 4 * L**2, 13 * L, -3 * L**2],
                  [54 * one, 13 * L, 156 * one, -22 * L],
                  [-13 * L, -3 * L**2, -22 * L, 4 * L**2]])
    return np.moveaxis(m, 2, 0) * (L / 420.0)[:, None, None]


def _place(out: np.ndarray, dofs: tuple[int, ...], block: np.ndarray) -> None:
    idx = np.array(dofs)
    out[:, idx[:, None], idx[None, :]] += block


def local_stiffness(L, E, G, A, Iy, Iz, J) -> np.ndarray:
    """Stiffness (n, 12, 12) in local axes (N/m, N·m/rad) from arrays (n,) in SI."""
    L = np.asarray(L, float)
    k = np.zeros((L.size, 12, 12))
    bar = np.array([[1.0, -1.0], [-1.0, 1.0]])
    _place(k, _AXIAL, _bar(E * A / L, bar))
    _place(k, _TORSION, _bar(G * J / L, bar))
    kb = _bending_stiffness(L)
    _place(k, _BEND_XY, (E * Iz)[:, None, None] * kb)
    _place(k, _BEND_XZ, (E * Iy)[:, None, None] * (kb * np.outer(_XZ_SIGN, _XZ_SIGN)))
    return k


def local_mass(L, rho, A, Ip) -> np.ndarray:
    """Consistent mass (n, 12, 12) in local axes (kg, kg·m²) from arrays (n,) in SI.

    Axial ρAL(1/3, 1/6), torsional ρ·Ip·L(1/3, 1/6), bending ρAL/420·(156, 54, 22L, 13L, 4L², 3L²).
    """
    L = np.asarray(L, float)
    m = np.zeros((L.size, 12, 12))
    bar = np.array([[2.0, 1.0], [1.0, 2.0]]) / 6.0
    _place(m, _AXIAL, _bar(rho * A * L, bar))
    _place(m, _TORSION, _bar(rho * Ip * L, bar))
    mb = (rho * A)[:, None, None] * _bending_mass(L)
    _place(m, _BEND_XY, mb)
    _place(m, _BEND_XZ, mb * np.outer(_XZ_SIGN, _XZ_SIGN))
    return m
