"""The regularised least-squares QP of a rate problem, and its compiled solve with the own QP.

Objective (SI units of the rates):  ‖J x − b‖² + ε ‖x − x_k‖², with the proximal centre
x_0 = x_ref and x_k ← the previous solution for up to ``max_outer`` rounds (proximal-point
iterations). ε = ``eps_rel`` · trace(JᵀJ)/n (ε = ``eps_rel`` when J = 0) keeps every
subproblem strictly convex even where J loses rank (redundant arms, singular configurations).
The rounds drive the solution to a minimiser of the *unregularised* residual under the
constraints: for a square non-singular J each round shrinks the error by ε/(σ_min² + ε); for an
unconstrained redundant J the null-space part stays that of x_ref, so the result is the exact
solution closest to x_ref (x_ref = 0: the minimum-norm solution).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..optim.qp import qp_solve_certified
from .arrays import first_bad_value, residual_and_violation


@njit(cache=True)
def normal_equations(J, b, eps_rel):
    """(JᵀJ (n, n), −Jᵀb (n,), ε) of the least-squares objective ½‖J x − b‖² (halved)."""
    m, n = J.shape
    H = np.zeros((n, n))
    f = np.zeros(n)
    for k in range(m):
        for i in range(n):
            jki = J[k, i]
            f[i] -= jki * b[k]
            for j in range(n):
                H[i, j] += jki * J[k, j]
    tr = 0.0
    for i in range(n):
        tr += H[i, i]
    eps = eps_rel * tr / n if tr > 0.0 else eps_rel
    return H, f, eps


@njit(cache=True)
def least_squares_qp(J, b, lower, upper, A_ub, b_ub, x_ref, eps_rel, max_outer, tol):
    """Solve the regularised least-squares QP with the own dual active-set solver.

    Args: J (m, n), b (m,), lower/upper (n,), A_ub (k, n), b_ub (k,), x_ref (n,); eps_rel,
        max_outer: see the module docstring; tol: relative feasibility tolerance.
    Returns: (status, x (n,), active-set iterations, stats, certificate) with status from
    :mod:`pipeline.optim.qp` — OPTIMAL only when the KKT certificate of the *unregularised*
    problem min ½‖J x − b‖² under the bounds and rows passes
    (:func:`~pipeline.optim.qp.qp_solve_certified`), ITERATION_LIMIT when the rounds run out
    before it does —, stats the :func:`~pipeline.rates.arrays.residual_and_violation` of x and
    certificate (primal_residual, dual_residual, gap, polished); status −c < 0 when the values
    are unusable (c from :func:`~pipeline.rates.arrays.first_bad_value`; nothing solved).
    """
    n = J.shape[1]
    bad = first_bad_value(J, b, lower, upper, A_ub, b_ub, x_ref)
    if bad:
        return -bad, np.zeros(n), 0, (0.0, 0.0, 0.0, 1.0), (np.nan, np.nan, np.nan, False)
    H, f, eps = normal_equations(J, b, eps_rel)
    A_eq = np.zeros((0, n))
    status, x, _, it, primal, dual, gap, polished = qp_solve_certified(
        H, f, A_ub, b_ub, A_eq, np.zeros(0), lower, upper, eps, max_outer, np.int64(0), tol,
        x_ref)   # max_iter an int64 value: a literal 0 would compile a second copy
    for i in range(n):   # the active set meets bounds to ``tol``; return them exactly
        x[i] = min(max(x[i], lower[i]), upper[i])
    return (status, x, it, residual_and_violation(J, b, lower, upper, A_ub, b_ub, x),
            (primal, dual, gap, polished))
