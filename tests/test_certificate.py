"""The certificate module (pipeline.optim.certificate) against HiGHS's duals, on perturbed answers
(which must fail), and on Farkas and unbounded rays of small LPs (bogus rays must fail)."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.optimize as so
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from flexarm.pipeline.optim.certificate import (TOL, certify_lp, certify_lp_status,
                                                check_infeasible, check_optimal, check_unbounded)
from flexarm.pipeline.optim.standard_form import lp_arrays


def random_lp(seed: int, n: int = 8, p: int = 6, q: int = 3):
    """A feasible, bounded LP (x0 strictly inside, boxed columns) with a unique-ish optimum."""
    rng = np.random.default_rng(seed)
    x0 = rng.uniform(0.5, 1.5, n)
    A_ub, A_eq = rng.normal(size=(p, n)), rng.normal(size=(q, n))
    b_ub, b_eq = A_ub @ x0 + rng.uniform(0.1, 1.0, p), A_eq @ x0
    lb = np.where(rng.random(n) < 0.2, -np.inf, 0.0)
    ub = np.where(rng.random(n) < 0.5, 3.0, np.inf)
    ub[np.isinf(lb)] = 3.0
    return lp_arrays(rng.normal(size=n), A_ub, b_ub, A_eq, b_eq, list(zip(lb, ub)))


def highs(lp):
    r = so.linprog(lp.c, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, list(zip(lp.lb, lp.ub)),
                   method="highs")
    assert r.status == 0
    return r


def check(lp, x, y_ub, y_eq):
    return check_optimal(lp.c, x, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, lp.lb, lp.ub, y_ub, y_eq,
                         float(lp.c @ x))


@pytest.mark.parametrize("seed", range(20))
def test_highs_answer_passes_and_perturbed_answers_fail(seed):
    lp = random_lp(seed)
    r = highs(lp)
    y_ub, y_eq = r.ineqlin.marginals, r.eqlin.marginals
    ok = check(lp, r.x, y_ub, y_eq)
    assert ok.passed, ok.detail
    assert ok.primal_residual <= 1e-9 and ok.gap <= 1e-9
    # duals recovered from the active set instead of HiGHS's: the same verdict
    assert certify_lp(lp, r.x).passed
    # x moved off the feasible set: the primal check fails
    bad_x = r.x + 1e-4 * np.sign(lp.A_eq[0].toarray().ravel())
    assert not check(lp, bad_x, y_ub, y_eq).passed
    # a feasible point that is not optimal: the middle of x* and another vertex
    other = other_vertex(lp)
    if lp.c @ other > lp.c @ r.x + 1e-6:
        assert not certify_lp(lp, 0.5 * (r.x + other)).passed
    # duals of the wrong sign or wrong size
    assert not check(lp, r.x, -y_ub - 1e-3, y_eq).passed
    assert not check(lp, r.x, y_ub, y_eq + 1e-3).passed


def other_vertex(lp):
    """The feasible vertex HiGHS finds for the cost −c inside the box [−5, 5]ⁿ."""
    box = list(zip(np.maximum(lp.lb, -5.0), np.minimum(lp.ub, 5.0)))
    return so.linprog(-lp.c, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, box, method="highs").x


def test_farkas_rays():
    # x ≤ −1 with x ≥ 0: y_ub = −1 proves it; 0 and +1 do not
    A, b, lb, ub = np.array([[1.0]]), np.array([-1.0]), np.zeros(1), np.full(1, np.inf)
    assert check_infeasible(A, b, None, None, lb, ub, [-1.0], None).passed
    assert check_infeasible(A, b, None, None, lb, ub, [-7.5], None).passed   # any scale
    assert not check_infeasible(A, b, None, None, lb, ub, [0.0], None).passed
    assert not check_infeasible(A, b, None, None, lb, ub, [1.0], None).passed
    # x1 + x2 = 1 and x1 + x2 = 2 (x free): y_eq = (−1, 1) proves it, (1, 1) does not
    Aeq, beq = np.array([[1.0, 1.0], [1.0, 1.0]]), np.array([1.0, 2.0])
    free = np.full(2, -np.inf), np.full(2, np.inf)
    assert check_infeasible(None, None, Aeq, beq, *free, None, [-1.0, 1.0]).passed
    assert not check_infeasible(None, None, Aeq, beq, *free, None, [1.0, 1.0]).passed
    # a ray that needs a bound the column does not have fails: x1 − x2 = −1, x ≥ 0 is feasible
    assert not check_infeasible(None, None, np.array([[1.0, -1.0]]), np.array([-1.0]),
                                np.zeros(2), np.full(2, np.inf), None, [1.0]).passed
    # an empty bound interval is its own proof
    assert check_infeasible(None, None, None, None, np.array([2.0]), np.array([1.0]),
                            None, None).passed


def test_unbounded_rays():
    # min −x1, x1 − x2 ≤ 1, x ≥ 0: x = 0 with r = (1, 1) proves it
    c, A, b = np.array([-1.0, 0.0]), np.array([[1.0, -1.0]]), np.array([1.0])
    lb, ub, x = np.zeros(2), np.full(2, np.inf), np.zeros(2)
    assert check_unbounded(c, None, x, [1.0, 1.0], A, b, None, None, lb, ub).passed
    assert not check_unbounded(c, None, x, [1.0, 0.0], A, b, None, None, lb, ub).passed  # A r > 0
    assert not check_unbounded(c, None, x, [0.0, 1.0], A, b, None, None, lb, ub).passed  # cᵀr = 0
    assert not check_unbounded(c, None, x, [-1.0, -1.0], A, b, None, None, lb, ub).passed
    assert not check_unbounded(c, None, [5.0, 0.0], [1.0, 1.0], A, b, None, None, lb,
                               ub).passed                                              # x infeasible


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(2, 10), p=st.integers(0, 8),
       q=st.integers(0, 4), eps=st.floats(1e-5, 1e-2))
def test_property_highs_certified_and_shifted_objective_fails(seed, n, p, q, eps):
    """Every HiGHS optimum with its marginals is certified; for a cost tilted so that another
    feasible vertex is strictly better (by ε relative), the same x is not."""
    q = min(q, n - 1)
    lp = random_lp(seed, n, p, q)
    r = so.linprog(lp.c, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, list(zip(lp.lb, lp.ub)),
                   method="highs")
    assume(r.status == 0)   # few rows and unbounded columns: an unbounded LP now and then
    cert = certify_lp_status("optimal", lp, r.x, r.ineqlin.marginals, r.eqlin.marginals)
    assert cert.passed, cert.detail
    other = other_vertex(lp)
    d = other - r.x
    assume(np.abs(d).max() > 1e-3)   # another vertex to compare with
    t = (1.0 + eps) * float(lp.c @ d) / float(d @ d) + eps * (1.0 + np.abs(lp.c).max())
    tilted = lp_arrays(lp.c - t * d, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq,
                       list(zip(lp.lb, lp.ub)))
    assert tilted.c @ other < tilted.c @ r.x - TOL["gap"] * (1 + abs(tilted.c @ r.x))
    assert not certify_lp(tilted, r.x).passed


def stiff_l1_lp(n: int = 12, k: float = 3e10):
    """The constrained stage's L1 step LP on a chain of n springs of stiffness k (N/m; the
    T3R3 step matrices reach 3·10¹⁰): min Σ(r⁺ + r⁻) s.t. K u − r⁺ + r⁻ = f, −u_n ≤ 8·10⁻⁴
    (a stop at half the free tip deflection), u free, r± ≥ 0 — rows of size 10¹⁰ next to
    rows of size 1."""
    K = k * (2 * np.eye(n) - np.eye(n, k=1) - np.eye(n, k=-1))
    K[-1, -1] = k
    f = np.zeros(n)
    f[-1] = -1.6e-3 * k / n            # free tip deflection −1.6 mm
    I = np.eye(n)
    G = np.zeros((1, 3 * n))
    G[0, n - 1] = -1.0
    bounds = [(None, None)] * n + [(0, None)] * (2 * n)
    return lp_arrays(np.r_[np.zeros(n), np.ones(2 * n)], G, [8e-4], np.hstack([K, -I, I]), f,
                     bounds)


def scaled_rows(lp, seed: int):
    """The same LP with every row multiplied by a random 10^u, u in [−4, 4], and the factors
    (p,), (q,) (the duals of the scaled rows are y / factor)."""
    rng = np.random.default_rng(seed)
    s_ub, s_eq = 10.0 ** rng.uniform(-4, 4, lp.b_ub.size), 10.0 ** rng.uniform(-4, 4,
                                                                               lp.b_eq.size)
    return lp_arrays(lp.c, np.diag(s_ub) @ lp.A_ub.toarray(), s_ub * lp.b_ub,
                     np.diag(s_eq) @ lp.A_eq.toarray(), s_eq * lp.b_eq,
                     list(zip(lp.lb, lp.ub))), s_ub, s_eq


def test_badly_scaled_lp_right_answer_passes_wrong_answers_fail():
    """Backward-error measures: HiGHS's answer of the stiff L1 LP is certified (the old
    1 + ‖g‖∞ scaling of the dual residual called it 1.5e-4 off); a displacement off by 10⁻⁹ m
    (a residual of 30 N in a row of size 3·10⁷) or a dual off by 10⁻³ on the unit rows is not;
    and the verdicts are the same when the rows are scaled by 10^±4 (duals with them)."""
    lp = stiff_l1_lp()
    r = highs(lp)
    n = lp.c.size // 3
    y_ub, y_eq = r.ineqlin.marginals, r.eqlin.marginals
    assert abs(r.x[n - 1] + 8e-4) < 1e-12 and np.abs(lp.A_eq.toarray()).max() >= 3e10
    bad_x = r.x.copy()
    bad_x[n // 2] += 1e-9
    bad_y = y_eq.copy()
    bad_y[n - 1] += 1e-3
    answers = {"right": (r.x, y_ub, y_eq), "x off": (bad_x, y_ub, y_eq),
               "y off": (r.x, y_ub, bad_y), "y sign": (r.x, y_ub + 1e-3 + 2 * abs(y_ub), y_eq)}
    expect = {"right": True, "x off": False, "y off": False, "y sign": False}
    for seed in (None, 1, 2, 3):
        form, s_ub, s_eq = (lp, np.ones(1), np.ones(n)) if seed is None else scaled_rows(lp, seed)
        for name, (x, yu, ye) in answers.items():
            c = check(form, x, yu / s_ub, ye / s_eq)
            assert c.passed == expect[name], (seed, name, c)
    # HiGHS on a scaled form gives the same certified optimum
    form, *_ = scaled_rows(lp, 4)
    r4 = highs(form)
    assert check(form, r4.x, r4.ineqlin.marginals, r4.eqlin.marginals).passed
    assert certify_lp(lp, r4.x).passed and abs(r4.fun - r.fun) <= 1e-9 * abs(r.fun)


@pytest.mark.parametrize("seed", range(6))
def test_compiled_and_numpy_measures_agree(seed):
    """check_optimal's two implementations (the compiled dense kernel for small problems,
    vectorised numpy for sparse/large ones) give the same measures and verdicts — on HiGHS's
    answers, perturbed ones, wrong-sign duals, a badly scaled LP, sparse and dense input."""
    lp = random_lp(seed) if seed < 5 else stiff_l1_lp()
    r = highs(lp)
    rng = np.random.default_rng(seed)
    trials = [(r.x, r.ineqlin.marginals, r.eqlin.marginals),
              (r.x + 1e-5 * rng.normal(size=r.x.size), r.ineqlin.marginals,
               r.eqlin.marginals * (1 + 0.1 * rng.normal(size=r.eqlin.marginals.size))),
              (r.x, -r.ineqlin.marginals + 0.01, r.eqlin.marginals),
              (np.full(r.x.size, np.nan), r.ineqlin.marginals, r.eqlin.marginals),
              (r.x, np.full(r.ineqlin.marginals.size, np.inf), r.eqlin.marginals)]
    for x, yu, ye in trials:
        got = [check_optimal(lp.c, x, A_ub, lp.b_ub, A_eq, lp.b_eq, lp.lb, lp.ub, yu, ye,
                             float(lp.c @ x), compiled=comp)
               for comp in (True, False) for A_ub, A_eq in ((lp.A_ub, lp.A_eq),
                                                            (lp.A_ub.toarray(), lp.A_eq.toarray()))]
        for c in got[1:]:
            assert c.passed == got[0].passed and c.detail == got[0].detail
            np.testing.assert_allclose([c.primal_residual, c.dual_residual, c.gap],
                                       [got[0].primal_residual, got[0].dual_residual,
                                        got[0].gap], rtol=1e-9, atol=1e-15)
