"""One conformance suite for every linsolver plugin (configs/linsolver/*.yaml and entry points),
each built from its config as a run builds it (:func:`pipeline.registry.instantiate_plugin`).

Contract, each part checked against a solver the plugins do not use (numpy, SciPy's SuperLU):
the worked example of docs/method.md §6.8 exactly; random SPD and sparse 2-D Laplacian systems;
factorize once, solve many (b untouched, deterministic); refactorize gives the new solution;
singular, non-2-D, NaN and wrong right-hand sides refused with a SolverError saying why; a
non-symmetric or non-square matrix is either solved (the numpy solution / least squares) or
refused with a SolverError saying "not symmetric" / "square" — never solved wrongly.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp
from hypothesis import given, settings, strategies as st

from tests._conformance import plugin_nodes
from tests._linalg_matrices import SPEC_A, SPEC_B, SPEC_Q, beam_1d, laplacian_2d, random_spd
from flexarm.pipeline.errors import SolverError
from flexarm.pipeline.protocols import Factorization, LinearSolver
from flexarm.pipeline.registry import instantiate_plugin

#: options of built-in plugins that change the code path (a plugin not listed runs its config)
VARIANTS = {"skyline_ldlt": [{"ordering": "rcm"}], "scipy_lapack": [{"assume": "general"}]}
NODES = plugin_nodes("linsolver", VARIANTS)
NAMES = list(NODES)


def make(name: str) -> LinearSolver:
    """The plugin of ``NODES[name]``, built as the plan builds ``cfg.linsolver``."""
    return instantiate_plugin("linsolver", NODES[name])


@pytest.fixture(params=NAMES)
def name(request) -> str:
    return request.param


def test_registry_lists_every_config():
    from tests._conformance import ROOT

    on_disk = {p.stem for p in (ROOT / "configs" / "linsolver").glob("*.yaml")}
    assert on_disk <= set(NODES) and {"skyline_ldlt", "ldlt", "cholesky", "qr"} <= on_disk


def test_protocols(name):
    solver = make(name)
    assert isinstance(solver, LinearSolver)
    fact = solver.factorize(SPEC_A)
    assert isinstance(fact, Factorization)
    assert hasattr(fact, "refactorize")


def test_spec_example_exact(name):
    """docs/method.md §6.8 / Eq. 3.20: q = (1.6, 2.6, 2.4, 1.4), dense and sparse input."""
    for A in (SPEC_A, sp.csr_array(SPEC_A), sp.csc_matrix(SPEC_A)):
        q = make(name).factorize(A).solve(SPEC_B)
        assert q.shape == (4,)
        np.testing.assert_allclose(q, SPEC_Q, rtol=0, atol=1e-12)


@pytest.mark.parametrize("name", NAMES)
@settings(max_examples=25, deadline=None)
@given(n=st.integers(1, 30), k=st.integers(1, 4), seed=st.integers(0, 2**32 - 1))
def test_random_spd_matches_numpy(name, n, k, seed):
    rng = np.random.default_rng(seed)
    A = random_spd(n, rng, cond=1e4)
    B = rng.standard_normal((n, k))
    X_ref = np.linalg.solve(A, B)
    fact = make(name).factorize(A)
    X = fact.solve(B)
    assert X.shape == (n, k)
    np.testing.assert_allclose(X, X_ref, rtol=1e-8, atol=1e-8 * np.abs(X_ref).max())
    np.testing.assert_allclose(fact.solve(B[:, 0]), X_ref[:, 0], rtol=1e-8,
                               atol=1e-8 * np.abs(X_ref).max())


def test_sparse_2d_laplacian_matches_scipy(name):
    A = laplacian_2d(12, 9)
    rng = np.random.default_rng(1)
    b = rng.standard_normal(A.shape[0])
    x = make(name).factorize(A).solve(b)
    np.testing.assert_allclose(x, sp.linalg.spsolve(sp.csc_matrix(A), b), rtol=1e-10, atol=1e-12)


def test_factorize_once_solve_many(name):
    rng = np.random.default_rng(2)
    A = random_spd(20, rng)
    fact = make(name).factorize(A)
    for _ in range(5):
        b = rng.standard_normal(20)
        b0 = b.copy()
        x = fact.solve(b)
        np.testing.assert_array_equal(b, b0)                  # b untouched
        np.testing.assert_allclose(A @ x, b, atol=1e-10 * np.abs(b).max())
        np.testing.assert_array_equal(fact.solve(b), x)       # deterministic


def test_refactorize_gives_the_new_solution(name):
    rng = np.random.default_rng(3)
    A1 = laplacian_2d(5, 4)
    A2 = sp.csr_array(A1 + sp.diags(rng.uniform(0.5, 2.0, A1.shape[0])))   # same pattern
    b = rng.standard_normal(A1.shape[0])
    fact = make(name).factorize(A1)
    x1 = fact.solve(b)
    fact2 = fact.refactorize(A2)
    np.testing.assert_allclose(fact2.solve(b), np.linalg.solve(A2.toarray(), b), rtol=1e-10)
    assert not np.allclose(x1, fact2.solve(b))


def test_singular_free_free_beam_refused(name):
    """A beam without supports has rigid-body modes: a clear error, not garbage."""
    K, _ = beam_1d(8, clamped=False)
    with pytest.raises(SolverError, match="singular|rank deficient"):
        make(name).factorize(K)


def test_singular_zero_row_refused_naming_the_dof(name):
    A = SPEC_A.copy()
    A[2, :] = A[:, 2] = 0.0
    with pytest.raises(SolverError, match=r"(singular|rank deficient).*(DOF|column) 2\b"):
        make(name).factorize(A)


@pytest.mark.parametrize("bad", [np.ones(4), np.ones((2, 2, 2))])
def test_not_a_matrix_refused(name, bad):
    with pytest.raises(SolverError, match="2-D"):
        make(name).factorize(bad)


def test_non_square_solved_by_least_squares_or_refused(name):
    """An over-determined A (6×4): the least-squares solution (numpy) or "square" refused."""
    rng = np.random.default_rng(4)
    A, b = rng.standard_normal((6, 4)), rng.standard_normal(6)
    try:
        fact = make(name).factorize(A)
    except SolverError as exc:
        assert "square" in str(exc), str(exc)
        return
    np.testing.assert_allclose(fact.solve(b), np.linalg.lstsq(A, b, rcond=None)[0], rtol=1e-10)


def test_nan_refused(name):
    A = SPEC_A.copy()
    A[1, 1] = np.nan
    with pytest.raises(SolverError, match="NaN"):
        make(name).factorize(A)


def test_wrong_rhs_shape_refused(name):
    fact = make(name).factorize(SPEC_A)
    for b in (np.ones(3), np.ones((5, 2)), np.ones((4, 2, 1))):
        with pytest.raises(SolverError, match="right-hand side"):
            fact.solve(b)


def test_non_symmetric_solved_or_refused(name):
    """A non-symmetric regular matrix: numpy's solution, or "not symmetric" refused (a
    symmetric solver reading one triangle would give a wrong x: the test fails)."""
    rng = np.random.default_rng(5)
    A = random_spd(6, rng) + 0.3 * rng.standard_normal((6, 6))
    b = rng.standard_normal(6)
    try:
        fact = make(name).factorize(A)
    except SolverError as exc:
        assert "not symmetric" in str(exc), str(exc)
        return
    np.testing.assert_allclose(fact.solve(b), np.linalg.solve(A, b), rtol=1e-10)
