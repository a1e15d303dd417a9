"""LP presolve/postsolve (pipeline.optim.presolve): the reduced problem solved by HiGHS and mapped
back must give HiGHS's optimum of the original problem with duals that pass the certificate on
the original rows; reductions counted on a hand-made LP; infeasibility found by presolve."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize as so

from flexarm.pipeline.optim.certificate import check_infeasible, check_optimal
from flexarm.pipeline.optim.presolve import presolve
from flexarm.pipeline.optim.standard_form import lp_arrays


def solve_highs(lp):
    """(x, y_ub, y_eq) of HiGHS on an LPArrays (an empty problem is its own answer)."""
    if lp.c.size == 0:
        return np.zeros(0), np.zeros(lp.b_ub.size), np.zeros(lp.b_eq.size)
    r = so.linprog(lp.c, lp.A_ub if lp.b_ub.size else None, lp.b_ub if lp.b_ub.size else None,
                   lp.A_eq if lp.b_eq.size else None, lp.b_eq if lp.b_eq.size else None,
                   list(zip(lp.lb, lp.ub)), method="highs")
    assert r.status == 0, r.message
    return r.x, r.ineqlin.marginals, r.eqlin.marginals


def reducible_lp(seed: int):
    """A feasible LP with a singleton ≤ row, a singleton = row, a dependent equality row
    (a combination of two others) and fixed columns."""
    rng = np.random.default_rng(seed)
    n, p, q = 10, 6, 4
    x0 = rng.uniform(0.2, 2.0, n)
    A_ub = rng.normal(size=(p, n)) * (rng.random((p, n)) < 0.6)
    A_eq = rng.normal(size=(q, n)) * (rng.random((q, n)) < 0.7)
    A_ub[0] = 0.0
    A_ub[0, rng.integers(n)] = rng.choice([-2.0, 3.0])
    A_eq[1] = 0.0
    A_eq[1, rng.integers(n)] = 1.5
    A_eq[3] = A_eq[0] - 2.0 * A_eq[2]
    b_ub, b_eq = A_ub @ x0 + rng.uniform(0.0, 1.0, p), A_eq @ x0
    lb, ub = np.zeros(n), np.where(rng.random(n) < 0.5, 3.0, 10.0)   # bounded
    fixed = rng.choice(n, 2, replace=False)
    lb[fixed] = ub[fixed] = x0[fixed]
    return lp_arrays(rng.normal(size=n), A_ub, b_ub, A_eq, b_eq, list(zip(lb, ub)))


@pytest.mark.parametrize("seed", range(40))
def test_postsolved_answer_is_certified_on_the_original(seed):
    lp = reducible_lp(seed)
    ps = presolve(lp)
    assert not ps.infeasible
    assert ps.removed["dependent_rows"] + ps.removed["singleton_rows"] >= 1
    x, y_ub, y_eq = ps.postsolve(*solve_highs(ps.lp))
    ref = so.linprog(lp.c, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, list(zip(lp.lb, lp.ub)),
                     method="highs")
    assert lp.c @ x == pytest.approx(ref.fun, rel=1e-9, abs=1e-9)
    cert = check_optimal(lp.c, x, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, lp.lb, lp.ub, y_ub, y_eq,
                         float(lp.c @ x))
    assert cert.passed, cert.detail


def test_reductions_counted():
    # x0 fixed by its bounds; then both equality rows are singletons on x2 (fixing it at 2),
    # row 0 bounds x1 ≤ 2 (then row 1 too, x1 ≤ 8), and x1, left in no row, goes to its bound
    # (its cost is −1)
    c = np.array([1.0, -1.0, 1.0])
    A_ub, b_ub = np.array([[0.0, 2.0, 0.0], [1.0, 1.0, 1.0]]), np.array([4.0, 10.0])
    A_eq, b_eq = np.array([[1.0, 0.0, 1.0], [2.0, 0.0, 2.0]]), np.array([3.0, 6.0])
    lp = lp_arrays(c, A_ub, b_ub, A_eq, b_eq, [(1.0, 1.0), (0, None), (0, None)])
    ps = presolve(lp)
    assert ps.removed == dict(fixed_columns=2, empty_columns=1, singleton_rows=4, empty_rows=0,
                              dependent_rows=0)
    assert ps.lp.c.size == 0
    x, y_ub, y_eq = ps.postsolve(*solve_highs(ps.lp))
    np.testing.assert_allclose(x, [1.0, 2.0, 2.0], atol=1e-12)
    # the singleton rows' bounds are active: their duals come back (x1's −1 on row 0 as −1/2,
    # x2's cost 1 on the first equality row)
    assert y_ub[0] == pytest.approx(-0.5) and y_eq[0] == pytest.approx(1.0)
    assert check_optimal(c, x, lp.A_ub, b_ub, lp.A_eq, b_eq, lp.lb, lp.ub, y_ub, y_eq,
                         float(c @ x)).passed


def test_infeasible_found_by_presolve():
    # dependent equality rows with inconsistent right-hand sides
    lp = lp_arrays([1.0, 1.0], A_eq=[[1.0, 1.0], [2.0, 2.0]], b_eq=[1.0, 3.0])
    ps = presolve(lp)
    assert ps.infeasible and "inconsistent" in ps.reason
    # two singleton rows leave x an empty interval: x ≥ 2 and x ≤ 1
    ps = presolve(lp_arrays([1.0], A_ub=[[-1.0], [1.0]], b_ub=[-2.0, 1.0]))
    assert ps.infeasible and "empty bound" in ps.reason


def test_farkas_ray_maps_back():
    # x1 + x2 ≤ 1 (kept), x1 ≥ 2 as a singleton row: a ray of the reduced problem (a bound
    # infeasibility of x1) is carried back onto both rows
    lp = lp_arrays([0.0, 0.0], A_ub=[[1.0, 1.0], [-1.0, 0.0]], b_ub=[1.0, -2.0])
    ps = presolve(lp)
    assert not ps.infeasible and ps.removed["singleton_rows"] == 1
    y_ub, y_eq = ps.postsolve_ray(np.array([-1.0]), np.zeros(0))
    cert = check_infeasible(lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, lp.lb, lp.ub, y_ub, y_eq)
    assert cert.passed, cert.detail
    np.testing.assert_allclose(y_ub, [-1.0, -1.0])


def _sparse_rows(rng, k: int, n: int, density: float, dependent: int):
    """(k + dependent, n) CSR: k sparse random rows (each with at least one entry), then
    ``dependent`` rows that are combinations of two of them."""
    import scipy.sparse as sp

    M = rng.normal(size=(k, n)) * (rng.random((k, n)) < density)
    M[np.arange(k), rng.integers(n, size=k)] = 1.0 + rng.random(k)
    pick = rng.integers(k, size=(dependent, 2))
    extra = M[pick[:, 0]] - 0.5 * M[pick[:, 1]]
    return sp.csr_matrix(np.vstack([M, extra]))


@pytest.mark.parametrize("seed", range(20))
def test_peeled_rows_keep_the_rank(seed):
    # the rows peeled off (alone in a column) are independent of the rest: rank M = peeled +
    # rank of the core, by numpy's SVD rank; an empty core means full row rank
    from flexarm.pipeline.optim.presolve import _core_rows

    rng = np.random.default_rng(seed)
    k, n = int(rng.integers(5, 40)), int(rng.integers(20, 80))
    M = _sparse_rows(rng, k, n, density=rng.uniform(0.02, 0.2), dependent=int(seed % 3))
    core = _core_rows(M)
    D = M.toarray()
    rank_core = np.linalg.matrix_rank(D[core]) if core.size else 0
    assert np.linalg.matrix_rank(D) == M.shape[0] - core.size + rank_core
    if seed % 3:                                 # planted dependencies stay in the core
        assert core.size >= 2


def test_dependent_rows_found_with_and_without_a_core():
    from flexarm.pipeline.optim.presolve import _core_rows, _dependent_rows

    rng = np.random.default_rng(7)
    M = _sparse_rows(rng, 30, 60, 0.05, dependent=2)
    dep, consistent = _dependent_rows(M, M @ rng.random(60))
    assert dep.size == 2 and consistent
    keep = np.setdiff1d(np.arange(M.shape[0]), dep)
    assert np.linalg.matrix_rank(M.toarray()[keep]) == keep.size
    # a standard form's slack columns (an identity block) leave no core: no QR, no dependency
    import scipy.sparse as sp
    S = sp.hstack([M[:30], sp.identity(30)]).tocsr()
    assert _core_rows(S).size == 0 and _dependent_rows(S, np.ones(30))[0].size == 0
