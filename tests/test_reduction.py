"""The built-in reduction plugins one by one (none, guyan, cms): Rayleigh–Ritz bounds of each
variant, convergence, static exactness, full-spectrum reproduction, master selection, errors — on
a spring–mass chain and a 1-D beam. The contract every reduction plugin meets, built from its
config: tests/test_reduction_conformance.py."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla
import scipy.sparse as sp
from hypothesis import given, settings, strategies as st

from flexarm.pipeline.errors import ConfigError, ModelError, SolverError
from flexarm.pipeline.linalg import condensation
from flexarm.plugins.reduction.cms import CraigBampton
from flexarm.plugins.reduction.guyan import Guyan
from flexarm.plugins.reduction.none import NoReduction
from tests._linalg_matrices import beam_1d, spring_mass_chain

RTOL_BOUND = 1e-9       # Rayleigh–Ritz: ω_r,i ≥ ω_i up to round-off


def eigvals(K, M) -> np.ndarray:
    K = K.toarray() if sp.issparse(K) else K
    M = M.toarray() if sp.issparse(M) else M
    return sla.eigh(K, M, eigvals_only=True)


def test_test_beam_matches_euler_bernoulli():
    """The test beam itself: cantilever frequencies vs λL = 1.875104, 4.694091, 7.854757."""
    K, M = beam_1d(40, length=2.0, EI=3.0, rhoA=1.5)
    omega = np.sqrt(eigvals(K, M)[:3])
    lam = np.array([1.875104, 4.694091, 7.854757]) / 2.0
    np.testing.assert_allclose(omega, lam**2 * np.sqrt(3.0 / 1.5), rtol=1e-5)


def test_none_is_identity():
    K, M = beam_1d(5)
    out = NoReduction().reduce(K, M)
    np.testing.assert_array_equal(out.T, np.eye(10))
    np.testing.assert_allclose(out.K, K.toarray())
    np.testing.assert_array_equal(out.masters, np.arange(10))


# --------------------------------------------------------------------------- Rayleigh–Ritz
def _models():
    rng = np.random.default_rng(0)
    return {"chain": spring_mass_chain(30, rng=rng), "beam": beam_1d(20, length=1.0),
            "beam_dense": tuple(A.toarray() for A in beam_1d(20, length=1.0))}


@pytest.mark.parametrize("model", ["chain", "beam", "beam_dense"])
@pytest.mark.parametrize("reduction", [Guyan(10), Guyan(10, selection="iterative"),
                                       CraigBampton(10), CraigBampton(10, n_modes=7)],
                         ids=["guyan", "guyan_iter", "cms", "cms_r7"])
def test_reduced_frequencies_are_upper_bounds(model, reduction):
    K, M = _models()[model]
    full = eigvals(K, M)
    out = reduction.reduce(K, M)
    red = eigvals(out.K, out.M)
    assert red.size == 10
    assert np.all(red >= full[:10] * (1 - RTOL_BOUND))
    # T is what the reduced matrices say it is
    Kd = K.toarray() if sp.issparse(K) else K
    np.testing.assert_allclose(out.K, out.T.T @ Kd @ out.T, rtol=1e-10,
                               atol=1e-10 * np.abs(out.K).max())


@pytest.mark.parametrize("model", ["chain", "beam"])
@pytest.mark.parametrize("cls", [Guyan, CraigBampton])
def test_convergence_with_n_retained(model, cls):
    """Nested master sets / mode sets ⇒ the errors of f1…f4 never grow; exact at n = N."""
    K, M = _models()[model]
    full = eigvals(K, M)
    N = full.size
    errs = []
    for n in (8, 10, 12, 15, 20, 30, N):
        red = cls(n, n_modes=n // 2) if cls is CraigBampton else cls(n)
        out = red.reduce(K, M)
        lam = eigvals(out.K, out.M)[:4]
        errs.append((lam - full[:4]) / full[:4])
    errs = np.array(errs)
    if cls is Guyan:      # nested masters (one ranking)
        assert np.all(np.diff(errs, axis=0) <= 1e-8)
    assert errs[0].max() > 1e-9           # the smallest model really is approximate
    np.testing.assert_allclose(errs[-1], 0.0, atol=1e-9)


def test_cms_nested_modes_converge_monotonically():
    K, M = beam_1d(20)
    full = eigvals(K, M)
    interface = np.array([0, 1, 18, 19])
    prev = None
    for r in range(0, 37, 4):
        out = CraigBampton(4 + r).reduce(K, M, interface=interface)
        lam = eigvals(out.K, out.M)[:4]
        err = (lam - full[:4]) / full[:4]
        if prev is not None:
            assert np.all(err <= prev + 1e-8)      # 1e-8: round-off of the beam eigenvalues
        prev = err
    np.testing.assert_allclose(prev, 0.0, atol=1e-8)   # r = all 36 free modes (round-off)


@settings(max_examples=15, deadline=None)
@given(n=st.integers(4, 25), seed=st.integers(0, 2**32 - 1), frac=st.floats(0.1, 0.9))
def test_cms_with_all_modes_reproduces_the_full_spectrum(n, seed, frac):
    K, M = spring_mass_chain(n, rng=np.random.default_rng(seed))
    n_I = max(1, int(frac * n))
    rng = np.random.default_rng(seed + 1)
    I = np.sort(rng.choice(n, n_I, replace=False))
    out = CraigBampton(n).reduce(K, M, interface=I)
    np.testing.assert_allclose(eigvals(out.K, out.M), eigvals(K, M), rtol=1e-9)
    np.testing.assert_array_equal(out.masters, I)
    np.testing.assert_allclose(out.T[I, :n_I], np.eye(n_I), atol=1e-14)
    np.testing.assert_allclose(out.T[I, n_I:], 0.0, atol=1e-14)
    # fixed-interface block: K_r diagonal ω² and M_r = I on the modal coordinates
    np.testing.assert_allclose(out.M[n_I:, n_I:], np.eye(n - n_I), atol=1e-9)
    np.testing.assert_allclose(out.K[:n_I, n_I:], 0.0, atol=1e-8 * np.abs(out.K).max())


# --------------------------------------------------------------------------- statics
@pytest.mark.parametrize("selection", ["ratio", "iterative"])
def test_guyan_is_exact_for_static_loads_on_masters(selection):
    K, M = beam_1d(15)
    out = Guyan(9, selection=selection).reduce(K, M)
    rng = np.random.default_rng(4)
    F = np.zeros(K.shape[0])
    F[out.masters] = rng.standard_normal(out.masters.size)
    u_full = sp.linalg.spsolve(sp.csc_matrix(K), F)
    u_red = out.T @ np.linalg.solve(out.K, out.T.T @ F)
    np.testing.assert_allclose(u_red, u_full, rtol=1e-9, atol=1e-12 * np.abs(u_full).max())
    # a load on a slave is not reproduced (the test can fail)
    F_s = np.zeros(K.shape[0])
    F_s[np.setdiff1d(np.arange(K.shape[0]), out.masters)[0]] = 1.0
    u_full = sp.linalg.spsolve(sp.csc_matrix(K), F_s)
    u_red = out.T @ np.linalg.solve(out.K, out.T.T @ F_s)
    assert np.abs(u_red - u_full).max() > 1e-6 * np.abs(u_full).max()


def test_cms_is_exact_for_static_loads_on_the_interface():
    K, M = beam_1d(12)
    I = np.array([4, 5, 22, 23])
    out = CraigBampton(8).reduce(K, M, interface=I)
    F = np.zeros(K.shape[0])
    F[I] = [1.0, -2.0, 0.5, 3.0]
    u_full = sp.linalg.spsolve(sp.csc_matrix(K), F)
    u_red = out.T @ np.linalg.solve(out.K, out.T.T @ F)
    np.testing.assert_allclose(u_red, u_full, rtol=1e-9)


# --------------------------------------------------------------------------- master selection
def test_guyan_masters_are_the_lowest_ratios_in_original_order():
    rng = np.random.default_rng(5)
    K, M = spring_mass_chain(20, rng=rng)
    out = Guyan(6).reduce(K, M)
    ratio = np.diag(K) / np.diag(M)
    expect = np.sort(np.argsort(ratio)[:6])
    np.testing.assert_array_equal(out.masters, expect)
    np.testing.assert_allclose(out.T[out.masters], np.eye(6))     # T = [I; −K_ss⁻¹K_sm]
    s = np.setdiff1d(np.arange(20), out.masters)
    np.testing.assert_allclose(out.T[s], -np.linalg.solve(K[np.ix_(s, s)],
                                                          K[np.ix_(s, out.masters)]))


def _reference_iterative_masters(K, M, n_keep):
    """Independent reference: at each step condense onto the current set by an explicit Schur
    complement of the original matrices, then drop the highest-ratio DOF."""
    keep = np.arange(K.shape[0])
    while keep.size > n_keep:
        s = np.setdiff1d(np.arange(K.shape[0]), keep)
        if s.size:
            T = np.zeros((K.shape[0], keep.size))
            T[keep] = np.eye(keep.size)
            T[s] = -np.linalg.solve(K[np.ix_(s, s)], K[np.ix_(s, keep)])
            Kr, Mr = T.T @ K @ T, T.T @ M @ T
        else:
            Kr, Mr = K, M
        ratio = np.diag(Kr) / np.diag(Mr)
        worst = np.flatnonzero(ratio == ratio.max())[-1]    # ties: the highest DOF index
        keep = np.delete(keep, worst)
    return keep


@pytest.mark.parametrize("seed", [None, 1, 2])
def test_guyan_iterative_selection_matches_an_independent_reference(seed):
    if seed is None:
        K, M = (A.toarray() for A in beam_1d(8))
    else:
        K, M = spring_mass_chain(14, rng=np.random.default_rng(seed))
    out = Guyan(5, selection="iterative").reduce(K, M)
    np.testing.assert_array_equal(out.masters, np.sort(_reference_iterative_masters(K, M, 5)))
    if seed is None:
        assert not np.array_equal(out.masters, Guyan(5).reduce(K, M).masters)


def test_forced_interface_dofs_are_guyan_masters():
    K, M = beam_1d(10)
    out = Guyan(6).reduce(K, M, interface=[19])
    assert 19 in out.masters and out.masters.size == 6


@pytest.mark.parametrize("sparse_min_dofs", [0, 10_000])     # SuperLU / dense condensation
def test_sparse_and_dense_give_the_same_reduction(monkeypatch, sparse_min_dofs):
    monkeypatch.setattr(condensation, "SPARSE_MIN_DOFS", sparse_min_dofs)
    K, M = beam_1d(30)
    for red in (Guyan(10), CraigBampton(12, n_modes=6)):
        a = red.reduce(K, M)
        b = red.reduce(K.toarray(), M.toarray())
        np.testing.assert_array_equal(a.masters, b.masters)
        np.testing.assert_allclose(eigvals(a.K, a.M), eigvals(b.K, b.M), rtol=1e-7)


def test_large_sparse_cms_modes_are_eigenvectors():
    """2,400 DOF through ARPACK shift-invert: the modal columns solve the fixed-interface
    eigenproblem, are M-orthonormal, and the reduced f1…f4 bound the full ones closely.

    (A 1-D beam's K has a condition number ~ n_el⁴: at this size the full model's lowest
    eigenvalue carries ~1e-8 relative round-off, hence the bound's tolerance.)"""
    K, M = beam_1d(1200)
    N = K.shape[0]
    I = np.array([0, 1, N - 2, N - 1])
    out = CraigBampton(14, n_modes=10).reduce(K, M, interface=I)
    F = np.setdiff1d(np.arange(N), I)
    K_FF, M_FF = K[F][:, F], M[F][:, F]
    phi = out.T[F, 4:]
    lam = np.einsum("ij,ij->j", phi, K_FF @ phi)
    np.testing.assert_allclose(phi.T @ (M_FF @ phi), np.eye(10), atol=1e-8)
    np.testing.assert_allclose(np.diag(out.K)[4:], lam, rtol=1e-6)   # ω² (φᵀKφ: round-off)
    resid = K_FF @ phi - (M_FF @ phi) * lam
    backward = np.linalg.norm(resid, axis=0) / (abs(K_FF).max() * np.linalg.norm(phi, axis=0))
    assert backward.max() <= 1e-12
    full = np.sort(sp.linalg.eigsh(sp.csc_matrix(K), k=4, M=sp.csc_matrix(M), sigma=0,
                                   which="LM")[0])
    red = eigvals(out.K, out.M)[:4]
    assert np.all(red >= full * (1 - 1e-7)) and np.all(red <= full * (1 + 1e-3))
    np.testing.assert_array_equal(out.T, CraigBampton(14, n_modes=10).reduce(K, M, I).T)


def test_cms_sparse_eigen_path_matches_dense(monkeypatch):
    from flexarm.plugins.reduction import cms
    monkeypatch.setattr(cms, "DENSE_EIGEN_LIMIT", 50)        # force ARPACK on 196 free DOF
    monkeypatch.setattr(condensation, "SPARSE_MIN_DOFS", 0)  # and keep the input sparse
    K, M = beam_1d(100)
    I = [0, 1, 198, 199]
    red_sparse = CraigBampton(10, n_modes=6).reduce(K, M, interface=I)
    red_dense = CraigBampton(10, n_modes=6).reduce(K.toarray(), M.toarray(), interface=I)
    signs = np.sign(np.sum(red_sparse.T * red_dense.T, axis=0))
    np.testing.assert_allclose(red_sparse.T * signs, red_dense.T, rtol=1e-6, atol=1e-8)


def test_cms_gives_modes_5_6_better_than_guyan_for_the_same_size():
    """The study's conclusion (docs/method.md §8), checked on a clamped beam with 8 coordinates."""
    K, M = beam_1d(30)
    full = eigvals(K, M)[:6]
    g = eigvals(*[Guyan(8).reduce(K, M).__dict__[k] for k in ("K", "M")])[:6]
    c = eigvals(*[CraigBampton(8).reduce(K, M).__dict__[k] for k in ("K", "M")])[:6]
    err_g, err_c = (g - full) / full, (c - full) / full
    assert np.all(err_c[4:] < err_g[4:])


# --------------------------------------------------------------------------- errors
@pytest.mark.parametrize("sparse_min_dofs", [0, 10_000])
def test_errors(monkeypatch, sparse_min_dofs):
    monkeypatch.setattr(condensation, "SPARSE_MIN_DOFS", sparse_min_dofs)
    K, M = spring_mass_chain(6)
    with pytest.raises(ConfigError, match="n_retained"):
        Guyan(0).reduce(K, M)
    with pytest.raises(ConfigError, match="n_retained"):
        CraigBampton(7).reduce(K, M)
    with pytest.raises(ConfigError, match="n_retained"):
        Guyan(2.5).reduce(K, M)
    with pytest.raises(ConfigError, match="selection"):
        Guyan(3, selection="best").reduce(K, M)
    with pytest.raises(ConfigError, match="interface"):
        CraigBampton(4).reduce(K, M, interface=[0, 9])
    with pytest.raises(ConfigError, match="exceed"):
        CraigBampton(2).reduce(K, M, interface=[0, 1, 2])
    with pytest.raises(ConfigError, match="n_modes"):
        CraigBampton(4, n_modes=1).reduce(K, M, interface=[0, 1])
    with pytest.raises(ModelError, match="differ"):
        Guyan(3).reduce(K, M[:5, :5])
    Kf, Mf = beam_1d(6, clamped=False)           # unsupported: condensed part can move freely
    with pytest.raises(SolverError, match="supports"):
        Guyan(1).reduce(Kf, Mf)                  # one master cannot hold two rigid modes
    with pytest.raises(SolverError, match="supports"):
        Guyan(1).reduce(Kf.toarray(), Mf.toarray())


def test_master_ranking_ignores_round_off_in_tied_ratios():
    """A uniform spring chain: every interior DOF has the same K_ii/M_ii. Perturbed by 1e-13
    relative (what a pose differing by one ulp gives), the tie must still be broken by index,
    not by the noise — it decided Table 3.7's Guyan masters (f5 moved by 5.9 Hz)."""
    from flexarm.pipeline.linalg.condensation import iterative_masters, ratio_ranking

    N = 12
    K = 2.0 * np.eye(N) - np.eye(N, k=1) - np.eye(N, k=-1)
    K[-1, -1] = 1.0
    M = np.eye(N)
    rng = np.random.default_rng(3)
    noise = 1.0 + 1e-13 * rng.standard_normal(N)
    Kp = K * np.sqrt(np.outer(noise, noise))
    expected = np.r_[N - 1, np.arange(N - 1)]         # the end DOF (ratio 1), then index order
    np.testing.assert_array_equal(ratio_ranking(K, M), expected)
    np.testing.assert_array_equal(ratio_ranking(Kp, M), expected)
    np.testing.assert_array_equal(np.sort(iterative_masters(Kp, M, 4, "test")),
                                  np.sort(iterative_masters(K, M, 4, "test")))
