"""The crossover (pipeline/optim/crossover.py) from an interior point to a certified vertex, on
random primal- and dual-degenerate LPs: the vertex against HiGHS's optimum and the certificate
(neither produced by it), column generation when the indicator leaves out columns the optimum
needs, and Karmarkar ending on it."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
import scipy.optimize as so
import scipy.sparse as sp

from flexarm.pipeline.optim.certificate import check_optimal
from flexarm.pipeline.optim.crossover import crossover, first_columns, priced_out
from flexarm.pipeline.optim.karmarkar import OPTIMAL, basic_indicator, karmarkar


def degenerate_lp(seed: int, m: int = 30, n: int = 90):
    """min cᵀx, A x = b, x ≥ 0 whose optimum is primal degenerate (b = A x₀ with m/2 positive
    entries of x₀) and dual degenerate (c = Aᵀy₀ + s, s ≥ 0 zero on 2m columns)."""
    rng = np.random.default_rng(seed)
    A = sp.random(m, n, density=0.2, random_state=rng, data_rvs=rng.standard_normal).tocsr()
    A = (A + sp.hstack([sp.eye(m), sp.csr_matrix((m, n - m))])).tocsr()   # full row rank
    x0 = np.zeros(n)
    x0[rng.choice(n, m // 2, replace=False)] = rng.uniform(1, 2, m // 2)
    s = rng.uniform(0.5, 1.5, n)
    s[rng.choice(n, 2 * m, replace=False)] = 0.0
    s[x0 > 0] = 0.0
    c = A.T @ rng.standard_normal(m) + s
    return c, A, A @ x0


def highs_ipm(c, A, b):
    """HiGHS's interior point without crossover (x, reduced costs d) and HiGHS's dual simplex
    optimum."""
    with warnings.catch_warnings():     # SciPy passes the HiGHS option on "verbatim"
        warnings.simplefilter("ignore", so.OptimizeWarning)
        r = so.linprog(c, A_eq=A, b_eq=b, method="highs-ipm",
                       options={"run_crossover": "off"})
    ref = so.linprog(c, A_eq=A, b_eq=b, method="highs-ds")
    assert r.status == 0 and ref.status == 0, (r.message, ref.message)
    return r.x, c - A.T @ r.eqlin.marginals, ref.fun


def certify(c, A, b):
    n = c.size
    return lambda x, y: check_optimal(c, x, None, None, A, b, np.zeros(n), np.full(n, np.inf),
                                      None, y, float(c @ x))


@pytest.mark.parametrize("seed", range(5))
def test_crossover_reaches_the_certified_optimum(seed):
    c, A, b = degenerate_lp(seed)
    x_ipm, d_ipm, fun = highs_ipm(c, A, b)
    check = certify(c, A, b)
    out = crossover(c, A, b, basic_indicator(x_ipm, d_ipm), lambda x, y: check(x, y).passed)
    assert out is not None
    assert check(out.x, out.y).passed
    assert c @ out.x == pytest.approx(fun, rel=1e-9, abs=1e-9)
    # a vertex: at most m positive components
    assert np.count_nonzero(out.x) <= A.shape[0]


def test_columns_the_indicator_misses_enter_by_pricing():
    """An indicator that ranks an optimal basis's columns last: the first restricted LP is
    feasible (it holds the slack-like identity columns) but not optimal; pricing adds columns
    until the certificate passes, at HiGHS's optimum."""
    c, A, b = degenerate_lp(7)
    _, _, fun = highs_ipm(c, A, b)
    m, n = A.shape
    ref = so.linprog(c, A_eq=A, b_eq=b, method="highs-ds")
    indicator = np.ones(n)
    indicator[ref.x > 1e-9] = 0.0          # the optimal support ranked last
    indicator[:m] = 2.0                    # the identity block first (feasible start)
    check = certify(c, A, b)
    out = crossover(c, A, b, indicator, lambda x, y: check(x, y).passed, max_add=5)
    if np.isin(np.flatnonzero(ref.x > 1e-9), first_columns(indicator, m)).all():
        pytest.skip("the first restricted LP already holds the optimal support")
    assert out is not None and out.solves > 1
    assert c @ out.x == pytest.approx(fun, rel=1e-9, abs=1e-9)


def test_refused_vertices_give_none():
    c, A, b = degenerate_lp(1)
    x_ipm, d_ipm, _ = highs_ipm(c, A, b)
    calls = []
    out = crossover(c, A, b, basic_indicator(x_ipm, d_ipm),
                    lambda x, y: calls.append(x) is not None, rounds=3)
    assert out is None and 1 <= len(calls) <= 3


def test_priced_out_is_the_relative_reduced_cost():
    rng = np.random.default_rng(3)
    A = sp.random(6, 10, density=0.5, random_state=rng).tocsr()
    c, y = rng.standard_normal(10), rng.standard_normal(6)
    Ad = A.toarray()
    want = -(c - Ad.T @ y) / (1 + np.abs(c) + np.abs(Ad).T @ np.abs(y))
    np.testing.assert_allclose(priced_out(c, A, y, abs(A).T.tocsr()), want, rtol=1e-14)


def test_bad_indicator_shape_is_refused():
    c, A, b = degenerate_lp(0)
    with pytest.raises(ValueError, match="indicator"):
        crossover(c, A, b, np.ones(3), lambda x, y: True)


@pytest.mark.parametrize("seed", range(3))
def test_karmarkar_ends_on_a_certified_vertex_of_a_degenerate_lp(seed):
    c, A, b = degenerate_lp(seed, m=40, n=120)
    _, _, fun = highs_ipm(c, A, b)
    r = karmarkar(c, A, b)
    assert r.status == OPTIMAL and r.certificate.passed, r.stop_reason
    assert r.fun == pytest.approx(fun, rel=1e-7, abs=1e-9)
    assert certify(c, A, b)(r.x, r.y).passed


def test_a_restricted_lp_the_simplex_cannot_settle_grows(monkeypatch):
    """A restricted LP whose simplex ends with numerical_error (perold: phase 1 ends on an
    infeasibility of 1e-10 whose Farkas ray does not certify) is treated like an infeasible one:
    the next columns by the indicator join it, and the crossover still ends at HiGHS's optimum."""
    import dataclasses

    import flexarm.pipeline.optim.lp as lp_module

    c, A, b = degenerate_lp(2)
    x_ipm, d_ipm, fun = highs_ipm(c, A, b)
    indicator = basic_indicator(x_ipm, d_ipm)
    real, sizes = lp_module.linprog, []

    def first_unsettled(*args, **kw):
        r = real(*args, **kw)
        sizes.append(kw["A_eq"].shape[1])
        return dataclasses.replace(r, status=lp_module.NUMERICAL) if len(sizes) == 1 else r

    monkeypatch.setattr(lp_module, "linprog", first_unsettled)
    check = certify(c, A, b)
    out = crossover(c, A, b, indicator, lambda x, y: check(x, y).passed)
    assert out is not None and out.solves >= 2
    assert sizes[1] > sizes[0] == first_columns(indicator, A.shape[0]).size
    assert check(out.x, out.y).passed
    assert c @ out.x == pytest.approx(fun, rel=1e-9, abs=1e-9)
