"""Row/column scaling of LPs (pipeline.optim.scaling) and its use in lp.linprog: the factors are
exact powers of 2 that shrink the spread of badly scaled matrices, HiGHS's answer of the scaled
problem mapped back is HiGHS's answer of the original (certified there), and linprog with and
without scaling gives the same certified optimum as HiGHS on NETLIB problems and their
row-scaled forms, and certified rays on infeasible and unbounded badly scaled LPs."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize as so
import scipy.sparse as sp

from benchmarks._netlib import DATA, TARGET
from flexarm.pipeline.optim.certificate import certify_lp_status, check_optimal
from flexarm.pipeline.optim.lp import linprog, read_lp
from flexarm.pipeline.optim.scaling import scale_factors, scale_lp
from flexarm.pipeline.optim.standard_form import lp_arrays

from ._netlib_forms import equivalent_form


def badly_scaled(seed: int, m: int = 12, n: int = 20, decades: float = 6.0):
    """A feasible bounded LP whose rows and columns are multiplied by 10^u, u in ±decades/2."""
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(m, n)) * (rng.random((m, n)) < 0.5)
    A[np.arange(m), rng.integers(n, size=m)] = 1.0          # no empty row
    x0 = rng.uniform(0.5, 1.5, n)
    b = A @ x0 + rng.uniform(0.1, 1.0, m)
    r, s = 10.0 ** rng.uniform(-decades / 2, decades / 2, m), 10.0 ** rng.uniform(
        -decades / 2, decades / 2, n)
    A = r[:, None] * A * s[None, :]
    return lp_arrays(rng.normal(size=n) * s, A, r * b, None, None,
                     list(zip(np.zeros(n), 3.0 / s)))


def spread(A) -> float:
    v = np.abs(sp.csr_matrix(A).data)
    v = v[v > 0]
    return float(v.max() / v.min())


@pytest.mark.parametrize("seed", range(5))
def test_factors_are_powers_of_two_and_shrink_the_spread(seed):
    lp = badly_scaled(seed)
    scaled, sc = scale_lp(lp)
    for f in (sc.row, sc.col):
        assert np.all(np.log2(f) == np.round(np.log2(f)))
    # exact: every scaled entry is the original times its two factors, bit for bit
    A, As = lp.A_ub.toarray(), scaled.A_ub.toarray()
    assert np.array_equal(As, sc.row[:, None] * A * sc.col[None, :])
    assert np.array_equal(scaled.b_ub / sc.row, lp.b_ub)
    assert spread(lp.A_ub) > 1e5 and spread(scaled.A_ub) < 1e-3 * spread(lp.A_ub)
    # equilibrated: every column's largest entry within a factor √2 of 1, rows at most 2
    colmax, rowmax = np.abs(As).max(axis=0), np.abs(As).max(axis=1)
    assert np.all((colmax >= 2 ** -0.5) & (colmax <= 2 ** 0.5)) and np.all(rowmax <= 2.0)


def test_well_scaled_matrix_is_left_alone():
    A = sp.csr_matrix(np.array([[1.0, -1.0, 0.0], [0.0, 1.0, 1.0]]))
    assert scale_factors(A).identity
    lp = lp_arrays(np.ones(3), A, np.ones(2))
    assert scale_lp(lp)[0] is lp


def test_a_tiny_entry_is_no_reason_to_scale():
    """A Jacobian-like matrix with one round-off entry (1e-17): rows and columns balanced, so
    no scaling (geometric means would chase the entry with factors up to 2^25); a badly scaled
    one gets factors within 2^±20."""
    rng = np.random.default_rng(5)
    A = rng.uniform(0.1, 1.0, (6, 12))
    A[2, 3] = 1e-17
    assert scale_factors(sp.csr_matrix(A)).identity
    A[0] *= 1e12
    sc = scale_factors(sp.csr_matrix(A))
    assert not sc.identity and np.abs(np.log2(np.r_[sc.row, sc.col])).max() <= 20


def highs(lp):
    r = so.linprog(lp.c, lp.A_ub, lp.b_ub, lp.A_eq if lp.b_eq.size else None,
                   lp.b_eq if lp.b_eq.size else None, list(zip(lp.lb, lp.ub)), method="highs")
    assert r.status == 0
    return r


@pytest.mark.parametrize("seed", range(5))
def test_scaled_answer_maps_back_to_the_original(seed):
    """HiGHS on the scaled problem, x and duals mapped back: HiGHS's optimum of the original,
    certified on the original rows with the mapped duals."""
    lp = badly_scaled(seed)
    scaled, sc = scale_lp(lp)
    r, rs = highs(lp), highs(scaled)
    x = sc.x(rs.x)
    y_ub, _ = sc.duals(rs.ineqlin.marginals, np.zeros(0))
    assert lp.c @ x == pytest.approx(r.fun, rel=1e-9, abs=1e-12)
    cert = check_optimal(lp.c, x, lp.A_ub, lp.b_ub, None, None, lp.lb, lp.ub, y_ub, None,
                         float(lp.c @ x))
    assert cert.passed, cert.detail


@pytest.mark.parametrize("method", ["simplex", "karmarkar"])
@pytest.mark.parametrize("seed", range(4))
def test_linprog_scaled_and_unscaled_agree_with_highs(method, seed):
    lp = badly_scaled(seed)
    kw = dict(c=lp.c, A_ub=lp.A_ub, b_ub=lp.b_ub, bounds=list(zip(lp.lb, lp.ub)), method=method)
    ref = highs(lp).fun
    on, off = linprog(**kw), linprog(**kw, scale=False)
    assert on.status == 0, on.message
    assert on.extra.get("scaled") and not off.extra.get("scaled")
    assert on.fun == pytest.approx(ref, rel=1e-8, abs=1e-10)
    assert certify_lp_status("optimal", lp, on.x, on.y_ub, on.y_eq).passed
    if off.status == 0:                     # unscaled, the own methods may not get there
        assert off.fun == pytest.approx(on.fun, rel=1e-8, abs=1e-10)


@pytest.mark.parametrize("name", ["afiro", "sc50a", "adlittle", "blend", "kb2", "recipe",
                                  "share2b", "boeing2", "israel"])
@pytest.mark.parametrize("form", ["original", "scaled"])
def test_netlib_scaled_and_unscaled_give_the_same_certified_optimum(name, form):
    kw, off = read_lp(DATA / f"{name}.mps")
    if form != "original":
        kw, shift = equivalent_form(kw, form, seed=3)
        off += shift
    on, plain = linprog(**kw, method="simplex"), linprog(**kw, method="simplex", scale=False)
    for r in (on, plain):
        assert r.status == 0, r.message
        assert r.fun + off == pytest.approx(TARGET[name], rel=1e-6)
    assert on.fun == pytest.approx(plain.fun, rel=1e-9, abs=1e-9)


def test_infeasible_and_unbounded_badly_scaled_rays_are_certified():
    # x1 + x2 ≤ −1e-6·1e8 rows next to rows of size 1e-4: infeasible with x ≥ 0
    A = np.array([[1e8, 1e8], [1e-4, -2e-4]])
    r = linprog(np.ones(2), A, np.array([-1e2, 1e-4]))
    assert r.status_name == "infeasible" and r.extra.get("scaled")
    lp = lp_arrays(np.ones(2), A, np.array([-1e2, 1e-4]))
    assert certify_lp_status("infeasible", lp, r.x, r.y_ub, r.y_eq).passed
    # min −x1 with 1e8 x1 − 1e-4 x2 ≤ 1: x1 grows with x2 without bound
    A = np.array([[1e8, -1e-4]])
    r = linprog(np.array([-1.0, 0.0]), A, np.ones(1))
    assert r.status_name == "unbounded" and r.extra.get("scaled")
    lp = lp_arrays(np.array([-1.0, 0.0]), A, np.ones(1))
    assert certify_lp_status("unbounded", lp, r.x, ray=r.ray).passed
