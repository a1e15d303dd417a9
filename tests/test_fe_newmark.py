"""Newmark against closed forms: SDOF (discrete and continuous), modal superposition, energy."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.fe.assembly import assemble
from flexarm.pipeline.fe.modal import natural_frequencies
from flexarm.pipeline.fe.newmark import combine, newmark, rayleigh_coefficients
from flexarm.pipeline.fe.build import structure_from_config

from .fe_support import SciPySolver, beam_config

SOLVER = SciPySolver()


def test_sdof_free_vibration_equals_discrete_closed_form():
    m, k, dt, n = 2.0, 800.0, 0.01, 400
    w = np.sqrt(k / m)
    res = newmark((np.array([[m]]), np.array([[k]])), np.zeros((n, 1)), n, dt, SOLVER,
                  u0=np.array([1.0]))
    # average acceleration: u_n = cos(n·φ), tan(φ/2) = ωΔt/2 (period elongation, no decay)
    phi = 2 * np.arctan(w * dt / 2)
    np.testing.assert_allclose(res.u[:, 0], np.cos(phi * np.arange(n)), atol=1e-12)
    assert res.energy_error < 1e-13


def test_sdof_step_load_converges_to_exact_at_second_order():
    m, c, k, F0, T = 1.5, 0.6, 600.0, 10.0, 1.0
    w = np.sqrt(k / m)
    zeta = c / (2 * m * w)
    wd = w * np.sqrt(1 - zeta**2)
    errors = []
    for n in (200, 400, 800):
        t = np.linspace(0, T, n + 1)
        dt = t[1]
        res = newmark((np.array([[m]]), np.array([[k]])), np.full((n + 1, 1), F0), n + 1, dt,
                      SOLVER, rayleigh=(c / m, 0.0))
        exact = F0 / k * (1 - np.exp(-zeta * w * t) * (np.cos(wd * t) + zeta * w / wd * np.sin(wd * t)))
        errors.append(np.abs(res.u[:, 0] - exact).max())
    assert errors[-1] < 2e-3 * F0 / k
    assert errors[0] / errors[1] == pytest.approx(4, rel=0.1)
    assert errors[1] / errors[2] == pytest.approx(4, rel=0.1)


def test_modal_superposition_and_exact_harmonic_response():
    s = structure_from_config(beam_config(n_elements=6))
    mats = assemble(s)
    K, M = mats.K, mats.M
    n = mats.n_dof
    f, phi = natural_frequencies(K, M, n, method="dense")
    omega = 2 * np.pi * f
    a, b = rayleigh_coefficients(omega[[0, 2]], [0.02, 0.05])
    shape = np.zeros(n)
    shape[mats.tip_dofs[2]] = 50.0                     # harmonic point load at the tip
    Om, N, dt = 40.0, 300, 2e-4
    t = dt * np.arange(N)
    F = np.sin(Om * t)[:, None] * shape
    full = newmark((M, K), F, N, dt, SOLVER, rayleigh=(a, b))
    # the same scheme on every decoupled modal equation, then back to physical coordinates
    modal_u = np.zeros((N, n))
    for i in range(n):
        r = newmark((np.eye(1), np.array([[omega[i] ** 2]])), (F @ phi[:, i])[:, None], N, dt,
                    SOLVER, rayleigh=(a, b))
        modal_u[:, i] = r.u[:, 0]
    np.testing.assert_allclose(full.u, modal_u @ phi.T, atol=1e-9 * np.abs(full.u).max())
    # and against the exact continuous modal solution (all modes)
    exact = np.zeros(N)
    tip = mats.tip_dofs[2]
    for i in range(n):
        wi, zi, p = omega[i], a / (2 * omega[i]) + b * omega[i] / 2, shape @ phi[:, i]
        wd = wi * np.sqrt(1 - zi**2) if zi < 1 else None
        if wd is None:
            continue
        # steady state + transient from rest for p·sin(Ωt)
        H = p / (wi**2 - Om**2 + 2j * zi * wi * Om)
        ss = np.imag(H * np.exp(1j * Om * t))
        A0, B0 = -np.imag(H), -Om * np.real(H)   # cancel u(0) and u̇(0) of the steady state
        tr = np.exp(-zi * wi * t) * (A0 * np.cos(wd * t) + (B0 + zi * wi * A0) / wd * np.sin(wd * t))
        exact += phi[tip, i] * (ss + tr)
    np.testing.assert_allclose(full.u[:, tip], exact, atol=2e-3 * np.abs(exact).max())


def test_energy_balance_exact_for_average_acceleration_only():
    rng = np.random.default_rng(2)
    n = 8
    A = rng.normal(size=(n, n))
    K = A @ A.T + n * np.eye(n)
    B = rng.normal(size=(n, n))
    M = B @ B.T + n * np.eye(n)
    F = rng.normal(size=(200, n))
    res = newmark((M, K), F, 200, 0.05, SOLVER)
    assert res.energy_error < 1e-12
    damped = newmark((M, K), F, 200, 0.05, SOLVER, rayleigh=(0.1, 0.01))
    assert damped.energy_error < 1e-12 and damped.dissipated[-1] > 0
    other = newmark((M, K), F, 200, 0.05, SOLVER, beta=0.3025, gamma=0.6)   # numerical damping
    assert other.energy_error > 1e-4


def test_factorisation_reused_only_while_matrices_are_fixed():
    s = structure_from_config(beam_config(n_elements=4))
    m = assemble(s)
    F = np.ones((10, m.n_dof))
    fixed = newmark((m.M, m.K), F, 10, 1e-3, SOLVER)
    assert fixed.n_factorizations == 2                # M for a₀, then A₁ once
    varying = newmark(lambda k: (m.M, m.K * (1 + 0.01 * k)), F, 10, 1e-3, SOLVER)
    assert varying.n_factorizations == 10


def test_combine_and_rayleigh_and_errors():
    m = assemble(structure_from_config(beam_config(n_elements=3)))
    np.testing.assert_allclose(combine(2.0, m.M, 3.0, m.K).toarray(),
                               (2.0 * m.M + 3.0 * m.K).toarray())
    X = sp.random(5, 5, density=0.5, format="csr", random_state=1) + sp.eye(5)
    np.testing.assert_allclose(combine(1.0, X, 1.0, sp.eye(5, format="csr")).toarray(),
                               (X + sp.eye(5)).toarray())
    a, b = rayleigh_coefficients([10.0, 50.0], [0.02, 0.03])
    for w, z in ((10.0, 0.02), (50.0, 0.03)):
        assert a / (2 * w) + b * w / 2 == pytest.approx(z)
    with pytest.raises(ConfigError):
        rayleigh_coefficients([10.0, 10.0], [0.02, 0.02])
    with pytest.raises(ConfigError):
        newmark((m.M, m.K), np.zeros((3, m.n_dof)), 3, 1e-3, SOLVER, beta=0.0)
    with pytest.raises(ConfigError):
        newmark((m.M, m.K), np.zeros((3, m.n_dof)), 3, -1e-3, SOLVER)


def test_progress_reports_every_step_and_the_end():
    """newmark's progress callback sees done = 2 … n_steps in order and ends at the total."""
    from flexarm.pipeline.fe.newmark import newmark
    from flexarm.plugins.linsolver.cholesky import Cholesky

    M, K = np.diag([1.0, 2.0]), np.array([[4.0, -1.0], [-1.0, 3.0]])
    seen = []
    newmark((M, K), np.ones((6, 2)), 6, 0.01, Cholesky(), progress=lambda d, t: seen.append((d, t)))
    assert seen == [(k, 6) for k in range(2, 7)]
