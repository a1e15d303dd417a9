"""Beam element and transformation: Hermite-shape quadrature, rigid-body null space, symmetry."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from flexarm.pipeline.errors import ModelError
from flexarm.pipeline.fe.element import local_mass, local_stiffness
from flexarm.pipeline.fe.transform import direction_cosines, to_global


def _shapes(xi, L):
    """Linear and Hermite shape functions and derivatives on [0, L] at ξ = x/L."""
    lin = np.array([1 - xi, xi])
    dlin = np.array([-np.ones_like(xi), np.ones_like(xi)]) / L
    her = np.array([1 - 3 * xi**2 + 2 * xi**3, L * (xi - 2 * xi**2 + xi**3),
                    3 * xi**2 - 2 * xi**3, L * (-xi**2 + xi**3)])
    d2her = np.array([-6 + 12 * xi, L * (-4 + 6 * xi), 6 - 12 * xi, L * (-2 + 6 * xi)]) / L**2
    return lin, dlin, her, d2her


def _quadrature_element(L, E, G, A, Iy, Iz, J, rho, Ip):
    """K and M (12×12) integrated numerically from the shape functions (Gauss, 6 points)."""
    xg, wg = np.polynomial.legendre.leggauss(6)
    xi, w = (xg + 1) / 2, wg * L / 2
    lin, dlin, her, d2her = _shapes(xi, L)
    K, M = np.zeros((12, 12)), np.zeros((12, 12))
    # N rows: u, v, w, θx as functions of the 12 DOF
    Nu, Nv, Nw, Nt = (np.zeros((12, xi.size)) for _ in range(4))
    Bu, Bv, Bw, Bt = (np.zeros((12, xi.size)) for _ in range(4))
    Nu[[0, 6]], Bu[[0, 6]] = lin, dlin
    Nt[[3, 9]], Bt[[3, 9]] = lin, dlin
    Nv[[1, 5, 7, 11]], Bv[[1, 5, 7, 11]] = her, d2her         # θz = dv/dx
    sign = np.array([1, -1, 1, -1])[:, None]                  # θy = −dw/dx
    Nw[[2, 4, 8, 10]], Bw[[2, 4, 8, 10]] = sign * her, sign * d2her
    for N, B, stiff, mass in ((Nu, Bu, E * A, rho * A), (Nt, Bt, G * J, rho * Ip),
                              (Nv, Bv, E * Iz, rho * A), (Nw, Bw, E * Iy, rho * A)):
        K += stiff * (B * w) @ B.T
        M += mass * (N * w) @ N.T
    return K, M


def test_element_matches_shape_function_quadrature():
    props = dict(L=0.7, E=2.1e11, G=8.1e10, A=3e-3, Iy=4e-6, Iz=9e-6, J=5e-6, rho=7800.0, Ip=1.3e-5)
    Kq, Mq = _quadrature_element(**props)
    arr = {k: np.array([v]) for k, v in props.items()}
    K = local_stiffness(arr["L"], arr["E"], arr["G"], arr["A"], arr["Iy"], arr["Iz"], arr["J"])[0]
    M = local_mass(arr["L"], arr["rho"], arr["A"], arr["Ip"])[0]
    np.testing.assert_allclose(K, Kq, rtol=1e-12, atol=1e-9 * np.abs(Kq).max())
    np.testing.assert_allclose(M, Mq, rtol=1e-12, atol=1e-12 * np.abs(Mq).max())


def _rigid_modes(p1, p2):
    """(12, 6) nodal displacements of the 6 rigid motions of an element with nodes p1, p2."""
    modes = np.zeros((12, 6))
    for k, p in enumerate((p1, p2)):
        modes[6 * k:6 * k + 3, :3] = np.eye(3)
        for j in range(3):
            e = np.eye(3)[j]
            modes[6 * k:6 * k + 3, 3 + j] = np.cross(e, p)
            modes[6 * k + 3:6 * k + 6, 3 + j] = e
    return modes


vec = st.lists(st.floats(-3, 3, allow_nan=False), min_size=3, max_size=3).map(np.array)


@settings(max_examples=60, deadline=None)
@given(p1=vec, p2=vec, ref=vec)
def test_global_element_rigid_body_and_definiteness(p1, p2, ref):
    if np.linalg.norm(p2 - p1) < 1e-2:
        return
    R, L = direction_cosines(p1[None], p2[None], ref)
    np.testing.assert_allclose(R[0] @ R[0].T, np.eye(3), atol=1e-12)
    assert np.linalg.det(R[0]) == pytest.approx(1.0)
    np.testing.assert_allclose(R[0, 0], (p2 - p1) / L[0], atol=1e-12)
    one = np.ones(1)
    K = to_global(local_stiffness(L, 2e11 * one, 8e10 * one, 1e-3 * one, 2e-7 * one, 5e-7 * one,
                                  3e-7 * one), R)[0]
    M = to_global(local_mass(L, 7800 * one, 1e-3 * one, 7e-7 * one), R)[0]
    np.testing.assert_allclose(K, K.T, rtol=0, atol=1e-9 * np.abs(K).max())
    np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-12 * np.abs(M).max())
    rigid = _rigid_modes(p1, p2)
    assert np.abs(K @ rigid).max() <= 1e-8 * np.abs(K).max() * max(1.0, np.abs(rigid).max())
    ev = np.linalg.eigvalsh(K)
    assert np.sum(ev > 1e-9 * ev.max()) == 6          # exactly 6 deformation modes
    assert np.linalg.eigvalsh(M).min() > 0


def test_reference_point_convention_and_collinear_fallback():
    # beam along X with P above: local y points up (global Z), local z = −Y
    R, _ = direction_cosines(np.zeros((1, 3)), np.array([[2.0, 0, 0]]), np.array([0, 0, 10.0]))
    np.testing.assert_allclose(R[0], [[1, 0, 0], [0, 0, 1], [0, -1, 0]], atol=1e-15)
    # vertical beam: P = (0, 0, 10) is on its axis -> another reference point, still orthonormal
    R, _ = direction_cosines(np.zeros((1, 3)), np.array([[0, 0, 3.0]]), np.array([0, 0, 10.0]))
    assert np.all(np.isfinite(R))
    np.testing.assert_allclose(R[0] @ R[0].T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(R[0, 0], [0, 0, 1])


def test_zero_length_element_raises():
    with pytest.raises(ModelError, match="zero length"):
        direction_cosines(np.ones((1, 3)), np.ones((1, 3)), np.zeros(3))
