"""The least-absolute-residual LP of a rate problem, solved by the shared simplex (compiled).

    minimise  Σ_i |(J x − b)_i| + δ Σ_j |x_j − x_ref,j|
    s.t.      lower ≤ x ≤ upper,  A_ub x ≤ b_ub

with the absolute values split into non-negative parts: J x − r⁺ + r⁻ = b and
x − s⁺ + s⁻ = x_ref, r±, s± ≥ 0 (variables [x, r⁺, r⁻, s⁺, s⁻]). The δ term is used for
redundant J only (m < n; square and over-determined problems keep the smaller LP without s±):
δ = ``delta_rel``·max|J_ij| (``delta_rel`` when J = 0; ``delta_rel`` = 0 drops it) picks,
among the L1-optimal x, one close to x_ref, and is an exact penalty: as long as
δ < σ_min(J)/√n every exact solution of a consistent system stays optimal. The LP optimum is a
vertex: for redundant arms it moves as few joints (away from x_ref) as the task allows.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from ..optim.simplex import simplex_solve
from .arrays import first_bad_value, residual_and_violation


@njit(cache=True)
def least_absolute_arrays(J, b, lower, upper, A_ub, b_ub, x_ref, delta_rel):
    """The LP above as (c, A_ub, b_ub, A_eq, b_eq, lb, ub) over [x, r⁺, r⁻, s⁺, s⁻] (the form
    :func:`~pipeline.optim.simplex.simplex_solve` takes; any LP method can solve it)."""
    m, n = J.shape
    n_ref = n if (delta_rel > 0.0 and m < n) else 0
    nv = n + 2 * m + 2 * n_ref
    jmax = 0.0
    for i in range(m):
        for j in range(n):
            jmax = max(jmax, abs(J[i, j]))
    delta = delta_rel * jmax if jmax > 0.0 else delta_rel
    c = np.zeros(nv)
    c[n:n + 2 * m] = 1.0
    c[n + 2 * m:] = delta
    A_eq = np.zeros((m + n_ref, nv))
    b_eq = np.empty(m + n_ref)
    for i in range(m):
        A_eq[i, :n] = J[i]
        A_eq[i, n + i] = -1.0
        A_eq[i, n + m + i] = 1.0
        b_eq[i] = b[i]
    for j in range(n_ref):
        A_eq[m + j, j] = 1.0
        A_eq[m + j, n + 2 * m + j] = -1.0
        A_eq[m + j, n + 2 * m + n + j] = 1.0
        b_eq[m + j] = x_ref[j]
    k = A_ub.shape[0]
    G = np.zeros((k, nv))
    G[:, :n] = A_ub
    lb = np.zeros(nv)
    ub = np.full(nv, np.inf)
    lb[:n] = lower
    ub[:n] = upper
    return c, G, b_ub.copy(), A_eq, b_eq, lb, ub


@njit(cache=True)
def least_absolute_lp(J, b, lower, upper, A_ub, b_ub, x_ref, delta_rel, max_iter):
    """Solve the LP above. Shapes as in :class:`~pipeline.rates.arrays.ProblemArrays`.

    Returns: (status, x (n,), simplex iterations, stats), status from
    :mod:`pipeline.optim.simplex`, stats the :func:`~pipeline.rates.arrays.residual_and_violation`
    of x; status −c < 0 when the values are unusable (see
    :func:`~pipeline.rates.least_squares.least_squares_qp`).
    """
    m, n = J.shape
    bad = first_bad_value(J, b, lower, upper, A_ub, b_ub, x_ref)
    if bad:
        return -bad, np.zeros(n), 0, (0.0, 0.0, 0.0, 1.0)
    c, G, h, A_eq, b_eq, lb, ub = least_absolute_arrays(J, b, lower, upper, A_ub, b_ub, x_ref,
                                                        delta_rel)
    status, z, fun, it = simplex_solve(c, G, h, A_eq, b_eq, lb, ub, max_iter)
    x = z[:n].copy()
    return status, x, it, residual_and_violation(J, b, lower, upper, A_ub, b_ub, x)
