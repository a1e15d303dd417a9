"""Stage functions on the T3R3 model: modal map, reference matrices, transient response."""

from __future__ import annotations

import numpy as np
import pytest

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.fe.reference_poses import T3R3_TIP_POSITIONS, t3r3_elbow_up
from flexarm.pipeline.fe.stages import fe_reference, modal_stage, transient_stage
from flexarm.pipeline.fe.build import structure_from_config

from .fe_support import SciPySolver, beam_config, structure_config


@pytest.fixture(scope="module")
def t3r3(robots):
    robot = robots["t3r3"]
    return robot, structure_from_config(structure_config("t3r3"), robot)


def _side_trajectory(q0, N=24, dt=0.01495):
    """A smooth rest-to-rest joint motion (cycloidal in every arm joint)."""
    t = dt * np.arange(N)
    T = t[-1]
    s = t / T - np.sin(2 * np.pi * t / T) / (2 * np.pi)
    sd = (1 - np.cos(2 * np.pi * t / T)) / T
    sdd = 2 * np.pi * np.sin(2 * np.pi * t / T) / T**2
    dq = np.array([0.05, -0.08, 0.1, 0, 0, 0])
    return t, q0 + s[:, None] * dq, sd[:, None] * dq, sdd[:, None] * dq


def test_modal_stage_three_spec_positions(t3r3):
    robot, s = t3r3
    q = np.array([t3r3_elbow_up(p) for p in T3R3_TIP_POSITIONS])
    calls = []
    res = modal_stage(robot, s, q, n_modes=6, progress=calls.append)
    assert res.frequencies_hz.shape == (3, 6) and res.n_dof == 66 and len(calls) == 3
    np.testing.assert_allclose(res.tip, T3R3_TIP_POSITIONS, atol=1e-12)
    assert np.all(np.diff(res.frequencies_hz, axis=1) >= 0) and np.all(res.frequencies_hz > 1)
    sparse = modal_stage(robot, s, q, n_modes=6, method="sparse")
    np.testing.assert_allclose(sparse.frequencies_hz, res.frequencies_hz, rtol=1e-9)
    # the waist rotation θ1 moves the arm rigidly about Z, and P = (0, 0, 10) lies on Z
    turned = q.copy()
    turned[:, 0] += 0.7
    np.testing.assert_allclose(modal_stage(robot, s, turned).frequencies_hz, res.frequencies_hz,
                               rtol=1e-9)


def test_fe_reference_matrices(t3r3):
    robot, s = t3r3
    m = fe_reference(robot, s, t3r3_elbow_up([2.0, 0.25, 0.5]))
    assert m.K.shape == m.M.shape == (66, 66) and m.K.format == "csr"
    assert m.nodes.shape == (12, 3) and m.elements.shape == (11, 2)
    # nodes are numbered along the members: shoulder, upper arm, elbow, forearm, tip, motor end
    assert s.node_names.index("tip") == s.tip_node == 10
    assert list(m.tip_dofs) == [54, 55, 56]    # after the fixed shoulder node 0
    assert np.abs(np.diff(m.elements, axis=1)).max() <= 7    # small bandwidth


def test_transient_fixed_and_updated_matrices(t3r3):
    robot, s = t3r3
    t, q, qd, qdd = _side_trajectory(t3r3_elbow_up([2.0, 0.125, 0.5]))
    fixed = transient_stage(robot, s, t, q, qd, qdd, SciPySolver(), update_matrices=False)
    assert fixed.tip_displacement.shape == (24, 3) and fixed.n_dof == 66
    assert fixed.energy_error < 1e-10 and fixed.n_factorizations == 2
    assert np.all(fixed.tip_displacement[0] == 0)
    assert 1e-4 < np.abs(fixed.tip_displacement).max() < 0.05   # mm-scale elastic motion
    moving = transient_stage(robot, s, t, q, qd, qdd, SciPySolver(), update_matrices=True)
    assert moving.n_factorizations == 24
    # the motion is small, so both agree to the order of the configuration change
    diff = np.abs(moving.tip_displacement - fixed.tip_displacement).max()
    assert diff < 0.3 * np.abs(fixed.tip_displacement).max()
    damped = transient_stage(robot, s, t, q, qd, qdd, SciPySolver(), update_matrices=False,
                             damping={"modes": [1, 2], "ratios": [0.05, 0.05]})
    assert damped.rayleigh[0] > 0 and damped.energy_error < 1e-10
    assert damped.dissipated[-1] > 0


def test_transient_load_fit_and_static_start(t3r3):
    robot, s = t3r3
    t, q, qd, qdd = _side_trajectory(t3r3_elbow_up([2.0, 0.125, 0.5]))
    exact = transient_stage(robot, s, t, q, qd, qdd, SciPySolver(), update_matrices=False)
    fitted = transient_stage(robot, s, t, q, qd, qdd, SciPySolver(), update_matrices=False,
                             load_fit_degree=6)
    err = np.abs(fitted.tip_displacement - exact.tip_displacement).max()
    assert err < 0.05 * np.abs(exact.tip_displacement).max()
    # gravity only, starting from the static deflection: nothing moves
    still = transient_stage(robot, s, t, np.repeat(q[:1], 24, 0), np.zeros_like(qd),
                            np.zeros_like(qdd), SciPySolver(), update_matrices=False,
                            initial="static")
    sag = still.tip_displacement
    np.testing.assert_allclose(sag, np.repeat(sag[:1], 24, 0), atol=1e-12)
    assert sag[0, 2] < -1e-4


def test_transient_bad_inputs(t3r3):
    robot, s = t3r3
    t, q, qd, qdd = _side_trajectory(t3r3_elbow_up([2.0, 0.125, 0.5]))
    t_bad = t.copy()
    t_bad[5] += 1e-3
    with pytest.raises(ConfigError, match="uniformly"):
        transient_stage(robot, s, t_bad, q, qd, qdd, SciPySolver())
    with pytest.raises(ConfigError, match="shape"):
        transient_stage(robot, s, t, q[:, :3], qd, qdd, SciPySolver())
    with pytest.raises(ConfigError, match="load_fit_degree"):
        transient_stage(robot, s, t, q, qd, qdd, SciPySolver(), load_fit_degree=12)
    with pytest.raises(ConfigError, match="damping"):
        transient_stage(robot, s, t, q, qd, qdd, SciPySolver(), damping=0.05)


def test_frame_structure_stages():
    s = structure_from_config(beam_config(n_elements=8))
    res = modal_stage(None, s, None, n_modes=4)
    assert res.frequencies_hz.shape == (1, 4)
    t = 1e-3 * np.arange(50)
    tr = transient_stage(None, s, t, None, None, None, SciPySolver())
    # sudden gravity from rest: the tip oscillates about the static sag, between 0 and ~2× sag
    w = tr.tip_displacement[:, 2]
    assert w.min() < 0 and w.max() <= 1e-15 and tr.energy_error < 1e-12
