"""Two-phase revised simplex for small and medium dense LPs (shared by IK, rate and LP solvers).

Problem: minimise cᵀx subject to A_ub x ≤ b_ub, A_eq x = b_eq, lb ≤ x ≤ ub (lb may be −inf, ub
+inf). Inequality rows get slack columns s ≥ 0; every variable is handled directly with its bounds
(bounded-variable simplex: a nonbasic variable sits at a finite bound, or at 0 when free; a move
that reaches the entering variable's other bound flips it without a basis change). Phase 1
starts from the slack/artificial basis and minimises the sum of the artificials; phase 2 fixes
the artificials at 0 (bounds [0, 0]) and minimises cᵀx.

The basis inverse is kept explicitly (dense, product-form row updates) and recomputed from the
basis columns every ``_REFACTOR`` pivots. Pricing is Dantzig's (largest scaled reduced cost) with
a Harris two-pass ratio test; after a run of degenerate pivots the rule switches to Bland's
(smallest index) until the objective moves again, which prevents cycling.

:func:`simplex_solve` is the compiled core (callable from other ``@njit`` code);
:func:`linprog` is the checked Python entry point returning an :class:`LPResult`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from .common import SolverStatus

OPTIMAL, ITERATION_LIMIT, INFEASIBLE, UNBOUNDED = 0, 1, 2, 3
STATUS_NAMES = ("optimal", "iteration_limit", "infeasible", "unbounded")

_TOL_FEAS = 1e-9      # primal feasibility (absolute; Harris ratio test)
_TOL_OPT = 1e-9       # dual feasibility (reduced costs)
_TOL_PIV = 1e-9       # smallest acceptable pivot |α_r|
_REFACTOR = 50        # pivots between explicit recomputations of B⁻¹ and x_B
_DEGENERATE_SWITCH = 30  # consecutive degenerate pivots before Bland's rule


@dataclass
class LPResult(SolverStatus, names=STATUS_NAMES):
    """Outcome of :func:`linprog` (``status_name`` and ``success`` from :class:`SolverStatus`).

    Attributes:
        x: (n,) the solution (the last iterate when not optimal).
        fun: cᵀx.
        status: OPTIMAL, ITERATION_LIMIT, INFEASIBLE or UNBOUNDED.
        iterations: simplex pivots and bound flips of both phases.
    """

    x: np.ndarray
    fun: float
    status: int
    iterations: int


@njit(cache=True)
def _refactor(AT, basis, Binv, x, b):
    """Recompute B⁻¹ from the basis columns and x_B = B⁻¹(b − N x_N) (AT is Aᵀ, (ntot, m))."""
    m = AT.shape[1]
    B = np.empty((m, m))
    for k in range(m):
        B[:, k] = AT[basis[k]]
    Binv[:, :] = np.linalg.inv(B)
    _basic_values(AT, basis, Binv, x, b)


@njit(cache=True)
def _basic_values(AT, basis, Binv, x, b):
    """x_B = B⁻¹(b − N x_N) with the current B⁻¹."""
    m = AT.shape[1]
    r = b.copy()
    for j in range(AT.shape[0]):
        if x[j] != 0.0:
            r -= AT[j] * x[j]
    for k in range(m):
        r += AT[basis[k]] * x[basis[k]]
    xb = Binv @ r
    for k in range(m):
        x[basis[k]] = xb[k]


@njit(cache=True)
def _phase(AT, b, cost, lo, hi, basis, is_basic, Binv, x, max_iter, it0):
    """Run simplex iterations on min costᵀx, A x = b, lo ≤ x ≤ hi from a feasible basis.

    AT is Aᵀ (ntot, m) so that columns of A are contiguous rows. Returns (status, iterations
    so far) with status OPTIMAL, UNBOUNDED or ITERATION_LIMIT.
    """
    ntot, m = AT.shape
    it = it0
    since_refactor = 0
    degenerate_run = 0
    bland = False
    alpha = np.empty(m)
    y = np.empty(m)
    while True:
        if it >= max_iter:
            return ITERATION_LIMIT, it
        if since_refactor >= _REFACTOR:
            _refactor(AT, basis, Binv, x, b)
            since_refactor = 0
        y[:] = 0.0
        for k in range(m):
            ck = cost[basis[k]]
            if ck != 0.0:
                for i in range(m):
                    y[i] += ck * Binv[k, i]
        # ---- pricing
        enter = -1
        best = 0.0
        direction = 0
        for j in range(ntot):
            if is_basic[j] or lo[j] == hi[j]:
                continue
            d = cost[j]
            for i in range(m):
                d -= AT[j, i] * y[i]
            at_lo = x[j] <= lo[j]
            at_hi = x[j] >= hi[j]
            dj = 0
            if d < -_TOL_OPT and not at_hi:
                dj = 1
            elif d > _TOL_OPT and not at_lo:
                dj = -1
            if dj == 0:
                continue
            if bland:
                enter = j
                direction = dj
                break
            score = abs(d)
            if score > best:
                best = score
                enter = j
                direction = dj
        if enter < 0:
            return OPTIMAL, it
        for k in range(m):
            acc = 0.0
            for i in range(m):
                acc += Binv[k, i] * AT[enter, i]
            alpha[k] = acc
        # ---- ratio test (Harris two-pass; basic x_k moves by -direction*alpha_k per unit step)
        t_max = np.inf
        for k in range(m):
            delta = -direction * alpha[k]
            v = basis[k]
            if delta < -_TOL_PIV and lo[v] > -np.inf:
                t = (x[v] - lo[v] + _TOL_FEAS) / -delta
                if t < t_max:
                    t_max = t
            elif delta > _TOL_PIV and hi[v] < np.inf:
                t = (hi[v] - x[v] + _TOL_FEAS) / delta
                if t < t_max:
                    t_max = t
        flip = hi[enter] - lo[enter]
        leave = -1
        t_step = np.inf
        if t_max < np.inf:
            best_piv = 0.0
            for k in range(m):
                delta = -direction * alpha[k]
                v = basis[k]
                t = np.inf
                if delta < -_TOL_PIV and lo[v] > -np.inf:
                    t = (x[v] - lo[v]) / -delta
                elif delta > _TOL_PIV and hi[v] < np.inf:
                    t = (hi[v] - x[v]) / delta
                if t <= t_max:
                    if bland:
                        if leave < 0 or v < basis[leave]:
                            leave = k
                            t_step = t
                    elif abs(delta) > best_piv:
                        best_piv = abs(delta)
                        leave = k
                        t_step = t
            if t_step < 0.0:
                t_step = 0.0
        if flip <= t_step:
            # bound flip of the entering variable, no basis change
            t_step = flip
            leave = -1
        if t_step == np.inf:
            return UNBOUNDED, it
        # ---- update primal values
        if t_step != 0.0:
            for k in range(m):
                x[basis[k]] -= direction * t_step * alpha[k]
            degenerate_run = 0
            bland = False
        else:
            degenerate_run += 1
            if degenerate_run > _DEGENERATE_SWITCH:
                bland = True
        if leave < 0:
            x[enter] = hi[enter] if direction > 0 else lo[enter]
        else:
            x[enter] += direction * t_step
            v = basis[leave]
            # the leaving variable lands exactly on the bound it reached
            if -direction * alpha[leave] < 0.0:
                x[v] = lo[v]
            else:
                x[v] = hi[v]
            is_basic[v] = False
            is_basic[enter] = True
            basis[leave] = enter
            piv = alpha[leave]
            for i in range(m):
                Binv[leave, i] /= piv
            for k in range(m):
                ak = alpha[k]
                if k != leave and ak != 0.0:
                    for i in range(m):
                        Binv[k, i] -= ak * Binv[leave, i]
            since_refactor += 1
        it += 1


@njit(cache=True)
def simplex_solve(c, A_ub, b_ub, A_eq, b_eq, lb, ub, max_iter):
    """Compiled two-phase simplex: min cᵀx s.t. A_ub x ≤ b_ub, A_eq x = b_eq, lb ≤ x ≤ ub.

    Args:
        c: (n,) costs. A_ub: (p, n), b_ub: (p,); A_eq: (q, n), b_eq: (q,) — use empty (0, n)
            and (0,) arrays for absent blocks. lb, ub: (n,) bounds, ±np.inf allowed.
        max_iter: pivot limit for both phases together (≤ 0: automatic, 50·(rows + n) + 1000).

    Returns:
        (status, x (n,), cᵀx, iterations).
    """
    n = c.shape[0]
    p = A_ub.shape[0]
    q = A_eq.shape[0]
    m = p + q
    if max_iter <= 0:
        max_iter = 50 * (m + n) + 1000
    for j in range(n):
        if lb[j] > ub[j] or lb[j] == np.inf or ub[j] == -np.inf:
            return INFEASIBLE, np.zeros(n), 0.0, 0
    ntot = n + p + m  # structurals, slacks, artificials
    A = np.zeros((m, ntot))
    b = np.empty(m)
    A[:p, :n] = A_ub
    A[p:, :n] = A_eq
    b[:p] = b_ub
    b[p:] = b_eq
    lo = np.empty(ntot)
    hi = np.empty(ntot)
    x = np.zeros(ntot)
    lo[:n] = lb
    hi[:n] = ub
    for j in range(n):
        if lb[j] > -np.inf:
            x[j] = lb[j]
        elif ub[j] < np.inf:
            x[j] = ub[j]
    for i in range(p):
        A[i, n + i] = 1.0
        lo[n + i] = 0.0
        hi[n + i] = np.inf
    r = b - np.ascontiguousarray(A[:, :n]) @ x[:n]
    basis = np.empty(m, dtype=np.int64)
    is_basic = np.zeros(ntot, dtype=np.bool_)
    phase1_cost = np.zeros(ntot)
    Binv = np.eye(m)
    for i in range(m):
        a = n + p + i
        lo[a] = 0.0
        if i < p and r[i] >= 0.0:
            # the slack is a feasible basic variable; its artificial stays fixed at 0
            basis[i] = n + i
            x[n + i] = r[i]
            hi[a] = 0.0
            A[i, a] = 1.0
        else:
            sign = 1.0 if r[i] >= 0.0 else -1.0
            A[i, a] = sign
            Binv[i, i] = sign
            basis[i] = a
            x[a] = abs(r[i])
            hi[a] = np.inf
            phase1_cost[a] = 1.0
        is_basic[basis[i]] = True
    AT = np.ascontiguousarray(A.T)
    it = 0
    need_phase1 = False
    for i in range(m):
        if phase1_cost[n + p + i] != 0.0:
            need_phase1 = True
    if need_phase1:
        status, it = _phase(AT, b, phase1_cost, lo, hi, basis, is_basic, Binv, x, max_iter, 0)
        if status == ITERATION_LIMIT:
            return ITERATION_LIMIT, x[:n].copy(), c @ x[:n], it
        infeas = 0.0
        scale = 1.0
        for i in range(m):
            infeas += x[n + p + i]
            scale = max(scale, abs(b[i]))
        if infeas > 1e-8 * scale:
            return INFEASIBLE, x[:n].copy(), c @ x[:n], it
        for i in range(m):
            a = n + p + i
            hi[a] = 0.0
            if not is_basic[a]:
                x[a] = 0.0
    cost = np.zeros(ntot)
    cost[:n] = c
    status, it = _phase(AT, b, cost, lo, hi, basis, is_basic, Binv, x, max_iter, it)
    if it > 0:
        _basic_values(AT, basis, Binv, x, b)  # basic values that satisfy the rows to round-off
    xs = x[:n].copy()
    # clip round-off outside the bounds
    for j in range(n):
        if xs[j] < lb[j]:
            xs[j] = lb[j]
        elif xs[j] > ub[j]:
            xs[j] = ub[j]
    return status, xs, c @ xs, it


def _block(A, b, n: int, name: str) -> tuple[np.ndarray, np.ndarray]:
    if A is None:
        return np.zeros((0, n)), np.zeros(0)
    A = np.atleast_2d(np.asarray(A, dtype=float))
    b = np.atleast_1d(np.asarray(b, dtype=float))
    if A.shape[1] != n or b.shape != (A.shape[0],):
        raise ValueError(f"{name}: A must be (k, {n}) and b (k,), got {A.shape} and {b.shape}")
    return np.ascontiguousarray(A), np.ascontiguousarray(b)


def linprog(c, A_ub=None, b_ub=None, A_eq=None, b_eq=None, lb=None, ub=None,
            max_iter: int | None = None) -> LPResult:
    """Solve min cᵀx s.t. A_ub x ≤ b_ub, A_eq x = b_eq, lb ≤ x ≤ ub with the compiled simplex.

    Args:
        c: (n,) costs. A_ub (p, n), b_ub (p,); A_eq (q, n), b_eq (q,): dense, may be None.
        lb: (n,) lower bounds (default 0; −inf = free below). ub: (n,) upper bounds (default +inf).
        max_iter: pivot limit (default 50·(rows + n) + 1000).
    """
    c = np.ascontiguousarray(np.atleast_1d(np.asarray(c, dtype=float)))
    n = c.shape[0]
    Aub, bub = _block(A_ub, b_ub, n, "A_ub/b_ub")
    Aeq, beq = _block(A_eq, b_eq, n, "A_eq/b_eq")
    lo = np.zeros(n) if lb is None else np.broadcast_to(np.asarray(lb, float), (n,)).copy()
    hi = np.full(n, np.inf) if ub is None else np.broadcast_to(np.asarray(ub, float), (n,)).copy()
    if np.isnan(lo).any() or np.isnan(hi).any() or not np.isfinite(c).all():
        raise ValueError("linprog: c must be finite and lb/ub must not contain NaN")
    status, x, fun, it = simplex_solve(c, Aub, bub, Aeq, beq, lo, hi,
                                       0 if max_iter is None else int(max_iter))
    return LPResult(x=x, fun=float(fun), status=int(status), iterations=int(it))
