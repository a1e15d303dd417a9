"""The ``kind: lattice`` space-frame boom: matrices, mass, sparse vs dense modes, member-mesh
convergence, the equivalent Euler–Bernoulli cantilever, and sparse-only Newmark."""

from __future__ import annotations

import copy

import numpy as np
import pytest
import scipy.sparse as sp

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.fe.assembly import assemble
from flexarm.pipeline.fe.lattice import equivalent_beam, lattice_frame_config
from flexarm.pipeline.fe.modal import natural_frequencies
from flexarm.pipeline.fe.newmark import newmark
from flexarm.pipeline.fe.sections import hollow_circle
from flexarm.pipeline.fe.build import structure_from_config

from .fe_support import SciPySolver, structure_config

E, RHO = 6.9e10, 2700.0
CHORD, LACING = hollow_circle(0.05, 0.044), hollow_circle(0.03, 0.026)
LAMBDA1 = 1.875104


def _boom(n_bays=6, n_elements=1, tip_mass=None, **extra) -> dict:
    cfg = copy.deepcopy(structure_config("lattice_boom"))
    cfg["n_bays"] = n_bays
    for fam in cfg["members"].values():
        fam["n_elements"] = n_elements
    cfg.pop("tip_mass", None)
    if tip_mass is not None:
        cfg["tip_mass"] = tip_mass
    cfg.update(extra)
    return cfg


def _mats(cfg):
    return assemble(structure_from_config(cfg))


def _forbid_dense(monkeypatch):
    """Make any densification of a sparse matrix fail loudly."""
    def boom(*_a, **_k):
        raise AssertionError("a sparse matrix was densified")
    for cls in (sp.csr_matrix, sp.csc_matrix, sp.coo_matrix):
        monkeypatch.setattr(cls, "toarray", boom)
        monkeypatch.setattr(cls, "todense", boom)


def test_dof_count_and_topology():
    cfg = _boom(n_bays=5)
    s = structure_from_config(cfg)
    assert s.n_nodes == 4 * 6
    assert s.n_elements == 13 * 5                 # 4 longerons, 4 diagonals, 4 battens, 1 × bay
    assert _mats(cfg).n_dof == 24 * 5              # root station clamped
    s2 = structure_from_config(_boom(n_bays=3, cells=2, width=1.0, n_elements=2))
    # (cells+1)² joints per station; 9 + 12 + 12 + 4 members per bay, 2 elements each
    assert s2.n_elements == 2 * 3 * (9 + 12 + 12 + 4)
    assert s2.n_nodes == 9 * 4 + 3 * (9 + 12 + 12 + 4)


def test_matrices_symmetric_and_definite():
    m = _mats(_boom(n_bays=4, n_elements=2, tip_mass=5.0))
    K, M = m.K.toarray(), m.M.toarray()
    for A in (K, M):
        np.testing.assert_allclose(A, A.T, rtol=0, atol=1e-12 * np.abs(A).max())
    assert np.linalg.eigvalsh(M).min() > 0
    assert np.linalg.eigvalsh(K).min() > 0       # clamped: K positive definite
    free = _mats(_boom(n_bays=4, root="free"))
    kf = np.linalg.eigvalsh(free.K.toarray())
    assert np.sum(np.abs(kf) < 1e-6 * kf.max()) == 6   # six rigid-body modes, rest positive
    assert kf.min() > -1e-6 * kf.max()


def test_total_mass_equals_member_masses_plus_tip_mass():
    n, w, b, tip = 7, 0.5, 0.5, 12.5
    members = n * (4 * CHORD.A * b + (4 * w + w * np.sqrt(2)) * LACING.A
                   + 4 * np.hypot(w, b) * LACING.A) * RHO
    free = _mats(_boom(n_bays=n, root="free", tip_mass=tip, n_elements=2))
    r = np.zeros(free.n_dof)
    r[free.free_dofs % 6 == 0] = 1.0              # unit rigid translation along X
    assert r @ (free.M @ r) == pytest.approx(members + tip, rel=1e-12)
    clamped = _mats(_boom(n_bays=n, tip_mass=tip))
    assert clamped.node_masses.sum() == pytest.approx(members + tip, rel=1e-12)


def test_sparse_shift_invert_matches_dense():
    m = _mats(_boom(n_bays=12, tip_mass=10.0))
    fd, _ = natural_frequencies(m.K, m.M, 8, method="dense")
    fs, phi = natural_frequencies(m.K, m.M, 8, method="sparse")
    np.testing.assert_allclose(fs, fd, rtol=1e-8)
    np.testing.assert_allclose(phi.T @ (m.M @ phi), np.eye(8), atol=1e-9)


def test_f1_converges_with_member_refinement():
    f1 = [natural_frequencies(*(lambda m: (m.K, m.M))(_mats(_boom(n_bays=20, n_elements=k))),
                              3, method="sparse")[0] for k in (1, 2, 4)]
    f1 = np.array(f1)
    d1, d2 = np.abs(f1[1] - f1[0]), np.abs(f1[2] - f1[1])
    assert np.all(d2 < 0.25 * d1)                 # consistent-mass beams: error ~ h⁴ (ratio ~16)
    assert d1[0] < 1e-4 * f1[2, 0]                # f1: one element per member already close
    assert np.all(d1 < 1e-3 * f1[2])
    assert np.all(f1[1] < f1[0]) and np.all(f1[2] <= f1[1] * (1 + 1e-12))


def test_f1_matches_equivalent_euler_bernoulli_cantilever():
    n, b, w = 60, 0.5, 0.5                       # 30 m long, 0.5 m wide: slenderness 60
    cfg = _boom(n_bays=n)
    EI = E * 4 * (CHORD.A * (w / 2) ** 2 + CHORD.Iy)
    mu = RHO * (4 * CHORD.A * b + (4 * w + w * np.sqrt(2) + 4 * np.hypot(w, b)) * LACING.A) / b
    eq = equivalent_beam(cfg)
    assert eq["EI"] == pytest.approx(EI, rel=1e-12)
    assert eq["mass_per_length"] == pytest.approx(mu, rel=1e-12)
    f_eb = LAMBDA1**2 / (2 * np.pi * (n * b) ** 2) * np.sqrt(EI / mu)
    m = _mats(cfg)
    f, _ = natural_frequencies(m.K, m.M, 2, method="sparse")
    # lacing shear flexibility lowers f1 (−1.2 % at this slenderness), the diagonals' share of
    # the bending stiffness raises it (+0.03 % at 417 bays, see benchmarks/bench_fe.py)
    np.testing.assert_allclose(f, f_eb, rtol=0.03)


def test_newmark_undamped_energy_conserved_without_dense(monkeypatch):
    m = _mats(_boom(n_bays=120, tip_mass=10.0))     # 2,880 free DOF
    _forbid_dense(monkeypatch)
    f, phi = natural_frequencies(m.K, m.M, 2, method="sparse")
    assert sp.issparse(m.K) and sp.issparse(m.M)
    rng = np.random.default_rng(1)
    v0 = phi @ np.array([1.0, 0.5]) + 1e-3 * rng.standard_normal(m.n_dof)
    dt = 0.02 / f[0]
    r = newmark((m.M, m.K), np.zeros((40, m.n_dof)), 40, dt, SciPySolver(), v0=v0,
                record=m.tip_dofs)
    # exact in exact arithmetic; round-off grows like ε·κ(K) ~ ε·n_bays⁴ (1.5e-9 here, 1e-12 at
    # 15 bays)
    assert r.energy_error < 1e-8
    assert np.ptp(r.energy) < 1e-8 * r.energy[0]
    assert np.abs(r.u).max() > 0
    damped = newmark((m.M, m.K), np.zeros((40, m.n_dof)), 40, dt, SciPySolver(), beta=0.36,
                     gamma=0.7, v0=v0, record=m.tip_dofs)   # numerically dissipative scheme
    assert damped.energy_error > 1e-4


def test_lattice_config_errors():
    with pytest.raises(ConfigError, match="n_bays"):
        structure_from_config(_boom(n_bays=0))
    bad = _boom()
    del bad["members"]["batten"]
    with pytest.raises(ConfigError, match="missing \\['batten'\\]"):
        structure_from_config(bad)
    with pytest.raises(ConfigError, match="root"):
        structure_from_config(_boom(root="pinned"))
    frame = lattice_frame_config(_boom(n_bays=2))
    assert frame["kind"] == "frame" and len(frame["members"]) == 26
