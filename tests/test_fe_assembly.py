"""Sparse assembly against a naive dense loop; symmetry, definiteness, rigid modes, invariance."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from benchmarks._fe_naive import naive_dense_assembly
from flexarm.pipeline.fe.assembly import FEModel, assemble, lumped_mass_blocks
from flexarm.pipeline.fe.modal import natural_frequencies
from flexarm.pipeline.fe.reference_poses import t3r3_elbow_up
from flexarm.pipeline.fe.build import structure_from_config

from .fe_support import structure_config


def _naive_dense(s, nodes):
    """Full K, M by the plain loop, with direction cosines computed here (not by the code under
    test)."""
    R, L = [], []
    for e, (a, b) in enumerate(s.elements):
        d = nodes[b] - nodes[a]
        L.append(np.linalg.norm(d))
        x = d / L[-1]
        z = np.cross(x, s.ref_points[e] - nodes[a])
        if np.linalg.norm(z) < 1e-8 * np.linalg.norm(s.ref_points[e] - nodes[a]):
            z = np.cross(x, np.eye(3)[np.argmin(np.abs(x))])
        z /= np.linalg.norm(z)
        R.append(np.vstack([x, np.cross(z, x), z]))
    return naive_dense_assembly(s, np.array(R), np.array(L))


@pytest.mark.parametrize("name", ["portal_frame", "cantilever_tip_mass"])
def test_sparse_assembly_equals_naive_loop_frames(name):
    s = structure_from_config(structure_config(name))
    m = assemble(s)
    K, M = _naive_dense(s, s.nodes)
    np.testing.assert_allclose(m.K.toarray(), K, rtol=0, atol=1e-12 * np.abs(K).max())
    np.testing.assert_allclose(m.M.toarray(), M, rtol=0, atol=1e-12 * np.abs(M).max())
    assert (m.K.indptr == m.M.indptr).all() and (m.K.indices == m.M.indices).all()


def test_sparse_assembly_equals_naive_loop_robot(robots):
    robot = robots["t3r3"]
    s = structure_from_config(structure_config("t3r3"), robot)
    model = FEModel(s)
    for tip in ([2.0, 0.25, 0.5], [1.0, 0.25, 0.5]):     # the pattern is reused between q
        m = model.assemble(t3r3_elbow_up(tip))
        K, M = _naive_dense(s, m.nodes)
        np.testing.assert_allclose(m.K.toarray(), K, rtol=0, atol=1e-12 * np.abs(K).max())
        np.testing.assert_allclose(m.M.toarray(), M, rtol=0, atol=1e-12 * np.abs(M).max())


def test_offset_mass_block_kinetic_energy():
    rng = np.random.default_rng(0)
    m, r, inertia = 3.0, rng.normal(size=3), np.array([0.2, 0.3, 0.4])
    block = lumped_mass_blocks(np.array([m]), r[None], np.diag(inertia)[None])[0]
    for _ in range(5):
        vel, omega = rng.normal(size=3), rng.normal(size=3)
        vp = vel + np.cross(omega, r)
        ke = 0.5 * m * vp @ vp + 0.5 * omega @ (inertia * omega)
        x = np.r_[vel, omega]
        assert 0.5 * x @ block @ x == pytest.approx(ke, rel=1e-12)


coord = st.floats(-2.0, 2.0, allow_nan=False)
point = st.tuples(coord, coord, coord)


@settings(max_examples=30, deadline=None)
@given(points=st.lists(point, min_size=3, max_size=5, unique=True),
       iz=st.floats(1e-7, 1e-5), iy=st.floats(1e-7, 1e-5), seed=st.integers(0, 2**31))
def test_random_free_frames(points, iz, iy, seed):
    pts = np.array(points)
    if np.min(np.linalg.norm(np.diff(pts, axis=0), axis=1)) < 0.05:
        return
    axes = np.diff(pts, axis=0)
    to_p = np.array([0, 0, 10.0]) - pts[:-1]
    sines = np.linalg.norm(np.cross(axes, to_p), axis=1) / (
        np.linalg.norm(axes, axis=1) * np.linalg.norm(to_p, axis=1))
    if sines.min() < 1e-3:   # P on a member axis: the fallback P is not rotation-invariant
        return
    cfg = {"kind": "frame", "materials": {"m": {"E": 7e10, "rho": 2700}},
           "sections": {"s": {"A": 1e-3, "Iy": iy, "Iz": iz, "J": iy + iz}},
           "nodes": {f"n{k}": p.tolist() for k, p in enumerate(pts)},
           "members": [{"from": f"n{k}", "to": f"n{k + 1}", "section": "s", "material": "m",
                        "n_elements": 2} for k in range(len(pts) - 1)],
           "masses": [{"node": "n0", "mass": 2.0, "offset": [0.1, 0, 0.05]}]}
    s = structure_from_config(cfg)
    m = assemble(s)
    K, M = m.K.toarray(), m.M.toarray()
    np.testing.assert_allclose(K, K.T, rtol=0, atol=1e-10 * np.abs(K).max())
    np.testing.assert_allclose(M, M.T, rtol=0, atol=1e-12 * np.abs(M).max())
    assert np.linalg.eigvalsh(M).min() > 0
    assert np.linalg.eigvalsh(K).min() >= -1e-9 * np.abs(K).max()
    # every rigid motion u = t + θ × x, rotation θ is in the null space of K
    x = m.nodes
    for j in range(6):
        r = np.zeros((s.n_nodes, 6))
        if j < 3:
            r[:, j] = 1.0
        else:
            e = np.eye(3)[j - 3]
            r[:, :3], r[:, 3:] = np.cross(e, x), e
        assert np.abs(K @ r.ravel()).max() <= 1e-9 * np.abs(K).max() * (1 + np.abs(x).max())
    # invariance of frequencies under a rigid rotation (and translation) of the frame
    rng = np.random.default_rng(seed)
    Q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    Q *= np.sign(np.linalg.det(Q))
    shift = rng.normal(size=3)
    moved = dict(cfg, nodes={f"n{k}": (Q @ p + shift).tolist() for k, p in enumerate(pts)},
                 reference_point=(Q @ [0, 0, 10.0] + shift).tolist(),
                 masses=[{"node": "n0", "mass": 2.0, "offset": (Q @ [0.1, 0, 0.05]).tolist()}])
    m2 = assemble(structure_from_config(moved))
    f1 = natural_frequencies(m.K, m.M, 12, method="dense")[0]
    f2 = natural_frequencies(m2.K, m2.M, 12, method="dense")[0]
    np.testing.assert_allclose(f1[6:], f2[6:], rtol=1e-7)


def test_unsupported_frame_has_six_rigid_modes():
    cfg = structure_config("portal_frame")
    cfg["supports"] = {}
    m = assemble(structure_from_config(cfg))
    for method in ("dense", "sparse"):
        f, phi = natural_frequencies(m.K, m.M, 8, method=method)
        assert np.all(f[:6] < 1e-3 * f[6]) and f[6] > 0.5
        np.testing.assert_allclose(phi.T @ (m.M @ phi), np.eye(8), atol=1e-8)


def test_free_frame_rigid_modes_robust_to_the_start_vector():
    """The sparse shift-invert solver finds exactly six rigid modes whatever ARPACK's start
    vector (a tiny shift once gave spurious near-zero modes for 10 % of random starts)."""
    import scipy.sparse as sp
    import scipy.sparse.linalg as spla

    from flexarm.pipeline.fe.modal import default_shift

    cfg = structure_config("portal_frame")
    cfg["supports"] = {}
    m = assemble(structure_from_config(cfg))
    K, M = sp.csc_matrix(m.K), sp.csc_matrix(m.M)
    s = default_shift(K, M)
    lu = spla.splu((K - s * M).tocsc())
    op = spla.LinearOperator(K.shape, matvec=lu.solve, dtype=float)
    for trial in range(20):
        v0 = np.random.default_rng(trial).normal(size=K.shape[0])
        lam = np.sort(spla.eigsh(K, k=8, M=M, sigma=s, which="LM", OPinv=op, v0=v0)[0])
        f = np.sqrt(np.clip(lam, 0, None)) / (2 * np.pi)
        assert np.all(f[:6] < 1e-3 * f[6]) and f[6] > 0.5, (trial, f)
