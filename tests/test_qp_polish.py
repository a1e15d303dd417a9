"""The active-set polish of approximate QP solutions (pipeline.optim.qp.polish_active_set)."""

from __future__ import annotations

import numpy as np
import qpsolvers
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from flexarm.pipeline.optim.qp import box_rows, polish_active_set
from tests.test_qp_solver import _kkt_violation, _random_problem


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), n=st.integers(1, 8), k=st.integers(0, 16),
       n_eq=st.integers(0, 2))
def test_polishes_a_loose_osqp_solution_to_the_quadprog_optimum(seed, n, k, n_eq):
    """OSQP stopped at 1e-5 gives the active set; the polished point meets the KKT conditions to
    round-off and matches quadprog (an independent dual active-set code)."""
    n_eq = min(n_eq, n - 1)
    H, f, A, b, Aeq, beq, lb, ub = _random_problem(seed, n, k, n_eq)
    C, d, ne = box_rows(lb, ub, A, b, Aeq, beq)
    G, h = C[ne:], d[ne:]
    eq = {"A": Aeq, "b": beq} if n_eq else {}
    rough = qpsolvers.solve_problem(qpsolvers.Problem(H, f, G, h, **eq), solver="osqp",
                                    eps_abs=1e-5, eps_rel=1e-5, polishing=False, verbose=False)
    assume(rough.found)  # OSQP at loose tolerances may stop at its iteration limit (seed=116, n=1, k=8)
    z = np.concatenate([rough.y if n_eq else np.zeros(0), rough.z])
    ok, x, lam = polish_active_set(H, f, C, d, ne, rough.x, z, 1e-10)
    assert ok
    assert _kkt_violation(H, f, A, b, Aeq, beq, lb, ub, x, lam) < 1e-12
    ref = qpsolvers.solve_qp(H, f, G, h, Aeq if n_eq else None, beq if n_eq else None,
                             solver="quadprog")
    np.testing.assert_allclose(x, ref, rtol=0, atol=1e-10)


def test_polish_removes_the_error_of_a_loose_solution():
    H, f, A, b, _, _, lb, ub = _random_problem(7, 6, 10)
    C, d, _ = box_rows(lb, ub, A, b, np.zeros((0, 6)), np.zeros(0))
    rough = qpsolvers.solve_problem(qpsolvers.Problem(H, f, C, d), solver="osqp", eps_abs=1e-4,
                                    eps_rel=1e-4, polishing=False, verbose=False)
    ref = qpsolvers.solve_qp(H, f, C, d, solver="quadprog")
    ok, x, _ = polish_active_set(H, f, C, d, 0, rough.x, rough.z, 1e-10)
    assert ok and np.abs(rough.x - ref).max() > 1e-7
    np.testing.assert_allclose(x, ref, rtol=0, atol=1e-12)


def _box(c):
    """min ½‖x − c‖² s.t. x ≤ 1 (rows of box_rows for ub = 1): solution min(c, 1)."""
    n = len(c)
    C, d, _ = box_rows(np.full(n, -np.inf), np.ones(n), np.zeros((0, n)), np.zeros(0),
                       np.zeros((0, n)), np.zeros(0))
    return np.eye(n), -np.asarray(c, dtype=float), C, d


def test_weakly_active_row_missed_by_the_guess_is_added():
    """c₀ = 1 + 1e-9: the bound is active with multiplier 1e-9; a guess with z = 0 and slack
    1e-7 leaves it out, the unconstrained point breaks it, the correction adds it."""
    H, f, C, d = _box([1.0 + 1e-9, 0.3])
    ok, x, lam = polish_active_set(H, f, C, d, 0, np.array([1.0 - 1e-7, 0.3]), np.zeros(2), 1e-10)
    assert ok
    np.testing.assert_allclose(x, [1.0, 0.3], rtol=0, atol=1e-15)
    np.testing.assert_allclose(lam, [1e-9, 0.0], rtol=1e-6, atol=1e-18)


def test_wrongly_active_row_is_dropped():
    """c₀ = 0.5 is inside, but the guess says the bound is active (z = 0.5, slack 0): its
    multiplier comes out −0.5, the row is dropped and x = c."""
    H, f, C, d = _box([0.5, 0.3])
    ok, x, lam = polish_active_set(H, f, C, d, 0, np.array([1.0, 0.3]), np.array([0.5, 0.0]),
                                   1e-10)
    assert ok
    np.testing.assert_allclose(x, [0.5, 0.3], rtol=0, atol=1e-15)
    np.testing.assert_array_equal(lam, 0.0)


def test_dependent_or_too_many_rows_are_refused_unchanged():
    H, f = np.eye(2), -np.array([2.0, 2.0])
    x, z = np.array([1.0, 1.0]), np.array([1.0, 1.0, 1.0])
    C = np.array([[1.0, 1.0], [2.0, 2.0], [1.0, 0.0]])      # rows 0 and 1 are parallel
    ok, xp, lam = polish_active_set(H, f, C, np.array([2.0, 4.0, 1.0]), 0, x, z, 1e-10)
    assert not ok and xp is x and lam is z   # 3 flagged > n = 2: rows 0, 1 kept, dependent
    ok, xp, _ = polish_active_set(H, f, C[:2], np.array([2.0, 4.0]), 0, x, z[:2], 1e-10)
    assert not ok and xp is x                               # dependent working set
    assert np.linalg.matrix_rank(C[:2]) == 1


def test_more_flagged_rows_than_unknowns_keeps_the_most_confident():
    """A loose solution flags a spurious extra row (small multiplier, small slack) on top of a
    vertex: the n most confident rows start the working set and the polish still reaches the
    exact optimum (found by hypothesis: seed 8789, n 8, k 7, one equality)."""
    from tests.test_qp_solver import _random_problem as problem

    H, f, A, b, Aeq, beq, lb, ub = problem(8789, 8, 7, 1)
    C, d, ne = box_rows(lb, ub, A, b, Aeq, beq)
    G, h = C[ne:], d[ne:]
    rough = qpsolvers.solve_problem(qpsolvers.Problem(H, f, G, h, A=Aeq, b=beq), solver="osqp",
                                    eps_abs=1e-5, eps_rel=1e-5, polishing=False, verbose=False)
    z = np.concatenate([rough.y, rough.z])
    ref = qpsolvers.solve_qp(H, f, G, h, Aeq, beq, solver="quadprog")
    assert np.sum(z[ne:] > 0) + ne > 8  # the loose answer flags more rows than unknowns
    ok, x, _ = polish_active_set(H, f, C, d, ne, rough.x, z, 1e-10)
    assert ok
    np.testing.assert_allclose(x, ref, rtol=0, atol=1e-10)
