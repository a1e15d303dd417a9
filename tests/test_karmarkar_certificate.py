"""Karmarkar's certified answers on small LPs: the certificate decides OPTIMAL, the returned duals
against HiGHS's marginals (via SciPy), the purification steps against their defining properties,
and the degenerate inputs that used to raise (a row without entries, as in NETLIB brandy)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize as so
import scipy.sparse as sp

from flexarm.pipeline.optim import linprog
from flexarm.pipeline.optim.certificate import (Certificate, check_infeasible, check_optimal,
                                                check_unbounded)
from flexarm.pipeline.optim.karmarkar import (INFEASIBLE, NUMERICAL, OPTIMAL, UNBOUNDED,
                                              karmarkar, negated_pairs)
from flexarm.pipeline.optim.purify import complementary_duals, project_primal
from flexarm.pipeline.optim.standard_form import lp_arrays, to_standard


def _random_lp(seed: int):
    """A feasible, bounded LP with ≤ rows, = rows and every kind of bound (as in test_lp)."""
    rng = np.random.default_rng(seed)
    n, p, q = 8, 5, 3
    x0 = rng.uniform(-1, 1, n)
    A_ub, A_eq = rng.normal(size=(p, n)), rng.normal(size=(q, n))
    b_ub, b_eq = A_ub @ x0 + rng.uniform(0, 1, p), A_eq @ x0
    bounds = [(-2.0, 2.0), (None, 2.0), (-1.5, 1.5), (-3.0, None)] * 2
    return rng.normal(size=n), A_ub, b_ub, A_eq, b_eq, bounds


def test_failing_certificate_is_never_optimal():
    """The stopping rule: whatever the gap says, no OPTIMAL without a passing certificate."""
    A, b, c = np.array([[1.0, 2.0], [1.0, 1.0]]), np.array([3.0, 2.0]), np.array([2.0, 3.0])
    calls = []

    def refuse(x, y):
        calls.append(x)
        return Certificate("optimal", False, 1.0, 0.0, 0.0, "refused by the test")

    r = karmarkar(c, A, b, certify=refuse)
    assert calls and r.status != OPTIMAL and not r.polished
    assert "refused by the test" in r.stop_reason
    ok = karmarkar(c, A, b)
    assert ok.status == OPTIMAL and ok.certificate.passed
    np.testing.assert_allclose(ok.x, [1.0, 1.0], atol=1e-12)


@pytest.mark.parametrize("seed", range(6))
def test_duals_match_highs_marginals(seed):
    c, A_ub, b_ub, A_eq, b_eq, bounds = _random_lp(seed)
    ref = so.linprog(c, A_ub, b_ub, A_eq, b_eq, bounds, method="highs")
    assert ref.status == 0
    lp = lp_arrays(c, A_ub, b_ub, A_eq, b_eq, bounds)
    sf = to_standard(lp)
    r = karmarkar(sf.c, sf.A, sf.b)
    assert r.status == OPTIMAL and r.certificate.passed
    x = sf.recover(r.x)
    y_ub, y_eq = sf.duals(r.y)
    cert = check_optimal(c, x, A_ub, b_ub, A_eq, b_eq, lp.lb, lp.ub, y_ub, y_eq, float(c @ x))
    assert cert.passed, cert.detail
    assert float(c @ x) == pytest.approx(ref.fun, rel=1e-9, abs=1e-12)
    # a random LP has one dual solution: the marginals of HiGHS
    np.testing.assert_allclose(y_ub, ref.ineqlin.marginals, atol=1e-7)
    np.testing.assert_allclose(y_eq, ref.eqlin.marginals, atol=1e-7)


def test_classical_step_certified_too():
    """The study's method (α = ¼, r = 1/√(N(N−1))) ends on the same certified optimum."""
    c, A_ub, b_ub, A_eq, b_eq, bounds = _random_lp(1)
    ref = so.linprog(c, A_ub, b_ub, A_eq, b_eq, bounds, method="highs")
    sf = to_standard(lp_arrays(c, A_ub, b_ub, A_eq, b_eq, bounds))
    r = karmarkar(sf.c, sf.A, sf.b, alpha=0.25, step="classical", max_iter=20000)
    assert r.status == OPTIMAL and r.certificate.passed
    assert float(c @ sf.recover(r.x)) == pytest.approx(ref.fun, rel=1e-8)


def test_row_without_entries():
    """A row with no entries (brandy has one) is redundant when b_i = 0 (this raised
    ``KeyError: 1`` in the block detection) and proves infeasibility, with a ray, when not."""
    A = sp.csr_matrix(np.array([[1.0, 2.0, 1.0], [0.0, 0.0, 0.0], [1.0, 1.0, 0.0]]))
    c = np.array([2.0, 3.0, 1.0])
    ref = so.linprog(c, A_eq=A.toarray(), b_eq=[3.0, 0.0, 2.0], method="highs")
    r = karmarkar(c, A, np.array([3.0, 0.0, 2.0]))
    assert r.status == OPTIMAL and r.fun == pytest.approx(ref.fun, rel=1e-9)
    bad = karmarkar(c, A, np.array([3.0, 1.0, 2.0]))
    assert bad.status == INFEASIBLE
    ray = check_infeasible(None, None, A, np.array([3.0, 1.0, 2.0]), np.zeros(3),
                           np.full(3, np.inf), None, bad.y)
    assert ray.passed, ray.detail


def test_dependent_rows_without_presolve():
    """A repeated equality row (rank-deficient blocks: the dense, rank-revealing QR) is solved
    and certified by the method itself."""
    rng = np.random.default_rng(3)
    A = rng.uniform(0.1, 1.0, size=(4, 9))
    A = np.vstack([A, A[0] + A[2]])
    b = A @ rng.uniform(0.5, 1.5, 9)
    c = rng.uniform(0.0, 1.0, 9)
    ref = so.linprog(c, A_eq=A, b_eq=b, method="highs")
    r = karmarkar(c, A, b)
    assert r.status == OPTIMAL and r.certificate.passed
    assert r.fun == pytest.approx(ref.fun, rel=1e-7)          # the certificate's gap


def test_project_primal_lands_on_the_rows():
    rng = np.random.default_rng(0)
    A = sp.csr_matrix(rng.normal(size=(6, 15)))
    x = rng.uniform(0.5, 2.0, 15)
    x[[2, 7]] = 0.0                                  # on a face: must stay there
    b = A @ x + 1e-4 * rng.normal(size=6)            # the round-off an iterate gathers
    out = project_primal(A, b, x)
    assert np.abs(A @ out - b).max() <= 1e-12 * (1 + np.abs(b).max())
    assert np.all(out >= 0.0) and np.all(out[[2, 7]] == 0.0)
    assert np.abs(out - x).max() < 1e-2               # a small correction, not a new point


def test_complementary_duals_are_highs_marginals():
    """At HiGHS's vertex, the duals of the complementary active set are its marginals."""
    rng = np.random.default_rng(5)
    A = rng.uniform(0.1, 1.0, size=(4, 10))
    b = A @ rng.uniform(0.5, 1.5, 10)
    c = rng.uniform(0.0, 1.0, 10)
    ref = so.linprog(c, A_eq=A, b_eq=b, method="highs")
    y = complementary_duals(sp.csr_matrix(A), b, c, np.where(ref.x > 1e-12, ref.x, 0.0))
    np.testing.assert_allclose(y, ref.eqlin.marginals, atol=1e-9)


def test_negated_pairs_are_the_free_variables_parts():
    """The split of a free variable (to_standard: x = z⁺ − z⁻) is found from A and c alone."""
    c, A_ub, b_ub, A_eq, b_eq, _ = _random_lp(2)
    bounds = [(None, None), (0, None), (None, 2.0), (None, None)] * 2
    sf = to_standard(lp_arrays(c, A_ub, b_ub, A_eq, b_eq, bounds))
    j, l = negated_pairs(sf.A, sf.c)
    free = np.flatnonzero(sf.neg >= 0)
    assert sorted(zip(j.tolist(), l.tolist())) == sorted(zip(sf.col[free].tolist(),
                                                             sf.neg[free].tolist()))


def _highs_status(c, A_ub=None, b_ub=None, A_eq=None, b_eq=None, bounds=(0, None)) -> int:
    return so.linprog(c, A_ub, b_ub, A_eq, b_eq, bounds, method="highs").status


# (name, c, A_ub, b_ub, A_eq, b_eq, bounds): LPs without a feasible point
INFEASIBLE_LPS = [
    ("contradicting rows", [1.0, 1.0, 0.0], None, None, [[1.0, 1.0, 0.0], [1.0, 1.0, 0.0]],
     [1.0, 2.0], (0, None)),
    ("negative sum", [1.0, 2.0], None, None, [[1.0, 1.0]], [-1.0], (0, None)),
    ("cycle of equalities", [1.0, 2.0, 3.0], None, None,
     [[1.0, 1.0, 1.0], [1.0, -1.0, 0.0], [0.0, 1.0, -1.0], [1.0, 0.0, -1.0]],
     [1.0, 0.0, 0.0, 0.5], (0, None)),
    ("box against a row", [1.0, -1.0], [[-1.0, -1.0]], [-3.0], None, None, [(0, 1), (0, 1)]),
    ("free variables", [0.0, 1.0], [[1.0, 1.0], [-1.0, -1.0]], [1.0, -2.0], None, None,
     [(None, None), (None, None)]),
]


@pytest.mark.parametrize("case", INFEASIBLE_LPS, ids=[c[0] for c in INFEASIBLE_LPS])
def test_infeasible_only_with_a_checked_farkas_ray(case):
    """HiGHS says infeasible; Karmarkar (without presolve, so the method itself decides) says
    so too, and its ray passes check_infeasible on the LP as posed."""
    _, c, A_ub, b_ub, A_eq, b_eq, bounds = case
    assert _highs_status(c, A_ub, b_ub, A_eq, b_eq, bounds) == 2
    r = linprog(c, A_ub, b_ub, A_eq, b_eq, bounds, method="karmarkar", presolve=False)
    assert r.status == INFEASIBLE and r.crossover == "", (r.message, r.stop_reason)
    lp = lp_arrays(c, A_ub, b_ub, A_eq, b_eq, bounds)
    ray = check_infeasible(lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, lp.lb, lp.ub, r.y_ub, r.y_eq)
    assert ray.passed, ray.detail


def test_unbounded_only_with_a_checked_ray():
    """min −x₁ with x₁ = x₂ ≥ 0 and x₃ = 1: HiGHS says unbounded; Karmarkar returns a feasible
    point and a ray that check_unbounded accepts."""
    c, A, b = np.array([-1.0, 0.0, 0.0]), np.array([[1.0, -1.0, 0.0], [0.0, 0.0, 1.0]]), \
        np.array([0.0, 1.0])
    assert _highs_status(c, A_eq=A, b_eq=b) == 3
    r = karmarkar(c, A, b)
    assert r.status == UNBOUNDED, r.stop_reason
    n = c.size
    cert = check_unbounded(c, None, r.x, r.ray, None, None, A, b, np.zeros(n),
                           np.full(n, np.inf))
    assert cert.passed, cert.detail


def test_no_ray_sought_is_numerical():
    """Without the auxiliary LPs an infeasibility claim has no proof: NUMERICAL, not INFEASIBLE."""
    r = karmarkar(np.ones(2), np.array([[1.0, 1.0]]), np.array([-1.0]), rays=False)
    assert r.status == NUMERICAL and "no ray" in r.stop_reason


def test_netlib_cut_below_its_optimum_is_infeasible():
    """afiro with the row cᵀx ≤ optimum − 1 (no point is that cheap): HiGHS and Karmarkar agree
    it is infeasible, Karmarkar's own ray (no simplex crossover) checked on the rows as posed."""
    from benchmarks._netlib import DATA, PUBLISHED
    from flexarm.pipeline.optim import read_lp

    kw, offset = read_lp(DATA / "afiro.mps")
    lp = lp_arrays(**kw)
    cut = PUBLISHED["afiro"] - offset - 1.0
    A_ub = sp.vstack([lp.A_ub, sp.csr_matrix(lp.c)]).tocsr()
    b_ub = np.append(lp.b_ub, cut)
    bounds = np.column_stack([lp.lb, lp.ub])
    assert _highs_status(lp.c, A_ub, b_ub, lp.A_eq, lp.b_eq, bounds) == 2
    r = linprog(lp.c, A_ub, b_ub, lp.A_eq, lp.b_eq, bounds, method="karmarkar")
    assert r.status == INFEASIBLE and r.crossover == "", (r.message, r.stop_reason)
    ray = check_infeasible(A_ub, b_ub, lp.A_eq, lp.b_eq, lp.lb, lp.ub, r.y_ub, r.y_eq)
    assert ray.passed, ray.detail
