"""Tool compliance, tool mode shapes and receptance FRF against direct solves."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as la

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.fe.assembly import assemble
from flexarm.pipeline.fe.response import FRFOptions
from flexarm.pipeline.fe.stages import modal_stage
from flexarm.pipeline.fe.build import structure_from_config

from .conftest import random_q
from .fe_support import structure_config


@pytest.fixture(scope="module")
def arm(robots):
    robot = robots["puma560"]
    s = structure_from_config({**structure_config("generated"), "joint_stiffness": "stated"}, robot)
    return robot, s, random_q(robot, np.random.default_rng(2))


def test_receptance_equals_the_direct_damped_solve_with_all_modes(arm):
    """With every mode kept, H(ω) = R (K + iωC − ω²M)⁻¹ Rᵀ where C = MΦ diag(2ζω_r) ΦᵀM is the
    modal damping matrix (solved directly, no modal superposition)."""
    robot, s, q = arm
    mats = assemble(s, q)
    n = mats.n_dof
    zeta = 0.03
    res = modal_stage(robot, s, q[None], n_modes=n, node_modes=True,
                      frf=FRFOptions(f_min=1.0, f_max=400.0, n_frequencies=7,
                                     damping_ratio=zeta, residual=False))
    K, M = mats.K.toarray(), mats.M.toarray()
    lam, phi = la.eigh(K, M)
    w_r = np.sqrt(lam)
    C = M @ phi @ np.diag(2 * zeta * w_r) @ phi.T @ M
    R = mats.node_rows(s.tip_node)
    for k, f in enumerate(res.frf_hz):
        w = 2 * np.pi * f
        H = R @ np.linalg.solve(K + 1j * w * C - w**2 * M, R.T.astype(complex))
        np.testing.assert_allclose(res.frf[0, k], H, atol=1e-9 * np.abs(H).max())
    np.testing.assert_allclose(res.frequencies_hz[0], w_r / (2 * np.pi), rtol=1e-7)
    # tool shapes are the tool rows of the node shapes, and span the compliance: C = Σ φφᵀ/ω²
    np.testing.assert_allclose(res.modes[0], res.node_modes[0][:, s.tip_node], atol=1e-14)
    Cm = np.einsum("r,ri,rj->ij", 1 / w_r**2, res.modes[0], res.modes[0])
    np.testing.assert_allclose(Cm, res.compliance[0], atol=1e-9 * np.abs(Cm).max())


def test_truncated_receptance_with_residual_is_exact_at_zero_frequency(arm):
    robot, s, q = arm
    res = modal_stage(robot, s, q[None], n_modes=4, frf=FRFOptions(n_frequencies=3))
    np.testing.assert_allclose(res.frf[0, 0], res.compliance[0], atol=1e-15)
    np.testing.assert_allclose(res.frf_hz[-1], 1.5 * np.nanmax(res.frequencies_hz))
    # the compliance is symmetric positive definite; the wrench → displacement map by K⁻¹
    C = res.compliance[0]
    np.testing.assert_allclose(C, C.T, atol=0)
    assert np.linalg.eigvalsh(C).min() > 0


def test_frf_options_are_checked():
    for bad in ({"damping_ratio": 1.5}, {"f_min": 10.0, "f_max": 5.0}, {"n_frequencies": 1}):
        with pytest.raises(ConfigError, match="modal.frf"):
            FRFOptions(**bad)


def test_frf_options_parse_strictly_with_the_project_schema():
    from flexarm.pipeline.schema import parse

    assert parse(FRFOptions, None, "modal.frf") == FRFOptions()
    opts = parse(FRFOptions, {"f_max": 300, "damping_ratio": 0.05}, "modal.frf")
    assert opts == FRFOptions(f_max=300.0, damping_ratio=0.05)
    for bad, msg in (({"zeta": 0.1}, "modal.frf.zeta: unknown key"),
                     ({"damping_ratio": 2.0}, "damping_ratio"),
                     ({"n_frequencies": 1}, "n_frequencies"), ({"residual": "yes"}, "residual")):
        with pytest.raises(ConfigError, match=msg):
            parse(FRFOptions, bad, "modal.frf")


def test_stiffness_summary_matches_direct_static_solves(arm):
    """k along a direction = force / displacement of a static solve with that force alone; the
    weakest direction's stiffness is the minimum over random directions."""
    from flexarm.pipeline.fe.maps import directional_stiffness, stiffness_summary

    robot, s, q = arm
    res = modal_stage(robot, s, q[None], n_modes=2)
    mats = assemble(s, q)
    R = mats.node_rows(s.tip_node)
    K = mats.K.toarray()
    summary = stiffness_summary(res.compliance)
    for axis, key in enumerate(("k_x", "k_y", "k_z")):
        w = np.zeros(6)
        w[axis] = 1.0                                   # 1 N along the axis
        u = R @ np.linalg.solve(K, R.T @ w)
        assert summary[key][0] == pytest.approx(1.0 / u[axis], rel=1e-9)
    dirs = np.random.default_rng(0).standard_normal((200, 3))
    ks = np.array([directional_stiffness(res.compliance[0], d) for d in dirs])
    assert summary["k_min"][0] <= ks.min() * (1 + 1e-12)
    assert directional_stiffness(res.compliance[0], summary["weakest_direction"][0]) == \
        pytest.approx(summary["k_min"][0], rel=1e-9)
