"""Closed-form verification: Euler–Bernoulli cantilever (with and without tip mass), axial and
torsion modes, static deflection, mesh convergence, dense vs sparse eigen-solvers."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from flexarm.pipeline.errors import ConfigError, ModelError
from flexarm.pipeline.fe.assembly import assemble
from flexarm.pipeline.fe.modal import natural_frequencies
from flexarm.pipeline.fe.sections import solid_rectangle
from flexarm.pipeline.fe.static import static_deflection
from flexarm.pipeline.fe.build import structure_from_config

from .fe_support import beam_config, mode_family

L, E, RHO, NU, B, H = 2.0, 2.0e11, 7800.0, 0.3, 0.05, 0.1
SEC = solid_rectangle(B, H)
LAMBDA = np.array([1.875104, 4.694091, 7.854757, 10.995541])
W_DOF, V_DOF = 2, 1      # beam along X, P above: local y = global Z (E·Iz), local z = −Y (E·Iy)


def _bending_hz(lam, inertia):
    return lam**2 / (2 * np.pi * L**2) * np.sqrt(E * inertia / (RHO * SEC.A))


def _modes(n_elements, n_modes=24, **kw):
    m = assemble(structure_from_config(beam_config(L, n_elements, B, H, E, RHO, NU, **kw)))
    f, phi = natural_frequencies(m.K, m.M, min(n_modes, m.n_dof), method="dense")
    return m, f, mode_family(phi, m.M, m.free_dofs)


def test_cantilever_bending_converged_within_0p1_percent():
    _, f, fam = _modes(40)
    for dof, inertia in ((W_DOF, SEC.Iz), (V_DOF, SEC.Iy)):
        fe = f[fam == dof][:4]
        np.testing.assert_allclose(fe, _bending_hz(LAMBDA, inertia), rtol=1e-3)
    # converged well beyond the criterion (λ values are given to 7 digits)
    np.testing.assert_allclose(f[fam == W_DOF][:4], _bending_hz(LAMBDA, SEC.Iz), rtol=1e-5)


def test_mesh_convergence_is_monotone_from_above():
    exact = _bending_hz(LAMBDA, SEC.Iz)
    errors = []
    for n in (3, 6, 12, 24):
        _, f, fam = _modes(n)
        errors.append(f[fam == W_DOF][:3] / exact[:3] - 1)
    errors = np.array(errors)
    assert np.all(errors[:, 0] > -1e-6)                    # consistent mass: upper bound
    assert np.all(np.diff(np.abs(errors[:, :3]), axis=0) < 0)
    # Hermite cubics converge like h⁴ in frequency
    assert errors[2, 1] / errors[3, 1] == pytest.approx(16, rel=0.15)


def test_axial_and_torsion_modes():
    _, f, fam = _modes(40)
    k = np.arange(1, 3)
    axial = (2 * k - 1) / (4 * L) * np.sqrt(E / RHO)
    G = E / (2 * (1 + NU))
    torsion = (2 * k - 1) / (4 * L) * np.sqrt(G * SEC.J / (RHO * SEC.polar))
    np.testing.assert_allclose(f[fam == 0][:2], axial, rtol=1e-3)
    np.testing.assert_allclose(f[fam == 3][:2], torsion, rtol=1e-3)


@pytest.mark.parametrize("ratio", [0.5, 1.0, 5.0])
def test_cantilever_with_tip_mass_frequency_equation(ratio):
    mt = ratio * RHO * SEC.A * L
    _, f, fam = _modes(40, masses=[{"node": "tip", "mass": mt}])

    def equation(lam):
        return 1 + np.cos(lam) * np.cosh(lam) - ratio * lam * (
            np.sin(lam) * np.cosh(lam) - np.cos(lam) * np.sinh(lam))
    grid = np.linspace(0.1, 12, 4000)
    vals = equation(grid)
    roots = [brentq(equation, a, b) for a, b, fa, fb in
             zip(grid[:-1], grid[1:], vals[:-1], vals[1:]) if fa * fb < 0][:3]
    np.testing.assert_allclose(f[fam == W_DOF][:3], _bending_hz(np.array(roots), SEC.Iz), rtol=1e-3)


def test_static_tip_deflection_and_rotation():
    cfg = beam_config(L, 3, B, H, E, RHO, NU)
    s = structure_from_config(cfg)
    m = assemble(s)
    P = 1.0e3
    F = np.zeros(m.n_dof)
    F[m.tip_dofs[2]] = P
    u = static_deflection(s, m, F)
    assert u[m.tip_dofs[2]] == pytest.approx(P * L**3 / (3 * E * SEC.Iz), rel=1e-12)
    tip_rot_y = m.tip_dofs[0] + 4                            # θy of the tip node
    assert u[tip_rot_y] == pytest.approx(-P * L**2 / (2 * E * SEC.Iz), rel=1e-12)
    F[:] = 0
    F[m.tip_dofs[0]] = P
    assert static_deflection(s, m, F)[m.tip_dofs[0]] == pytest.approx(P * L / (E * SEC.A), rel=1e-12)


def test_unsupported_static_solve_fails_clearly():
    s = structure_from_config(beam_config(supports={}))
    m = assemble(s)
    with pytest.raises(ModelError, match="supports"):
        static_deflection(s, m, np.ones(m.n_dof))
    s = structure_from_config(beam_config(supports={"root": "pinned", "tip": ["v", "w", "u"]}))
    m = assemble(s)                                         # 6 fixed DOF but torsion free
    with pytest.raises(ModelError, match="mechanism"):
        static_deflection(s, m, np.ones(m.n_dof))


def test_dense_and_sparse_agree_and_shapes_are_mass_normalised():
    m = assemble(structure_from_config(beam_config(L, 150)))
    fd, pd = natural_frequencies(m.K, m.M, 6, method="dense")
    fs, ps = natural_frequencies(m.K, m.M, 6, method="sparse")
    fa, _ = natural_frequencies(m.K, m.M, 6)                # auto -> sparse above DENSE_LIMIT
    np.testing.assert_allclose(fs, fd, rtol=1e-6)      # both ~1e-8 at 900 DOF (conditioning)
    np.testing.assert_allclose(fa, fs, rtol=1e-10)
    for phi in (pd, ps):
        np.testing.assert_allclose(phi.T @ (m.M @ phi), np.eye(6), atol=1e-9)
        lam = (2 * np.pi * fd) ** 2
        resid = m.K @ phi - (m.M @ phi) * lam
        assert np.abs(resid).max() <= 1e-6 * np.abs(m.K @ phi).max()
    with pytest.raises(ConfigError):
        natural_frequencies(m.K, m.M, 0)
    with pytest.raises(ConfigError):
        natural_frequencies(m.K, m.M, 3, method="lanczos")
