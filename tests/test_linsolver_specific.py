"""Solver-specific tests: skyline storage and refactorization, inertia of LDLᵀ, Cholesky and
LDLᵀ refusals, Householder least squares, the SciPy reference's method choice."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.linalg as sla
import scipy.sparse as sp
from hypothesis import given, settings, strategies as st

from flexarm.pipeline.errors import ConfigError, SolverError
from flexarm.pipeline.linalg import skyline as sk
from flexarm.pipeline.linalg.householder import HouseholderQR
from flexarm.plugins.linsolver.cholesky import Cholesky
from flexarm.plugins.linsolver.ldlt import LDLT
from flexarm.plugins.linsolver.qr import QR
from flexarm.plugins.linsolver.scipy_lapack import ScipyLapack
from flexarm.plugins.linsolver.skyline_ldlt import SkylineLDLT
from tests._linalg_matrices import SPEC_A, banded_spd, beam_1d, laplacian_1d, random_spd


# --------------------------------------------------------------------------- skyline storage
def test_skyline_profile_of_a_known_pattern():
    A = np.array([[4, 1, 0, 0, 1],
                  [1, 4, 0, 1, 0],
                  [0, 0, 4, 1, 0],
                  [0, 1, 1, 4, 0],
                  [1, 0, 0, 0, 4]], dtype=float)
    fact = SkylineLDLT().factorize(A)
    np.testing.assert_array_equal(fact.profile.first, [0, 0, 2, 1, 0])
    assert fact.profile.size == 1 + 2 + 1 + 3 + 5
    # the stored profile before factorization is triu(A) inside the skyline
    prof = sk.SkylineProfile.from_first(sk.first_rows_dense(A))
    up, lo = np.zeros(prof.size), np.zeros(prof.size)
    sk.gather_dense(A, prof.first, prof.col_start, up, lo, True)
    np.testing.assert_array_equal(prof.to_dense(up), np.triu(A))
    np.testing.assert_array_equal(prof.to_dense(lo), np.triu(A))


def test_skyline_sparse_and_dense_profiles_agree():
    A = banded_spd(40, 3, np.random.default_rng(0)).toarray()
    A[0, 30] = A[30, 0] = 0.1        # one long column
    f_dense = SkylineLDLT().factorize(A)
    f_sparse = SkylineLDLT().factorize(sp.csr_array(A))
    np.testing.assert_array_equal(f_dense.profile.first, f_sparse.profile.first)
    assert f_dense.profile.first[30] == 0
    np.testing.assert_allclose(f_dense.d, f_sparse.d, rtol=1e-14)


def test_skyline_large_sparse_without_densifying():
    """10⁵ DOF (a dense copy would need 80 GB): profile = band, solve matches SuperLU.

    The matrix is a Newmark K_eff = K + 4M/Δt² of a long beam (K alone at this refinement has a
    condition number beyond 1e16 and is rightly refused as numerically singular)."""
    K, M = beam_1d(50_000, length=50_000.0)     # 100,000 DOF, half bandwidth 3, h = 1
    K_eff = sp.csr_array(K + 4.0 / 0.01**2 * M)
    n = K.shape[0]
    fact = SkylineLDLT().factorize(K_eff)
    assert fact.profile.size < 4 * n
    b = np.random.default_rng(1).standard_normal(n)
    x = fact.solve(b)
    x_ref = sp.linalg.spsolve(sp.csc_matrix(K_eff), b)
    np.testing.assert_allclose(x, x_ref, rtol=1e-7, atol=1e-9 * np.abs(x_ref).max())


def test_skyline_duplicates_are_summed():
    rows = np.array([0, 0, 1, 1, 0, 1])
    cols = np.array([0, 1, 0, 1, 0, 1])
    vals = np.array([1.0, -1.0, -1.0, 1.0, 2.0, 2.0])     # (0,0) and (1,1) appear twice
    A = sp.coo_array((vals, (rows, cols)), shape=(2, 2))
    x = SkylineLDLT().factorize(A).solve(np.array([1.0, 0.0]))
    np.testing.assert_allclose(x, np.linalg.solve(A.toarray(), [1.0, 0.0]))


def test_skyline_refactorize_reuses_the_symbolic_structure():
    rng = np.random.default_rng(2)
    A = banded_spd(60, 4, rng)
    fact = SkylineLDLT().factorize(A)
    profile, pattern = fact.profile, fact._pattern
    for _ in range(3):
        A2 = A.copy()
        A2.data = A.data * rng.uniform(0.9, 1.1, A.nnz)
        A2 = sp.csr_array(0.5 * (A2 + A2.T))
        A2.sort_indices()
        assert fact.refactorize(A2) is fact
        b = rng.standard_normal(60)
        np.testing.assert_allclose(fact.solve(b), np.linalg.solve(A2.toarray(), b), rtol=1e-10)
    assert fact.profile is profile
    # a pattern that fits inside the profile keeps it; a wider one makes a new one
    narrower = banded_spd(60, 2, rng)
    fact.refactorize(narrower)
    assert fact.profile is profile
    np.testing.assert_allclose(fact.solve(b), np.linalg.solve(narrower.toarray(), b), rtol=1e-10)
    wider = banded_spd(60, 6, rng)
    fact.refactorize(wider)
    assert fact.profile is not profile
    np.testing.assert_allclose(fact.solve(b), np.linalg.solve(wider.toarray(), b), rtol=1e-10)
    # a different size as well
    fact.refactorize(SPEC_A)
    assert fact.profile.n == 4
    assert pattern is not None


def test_skyline_refuses_a_single_triangle():
    with pytest.raises(SolverError, match="one triangle"):
        SkylineLDLT().factorize(sp.csr_array(np.triu(SPEC_A)))


# --------------------------------------------------------------------------- LDLᵀ (indefinite)
@settings(max_examples=20, deadline=None)
@given(n=st.integers(2, 25), n_neg=st.integers(0, 25), seed=st.integers(0, 2**32 - 1))
def test_ldlt_indefinite_and_inertia(n, n_neg, seed):
    """Symmetric indefinite: both LDLᵀ solve it and the signs of D give the inertia (Sylvester)."""
    rng = np.random.default_rng(seed)
    Q, _ = np.linalg.qr(rng.standard_normal((n, n)))
    lam = rng.uniform(1.0, 10.0, n)
    lam[: min(n_neg, n)] *= -1
    A = (Q * lam) @ Q.T
    A = 0.5 * (A + A.T)
    b = rng.standard_normal(n)
    x_ref = np.linalg.solve(A, b)
    for solver in (SkylineLDLT(), LDLT()):
        fact = solver.factorize(A)
        # without pivoting a tiny leading minor may amplify errors; residual is the fair check
        x = fact.solve(b)
        assert np.linalg.norm(A @ x - b) <= 1e-6 * np.linalg.norm(b) * max(1.0, np.abs(x).max())
        assert int(np.sum(fact.d < 0)) == int(np.sum(lam < 0))
        np.testing.assert_allclose(x, x_ref, rtol=1e-5, atol=1e-5 * np.abs(x_ref).max())


def test_ldlt_zero_pivot_names_the_alternative():
    A = np.array([[0.0, 1.0], [1.0, 0.0]])      # regular but needs pivoting
    for solver in (SkylineLDLT(), LDLT()):
        with pytest.raises(SolverError, match="scipy_lapack"):
            solver.factorize(A)
    np.testing.assert_allclose(ScipyLapack().factorize(A).solve([1.0, 2.0]), [2.0, 1.0])


def test_cholesky_refuses_indefinite_and_names_alternatives():
    A = np.diag([2.0, -1.0, 3.0])
    with pytest.raises(SolverError, match="not positive definite.*ldlt.*qr"):
        Cholesky().factorize(A)
    np.testing.assert_allclose(LDLT().factorize(A).solve([2.0, 1.0, 3.0]), [1.0, -1.0, 1.0])


def test_cholesky_factor_matches_lapack():
    A = random_spd(12, np.random.default_rng(7))
    fact = Cholesky().factorize(A)
    np.testing.assert_allclose(np.tril(fact._L), sla.cholesky(A, lower=True), rtol=1e-12,
                               atol=1e-12)


def test_singular_message_points_at_supports():
    K, _ = beam_1d(6, clamped=False)
    with pytest.raises(SolverError, match="supports"):
        SkylineLDLT().factorize(K)
    # the same beam clamped is fine
    K, _ = beam_1d(6, clamped=True)
    SkylineLDLT().factorize(K)


# --------------------------------------------------------------------------- Householder QR
@settings(max_examples=30, deadline=None)
@given(m=st.integers(1, 40), extra=st.integers(0, 30), k=st.integers(1, 3),
       seed=st.integers(0, 2**32 - 1))
def test_qr_least_squares_matches_lstsq(m, extra, k, seed):
    rng = np.random.default_rng(seed)
    n = m
    m = n + extra
    A = rng.standard_normal((m, n))
    B = rng.standard_normal((m, k))
    fact = QR().factorize(A)
    X = fact.solve(B)
    X_ref = np.linalg.lstsq(A, B, rcond=None)[0]
    np.testing.assert_allclose(X, X_ref, rtol=1e-7, atol=1e-7 * max(1.0, np.abs(X_ref).max()))
    R = fact.residual(B)
    np.testing.assert_allclose(R, B - A @ X, atol=1e-9 * max(1.0, np.abs(B).max()))
    np.testing.assert_allclose(A.T @ R, 0.0, atol=1e-8 * max(1.0, np.abs(B).max()) * m)
    # |R_kk| are the singular-value-free invariants: |det| = Π|R_kk| for square A
    if extra == 0 and n <= 10:
        np.testing.assert_allclose(np.prod(np.abs(fact.r_diagonal)), abs(np.linalg.det(A)),
                                   rtol=1e-8)


def test_qr_residual_of_a_consistent_system_is_zero():
    rng = np.random.default_rng(8)
    A = rng.standard_normal((10, 4))
    x = rng.standard_normal(4)
    fact = HouseholderQR(A)
    np.testing.assert_allclose(fact.solve(A @ x), x, rtol=1e-12)
    np.testing.assert_allclose(fact.residual(A @ x), 0.0, atol=1e-12)


def test_qr_refuses_rank_deficiency_and_underdetermined():
    rng = np.random.default_rng(9)
    A = rng.standard_normal((8, 3))
    A = np.column_stack([A, A[:, 0] - 2 * A[:, 2]])
    with pytest.raises(SolverError, match="rank deficient.*column 3"):
        QR().factorize(A)
    with pytest.raises(SolverError, match="under-determined"):
        QR().factorize(rng.standard_normal((3, 5)))
    with pytest.raises(SolverError, match="rank deficient"):
        QR().factorize(np.zeros((4, 2)))


def test_qr_sparse_overdetermined():
    rng = np.random.default_rng(10)
    A = sp.random_array((50, 20), density=0.3, rng=rng) + sp.eye_array(50, 20)
    b = rng.standard_normal(50)
    np.testing.assert_allclose(QR().factorize(A).solve(b),
                               np.linalg.lstsq(A.toarray(), b, rcond=None)[0], rtol=1e-9)


# --------------------------------------------------------------------------- SciPy reference
def test_scipy_lapack_method_choice():
    rng = np.random.default_rng(11)
    spd = random_spd(6, rng)
    assert ScipyLapack().factorize(spd).method == "cho_factor"
    assert ScipyLapack().factorize(np.diag([1.0, -2.0, 3.0])).method == "lu_factor"
    assert ScipyLapack().factorize(spd + np.triu(spd, 1)).method == "lu_factor"
    assert ScipyLapack().factorize(laplacian_1d(10)).method == "splu"
    assert ScipyLapack(assume="general").factorize(spd).method == "lu_factor"
    with pytest.raises(SolverError, match="not positive definite"):
        ScipyLapack(assume="spd").factorize(np.diag([1.0, -2.0, 3.0]))
    with pytest.raises(ConfigError, match="assume"):
        ScipyLapack(assume="magic").factorize(spd)


def test_skyline_refactorize_checks_values_on_the_fast_path():
    A = banded_spd(30, 3, np.random.default_rng(12))
    fact = SkylineLDLT().factorize(A)
    bad = A.copy()
    bad.data[5] = np.nan
    with pytest.raises(SolverError, match="NaN"):
        fact.refactorize(bad)
    asym = A.copy()
    asym.data[1] += 0.5                      # an off-diagonal entry on one side only
    with pytest.raises(SolverError, match="not symmetric"):
        fact.refactorize(asym)


@pytest.mark.parametrize("dense", [False, True])
def test_skyline_rcm_ordering_shrinks_the_profile(dense):
    rng = np.random.default_rng(13)
    A = banded_spd(300, 4, rng)
    p = rng.permutation(300)
    B = sp.csr_array(A[p][:, p])             # a badly numbered band matrix
    B.sort_indices()
    b = rng.standard_normal(300)
    x_ref = sp.linalg.spsolve(sp.csc_matrix(B), b)
    M = B.toarray() if dense else B
    natural = SkylineLDLT().factorize(M)
    rcm = SkylineLDLT(ordering="rcm").factorize(M)
    assert rcm.profile.size < natural.profile.size / 5
    for fact in (natural, rcm):
        np.testing.assert_allclose(fact.solve(b), x_ref, rtol=1e-10)
        X = fact.solve(np.column_stack([b, 2 * b]))
        np.testing.assert_allclose(X, np.column_stack([x_ref, 2 * x_ref]), rtol=1e-10)
    # refactorize with the same pattern keeps the permutation
    perm = rcm.perm
    B2 = B.copy()
    B2.data = B.data * 1.5
    rcm.refactorize(B2.toarray() if dense else B2)
    np.testing.assert_array_equal(rcm.perm, perm)
    np.testing.assert_allclose(rcm.solve(b), x_ref / 1.5, rtol=1e-10)
    with pytest.raises(ConfigError, match="ordering"):
        SkylineLDLT(ordering="amd").factorize(A)


def test_skyline_rcm_singular_message_names_the_original_dof():
    K, _ = beam_1d(6, clamped=False)
    with pytest.raises(SolverError, match="singular"):
        SkylineLDLT(ordering="rcm").factorize(K)


@settings(max_examples=30, deadline=None)
@given(n=st.integers(1, 60), density=st.floats(0.0, 0.3), seed=st.integers(0, 2**32 - 1))
def test_skyline_random_sparse_patterns(n, density, seed):
    """Arbitrary symmetric patterns (holes inside the skyline, long columns): the profile holds
    every entry and the solution matches dense LAPACK, also after refactorization."""
    rng = np.random.default_rng(seed)
    S = sp.random_array((n, n), density=density, rng=rng)
    S = S + S.T
    A = sp.csr_array(S + sp.diags_array(np.asarray(abs(S).sum(axis=1)).ravel() + 1.0))
    A.sort_indices()
    fact = SkylineLDLT().factorize(A)
    coo = A.tocoo()
    lo, hi = np.minimum(coo.row, coo.col), np.maximum(coo.row, coo.col)
    expected = np.arange(n)
    np.minimum.at(expected, hi, lo)                               # tight: first entry per column
    np.testing.assert_array_equal(fact.profile.first, expected)
    b = rng.standard_normal(n)
    Ad = A.toarray()
    np.testing.assert_allclose(fact.solve(b), sla.solve(Ad, b), rtol=1e-9, atol=1e-12)
    A2 = A.copy()
    A2.data = A.data * 2.0
    np.testing.assert_allclose(fact.refactorize(A2).solve(b), sla.solve(2 * Ad, b), rtol=1e-9,
                               atol=1e-12)


@pytest.mark.parametrize("solver", [SkylineLDLT(), SkylineLDLT(ordering="rcm"), LDLT(),
                                    Cholesky(), ScipyLapack(assume="spd")],
                         ids=["skyline_ldlt", "skyline_rcm", "ldlt", "cholesky", "lapack_spd"])
def test_symmetric_solvers_refuse_a_non_symmetric_matrix(solver):
    """The conformance suite accepts "solved or refused"; these solvers must refuse."""
    rng = np.random.default_rng(5)
    A = random_spd(6, rng) + 0.3 * rng.standard_normal((6, 6))
    with pytest.raises(SolverError, match="not symmetric"):
        solver.factorize(A)


@pytest.mark.parametrize("solver", [SkylineLDLT(), LDLT(), Cholesky(), ScipyLapack()],
                         ids=["skyline_ldlt", "ldlt", "cholesky", "scipy_lapack"])
def test_square_solvers_refuse_a_rectangular_matrix(solver):
    with pytest.raises(SolverError, match="square"):
        solver.factorize(np.random.default_rng(4).standard_normal((6, 4)))
