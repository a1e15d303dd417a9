"""Compiled KKT certificate of a QP answer: the measures of :mod:`.certificate`, inside numba.

:func:`.certificate.check_optimal` is the reference (Python, dense or sparse rows). The rate
solvers call the own QP thousands of times per run on robot-sized problems (n ≈ 6–7, a few
dozen rows), where a Python call would cost as much as the solve; :func:`kkt_residuals` computes
the same three numbers (primal residual, dual residual, gap: definitions and tolerances in
:mod:`.certificate`) in O(n² + rows·n) flops from the multipliers the active-set core returns.

Multipliers come in the stacked order of :func:`.qp.box_rows` — [equalities; finite bounds
(ub then lb per variable); A_ub rows] — with the core's sign convention
H x + f + Cᵀλ = 0, λ ≥ 0 on inequalities. In :mod:`.certificate`'s convention (scipy marginals)
that is y_eq = −λ_eq, y_ub = −λ_ub; the bound multipliers are not taken from λ but, as there,
from the reduced gradient d = g − A_ubᵀy_ub − A_eqᵀy_eq.

The tolerances are :data:`.certificate.TOL`, frozen into the compiled code at import (numba
treats module globals as constants; after a change of TOL delete this module's cache).
"""

from __future__ import annotations

import numpy as np
from numba import njit

from .certificate import TOL

_TOL_PRIMAL = float(TOL["primal"])
_TOL_DUAL = float(TOL["dual"])
_TOL_GAP = float(TOL["gap"])


@njit(cache=True)
def kkt_residuals(H, f, A_ub, b_ub, A_eq, b_eq, lb, ub, x, lam):
    """(primal_residual, dual_residual, gap) of x for min ½xᵀHx + fᵀx on the original rows.

    Args:
        H (n, n), f (n,); A_ub (p, n), b_ub (p,); A_eq (q, n), b_eq (q,); lb, ub (n,) ±inf for
            none: the problem as the user posed it (no proximal term). H of shape (0, 0): an
            LP (min fᵀx).
        x (n,): the answer. lam (q + nb + p,): multipliers in :func:`.qp.box_rows` order (nb =
            number of finite bounds; their entries are not used).

    Returns the measures of :func:`.certificate.check_optimal` (inf when x or λ is not finite).
    """
    n = x.shape[0]
    q = A_eq.shape[0]
    nb = 0
    for j in range(n):
        nb += (ub[j] < np.inf) + (lb[j] > -np.inf)
    g = f.copy()
    obj = 0.0
    for j in range(H.shape[0]):
        t = 0.0
        for k in range(n):
            t += H[j, k] * x[k]
        g[j] += t
        obj += 0.5 * x[j] * t
    for j in range(n):
        obj += f[j] * x[j]
    return kkt_measures(g, obj, A_ub, b_ub, A_eq, b_eq, lb, ub, x, lam[q + nb:], lam[:q])


@njit(cache=True)
def kkt_measures(g, objective, A_ub, b_ub, A_eq, b_eq, lb, ub, x, lam_ub, lam_eq):
    """The measures of :func:`.certificate.check_optimal` (same arguments, dense) with the
    multipliers in the core's sign: lam_ub = −y_ub (p,), lam_eq = −y_eq (q,)."""
    n = x.shape[0]
    q = A_eq.shape[0]
    p = A_ub.shape[0]
    primal = 0.0
    comp = 0.0
    finite = True      # the multipliers
    for j in range(n):
        if not np.isfinite(x[j]):
            return np.inf, np.inf, np.inf
    # rows: violations relative to 1 + (|A||x|)_i + |b_i|, complementarity |y_ub|·|slack|
    for i in range(q):
        s = -b_eq[i]
        size = 1.0 + abs(b_eq[i])
        for j in range(n):
            s += A_eq[i, j] * x[j]
            size += abs(A_eq[i, j] * x[j])
        primal = max(primal, abs(s) / size)
        finite = finite and np.isfinite(lam_eq[i])
    for i in range(p):
        li = lam_ub[i]
        s = -b_ub[i]
        size = 1.0 + abs(b_ub[i])
        for j in range(n):
            s += A_ub[i, j] * x[j]
            size += abs(A_ub[i, j] * x[j])
        primal = max(primal, s / size)
        comp += max(li, 0.0) * abs(s)
        finite = finite and np.isfinite(li)
    # columns: the reduced gradient d = g + A_eqᵀλ_eq + A_ubᵀλ_ub carried by the bounds,
    # relative to 1 + |g_j| + (|A|ᵀ|λ|)_j; wrong-sign λ_ub < 0 count by (|A_ub|ᵀλ⁻)_j
    dual = 0.0
    for j in range(n):
        xj = x[j]
        dj = g[j]
        finite = finite and np.isfinite(dj)
        size = 1.0 + abs(dj)
        wrong = 0.0
        for i in range(q):
            dj += lam_eq[i] * A_eq[i, j]
            size += abs(lam_eq[i] * A_eq[i, j])
        for i in range(p):
            li = lam_ub[i]
            dj += li * A_ub[i, j]
            size += abs(li * A_ub[i, j])
            if li < 0.0:
                wrong -= li * abs(A_ub[i, j])
        if lb[j] > -np.inf:
            primal = max(primal, (lb[j] - xj) / (1.0 + abs(xj) + abs(lb[j])))
        if ub[j] < np.inf:
            primal = max(primal, (xj - ub[j]) / (1.0 + abs(xj) + abs(ub[j])))
        if dj > 0.0:          # the lower bound's multiplier
            if lb[j] > -np.inf:
                comp += dj * abs(xj - lb[j])
            else:
                wrong += dj
        elif dj < 0.0:        # the upper bound's
            if ub[j] < np.inf:
                comp += -dj * abs(ub[j] - xj)
            else:
                wrong -= dj
        dual = max(dual, wrong / size)
    if not (finite and np.isfinite(dual)):
        return primal, np.inf, np.inf
    return primal, dual, comp / (1.0 + abs(objective))


@njit(cache=True)
def passes(primal, dual, gap):
    """True when the three measures are within :data:`.certificate.TOL` (NaN fails)."""
    return primal <= _TOL_PRIMAL and dual <= _TOL_DUAL and gap <= _TOL_GAP


# --------------------------------------------------------------------------- Python confirmation
def stacked_duals(lam: np.ndarray, n_eq: int, lb: np.ndarray, ub: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray]:
    """(y_ub, y_eq) of :mod:`.certificate` from multipliers λ in :func:`.qp.box_rows` order
    (y = −λ; the bound rows' entries are dropped, the certificate derives them)."""
    nb = int(np.isfinite(ub).sum() + np.isfinite(lb).sum())
    return -lam[n_eq + nb:], -lam[:n_eq]


def confirm(status: int, H, f, A_ub, b_ub, A_eq, b_eq, lb, ub, x, lam, ray=None):
    """The status a QP answer may keep after :mod:`.certificate`'s check on the original rows.

    OPTIMAL needs :func:`~.certificate.check_optimal` with the core's multipliers, INFEASIBLE
    its Farkas ray (:func:`~.certificate.check_infeasible`; crossed bounds lb_j > ub_j are
    their own proof); a failed check turns either into NUMERICAL. An answer without a claim
    (ITERATION_LIMIT, NUMERICAL) becomes UNBOUNDED when ``ray`` (n,), the step of one more
    proximal round from x, passes :func:`~.certificate.check_unbounded`.

    Returns (status, the Certificate that decided it).
    """
    from . import certificate as cert
    from .qp import INFEASIBLE, ITERATION_LIMIT, NOT_CONVEX, NUMERICAL, OPTIMAL, UNBOUNDED

    y_ub, y_eq = stacked_duals(lam, A_eq.shape[0], lb, ub)
    if status == NOT_CONVEX:
        return status, cert.Certificate("optimal", False, np.nan, np.nan, np.nan,
                                        "H + prox·I is not positive definite")
    if status == INFEASIBLE:
        crossed = np.flatnonzero(lb > ub)
        if crossed.size:
            return status, cert.Certificate("infeasible", True, np.inf, 0.0, -np.inf,
                                            f"lb > ub for x[{crossed[0]}]")
        c = cert.check_infeasible(A_ub, b_ub, A_eq, b_eq, lb, ub, y_ub, y_eq)
        return (status if c.passed else NUMERICAL), c
    g = H @ x + f
    c = cert.check_optimal(g, x, A_ub, b_ub, A_eq, b_eq, lb, ub, y_ub, y_eq,
                           0.5 * float(x @ H @ x) + float(f @ x))
    if status == OPTIMAL:
        return (status if c.passed else NUMERICAL), c
    if status in (ITERATION_LIMIT, NUMERICAL) and ray is not None:
        u = cert.check_unbounded(f, H, x, ray, A_ub, b_ub, A_eq, b_eq, lb, ub)
        if u.passed:
            return UNBOUNDED, u
    return status, c
