"""The shared two-phase simplex (pipeline.optim.simplex) against closed forms and HiGHS."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from numba import njit
from scipy.optimize import linprog as highs_linprog

from flexarm.pipeline.optim.simplex import (INFEASIBLE, ITERATION_LIMIT, OPTIMAL, UNBOUNDED, linprog,
                                    simplex_solve)

HIGHS_STATUS = {0: OPTIMAL, 2: INFEASIBLE, 3: UNBOUNDED}


def highs(c, A_ub=None, b_ub=None, A_eq=None, b_eq=None, lb=None, ub=None):
    n = len(c)
    lb = np.zeros(n) if lb is None else lb
    ub = np.full(n, np.inf) if ub is None else ub
    return highs_linprog(c, A_ub, b_ub, A_eq, b_eq, bounds=list(zip(lb, ub)), method="highs")


def test_closed_form_vertex():
    # max 3x + 2y s.t. x + y ≤ 4, x + 3y ≤ 6, x ≤ 3: optimum (3, 1), value 11
    r = linprog([-3, -2], [[1, 1], [1, 3]], [4, 6], ub=[3, np.inf])
    assert r.status == OPTIMAL and r.status_name == "optimal"
    np.testing.assert_allclose(r.x, [3, 1], atol=1e-12)
    assert r.fun == pytest.approx(-11, abs=1e-12)


def test_equality_free_and_bounded_variables():
    # min x1 - x2 with x1 free, -1 ≤ x2 ≤ 2, x1 + x2 = 1, x1 ≥ -5 via a row: x1 = -1, x2 = 2
    r = linprog([1, -1], [[-1, 0]], [5], [[1, 1]], [1], lb=[-np.inf, -1], ub=[np.inf, 2])
    assert r.status == OPTIMAL
    np.testing.assert_allclose(r.x, [-1, 2], atol=1e-12)
    assert r.fun == pytest.approx(-3)


def test_statuses():
    assert linprog([1], [[1]], [-1]).status == INFEASIBLE               # x ≤ -1, x ≥ 0
    assert linprog([-1], [[-1]], [0]).status == UNBOUNDED               # max x, x ≥ 0
    assert linprog([0, 0], lb=[1, 0], ub=[0, 1]).status == INFEASIBLE   # lb > ub
    assert linprog([1, 1], A_eq=[[1, 1], [1, 1]], b_eq=[1, 2]).status == INFEASIBLE
    r = linprog([-1, -1, -1], [[1, 2, 1], [2, 1, 1], [1, 1, 3]], [4, 4, 5], max_iter=1)
    assert r.status == ITERATION_LIMIT and r.status_name == "iteration_limit"


def test_beale_cycling_example():
    # Beale's classic example cycles with the textbook rule; optimum -1/20... value −0.05
    c = np.array([-0.75, 150, -0.02, 6])
    A = np.array([[0.25, -60, -0.04, 9], [0.5, -90, -0.02, 3], [0, 0, 1, 0]])
    b = np.array([0, 0, 1])
    r = linprog(c, A, b)
    ref = highs(c, A, b)
    assert r.status == OPTIMAL
    assert r.fun == pytest.approx(ref.fun, abs=1e-12)
    assert r.fun == pytest.approx(-0.05, abs=1e-12)


def test_redundant_equalities():
    # duplicated equality row: the artificial stays basic at zero
    r = linprog([1, 2], A_eq=[[1, 1], [2, 2]], b_eq=[1, 2])
    assert r.status == OPTIMAL
    np.testing.assert_allclose(r.x, [1, 0], atol=1e-12)


def test_callable_from_njit():
    @njit
    def solve_tiny(k):
        c = np.array([-1.0, -1.0])
        A = np.array([[1.0, 2.0], [3.0, 1.0]])
        b = np.array([4.0, k])
        s, x, f, it = simplex_solve(c, A, b, np.zeros((0, 2)), np.zeros(0), np.zeros(2),
                                    np.full(2, np.inf), 0)
        return s, f

    s, f = solve_tiny(6.0)
    ref = highs([-1, -1], [[1, 2], [3, 1]], [4, 6])
    assert s == OPTIMAL and f == pytest.approx(ref.fun, abs=1e-12)


def test_bad_input_raises():
    with pytest.raises(ValueError):
        linprog([1, 2], [[1, 2, 3]], [1])
    with pytest.raises(ValueError):
        linprog([np.nan])


@st.composite
def random_lp(draw, medium: bool = False):
    """A random LP; ``medium``: 20–60 columns, 20–80 sparse rows (Devex pricing, refactorizations)."""
    n = draw(st.integers(20, 60) if medium else st.integers(1, 8))
    p = draw(st.integers(20, 80) if medium else st.integers(0, 12))
    q = draw(st.integers(0, min(n, 10 if medium else 4)))
    seed = draw(st.integers(0, 2**32 - 1))
    kind = draw(st.sampled_from(["feasible", "feasible", "infeasible", "unbounded", "degenerate"]))
    rng = np.random.default_rng(seed)
    A = rng.normal(size=(p, n))
    Aeq = rng.normal(size=(q, n))
    if medium:   # sparse rows, as in NETLIB
        A *= rng.random(size=A.shape) < 0.15
        Aeq *= rng.random(size=Aeq.shape) < 0.3
    lb = np.where(rng.random(n) < 0.3, -np.inf, rng.normal(size=n) - 1)
    ub = np.where(rng.random(n) < 0.3, np.inf, np.where(np.isinf(lb), rng.normal(size=n),
                                                      lb + 3 * rng.random(n)))
    x0 = np.clip(rng.normal(size=n), np.where(np.isinf(lb), -5, lb), np.where(np.isinf(ub), 5, ub))
    b = A @ x0 + rng.random(p)            # x0 is feasible
    beq = Aeq @ x0
    c = rng.normal(size=n)
    if kind == "degenerate":
        A, c = np.round(A), np.round(c)
        b = A @ np.round(x0) * 0 + np.abs(np.round(b))  # many ties
        x0 = None
    if kind == "infeasible" and n >= 1:
        row = rng.normal(size=n)
        A = np.vstack([A, row, -row])
        b = np.concatenate([b, [row @ np.nan_to_num(x0) - 1.0], [-(row @ np.nan_to_num(x0)) - 1.0]])
    if kind == "unbounded":
        lb, ub = np.full(n, -np.inf), np.full(n, np.inf)
        A, b, Aeq, beq = A[:0], b[:0], Aeq[:0], beq[:0]
        c[0] = c[0] if c[0] != 0 else 1.0
    return c, A, b, Aeq, beq, lb, ub


def _none(A, b):
    return (A, b) if A.shape[0] else (None, None)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_lp())
def test_random_lps_against_highs(lp):
    check_against_highs(lp)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_lp(medium=True))
def test_random_medium_lps_against_highs(lp):
    check_against_highs(lp)


def check_against_highs(lp):
    c, A, b, Aeq, beq, lb, ub = lp
    A_, b_ = _none(A, b)
    Aeq_, beq_ = _none(Aeq, beq)
    mine = linprog(c, A_, b_, Aeq_, beq_, lb, ub)
    ref = highs(c, A_, b_, Aeq_, beq_, lb, ub)
    want = HIGHS_STATUS.get(ref.status)
    if ref.status == 2 and mine.status == UNBOUNDED:
        # HiGHS's presolve may report "infeasible or unbounded" as infeasible: check feasibility
        feas = highs(np.zeros_like(c), A_, b_, Aeq_, beq_, lb, ub)
        want = UNBOUNDED if feas.status == 0 else INFEASIBLE
    assert mine.status == want, (mine, ref.message)
    if want == OPTIMAL:
        assert mine.fun == pytest.approx(ref.fun, rel=1e-8, abs=1e-8)
        x = mine.x
        assert np.all(x >= lb - 1e-9) and np.all(x <= ub + 1e-9)
        if A_ is not None:
            assert np.all(A @ x <= b + 1e-8)
        if Aeq_ is not None:
            np.testing.assert_allclose(Aeq @ x, beq, atol=1e-8)


def test_the_stacked_plate_lp_is_certified_optimal():
    """Table 3.5's stacked plate LP (1056 variables): it ended 'not certified' (dual residual
    2.4e-6) when the simplex equilibrated it a second time inside and applied its reduced-cost
    tolerance to the scaled problem (lp.linprog's scaling is the only one now)."""
    from flexarm.pipeline.optim import linprog
    from flexarm.pipeline.rates.stacked import plate_side_blocks, stacked_velocity_lp

    lp = stacked_velocity_lp(*plate_side_blocks(4))
    res = linprog(**lp, method="simplex")
    ref = linprog(**lp, method="highs")
    assert res.status_name == "optimal", res.message
    assert max(res.primal_residual, res.dual_residual, res.gap) <= 1e-7
    assert res.fun == pytest.approx(ref.fun, rel=1e-8)
