"""Two-phase revised simplex for small and medium LPs (shared by IK, rate and LP solvers).

Problem: minimise cᵀx subject to A_ub x ≤ b_ub, A_eq x = b_eq, lb ≤ x ≤ ub (lb may be −inf, ub
+inf). Inequality rows get slack columns s ≥ 0; every variable is handled directly with its bounds
(bounded-variable simplex: a nonbasic variable sits at a finite bound, or at 0 when free; a move
that reaches the entering variable's other bound flips it without a basis change). Every row has
an artificial fixed at 0; phase 1 starts from the slack/artificial basis and minimises the sum of
the bound violations of the basic variables (composite phase 1, which also recovers from basic
values that round-off or a singular-basis repair pushed outside their bounds); phase 2
minimises cᵀx and hands back to phase 1 if the basis loses feasibility.

The columns of [A | I | ±I] are kept compressed (nonzeros only). The basis is factored by
:mod:`.basis_lu` (unit columns directly, a dense LU with partial pivoting of the rest) with
product-form eta updates, refactored every ``_REFACTOR`` updates and whenever the pivot α_r of
B⁻¹a_q disagrees with the pivot row (B⁻ᵀe_r)ᵀa_q or is small against max|α|; a numerically
dependent basis column is replaced by the artificial of an uncovered row (rank-safe). Bases of
up to ``_DENSE_INVERSE`` rows (the SLA and rate LPs) keep an explicit B⁻¹ formed from the same
LU and updated in product form instead, kept across the phases; the start basis (a slack or
an artificial per row) gets it as a diagonal without the LU (:func:`~.basis_lu.unit_inverse`).
A kernel call costs reference counting per array argument — the fixed cost of the 6-row IK
LPs — so :func:`_phase` applies B⁻¹ inline, the small helpers on a solve's path are inlined
(``inline='always'``), no tuples of arrays are passed and the vectors of a solve share two
allocations. Reduced costs are updated from
the pivot row (in phase 1 too, while the phase-1 costs of the basic variables stay the same)
and recomputed before optimality is declared. Pricing is
Dantzig's (largest |d_j|) on small LPs (rows + columns ≤ ``_DEVEX_SIZE``, the SLA and rate LPs)
and Devex (largest d_j²/w_j) on larger ones, with a Harris two-pass ratio test; the LP is solved
as given (``lp.linprog`` equilibrates it first: :mod:`.scaling`). Against
degeneracy, a run of ``_DEGENERATE_SWITCH`` degenerate pivots moves the bounds the basic
variables sit on outward by a random ~``_SHIFT`` (bound shifting); the shifts are undone at the
end of a phase and the phase repeated on the true bounds (the last rounds use Bland's rule
instead). No kernel calls BLAS or LAPACK, so the pivot path does not depend on the BLAS thread
count.

:func:`simplex_solve_full` is the compiled core (callable from other ``@njit`` code; duals
y = B⁻ᵀc_B, the phase-1 Farkas ray, the unbounded direction), :func:`simplex_solve` its
(status, x, cᵀx, iterations) form for the IK and rate kernels; :func:`linprog` is the Python
entry point, which certifies the answer before returning an :class:`LPResult`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from .certificate import certify_lp_status
from .basis_lu import (btran, factor, ftran, ftran_column, inverse_column, inverse_update,
                       kept_inverse, n_updates, new_factor, set_updates, unit_inverse, update)
from .common import SolverStatus
from .standard_form import LPArrays

OPTIMAL, ITERATION_LIMIT, INFEASIBLE, UNBOUNDED, NUMERICAL = 0, 1, 2, 3, 4
STATUS_NAMES = ("optimal", "iteration_limit", "infeasible", "unbounded", "numerical_error")

_TOL_FEAS = 1e-9      # primal feasibility (absolute; Harris ratio test)
_TOL_OPT = 1e-9       # dual feasibility (reduced costs)
_TOL_PIV = 1e-9       # smallest acceptable pivot |α_r| (absolute)
_TOL_PIV_REL = 1e-9   # ... relative to max|α| (ratio-test candidates)
_TOL_PIV_SMALL = 1e-6  # a pivot below this × max|α| is retried on fresh factors
_TOL_ACCURACY = 1e-9  # |α_r − ρᵀa_q| / (1 + |α_r|) above which the factors are rebuilt
_TOL_SINGULAR = 1e-10  # LU pivot ≤ this × max|column|: the basis column is dependent
_REFACTOR = 100       # eta updates between factorizations of the basis
_DEGENERATE_SWITCH = 30  # consecutive degenerate pivots before Bland's rule
_ROUNDS = 8           # phase 1 / phase 2 rounds (after bound shifts, lost feasibility)
_TOL_INFEAS = 1e-9    # a basic value this far (× (1 + |bound|)) outside a bound is infeasible
_SHIFT = 1e-7         # bound shift against degeneracy (× (1 + |bound|))
_DEVEX_SIZE = 60      # rows + columns above which pricing uses Devex weights (else Dantzig)
_DENSE_INVERSE = 40   # rows up to which the basis is an explicit B⁻¹ (:mod:`.basis_lu`)


@dataclass
class LPResult(SolverStatus, names=STATUS_NAMES):
    """Outcome of :func:`linprog` (``status_name`` and ``success`` from :class:`SolverStatus`).

    Attributes:
        x: (n,) the solution (the last iterate when not optimal).
        fun: cᵀx.
        status: OPTIMAL, INFEASIBLE or UNBOUNDED only when the matching certificate of
            :mod:`.certificate` passed; NUMERICAL when the simplex claimed one of them and the
            check failed; ITERATION_LIMIT.
        iterations: simplex pivots and bound flips of both phases.
        y_ub (p,), y_eq (q,): the duals (scipy's marginals, y_ub ≤ 0) when optimal, the Farkas
            ray when infeasible. ray: (n,) the primal ray when unbounded (else zeros).
        primal_residual, dual_residual, gap: the certificate's measures (NaN when unchecked).
        detail: why the check failed ("" when it passed).
    """

    x: np.ndarray
    fun: float
    status: int
    iterations: int
    y_ub: np.ndarray | None = None
    y_eq: np.ndarray | None = None
    ray: np.ndarray | None = None
    primal_residual: float = float("nan")
    dual_residual: float = float("nan")
    gap: float = float("nan")
    detail: str = ""


@njit(cache=True)
def _csc(A):
    """Compressed columns of a dense (m, ntot) matrix: (start (ntot+1,), row (nnz,), value (nnz,))."""
    m, ntot = A.shape
    nnz = 0
    for i in range(m):
        for j in range(ntot):
            if A[i, j] != 0.0:
                nnz += 1
    start = np.zeros(ntot + 1, dtype=np.int64)
    row = np.empty(nnz, dtype=np.int64)
    val = np.empty(nnz)
    k = 0
    for j in range(ntot):
        for i in range(m):
            if A[i, j] != 0.0:
                row[k] = i
                val[k] = A[i, j]
                k += 1
        start[j + 1] = k
    return start, row, val


@njit(cache=True)
def _refactor(start, row, val, basis, is_basic, fac, x, b, n_art0, scratch, drop):
    """Factor the basis afresh and recompute x_B = B⁻¹(b − N x_N).

    A column the LU finds dependent on the others (a numerically singular basis) leaves the
    basis — nonbasic at its current value — and the artificial (index ``n_art0`` + row) of a
    row no column covers takes its position; then the basis is factored again. scratch
    (2, m) float and drop (2, m) int are work arrays.
    """
    drop_pos = drop[0]
    drop_row = drop[1]
    while True:
        d = factor(fac, start, row, val, basis, _TOL_SINGULAR, drop_pos, drop_row)
        if d == 0:
            break
        for s in range(d):
            is_basic[basis[drop_pos[s]]] = False
            a = n_art0 + drop_row[s]
            basis[drop_pos[s]] = a
            is_basic[a] = True
    _basic_values(start, row, val, basis, is_basic, fac, x, b, scratch)


@njit(cache=True, inline='always')
def _residual(start, row, val, skip_basic, is_basic, x, b, r):
    """r ← b − Σ_j a_j x_j over all columns (nonbasic ones only when ``skip_basic``)."""
    r[:] = b
    for j in range(start.shape[0] - 1):
        if x[j] != 0.0 and not (skip_basic and is_basic[j]):
            for p in range(start[j], start[j + 1]):
                r[row[p]] -= val[p] * x[j]


@njit(cache=True, inline='always')
def _basic_values(start, row, val, basis, is_basic, fac, x, b, scratch):
    """x_B = B⁻¹(b − N x_N) with the current factors (``scratch`` (2, m) work array)."""
    m = basis.shape[0]
    r = scratch[0]
    xb = scratch[1]
    _residual(start, row, val, True, is_basic, x, b, r)
    ftran(fac, start, row, val, r, xb)
    for k in range(m):
        x[basis[k]] = xb[k]


@njit(cache=True)
def _infeasibility(xv, lov, hiv, tol):
    """How far a value xv lies outside [lov, hiv] beyond tol·(1 + |bound|) (−: below, +: above,
    else 0). Scalars only: the ratio test calls it per basic variable, and array arguments
    would cost reference counting per call."""
    if xv < lov - tol * (1.0 + abs(lov)):
        return xv - lov
    if xv > hiv + tol * (1.0 + abs(hiv)):
        return xv - hiv
    return 0.0


@njit(cache=True, inline='always')
def _restore_bounds(lo, hi, lo0, hi0, x, is_basic):
    """Undo the bound shifts of :func:`_phase` (nonbasic variables at a shifted bound move to the
    original one). Returns True when a bound had been shifted."""
    shifted = False
    for j in range(lo.shape[0]):
        if lo[j] != lo0[j]:
            if not is_basic[j] and x[j] == lo[j]:
                x[j] = lo0[j]
            lo[j] = lo0[j]
            shifted = True
        if hi[j] != hi0[j]:
            if not is_basic[j] and x[j] == hi[j]:
                x[j] = hi0[j]
            hi[j] = hi0[j]
            shifted = True
    return shifted


@njit(cache=True)
def _refine(start, row, val, basis, is_basic, fac, x, b, cost, y, rounds):
    """Iterative refinement of x_B (B x_B = b − N x_N) and y (Bᵀy = c_B) with the current
    factors: ``rounds`` steps x_B += B⁻¹(b − A x), y += B⁻ᵀ(c_B − Bᵀy)."""
    m = basis.shape[0]
    r = np.empty(m)
    dx = np.empty(m)
    for _ in range(rounds):
        _residual(start, row, val, False, is_basic, x, b, r)
        ftran(fac, start, row, val, r, dx)
        for k in range(m):
            x[basis[k]] += dx[k]
        for k in range(m):
            j = basis[k]
            s = cost[j]
            for p in range(start[j], start[j + 1]):
                s -= val[p] * y[row[p]]
            r[k] = s
        btran(fac, start, row, val, r, dx)
        for i in range(m):
            y[i] += dx[i]


@njit(cache=True, inline='always')
def _row_duals(start, row, val, cost, basis, fac, y, cb):
    """y ← B⁻ᵀ c_B (m,) of the current basis (``cb`` (m,) work array)."""
    m = basis.shape[0]
    for k in range(m):
        cb[k] = cost[basis[k]]
    btran(fac, start, row, val, cb, y)


@njit(cache=True, inline='always')
def _reduced_costs(start, row, val, cost, basis, is_basic, fac, d, scratch):
    """d_j = c_j − yᵀa_j for the nonbasic j (0 for basic ones), y = B⁻ᵀc_B (``scratch``
    (2, m) work array)."""
    y = scratch[0]
    _row_duals(start, row, val, cost, basis, fac, y, scratch[1])
    for j in range(start.shape[0] - 1):
        if is_basic[j]:
            d[j] = 0.0
            continue
        s = cost[j]
        for p in range(start[j], start[j + 1]):
            s -= val[p] * y[row[p]]
        d[j] = s


@njit(cache=True)
def _phase(start, row, val, b, cost, lo, hi, basis, is_basic, fac, x, max_iter, it0, n_art0,
           phase1, shift, devex, alpha, rho, d, w, dense, erow, scratch, drop, info):
    """Run simplex iterations on A x = b from the current basis (factored afresh first).

    ``phase1`` (np.int64 flag) 1: minimise the sum of the bound violations of the basic
    variables (composite phase 1: each phase-1 cost is −1, 0 or +1 by the side a basic
    variable violates, recomputed every iteration; a violated bound is the one a basic
    variable may move to); 0: minimise costᵀx over lo ≤ x ≤ hi — if the basic values violate
    their bounds (round-off after a refactorization, a repaired singular basis) it returns
    INFEASIBLE at once, asking for phase 1. ``cost`` (ntot,) holds the phase-1 costs on
    return from phase 1.

    A is given by compressed columns (start, row, val); ``fac`` is the basis factorization
    (:mod:`.basis_lu`), rebuilt at the start (an explicit B⁻¹ is kept), when the eta file is
    full and when an accuracy check fails:
    the pivot α_r of B⁻¹a_q against the pivot row (B⁻ᵀe_r)ᵀa_q, or a pivot below
    ``_TOL_PIV_SMALL``·max|α| (the iteration is then repeated on fresh factors). ``devex``
    (np.int64 flag): price by d_j²/w_j with Devex reference weights w_j, else by |d_j|
    (Dantzig); the ratio test is Harris's two-pass one. After ``_DEGENERATE_SWITCH``
    degenerate pivots in a row, ``shift`` (np.int64 flag) 1 moves the bounds that the basic
    variables sit on outward by a small random amount (bound shifting; the caller undoes it
    with :func:`_restore_bounds`), 0 switches to Bland's rule until the objective moves.
    Work arrays (separate arguments, not a tuple: unpacking one costs reference counting per
    array): alpha, rho, dense (zeros), erow (m,), d, w (ntot,), scratch (2, m), ``drop`` (2, m)
    int of :func:`_refactor`.

    Returns (status, iterations so far): OPTIMAL (phase 1: feasible), INFEASIBLE (phase 1:
    no feasible point found; phase 2: the basis is infeasible), UNBOUNDED or ITERATION_LIMIT.
    On UNBOUNDED, ``info`` (2,) holds the entering column and its direction (±1) and
    ``alpha`` its B⁻¹a_q.
    """
    ntot = start.shape[0] - 1
    m = basis.shape[0]
    it = it0
    degenerate_run = 0
    bland = False
    for j in range(ntot):
        w[j] = 1.0
    invT = fac[1]   # the explicit (B⁻¹)ᵀ of a small basis (else (0, 0)): used inline below
    explicit = invT.shape[0] > 0
    updates = n_updates(fac)
    # an explicit B⁻¹ from the last phase is kept (small bases: a factorization costs more
    # than the pivots of a phase); else the phase starts on fresh factors
    refactor = not kept_inverse(fac)
    if not refactor:
        _basic_values(start, row, val, basis, is_basic, fac, x, b, scratch)
    check = True   # x_B was recomputed: phase 2 checks that the basis is feasible
    stale = True   # d must be recomputed (new factors, changed phase-1 costs of basic variables)
    fresh = True   # d was recomputed since the last pivot
    status = OPTIMAL
    while True:
        if it >= max_iter:
            status = ITERATION_LIMIT
            break
        if refactor or updates >= _REFACTOR:
            _refactor(start, row, val, basis, is_basic, fac, x, b, n_art0, scratch, drop)
            updates = 0
            refactor = False
            stale = True
            check = True
            if phase1:
                cost[:] = 0.0   # a dependent column the repair dropped is nonbasic now
        if check and not phase1:
            for k in range(m):
                v = basis[k]
                if _infeasibility(x[v], lo[v], hi[v], 10.0 * _TOL_INFEAS) != 0.0:
                    status = INFEASIBLE
            if status == INFEASIBLE:
                break
        check = False
        if phase1:
            # the phase-1 costs of the basic variables (nonbasic ones are 0); d is recomputed
            # only when one of them changed (else the pivot-row update kept it right)
            infeasible = False
            for k in range(m):
                v = basis[k]
                e = _infeasibility(x[v], lo[v], hi[v], _TOL_INFEAS)
                cv = 0.0 if e == 0.0 else (1.0 if e > 0.0 else -1.0)
                if cv != 0.0:
                    infeasible = True
                if cost[v] != cv:
                    cost[v] = cv
                    stale = True
            if not infeasible:
                status = OPTIMAL
                break
        if stale:
            _reduced_costs(start, row, val, cost, basis, is_basic, fac, d, scratch)
            stale = False
            fresh = True
        # ---- pricing
        enter = -1
        best = 0.0
        direction = 0
        for j in range(ntot):
            if is_basic[j] or lo[j] == hi[j]:
                continue
            dj_ = d[j]
            dj = 0
            if dj_ < -_TOL_OPT and not x[j] >= hi[j]:
                dj = 1
            elif dj_ > _TOL_OPT and not x[j] <= lo[j]:
                dj = -1
            if dj == 0:
                continue
            if bland:
                enter = j
                direction = dj
                break
            score = dj_ * dj_ / w[j] if devex else abs(dj_)
            if score > best:
                best = score
                enter = j
                direction = dj
        if enter < 0:
            if updates > 0 and not explicit:
                refactor = True   # decide on fresh factors (an explicit B⁻¹: on fresh d below)
                continue
            if phase1:
                status = INFEASIBLE
                break
            if fresh:
                status = OPTIMAL
                break
            _reduced_costs(start, row, val, cost, basis, is_basic, fac, d, scratch)
            fresh = True
            continue
        if explicit:
            inverse_column(invT, start, row, val, enter, alpha)
        else:
            ftran_column(fac, start, row, val, enter, dense, alpha)
        # ---- ratio test (Harris two-pass; basic x_k moves by -direction*alpha_k per unit
        # step between the bounds it may reach: its own, or in phase 1 the one it violates)
        amax = 0.0
        for k in range(m):
            amax = max(amax, abs(alpha[k]))
        tol_piv = max(_TOL_PIV, _TOL_PIV_REL * amax)
        t_max = np.inf
        for k in range(m):
            delta = -direction * alpha[k]
            if abs(delta) <= tol_piv:
                continue
            v = basis[k]
            le, he = _reach(x[v], lo[v], hi[v], phase1)
            if delta < 0.0 and le > -np.inf:
                t = (x[v] - le + _TOL_FEAS) / -delta
                if t < t_max:
                    t_max = t
            elif delta > 0.0 and he < np.inf:
                t = (he - x[v] + _TOL_FEAS) / delta
                if t < t_max:
                    t_max = t
        # distance to the entering variable's other bound (it may sit between its bounds after
        # a refactorization dropped it from a singular basis)
        flip = hi[enter] - x[enter] if direction > 0 else x[enter] - lo[enter]
        leave = -1
        t_step = np.inf
        land = 0.0
        if t_max < np.inf:
            best_piv = 0.0
            for k in range(m):
                delta = -direction * alpha[k]
                if abs(delta) <= tol_piv:
                    continue
                v = basis[k]
                le, he = _reach(x[v], lo[v], hi[v], phase1)
                t = np.inf
                if delta < 0.0 and le > -np.inf:
                    t = (x[v] - le) / -delta
                    bound = le
                elif delta > 0.0 and he < np.inf:
                    t = (he - x[v]) / delta
                    bound = he
                if t <= t_max:
                    if bland:
                        if leave < 0 or v < basis[leave]:
                            leave = k
                            t_step = t
                            land = bound
                    elif abs(delta) > best_piv:
                        best_piv = abs(delta)
                        leave = k
                        t_step = t
                        land = bound
            if t_step < 0.0:
                t_step = 0.0
        if flip <= t_step:
            # bound flip of the entering variable, no basis change
            t_step = flip
            leave = -1
        if t_step == np.inf:
            if updates > 0:
                refactor = True   # confirm on fresh factors
                continue
            info[0] = enter
            info[1] = direction
            status = UNBOUNDED
            break
        if leave >= 0:
            # ---- pivot row ρ = B⁻ᵀe_r and the accuracy check of α_r against ρᵀa_q
            if explicit:
                for i in range(m):
                    rho[i] = invT[i, leave]
            else:
                erow[:] = 0.0
                erow[leave] = 1.0
                btran(fac, start, row, val, erow, rho)
            piv = alpha[leave]
            piv_row = 0.0
            for p in range(start[enter], start[enter + 1]):
                piv_row += rho[row[p]] * val[p]
            if updates > 0 and (abs(piv - piv_row) > _TOL_ACCURACY * (1.0 + abs(piv))
                                       or abs(piv) < _TOL_PIV_SMALL * amax):
                refactor = True
                continue
        # ---- update primal values
        if t_step != 0.0:
            for k in range(m):
                x[basis[k]] -= direction * t_step * alpha[k]
            degenerate_run = 0
            bland = False
        else:
            degenerate_run += 1
            if degenerate_run > _DEGENERATE_SWITCH:
                if shift:
                    _shift_bounds(basis, x, lo, hi, it)
                    degenerate_run = 0
                else:
                    bland = True
        if leave < 0:
            x[enter] = hi[enter] if direction > 0 else lo[enter]
        else:
            x[enter] += direction * t_step
            v = basis[leave]
            x[v] = land   # the leaving variable lands exactly on the bound it reached
            # ---- reduced costs and Devex weights from the pivot row ρᵀA_N
            theta = d[enter] / piv
            wq = w[enter]
            for j in range(ntot):
                if is_basic[j] or j == enter or lo[j] == hi[j]:
                    continue
                arj = 0.0
                for p in range(start[j], start[j + 1]):
                    arj += rho[row[p]] * val[p]
                if arj != 0.0:
                    d[j] -= theta * arj
                    if devex:
                        wj = (arj / piv) ** 2 * wq
                        if wj > w[j]:
                            w[j] = wj
            d[enter] = 0.0
            d[v] = -theta
            if phase1 and cost[v] != 0.0:
                d[v] -= cost[v]   # v leaves: its phase-1 cost becomes 0 (y does not change)
                cost[v] = 0.0
            w[v] = max(wq / (piv * piv), 1.0)
            is_basic[v] = False
            is_basic[enter] = True
            basis[leave] = enter
            if explicit:
                inverse_update(invT, alpha, leave)
            else:
                update(fac, alpha, leave)
            updates += 1
            fresh = False
        it += 1
    if explicit:
        set_updates(fac, updates)
    return status, it


@njit(cache=True)
def _reach(xv, lov, hiv, phase1):
    """(lowest, highest) value a basic variable at xv with bounds [lov, hiv] may take in the
    ratio test: its bounds, or in phase 1 for a violated bound the interval from −inf (+inf)
    up (down) to the bound it violates."""
    if phase1:
        e = _infeasibility(xv, lov, hiv, _TOL_INFEAS)
        if e < 0.0:
            return -np.inf, lov
        if e > 0.0:
            return hiv, np.inf
    return lov, hiv


@njit(cache=True)
def _shift_bounds(basis, x, lo, hi, seed):
    """Move the bound each degenerate basic variable sits on (within ``_TOL_FEAS``; not a
    violated one) outward by
    ``_SHIFT``·(1 + |bound|)·u, u in [1, 2) from a hash of (variable, ``seed``)."""
    for k in range(basis.shape[0]):
        v = basis[k]
        u = 1.0 + ((v * 7919 + seed * 104729) % 1009) / 1009.0
        if lo[v] > -np.inf and abs(x[v] - lo[v]) <= _TOL_FEAS:
            lo[v] = min(lo[v], x[v]) - _SHIFT * (1.0 + abs(lo[v])) * u
        elif hi[v] < np.inf and abs(hi[v] - x[v]) <= _TOL_FEAS:
            hi[v] = max(hi[v], x[v]) + _SHIFT * (1.0 + abs(hi[v])) * u


@njit(cache=True)
def simplex_solve_full(c, A_ub, b_ub, A_eq, b_eq, lb, ub, max_iter):
    """Compiled two-phase simplex with the duals or the ray that back its status.

    Arguments as :func:`simplex_solve`.

    Returns:
        (status, x (n,), cᵀx, iterations, y (p + q,), ray (n,)). y = B⁻ᵀc_B of the final
        basis, rows in the order (A_ub; A_eq), sign convention of :mod:`.certificate`
        (y_ub ≤ 0): the duals when OPTIMAL, the phase-1 duals — a Farkas ray — when INFEASIBLE.
        ray: on UNBOUNDED the direction of the entering column (A_ub r ≤ 0, A_eq r = 0,
        cᵀr < 0), zeros otherwise.
    """
    return _two_phase(c, A_ub, b_ub, A_eq, b_eq, lb, ub, max_iter, np.int64(1))


@njit(cache=True)
def _two_phase(c, A_ub, b_ub, A_eq, b_eq, lb, ub, max_iter, with_duals):
    """The two-phase simplex of :func:`simplex_solve_full`; ``with_duals`` (np.int64 flag) 0
    leaves y and ray empty (the IK and rate kernels' path).
    """
    n = c.shape[0]
    p = A_ub.shape[0]
    q = A_eq.shape[0]
    m = p + q
    if max_iter <= 0:
        max_iter = 50 * (m + n) + 1000
    for j in range(n):
        if lb[j] > ub[j] or lb[j] == np.inf or ub[j] == -np.inf:
            return INFEASIBLE, np.zeros(n), 0.0, 0, np.zeros(m if with_duals else 0), \
                np.zeros(n if with_duals else 0)
    ntot = n + p + m  # structurals, slacks, artificials
    A = np.zeros((m, ntot))
    # the vectors live in two blocks (one allocation each: a tiny LP's solve time is mostly
    # fixed cost): ntot-vectors lo, hi, x, cost, phase-1 cost, lo0, hi0, d, w; m-vectors b,
    # alpha, rho, dense (zeros), erow, scratch (2)
    vn = np.zeros((9, ntot))
    vm = np.zeros((7, m))
    b = vm[0]
    lo = vn[0]
    hi = vn[1]
    x = vn[2]
    cost = vn[3]
    for i in range(p):   # loops, not slice copies: a tiny LP's solve is mostly fixed cost
        b[i] = b_ub[i]
        for j in range(n):
            A[i, j] = A_ub[i, j]
    for i in range(q):
        b[p + i] = b_eq[i]
        for j in range(n):
            A[p + i, j] = A_eq[i, j]
    for j in range(n):
        lo[j] = lb[j]
        hi[j] = ub[j]
        cost[j] = c[j]
        if lb[j] > -np.inf:
            x[j] = lb[j]
        elif ub[j] < np.inf:
            x[j] = ub[j]
    for i in range(p):
        A[i, n + i] = 1.0
        lo[n + i] = 0.0
        hi[n + i] = np.inf
    r = vm[1]   # b − A x (alpha's storage before the phases)
    for i in range(m):
        r[i] = b[i]
        s = 0.0
        for j in range(n):
            s += A[i, j] * x[j]
        r[i] -= s
    iw = np.empty((3, m), dtype=np.int64)   # basis, drop (2, m): :func:`_refactor`'s
    basis = iw[0]
    is_basic = np.zeros(ntot, dtype=np.bool_)
    need_phase1 = False
    for i in range(m):
        # artificials are fixed at 0: a basic one with a value is a violated bound (phase 1)
        a = n + p + i
        lo[a] = 0.0
        hi[a] = 0.0
        if i < p and r[i] >= 0.0:
            basis[i] = n + i   # the slack is a feasible basic variable
            x[n + i] = r[i]
            A[i, a] = 1.0
        else:
            A[i, a] = 1.0 if r[i] >= 0.0 else -1.0
            basis[i] = a
            x[a] = abs(r[i])
            need_phase1 = need_phase1 or r[i] != 0.0
        is_basic[basis[i]] = True
    devex = np.int64(m + n > _DEVEX_SIZE)
    start, row, val = _csc(A)
    fac = new_factor(m, _REFACTOR, m <= _DENSE_INVERSE)
    if m <= _DENSE_INVERSE:
        unit_inverse(fac, start, val, basis)   # the start basis: no LU needed
    alpha, rho, dense, erow, scratch = vm[1], vm[2], vm[3], vm[4], vm[5:7]
    d, w = vn[7], vn[8]
    drop = iw[1:3]
    info = np.zeros(2, dtype=np.int64)
    y = np.zeros(m if with_duals else 0)
    ray = np.zeros(n) if with_duals else y
    it = 0
    phase1_cost = vn[4]
    lo0 = vn[5]
    hi0 = vn[6]
    for j in range(ntot):
        lo0[j] = lo[j]
        hi0[j] = hi[j]
    status = OPTIMAL
    for attempt in range(_ROUNDS):
        shift = np.int64(attempt < _ROUNDS - 2)   # the last rounds: Bland's rule, no shifts
        if need_phase1:
            status, it = _phase(start, row, val, b, phase1_cost, lo, hi, basis, is_basic, fac,
                                x, max_iter, it, n + p, np.int64(1), shift, devex, alpha, rho,
                                d, w, dense, erow, scratch, drop, info)
            if _restore_bounds(lo, hi, lo0, hi0, x, is_basic) and status != ITERATION_LIMIT:
                continue   # phase 1 again on the true bounds (its basis is kept)
            if status != OPTIMAL:
                if status == UNBOUNDED:
                    status = NUMERICAL   # the phase-1 objective is bounded: round-off
                if with_duals:
                    _row_duals(start, row, val, phase1_cost, basis, fac, y, erow)
                xs = x[:n].copy()
                return status, xs, _dot(c, xs), it, y, ray
        status, it = _phase(start, row, val, b, cost, lo, hi, basis, is_basic, fac, x,
                            max_iter, it, n + p, np.int64(0), shift, devex, alpha, rho, d,
                            w, dense, erow, scratch, drop, info)
        shifted = _restore_bounds(lo, hi, lo0, hi0, x, is_basic)
        need_phase1 = status == INFEASIBLE
        if status == ITERATION_LIMIT or not (shifted or need_phase1):
            break
    if status == INFEASIBLE:
        status = NUMERICAL   # phase 2 kept losing feasibility
    if with_duals:
        _row_duals(start, row, val, cost, basis, fac, y, erow)
        if status == UNBOUNDED:
            if info[0] < n:
                ray[info[0]] = info[1]
            amax = 0.0
            for k in range(m):
                amax = max(amax, abs(alpha[k]))
            for k in range(m):   # entries the ratio test took as 0 are 0
                if basis[k] < n and abs(alpha[k]) > max(_TOL_PIV, _TOL_PIV_REL * amax):
                    ray[basis[k]] = -info[1] * alpha[k]
    if it > 0:
        # basic values that satisfy the rows to round-off
        _basic_values(start, row, val, basis, is_basic, fac, x, b, scratch)
        if with_duals:
            _refine(start, row, val, basis, is_basic, fac, x, b, cost, y, 2)
    xs = x[:n].copy()
    # clip round-off outside the bounds
    for j in range(n):
        if xs[j] < lb[j]:
            xs[j] = lb[j]
        elif xs[j] > ub[j]:
            xs[j] = ub[j]
    return status, xs, _dot(c, xs), it, y, ray


@njit(cache=True)
def simplex_solve(c, A_ub, b_ub, A_eq, b_eq, lb, ub, max_iter):
    """Compiled two-phase simplex: min cᵀx s.t. A_ub x ≤ b_ub, A_eq x = b_eq, lb ≤ x ≤ ub.

    Args:
        c: (n,) costs. A_ub: (p, n), b_ub: (p,); A_eq: (q, n), b_eq: (q,) — use empty (0, n)
            and (0,) arrays for absent blocks. lb, ub: (n,) bounds, ±np.inf allowed.
        max_iter: pivot limit for both phases together (≤ 0: automatic, 50·(rows + n) + 1000).

    Returns:
        (status, x (n,), cᵀx, iterations); :func:`simplex_solve_full` adds duals and rays.
    """
    status, x, fun, it, _, _ = _two_phase(c, A_ub, b_ub, A_eq, b_eq, lb, ub, max_iter,
                                    np.int64(0))
    return status, x, fun, it



@njit(cache=True)
def _dot(c, x):
    """Σ c_j x_j over the n = len(c) leading entries of x, in index order (no BLAS)."""
    s = 0.0
    for j in range(c.shape[0]):
        s += c[j] * x[j]
    return s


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

    The answer is checked (:func:`~.certificate.certify_lp_status`) before it is returned.
    """
    c = np.ascontiguousarray(np.atleast_1d(np.asarray(c, dtype=float)))
    n = c.shape[0]
    Aub, bub = _block(A_ub, b_ub, n, "A_ub/b_ub")
    Aeq, beq = _block(A_eq, b_eq, n, "A_eq/b_eq")
    lo = np.zeros(n) if lb is None else np.broadcast_to(np.asarray(lb, float), (n,)).copy()
    hi = np.full(n, np.inf) if ub is None else np.broadcast_to(np.asarray(ub, float), (n,)).copy()
    if np.isnan(lo).any() or np.isnan(hi).any() or not np.isfinite(c).all():
        raise ValueError("linprog: c must be finite and lb/ub must not contain NaN")
    status, x, fun, it, y, ray = simplex_solve_full(c, Aub, bub, Aeq, beq, lo, hi,
                                                    0 if max_iter is None else int(max_iter))
    p = bub.shape[0]
    res = LPResult(x=x, fun=float(fun), status=int(status), iterations=int(it), y_ub=y[:p],
                   y_eq=y[p:], ray=ray)
    if status in _CLAIMS:
        cert = certify_lp_status(_CLAIMS[status], LPArrays(c, Aub, bub, Aeq, beq, lo, hi), x,
                                 y[:p], y[p:], ray)
        res.primal_residual, res.dual_residual, res.gap = (cert.primal_residual,
                                                           cert.dual_residual, cert.gap)
        if not cert.passed:
            res.status, res.detail = NUMERICAL, f"{_CLAIMS[status]} not certified: {cert.detail}"
    return res


_CLAIMS = {OPTIMAL: "optimal", INFEASIBLE: "infeasible", UNBOUNDED: "unbounded"}
