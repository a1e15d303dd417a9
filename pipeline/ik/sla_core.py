"""The SLA iteration of position IK (docs/method.md §4.1), written once for compiled and Python kinematics.

U = a_N·‖F‖² + ‖q − q⁰‖²_W is minimised with the task first (the a_N → ∞ limit: the linearised
task equations are kept as equality rows whenever they fit). At the iterate q* the method solves
with the two-phase simplex the LP (variables Δq = x⁺ − x⁻ of the active joints, x± ≥ 0)

    min  2W(q* − q⁰)·Δq
    s.t. J_F Δq = −F,  J_h Δq = −h,  J_g Δq ≤ −g      (linearised task and extra constraints)
         max(q^L − q*, −Δ) ≤ Δq ≤ min(q^U − q*, Δ)   (joint limits and move limits)

Without extra constraints, an iteration whose Newton step — the optimum of the quadratic
counterpart min ½‖q* + Δq − q⁰‖²_W s.t. J_F Δq = −F (:func:`newton_step`) — fits the limits and
move limits takes it instead of the LP (quadratic convergence for a square task; no line search
needed), and stops when the task is met and that step is below ``step_tol``. A square task's
Newton step that the filter rejects is kept when the next Newton step from it lands below the
merit (a watchdog: beside a singular configuration the way into the quadratic basin can first
raise θ; without it the LP steps crawl along the near-null direction, 80 iterations instead
of 16 on a UR5 target with q5 ≈ π). When the LP is
infeasible (the Newton step does not fit the move limits, or a joint limit
blocks it), the elastic LP min ‖F + J_F Δq‖₁ + 10·(violations) (+ a tie-break on ‖Δq‖₁) over the
same box.
Steps are accepted by a filter: the task residual θ = max(‖F_pos‖, ‖F_rot‖) plus the constraint
violation must fall, or it must not grow beyond max(θ, tol) while the movement U2 = ‖q − q⁰‖²_W
falls. For redundant problems the minimum-norm Newton part of the step is always taken and the
null-space part is cut by an exact line search of U2, followed by up to three second-order
(minimum-norm Newton) corrections; the move limit Δ adapts to the progress (doubles after full
steps that hit it, shrinks ×¼ after rejections, follows the line-searched step). A stall (Δ below
its minimum) or a singular start is retried from a small deterministic perturbation inside the
limits; a crawl (``crawl_iters`` accepted steps without halving the merit: a saddle of the
linearisation on a singular fold, e.g. the stretched elbow) steps off the fold along J's
worst-conditioned direction (:func:`fold_escape`, alternating sign, growing size).

:func:`sla_loop` is the loop, written once; :func:`bind_loop` makes a copy bound to one kinematics
evaluator — compiled with numba for a compiled evaluator (:func:`pipeline.ik.evaluators.sla_solve_dh`,
no Python per iteration) or plain Python for Pinocchio (``sla_solve_python``).
``evaluate(params, q) -> (F (m,), J_F (m, n), c (p,), J_c (p, n), equality (p,))``.
"""

from __future__ import annotations

import types

import numpy as np
from numba import njit

from ..optim.simplex import INFEASIBLE, OPTIMAL, simplex_solve

CONVERGED, MAX_ITER, STALLED, CONSTRAINTS = 0, 1, 2, 3

# indices of the options vector
TOL, STEP_TOL, DELTA0, DELTA_MAX, DELTA_MIN, MAX_ITERS, MAX_PERTURB, CRAWL_ITERS = range(8)


def sla_options(tol: float = 1e-10, step_tol: float = 1e-9, delta0: float = 0.2,
                delta_max: float = 1.0, delta_min: float = 1e-13, max_iter: int = 200,
                max_perturb: int = 4, crawl_iters: int = 12) -> np.ndarray:
    """The options vector of :func:`sla_loop` (move limits Δ in rad or m).

    ``crawl_iters``: accepted steps without halving the merit θ + violation (while the task is
    not met) after which the iterate is treated as stalled on a singular fold (a saddle of the
    linearisation, such as the stretched elbow) and moved off it; ``max_perturb``: restarts per
    solve (stalls, crawls and singular starts together)."""
    return np.array([tol, step_tol, delta0, delta_max, delta_min, max_iter, max_perturb,
                     crawl_iters], dtype=float)


@njit(cache=True)
def _count_equalities(m, ceq):
    """Number of equality rows: the m task rows and the equality constraints."""
    n_eq = m
    for i in range(ceq.shape[0]):
        if ceq[i]:
            n_eq += 1
    return n_eq


@njit(cache=True)
def _split_rows(F, JF, C, JC, ceq, dlo, dhi, active, rho, nv):
    """The linearised rows in the scaled split step y = Δq/ρ = y⁺ − y⁻ (columns 0…2k−1 of nv):
    task and equality constraints J Δq = −(F, h) as A_eq, inequalities J_g Δq ≤ −g as A_ub, and
    the bounds (lb = 0, ub from the box dlo ≤ Δq ≤ dhi; +inf for the other columns).

    Returns (A_eq, b_eq, A_ub, b_ub, lb, ub).
    """
    k = active.shape[0]
    m = F.shape[0]
    p = C.shape[0]
    n_eq = _count_equalities(m, ceq)
    n_ub = p - (n_eq - m)
    lb = np.zeros(nv)
    ub = np.full(nv, np.inf)
    for a in range(k):
        ub[a] = max(dhi[active[a]], 0.0) / rho
        ub[k + a] = max(-dlo[active[a]], 0.0) / rho
    A_eq = np.zeros((n_eq, nv))
    b_eq = np.zeros(n_eq)
    A_ub = np.zeros((n_ub, nv))
    b_ub = np.zeros(n_ub)
    for i in range(m):
        for a in range(k):
            A_eq[i, a] = JF[i, active[a]]
            A_eq[i, k + a] = -JF[i, active[a]]
        b_eq[i] = -F[i] / rho
    r_eq = m
    r_ub = 0
    for i in range(p):
        if ceq[i]:
            row = A_eq[r_eq]
            b_eq[r_eq] = -C[i] / rho
            r_eq += 1
        else:
            row = A_ub[r_ub]
            b_ub[r_ub] = -C[i] / rho
            r_ub += 1
        for a in range(k):
            row[a] = JC[i, active[a]]
            row[k + a] = -JC[i, active[a]]
    return A_eq, b_eq, A_ub, b_ub, lb, ub


@njit(cache=True)
def _unsplit(x, active, rho, n):
    """Δq (n,) = ρ(y⁺ − y⁻) from the LP solution x."""
    k = active.shape[0]
    d = np.zeros(n)
    for a in range(k):
        d[active[a]] = rho * (x[a] - x[k + a])
    return d


@njit(cache=True, inline="always")  # one call site: no linked copy of its own
def _lp_full(grad, F, JF, C, JC, ceq, dlo, dhi, active, rho):
    """The full-step SLA LP in the scaled variables y = Δq/ρ (split y = y⁺ − y⁻): linearised task
    and constraint rows, movement gradient as objective. Returns (status, Δq (n,))."""
    k = active.shape[0]
    A_eq, b_eq, A_ub, b_ub, lb, ub = _split_rows(F, JF, C, JC, ceq, dlo, dhi, active, rho, 2 * k)
    c = np.zeros(2 * k)
    gmax = 0.0
    for a in range(k):
        gmax = max(gmax, abs(grad[active[a]]))
    if gmax > 0.0:
        for a in range(k):
            c[a] = grad[active[a]] / gmax
            c[k + a] = -grad[active[a]] / gmax
    status, x, _, _ = simplex_solve(c, A_ub, b_ub, A_eq, b_eq, lb, ub, 0)
    return status, _unsplit(x, active, rho, grad.shape[0])


@njit(cache=True, inline="always")  # one call site: no linked copy of its own
def _lp_elastic(F, JF, C, JC, ceq, dlo, dhi, active, rho):
    """The partial step when the full linearised task step does not fit the move limits:
    min ‖F + J_F Δq‖₁ + 10·(constraint violations) + 10⁻⁹‖Δq/ρ‖₁ over the box, in y = Δq/ρ.

    Returns (status, Δq (n,), achieved task fraction 1 − ‖F + J_F Δq‖₁/‖F‖₁).
    """
    k = active.shape[0]
    m = F.shape[0]
    n_eq = _count_equalities(m, ceq)
    n_ub = C.shape[0] - (n_eq - m)
    # variables: y+ (k), y- (k), r+ (n_eq), r- (n_eq), u (n_ub)
    nv = 2 * k + 2 * n_eq + n_ub
    A_eq, b_eq, A_ub, b_ub, lb, ub = _split_rows(F, JF, C, JC, ceq, dlo, dhi, active, rho, nv)
    c = np.zeros(nv)
    c[:2 * k] = 1e-9  # ties only: joints without influence stay put; near a singularity the
    # needed step is ≫ the residual and must not be penalised
    for r in range(n_ub):
        A_ub[r, 2 * k + 2 * n_eq + r] = -1.0
        c[2 * k + 2 * n_eq + r] = 10.0
    for i in range(n_eq):
        A_eq[i, 2 * k + i] = -1.0
        A_eq[i, 2 * k + n_eq + i] = 1.0
        w = 1.0 if i < m else 10.0
        c[2 * k + i] = w
        c[2 * k + n_eq + i] = w
    status, x, _, _ = simplex_solve(c, A_ub, b_ub, A_eq, b_eq, lb, ub, 0)
    d = _unsplit(x, active, rho, dlo.shape[0])
    before = 0.0
    after = 0.0
    for i in range(m):
        before += abs(F[i]) / rho
        after += x[2 * k + i] + x[2 * k + n_eq + i]
    frac = 1.0 - after / before if before > 0.0 else 1.0
    return status, d, max(0.0, min(frac, 1.0 - 1e-6))


@njit(cache=True, inline="always")  # one call site: no linked copy of its own
def sla_lp_step(grad, F, JF, C, JC, ceq, dlo, dhi, active):
    """Solve the SLA LP of one iteration.

    First with the linearised task equations as equality rows (the full step) and the movement
    gradient as objective; when that is infeasible within the move limits (or blocked by a
    joint limit), the elastic LP of :func:`_lp_elastic` (the largest ℓ₁ decrease of the
    linearised residual). Variables are scaled by ρ = the largest task residual or constraint
    violation, so that the simplex tolerances stay relative down to sub-nm steps. Without extra
    constraints and with at most one redundant joint, the full-step LP is solved in closed form
    (:func:`_lp_full_closed`, same optimum).

    Args:
        grad: (n,) gradient of the movement term U2 at q*. F (m,), JF (m, n): task residual and
            Jacobian. C (p,), JC (p, n), ceq (p,): extra constraint rows. dlo, dhi: (n,) bounds
            on Δq (limits ∩ move limits). active: (k,) indices of the joints that may move.

    Returns:
        (LP status, Δq (n,), s) with s = 1 for the full step, < 1 for a partial one.
    """
    rho = 0.0
    for i in range(F.shape[0]):
        rho = max(rho, abs(F[i]))
    for i in range(C.shape[0]):
        rho = max(rho, abs(C[i]) if ceq[i] else C[i])
    if rho < 1e-300:
        rho = 1e-300
    status = NOT_APPLICABLE
    if C.shape[0] == 0:
        status, d = _lp_full_closed(grad, F, JF, dlo, dhi, active, rho)
    if status == NOT_APPLICABLE:
        status, d = _lp_full(grad, F, JF, C, JC, ceq, dlo, dhi, active, rho)
    if status == OPTIMAL:
        return status, d, 1.0
    return _lp_elastic(F, JF, C, JC, ceq, dlo, dhi, active, rho)


@njit(cache=True)
def task_norm(F, rows):
    """θ: the position residual norm, the orientation one, or the max of both (rows 1, 2, 3)."""
    if rows == 3:
        return max(np.sqrt(F[0] ** 2 + F[1] ** 2 + F[2] ** 2),
                   np.sqrt(F[3] ** 2 + F[4] ** 2 + F[5] ** 2))
    acc = 0.0  # np.sum(F * F) in its order, without the temporary
    for i in range(F.shape[0]):
        acc += F[i] * F[i]
    return np.sqrt(acc)


@njit(cache=True)
def elastic_merit(F, C, ceq):
    """‖F‖₁ + 10·(Σ max(g, 0) + Σ|h|): the merit of the elastic partial step."""
    v = np.sum(np.abs(F))
    for i in range(C.shape[0]):
        v += 10.0 * (abs(C[i]) if ceq[i] else max(C[i], 0.0))
    return v


@njit(cache=True)
def violation(C, ceq):
    """Largest constraint violation (max(g, 0) for inequalities, |h| for equalities)."""
    v = 0.0
    for i in range(C.shape[0]):
        v = max(v, abs(C[i]) if ceq[i] else C[i])
    return v


@njit(cache=True)
def perturbation(q, lower, upper, active, size, count):
    """A deterministic small move of the active joints inside the limits (singular starts)."""
    out = q.copy()
    for a in range(active.shape[0]):
        j = active[a]
        sign = 1.0 if (a + count) % 2 == 0 else -1.0
        v = q[j] + sign * size
        if v > upper[j] or v < lower[j]:
            v = q[j] - sign * size
        out[j] = min(upper[j], max(lower[j], v))
    return out


@njit(cache=True)
def fold_escape(q, JF, lower, upper, active, size, count):
    """A move by ``size`` along the worst-conditioned task direction of J_F: the right singular
    vector of its smallest (non-null-space) singular value, along which the linearisation has a
    saddle on a singular fold. The sign alternates with ``count``; clipped into the limits."""
    Ja = _active_columns(JF, active)
    m, k = Ja.shape
    _, _, Vt = np.linalg.svd(Ja)
    v = Vt[min(m, k) - 1]
    sign = 1.0 if count % 2 == 1 else -1.0
    out = q.copy()
    for a in range(k):
        j = active[a]
        out[j] = min(upper[j], max(lower[j], q[j] + sign * size * v[a]))
    return out


@njit(cache=True)
def effective_joints(JF, JC, active):
    """Number of active joints that move the task or a constraint (non-zero Jacobian column);
    joints without influence (e.g. the wrist for a wrist-centre target) do not make a problem
    redundant."""
    big = 0.0
    for a in range(active.shape[0]):
        j = active[a]
        for i in range(JF.shape[0]):
            big = max(big, abs(JF[i, j]))
    count = 0
    for a in range(active.shape[0]):
        j = active[a]
        col = 0.0
        for i in range(JF.shape[0]):
            col = max(col, abs(JF[i, j]))
        for i in range(JC.shape[0]):
            col = max(col, abs(JC[i, j]))
        if col > 1e-12 * big:
            count += 1
    return count


@njit(cache=True)
def _active_columns(JF, active):
    """The columns (m, k) of J_F of the active joints."""
    m = JF.shape[0]
    k = active.shape[0]
    Ja = np.empty((m, k))
    for a in range(k):
        for i in range(m):
            Ja[i, a] = JF[i, active[a]]
    return Ja


@njit(cache=True)
def _gram_cholesky(Ja, shift=0.0):
    """Cholesky factor L (m, m) of G = Ja Jaᵀ + shift·I (m ≤ 6, by hand: no LAPACK call
    overhead in the hot loop) and the smallest pivot ratio min L_ii² / max (Ja Jaᵀ)_ii (0 when
    G is singular)."""
    m, k = Ja.shape
    L = np.zeros((m, m))
    gmax = 0.0
    for i in range(m):
        for j in range(i + 1):
            acc = 0.0
            for a in range(k):
                acc += Ja[i, a] * Ja[j, a]
            if i == j:
                gmax = max(gmax, acc)
                acc += shift
            for r in range(j):
                acc -= L[i, r] * L[j, r]
            if i == j:
                if acc <= 1e-300:
                    return L, 0.0
                L[i, i] = np.sqrt(acc)
            else:
                L[i, j] = acc / L[j, j]
    ratio = np.inf
    for i in range(m):
        ratio = min(ratio, L[i, i] * L[i, i] / gmax)
    return L, ratio


@njit(cache=True)
def _gram_solve(L, y):
    """y ← (L Lᵀ)⁻¹ y in place (forward and back substitution with the Cholesky factor L)."""
    m = L.shape[0]
    for i in range(m):
        for r in range(i):
            y[i] -= L[i, r] * y[r]
        y[i] /= L[i, i]
    for i in range(m - 1, -1, -1):
        for r in range(i + 1, m):
            y[i] -= L[r, i] * y[r]
        y[i] /= L[i, i]


@njit(cache=True)
def _times_columns(Ja, y, a):
    """(Jaᵀ y)_a: column ``a`` of Ja (m, k) times y (m,)."""
    acc = 0.0
    for i in range(Ja.shape[0]):
        acc += Ja[i, a] * y[i]
    return acc


@njit(cache=True)
def _row_space_step(Ja, L, b):
    """x (k,) = Jaᵀ (Ja Jaᵀ)⁻¹ b from the Cholesky factor L of Ja Jaᵀ: the minimum-norm solution
    of Ja x = b."""
    y = b.copy()
    _gram_solve(L, y)
    x = np.empty(Ja.shape[1])
    for a in range(Ja.shape[1]):
        x[a] = _times_columns(Ja, y, a)
    return x


@njit(cache=True)
def min_norm_correction(F, JF, active, damping=0.0):
    """Δq (n,) = −J_aᵀ (J_a J_aᵀ + λI)⁻¹ F over the active joints, λ = ``damping``: the
    minimum-norm Newton step (λ = 0, J of full row rank) or the damped least-squares (LM)
    step; zero when J_a J_aᵀ + λI is singular."""
    out = np.zeros(JF.shape[1])
    Ja = _active_columns(JF, active)
    L, ratio = _gram_cholesky(Ja, damping)
    if ratio == 0.0:
        return out
    x = _row_space_step(Ja, L, F)
    for a in range(active.shape[0]):
        out[active[a]] = -x[a]
    return out


@njit(cache=True)
def newton_step(e, weights, F, JF, dlo, dhi, active):
    """The step of the equality-constrained QP  min ½‖e + Δq‖²_W  s.t.  F + J_F Δq = 0  over the
    active joints (e = q* − q⁰, W = diag(weights)):

        Δq = −e + W⁻¹J_Fᵀ (J_F W⁻¹ J_Fᵀ)⁻¹ (J_F e − F),

    the Newton step −J_F⁻¹F of a square task and the Gauss–Newton (SQP) step of the
    minimum-movement problem of a redundant one, refined once. It is the optimum of the SLA LP's
    quadratic counterpart whenever no bound of the box dlo ≤ Δq ≤ dhi (joint and move limits)
    binds, so the loop takes it instead of the LP then (no extra constraints).

    Returns:
        (ok, Δq (n,)); ok is false when a weight of an active joint is not positive, when
        J_F W⁻¹ J_Fᵀ is (nearly) singular or when Δq leaves the box (the LP decides then).
    """
    n = JF.shape[1]
    m = F.shape[0]
    k = active.shape[0]
    d = np.zeros(n)
    if k < m:
        return False, d
    scale = np.empty(k)  # W^(-1/2) of the active joints
    Js = np.empty((m, k))  # J W^(-1/2) over the active joints
    for a in range(k):
        w = weights[active[a]]
        if not w > 0.0:
            return False, d
        scale[a] = 1.0 / np.sqrt(w)
        for i in range(m):
            Js[i, a] = JF[i, active[a]] * scale[a]
    L, ratio = _gram_cholesky(Js, 0.0)
    if ratio < 1e-12:
        return False, d
    y = np.empty(m)  # J e − F, with J e = Js (W^(1/2) e)
    for i in range(m):
        y[i] = -F[i]
        for a in range(k):
            y[i] += JF[i, active[a]] * e[active[a]]
    _gram_solve(L, y)
    u = np.empty(k)  # W^(1/2) (Δq + e) = Jsᵀ y, then Δq
    for a in range(k):
        u[a] = _times_columns(Js, y, a) * scale[a] - e[active[a]]
    for i in range(m):  # refinement: the residual of the linearised task, removed in the W-norm
        y[i] = F[i]
        for a in range(k):
            y[i] += JF[i, active[a]] * u[a]
    _gram_solve(L, y)
    for a in range(k):
        j = active[a]
        v = u[a] - _times_columns(Js, y, a) * scale[a]
        if not dlo[j] <= v <= dhi[j]:
            d[:] = 0.0
            return False, d
        d[j] = v
    return True, d


NOT_APPLICABLE = -1


@njit(cache=True, inline="always")  # one call site: no linked copy of its own
def _lp_full_closed(grad, F, JF, dlo, dhi, active, rho):
    """The full-step LP of :func:`_lp_full` in closed form when there are no extra constraints
    and the active task Jacobian is square or has one redundant joint (null space of dimension
    ≤ 1) and is well conditioned: Δq = Δq₀ + t·z with Δq₀ = −J⁺F (one refinement step) and z
    the unit null vector; the LP over t is an interval, optimal at the end the movement gradient
    points away from (t = 0 clipped when g·z = 0). With a zero movement gradient (the first
    iteration from the previous configuration) every feasible step is optimal: Δq₀ is returned
    for any number of redundant joints when it fits the box (else the simplex decides).

    Returns (OPTIMAL | INFEASIBLE | NOT_APPLICABLE, Δq (n,)); bounds are met to 1e-9·ρ as in
    the simplex, then Δq is clipped into them.
    """
    n = JF.shape[1]
    m = F.shape[0]
    k = active.shape[0]
    d = np.zeros(n)
    zero_grad = True
    for a in range(k):
        zero_grad = zero_grad and grad[active[a]] == 0.0
    if k < m or (k > m + 1 and not zero_grad):
        return NOT_APPLICABLE, d
    Ja = _active_columns(JF, active)
    L, ratio = _gram_cholesky(Ja, 0.0)
    if ratio < 1e-12:
        return NOT_APPLICABLE, d  # near-singular: the simplex factorises J itself
    d0 = -_row_space_step(Ja, L, F)
    r = F.copy()
    for i in range(m):
        for a in range(k):
            r[i] += Ja[i, a] * d0[a]
    d0 -= _row_space_step(Ja, L, r)
    tol = 1e-9 * rho
    z = np.zeros(k)
    if k > m + 1:  # zero gradient: the minimum-norm step if it fits
        for a in range(k):
            if not dlo[active[a]] - tol <= d0[a] <= dhi[active[a]] + tol:
                return NOT_APPLICABLE, d
    elif k == m + 1:
        best = -1.0
        e = np.zeros(k)
        for b in range(k):  # the unit vector with the largest null-space part
            e[:] = 0.0
            e[b] = 1.0
            cand = e - _row_space_step(Ja, L, Ja[:, b].copy())
            size = np.sqrt(np.sum(cand * cand))
            if size > best:
                best = size
                z = cand / size
    t_lo = -np.inf
    t_hi = np.inf
    for a in range(k):
        lo = dlo[active[a]] - tol - d0[a]
        hi = dhi[active[a]] + tol - d0[a]
        if abs(z[a]) > 1e-12:
            t1, t2 = lo / z[a], hi / z[a]
            t_lo = max(t_lo, min(t1, t2))
            t_hi = min(t_hi, max(t1, t2))
        elif lo > 0.0 or hi < 0.0:
            return INFEASIBLE, d
    if t_lo > t_hi:
        return INFEASIBLE, d
    gz = 0.0
    for a in range(k):
        gz += grad[active[a]] * z[a]
    t = t_hi if gz < 0.0 else (t_lo if gz > 0.0 else min(max(0.0, t_lo), t_hi))
    for a in range(k):
        j = active[a]
        d[j] = min(dhi[j], max(dlo[j], d0[a] + t * z[a]))
    return OPTIMAL, d


@njit(cache=True)
def _weighted_square(w, e):
    """‖e‖²_W = Σ w_j e_j² of (n,) vectors (a loop: no temporaries in the hot loop)."""
    acc = 0.0
    for j in range(e.shape[0]):
        acc += w[j] * e[j] * e[j]
    return acc


@njit(cache=True)
def _max_abs(d):
    """max_j |d_j| of an (n,) vector (0 for n = 0; NaN when an entry is NaN, as np.max)."""
    big = 0.0
    for j in range(d.shape[0]):
        a = abs(d[j])
        if a > big or a != a:
            big = a
    return big


def sla_loop(params, q_start, q_prev, lower, upper, active, weights, rows, opts):
    """Run SLA iterations from ``q_start`` (inside the limits).

    ``evaluate`` is a global of the function: use a copy made by :func:`bind_loop`.

    Args:
        params: data of the evaluator.
        q_start, q_prev: (n,) start and previous configuration (minimum-movement reference).
        lower, upper: (n,) joint limits. active: (k,) int indices of the joints that move.
        weights: (n,) weights W of the movement term. rows: 1, 2 or 3 (see task_norm).
        opts: :func:`sla_options` vector.

    Returns:
        (q (n,), status, iterations, θ, violation, perturbations used).
    """
    q = q_start.copy()
    F, JF, C, JC, ceq = evaluate(params, q)
    return sla_loop_from(params, q, F, JF, C, JC, ceq, q_prev, lower, upper, active, weights,
                         rows, opts)[:6]


def sla_loop_from(params, q, F, JF, C, JC, ceq, q_prev, lower, upper, active, weights, rows,
                  opts):
    """:func:`sla_loop` from ``q`` (n,; not modified) whose kinematics ``evaluate(params, q)``
    = (F, JF, C, JC, ceq) the caller has already evaluated (the restart loop after its LM phase:
    no second evaluation at the same point). ``evaluate`` is a global, as in sla_loop.

    Returns:
        sla_loop's (q, status, iterations, θ, violation, perturbations) and the kinematics
        (F, JF, C, JC, ceq) at that q (a tracked next target starts from them).
    """
    tol = opts[TOL]
    step_tol = opts[STEP_TOL]
    delta = opts[DELTA0]
    delta_max = opts[DELTA_MAX]
    delta_min = opts[DELTA_MIN]
    max_iter = int(opts[MAX_ITERS])
    max_perturb = int(opts[MAX_PERTURB])
    crawl_iters = int(opts[CRAWL_ITERS])
    n = q.shape[0]
    redundant = effective_joints(JF, JC, active) > _count_equalities(F.shape[0], ceq)
    theta = task_norm(F, rows)
    viol = violation(C, ceq)
    e = q - q_prev
    u2 = _weighted_square(weights, e)
    last_step = np.inf
    perturbs = 0
    it = 0
    dlo = np.empty(n)
    dhi = np.empty(n)
    restart = 0.0  # > 0: step aside by this much (rad / m) before the next iteration
    off_fold = False  # the step aside is along the worst-conditioned direction (crawl)
    ref_merit = theta + viol  # merit at the last halving (crawl detection)
    crawl = 0
    while True:
        if restart > 0.0:
            perturbs += 1
            if off_fold:
                q = fold_escape(q, JF, lower, upper, active, restart, perturbs)
            else:
                q = perturbation(q, lower, upper, active, restart, perturbs)
            restart = 0.0
            off_fold = False
            F, JF, C, JC, ceq = evaluate(params, q)
            theta = task_norm(F, rows)
            viol = violation(C, ceq)
            e = q - q_prev
            u2 = _weighted_square(weights, e)
            ref_merit = theta + viol
            crawl = 0
        feasible = theta < tol and viol < tol
        if feasible and (not redundant or last_step < step_tol):
            return q, CONVERGED, it, theta, viol, perturbs, F, JF, C, JC, ceq
        if it >= max_iter:
            return q, MAX_ITER, it, theta, viol, perturbs, F, JF, C, JC, ceq
        it += 1
        for j in range(n):
            dlo[j] = max(lower[j] - q[j], -delta)
            dhi[j] = min(upper[j] - q[j], delta)
        newton = False
        if C.shape[0] == 0:  # no extra constraints: the Newton step when no bound binds
            newton, d = newton_step(e, weights, F, JF, dlo, dhi, active)
        if newton:
            if feasible and _max_abs(d) < step_tol:
                # the task is met and the minimum-movement step is below its tolerance
                return q, CONVERGED, it, theta, viol, perturbs, F, JF, C, JC, ceq
            status, s = OPTIMAL, 1.0
        else:
            status, d, s = sla_lp_step(2.0 * weights * e, F, JF, C, JC, ceq, dlo, dhi, active)
        if status != OPTIMAL:
            delta *= 0.25
            if delta < delta_min:
                return q, CONSTRAINTS, it, theta, viol, perturbs, F, JF, C, JC, ceq
            continue
        full = s >= 1.0 - 1e-9
        if full and redundant and not newton:
            # exact line search of U2 on the null-space part of the step only: the task part
            # (the minimum-norm Newton step) is always taken in full
            d_task = min_norm_correction(F, JF, active, 0.0)
            d_null = d - d_task
            nn = _weighted_square(weights, d_null)
            t_null = 1.0
            if nn > 0.0:
                t_null = min(1.0, max(0.0, -np.sum(weights * (e + d_task) * d_null) / nn))
            d = d_task + t_null * d_null
            t = 1.0 if t_null == 1.0 else t_null
        else:
            t = 1.0
        step = _max_abs(d)
        if step == 0.0:
            if feasible:
                return q, CONVERGED, it, theta, viol, perturbs, F, JF, C, JC, ceq
            if s < 1e-12 and perturbs < max_perturb:
                # singular start or a constraint blocking every move: step aside and retry
                restart = max(1e-3, delta)
                continue
            return (q, (CONSTRAINTS if viol >= tol else STALLED), it, theta, viol, perturbs, F, JF,
                    C, JC, ceq)
        q_new = q + d
        for j in range(n):
            q_new[j] = min(upper[j], max(lower[j], q_new[j]))
        F2, JF2, C2, JC2, ceq2 = evaluate(params, q_new)
        theta2 = task_norm(F2, rows)
        merit = theta + viol
        n_soc = 0
        while redundant and full and theta2 > max(theta, tol) and n_soc < 3:
            # second-order correction: minimum-norm Newton steps back onto the task
            n_soc += 1
            q_c = q_new + min_norm_correction(F2, JF2, active, 0.0)
            inside = True
            for j in range(n):
                inside = inside and lower[j] <= q_c[j] <= upper[j]
            if not inside:
                break
            F3, JF3, C3, JC3, ceq3 = evaluate(params, q_c)
            theta3 = task_norm(F3, rows)
            if theta3 >= theta2:
                break
            q_new, F2, JF2, C2, JC2, ceq2, theta2 = q_c, F3, JF3, C3, JC3, ceq3, theta3
        viol2 = violation(C2, ceq2)
        e2 = q_new - q_prev
        u2_new = _weighted_square(weights, e2)
        merit2 = theta2 + viol2
        if not full:
            # a partial (elastic ℓ₁) step is judged by the ℓ₁ merit it minimises
            merit = elastic_merit(F, C, ceq)
            merit2 = elastic_merit(F2, C2, ceq2)
        # filter: the task residual falls, or it does not grow (beyond tol) and U2 falls
        accept = merit2 <= (1.0 - 1e-4) * merit or (
            merit2 <= max(merit, tol) and u2_new < u2)
        if not accept and newton and not redundant and it < max_iter:
            # watchdog: beside a singular configuration (a UR wrist at q5 ≈ π) the full Newton
            # step of a square task can raise θ on its way into the quadratic basin; it is
            # kept when the Newton step from it lands below (1 − 10⁻⁴)·merit (one iteration)
            for j in range(n):
                dlo[j] = max(lower[j] - q_new[j], -delta)
                dhi[j] = min(upper[j] - q_new[j], delta)
            ahead, d2 = newton_step(e2, weights, F2, JF2, dlo, dhi, active)
            if ahead:
                it += 1
                q_w = q_new + d2
                for j in range(n):
                    q_w[j] = min(upper[j], max(lower[j], q_w[j]))
                F3, JF3, C3, JC3, ceq3 = evaluate(params, q_w)
                theta3 = task_norm(F3, rows)
                if theta3 <= (1.0 - 1e-4) * merit:
                    q_new, F2, JF2, C2, JC2, ceq2, theta2 = q_w, F3, JF3, C3, JC3, ceq3, theta3
                    viol2 = 0.0  # no extra constraints on the Newton path
                    e2 = q_new - q_prev
                    u2_new = _weighted_square(weights, e2)
                    step = _max_abs(d2)
                    accept = True
        if accept:
            q, F, JF, C, JC, ceq = q_new, F2, JF2, C2, JC2, ceq2
            theta, viol, e, u2 = theta2, viol2, e2, u2_new
            last_step = step
            if theta + viol <= 0.5 * ref_merit or (theta < tol and viol < tol):
                ref_merit = theta + viol
                crawl = 0
            else:
                crawl += 1
                if crawl >= crawl_iters:
                    # accepted steps that hardly reduce the residual: a saddle of the
                    # linearisation (singular fold); step aside like a stall
                    if perturbs >= max_perturb:
                        return q, STALLED, it, theta, viol, perturbs, F, JF, C, JC, ceq
                    restart = 0.05 * 2.0 ** perturbs
                    off_fold = True
                    delta = opts[DELTA0]
                    continue
            if t < 1.0:
                # the movement line search cut the step: Δ follows the step actually needed
                delta = min(delta_max, max(2.0 * step, 1e3 * delta_min))
            elif not full or step >= 0.99 * delta:
                delta = min(delta_max, 2.0 * delta)
        else:
            if feasible:
                # the task is met and no movement step improves U2 any further
                return q, CONVERGED, it, theta, viol, perturbs, F, JF, C, JC, ceq
            delta *= 0.25
            if delta < delta_min:
                if perturbs >= max_perturb:
                    return q, STALLED, it, theta, viol, perturbs, F, JF, C, JC, ceq
                # stalled at a local minimum of the residual (typically on a singular fold):
                # step aside by 3°, 6°, 12°… and restart the move limit
                restart = 0.05 * 2.0 ** perturbs
                delta = opts[DELTA0]


evaluate = None  # the kinematics evaluator of sla_loop; bound per copy by bind_loop


def bind(template, name: str, **globals_):
    """A copy of the function ``template`` whose module globals ``globals_`` (e.g.
    ``evaluate``, ``sla_solve``) are replaced.

    Plain Python as returned; wrap it in ``njit(cache=True)`` for compiled evaluators (the bound
    functions are then ordinary globals of the compiled code, so numba caches it on disk)."""
    glob = dict(template.__globals__)
    glob.update(globals_)
    fn = types.FunctionType(template.__code__, glob, name, template.__defaults__)
    fn.__qualname__ = name
    fn.__doc__ = template.__doc__
    return fn


def bind_loop(evaluator, name: str, wrap=None):
    """Copies of (:func:`sla_loop`, :func:`sla_loop_from`) whose global ``evaluate`` is
    ``evaluator`` (see :func:`bind`), each wrapped in ``wrap`` (e.g. ``njit(cache=True)``; None:
    plain Python); the loop calls that copy of sla_loop_from."""
    wrap = wrap or (lambda f: f)
    start = wrap(bind(sla_loop_from, f"{name}_from", evaluate=evaluator))
    return wrap(bind(sla_loop, name, evaluate=evaluator, sla_loop_from=start)), start
