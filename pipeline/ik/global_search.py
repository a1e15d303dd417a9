"""Cold-start (global) position IK: a damped least-squares first phase and well-spread restarts.

Why SLA stalls from cold starts (diagnosed on ur5, ur10, panda, iiwa): mostly the joint limits.
From a random start inside the limits many descents run into a limit — also on the UR arms,
whose ±2π limits are crossed by the short way to a solution's branch. SLA keeps every iterate
inside the limits, so its step (the ℓ₁ elastic LP inside the move limits) is pinned there, no
step in the box gives the 10⁻⁴ relative merit decrease its filter asks for, the move limit is
quartered below its minimum and the solve ends "stalled (move limit below its minimum)".
Measured on 60 cold full-pose targets: local SLA solves 47 % on the UR5 (57 % Panda) with the
limits and 77 % (87 %) with them removed; an LM iteration with its steps clipped into the limits
reaches a solution's basin from 45 % of the UR5 starts, without the limits from 90 %. A revolute
solution outside its limits is the same pose shifted by whole turns.
So the first phase from far starts is LM (damped Gauss–Newton on ½‖F‖², damping
λ = w·½‖F‖²) *without* the limits, its result shifted by multiples of 2π into them
(:func:`wrap_into_limits`); SLA takes over near the solution for the exact, limit- and
constraint-respecting finish. A result that no shift brings inside (tight limits, e.g. the
Panda) is clipped and finished by SLA when it is at most ``clip_tol`` outside, else it goes to
the next start.

:func:`global_loop` (written once, bound per evaluator with :func:`pipeline.ik.sla_core.bind`)
tries the starts in order and stops at the first converged one:

- start 0 is the caller's start (when tracking: the previous solution); if its residual is
  below ``far`` it goes straight to SLA (the local solve of :func:`sla_loop`, unchanged), and
  with ``lm_after_local`` (tracking), when that fails (typically stalled beside a singular
  fold, where the damped LM step is the robust one), to the LM phase from the same start;
- every other start is the next point of a scrambled Halton sequence inside the limits
  (deterministic given ``seed``; an unlimited side spans 2π from the other, or [−π, π]);
- from a far start, LM steps (without the limits) run down to ``polish`` while they make
  progress (``progress_iters``), for at most ``lm_iters`` steps or until the damping blows
  up; below ``switch`` the 2π wrap and SLA follow. The wrap picks, among the whole-turn shifts
  that fit the limits, the one nearest the caller's reference ``q_prev``: a tracked path does
  not jump by a full turn where a joint's range spans more than 2π (the UR arms' ±2π).

The best iterate (lowest residual + violation) is returned when no start converges.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from .sla_core import (CONVERGED, MAX_ITERS, MAX_PERTURB, STALLED, fold_escape,
                       min_norm_correction, task_norm, violation)

_PRIMES = np.array([2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71,
                    73, 79, 83, 89, 97, 101, 103, 107, 109, 113], dtype=np.int64)


class SearchOptions(NamedTuple):
    """Options of :func:`global_loop` (build with :func:`search_options`: it fixes the types,
    so that every set of values is one compiled signature).

    Attributes:
        far: residual (m / rad) of the caller's start above which it gets the LM first phase
            (inf: every caller's start gets the local SLA solve first).
        switch: residual an LM phase must reach for SLA to take over.
        lm_iters: LM steps per start.
        seed: scrambling of the restart sequence (a non-negative integer; 0 = plain Halton).
        finish_perturb, finish_iters: the SLA loop's restarts (perturbations) and iterations
            after an LM phase (a start that does not converge soon is left for the next one).
        move_from_start: minimum movement after an LM phase refers to the caller's reference
            (true) or to the LM solution (false: any solution of the branch found).
        damping, damping_min: initial and smallest weight w of the LM damping λ = w·½‖F‖².
        progress_iters: an LM phase whose residual has not halved in this many steps is
            abandoned (a local minimum or a long valley: the next start is cheaper).
        clip_tol: an LM solution that lies outside the limits even after wrapping, but by at
            most this much (rad / m), is clipped into them and finished by SLA (a redundant
            arm moves along its self-motion to a solution inside); farther out, the next
            start follows.
        lm_after_local: when the local solve from a near caller's start fails, run the LM
            phase from that same start before the restarts (tracking samples after the first:
            the start is the previous solution, one task step away).
        repair_iters, repair_max: an LM solution more than ``clip_tol`` but at most
            ``repair_max`` outside the limits gets up to ``repair_iters`` steps of
            :func:`limit_repair` (0: none); farther out, repairing costs more than the next
            start (measured on the Panda: the median doubles when every LM solution is repaired).
        repair_from: the first start index whose LM solution may be repaired (the first
            starts are cheaper to replace than to repair: the median stays that of no repair).
        polish: residual down to which LM goes on while it converges (θ halving within
            ``progress_iters`` steps): below ``switch`` its quadratic steps are cheaper than
            SLA's LPs (paired on 2000 cold targets per arm: medians 3–9 % lower than stopping at
            ``switch``), and SLA then only confirms or finishes the limits and constraints.
    """

    far: float = 1e-2
    switch: float = 1e-3
    lm_iters: int = 40
    seed: int = 0
    finish_perturb: int = 1
    finish_iters: int = 200
    move_from_start: bool = False
    damping: float = 1.0
    progress_iters: int = 10
    damping_min: float = 1e-3
    clip_tol: float = 0.05
    lm_after_local: bool = False
    repair_iters: int = 30
    repair_max: float = 0.3
    repair_from: int = 8
    polish: float = 1e-11


    def vector(self) -> np.ndarray:
        """The options as the float vector the compiled entries take from Python (a vector
        dispatches in 0.4 µs, a 16-field named tuple in 4 µs); :func:`unpack_search` inverts
        it inside."""
        return np.array(self, dtype=float)


@njit(cache=True, inline="always")
def unpack_search(v):
    """The :class:`SearchOptions` of :meth:`SearchOptions.vector` ``v`` (16,) (inside the
    compiled entries; plain Python through ``unpack_search.py_func``)."""
    return SearchOptions(v[0], v[1], int(v[2]), int(v[3]), int(v[4]), int(v[5]), v[6] != 0.0,
                         v[7], int(v[8]), v[9], v[10], v[11] != 0.0, int(v[12]), v[13],
                         int(v[14]), v[15])


def search_options(**values) -> SearchOptions:
    """:class:`SearchOptions` with ``values`` (by name; the others default), each converted to
    its field's type (float, int or bool). Raises TypeError for an unknown name."""
    unknown = set(values) - set(SearchOptions._fields)
    if unknown:
        raise TypeError(f"search_options: unknown option(s) {sorted(unknown)}; the options are "
                        f"{', '.join(SearchOptions._fields)}")
    base = SearchOptions()._replace(**values)
    return SearchOptions(*(type(d)(v) for d, v in zip(SearchOptions(), base)))


class LMOptions(NamedTuple):
    """Options of the one Levenberg–Marquardt descent, :func:`lm_phase`.

    Attributes:
        iters: steps (accepted or rejected). target: θ below which it stops (m / rad).
        damping, damping_min, damping_max: initial, smallest and largest weight w of the
            damping λ = w·½‖F‖² (÷10 after an accepted step, ×10 after a rejected one; the
            descent stops when w exceeds ``damping_max``).
        progress_iters: stop when θ has not halved in this many steps.
        inside: reject steps that leave the joint limits (false: the limits are ignored and the
            caller wraps the result into them).
        violation_tol: reject steps whose extra-constraint violation is not below this (inf:
            the constraints are not evaluated).
    """

    iters: int
    target: float
    damping: float
    damping_min: float
    damping_max: float
    progress_iters: int
    inside: bool
    violation_tol: float


@njit(cache=True)
def halton_start(index, lower, upper, seed, out):
    """Point ``index`` ≥ 1 of the Halton sequence (bases 2, 3, 5, …), shifted modulo 1 by a
    seed-dependent vector (Cranley–Patterson rotation; none for seed 0), mapped into the
    middle 96 % of [lower, upper] (an unlimited side: 2π from the other, or ±π) and written to ``out`` (n,)."""
    n = lower.shape[0]
    state = np.uint64(seed) * np.uint64(6364136223846793005) + np.uint64(1442695040888963407)
    for j in range(n):
        base = _PRIMES[j % _PRIMES.shape[0]]
        f = 1.0
        r = 0.0
        i = index
        while i > 0:
            f /= base
            r += f * (i % base)
            i //= base
        state = state * np.uint64(6364136223846793005) + np.uint64(1442695040888963407)
        shift = float(state >> np.uint64(11)) / 9007199254740992.0 if seed != 0 else 0.0
        u = r + shift
        u -= np.floor(u)
        lo, hi = lower[j], upper[j]
        if not np.isfinite(lo):
            lo = hi - 2.0 * np.pi if np.isfinite(hi) else -np.pi
        if not np.isfinite(hi):
            hi = lo + 2.0 * np.pi
        out[j] = lo + (hi - lo) * (0.02 + 0.96 * u)


@njit(cache=True)
def wrap_into_limits(q, lower, upper, period, ref, clip=True):
    """``q`` with each joint of period > 0 (revolute: 2π) shifted by whole periods into
    [lower, upper] (the same pose), choosing among the shifts that fit the one nearest ``ref``
    (n,) (the previous configuration: no needless full turn between tracking samples); a joint
    no shift brings inside is clipped into its limits (left outside with ``clip=False``).
    Returns (q (n,), the largest distance a joint lies outside, rad / m: 0 when every joint
    fits, round-off of the shift aside)."""
    out = q.copy()
    excess = 0.0
    for j in range(q.shape[0]):
        v = q[j]
        p = period[j]
        if p > 0.0:
            k_lo = np.ceil((lower[j] - v) / p)
            k_hi = np.floor((upper[j] - v) / p)
            if k_lo <= k_hi:
                v += p * min(k_hi, max(k_lo, np.round((ref[j] - v) / p)))
        if v < lower[j] or v > upper[j]:
            gap = max(lower[j] - v, v - upper[j])
            if gap > 1e-12 * (1.0 + abs(v)):   # more than the round-off of the shift
                excess = max(excess, gap)
            if clip:
                v = min(upper[j], max(lower[j], v))
        out[j] = v
    return out, excess


FOLD_SIZES = np.array([0.4, 0.8])  # rad (m): moves off a fold along J's worst direction


def lm_phase(params, q_start, lower, upper, active, rows, lm):
    """The one Levenberg–Marquardt descent (damped Gauss–Newton on ½‖F‖², every LM of the
    package: the first phase of the restart loop and ``ik=lsm``) from ``q_start`` until
    θ < ``lm.target``: step Δq = −J_aᵀ(J_a J_aᵀ + λI)⁻¹F with λ = w·½‖F‖² + 10⁻¹² (the damping
    vanishes with the residual: quadratic convergence at a zero-residual solution), accepted
    when ‖F‖ falls (and, ``lm.inside``, the step stays inside [``lower``, ``upper``]; with a
    finite ``lm.violation_tol``, the constraint violation stays below it); w from
    ``lm.damping``, ÷10 after an accepted step (down to ``lm.damping_min``), ×10 after a
    rejected one. Stops after ``lm.iters`` steps, when w exceeds ``lm.damping_max`` or when θ
    has not halved in the last ``lm.progress_iters`` steps (a valley or a local minimum). The
    restart loop runs it without the limits (clipping the steps into the limits blocks the
    descent path of about half the starts) and wraps the result into them.

    ``evaluate`` is a global of the function: use a copy made by :func:`~pipeline.ik.sla_core.bind`.

    Returns:
        (q (n,), θ, steps taken).
    """
    F, JF, C, JC, ceq = evaluate(params, q_start)
    return lm_descent(params, q_start, F, JF, C, JC, ceq, lower, upper, active, rows, lm)[:3]


def lm_descent(params, q_start, F, JF, C, JC, ceq, lower, upper, active, rows, lm):
    """:func:`lm_phase` from ``q_start`` (not modified) whose kinematics ``evaluate(params,
    q_start)`` = (F, JF, C, JC, ceq) the caller has already evaluated. Returns (q, θ, steps, and
    the kinematics (F, JF, C, JC, ceq) at q: what the SLA loop that follows starts from)."""
    q = q_start.copy()
    E = 0.5 * np.sum(F * F)
    theta = task_norm(F, rows)
    theta_ref = theta  # θ at the last halving
    it_ref = 0
    w = lm.damping
    it = 0
    while theta >= lm.target and it < lm.iters:
        if it - it_ref >= lm.progress_iters:
            break  # θ has not halved in the last progress_iters steps
        it += 1
        q_new = q + min_norm_correction(F, JF, active, w * E + 1e-12)
        ok = not lm.inside or inside_limits(q_new, lower, upper, 0.0)
        if ok:
            F2, JF2, C2, JC2, ceq2 = evaluate(params, q_new)
            E2 = 0.5 * np.sum(F2 * F2)
            ok = E2 < E and (lm.violation_tol == np.inf or
                             violation(C2, ceq2) < lm.violation_tol)
        if ok:
            q, F, JF, C, JC, ceq, E = q_new, F2, JF2, C2, JC2, ceq2, E2
            theta = task_norm(F, rows)
            w = max(w * 0.1, lm.damping_min)
            if theta <= 0.5 * theta_ref:
                theta_ref, it_ref = theta, it
        else:
            w *= 10.0
            if w > lm.damping_max:
                break
    return q, theta, it, F, JF, C, JC, ceq


@njit(cache=True)
def same_point(a, b):
    """Whether the configurations ``a`` and ``b`` (n,) are the same numbers, joint by joint
    (the sign of a zero too; NaN never): the kinematics evaluated at one hold for the other."""
    for j in range(a.shape[0]):
        if a[j] != b[j] or math.copysign(1.0, a[j]) != math.copysign(1.0, b[j]):
            return False
    return True


@njit(cache=True)
def inside_limits(q, lower, upper, tol):
    """Whether lower − tol ≤ q ≤ upper + tol for every joint (compiled: no NumPy call overhead;
    the test of RobotModel.within_limits)."""
    for j in range(q.shape[0]):
        if not lower[j] - tol <= q[j] <= upper[j] + tol:
            return False
    return True


def limit_repair(params, q_start, lower, upper, active, rows, iters, tol):
    """Move an LM solution q_start (already wrapped by whole turns) that lies outside the joint
    limits back inside along the task's null space, keeping the task: per step
    Δq = −J⁺F − (I − J⁺J)·v with v the excess over the limits (v_j = q_j − clip(q_j)), the
    joints' largest move capped at 0.2 rad (m). A redundant arm slides along its self-motion
    into the box where that is possible. Stops when no joint is more than ``tol`` outside, after
    ``iters`` steps, or when the excess stops falling.

    ``evaluate`` is a global of the function: use a copy made by :func:`~pipeline.ik.sla_core.bind`.

    Returns:
        (q (n,), θ at q).
    """
    n = q_start.shape[0]
    q = q_start.copy()
    v = np.zeros(n)
    F, JF, C, JC, ceq = evaluate(params, q)
    best = np.inf
    for _ in range(iters):
        excess = 0.0
        for j in range(n):
            v[j] = q[j] - min(upper[j], max(lower[j], q[j]))
            excess = max(excess, abs(v[j]))
        if excess <= tol or excess >= best:
            break
        best = excess
        Jv = np.zeros(F.shape[0])        # J v by hand: no BLAS call in the kernels
        for i in range(F.shape[0]):
            for j in range(n):
                Jv[i] += JF[i, j] * v[j]
        d = min_norm_correction(F, JF, active, 1e-12) - v - min_norm_correction(Jv, JF, active,
                                                                                  1e-12)
        big = np.max(np.abs(d))
        if big > 0.2:
            d *= 0.2 / big
        q = q + d
        F, JF, C, JC, ceq = evaluate(params, q)
    return q, task_norm(F, rows)


def global_loop(params, q_start, q_prev, lower, upper, period, active, weights, rows, opts,
                gopts, first, count):
    """Starts ``first`` … ``first + count − 1`` (0 = ``q_start``, then Halton points) until one
    converges: LM first phase from far starts (its result wrapped into the limits: ``period``
    (n,) is 2π for revolute joints, 0 for prismatic ones), then the SLA loop (``opts``: its
    options vector, :func:`~pipeline.ik.sla_core.sla_options`; ``gopts``: the
    :class:`SearchOptions`).

    ``search_from`` (:func:`global_loop_from` bound to the same evaluator) is a global of the
    function: use a copy made by :func:`~pipeline.ik.sla_core.bind`.

    Returns:
        (q (n,), status, iterations (LM + SLA, all starts), θ, violation, index of the start of
        ``q`` (−1 when none ran)).
    """
    n = q_start.shape[0]
    none = np.empty(0)
    return search_from(params, q_start, none, np.empty((0, n)), none, np.empty((0, n)), none,
                       False, q_prev, lower, upper, period, active, weights, rows, opts, gopts,
                       first, count)[:6]


def global_loop_from(params, q_start, F_start, JF_start, C_start, JC_start, ceq_start, known,
                     q_prev, lower, upper, period, active, weights, rows, opts, gopts, first,
                     count):
    """:func:`global_loop`, given the kinematics ``evaluate(params, q_start)`` = (F_start,
    JF_start, C_start, JC_start, ceq_start) when ``known`` (else they are not read): a tracked
    target whose start, the previous solution, was evaluated by the previous solve.

    Each point's kinematics are evaluated once: the start's serve its distance test, local
    solve, LM phase and fold escapes; an LM solution's serve the SLA loop that finishes it.

    ``evaluate``, ``lm_descent``, ``limit_repair`` and ``sla_solve_from``
    (:func:`~pipeline.ik.sla_core.sla_loop_from`) are globals of the function: use a copy made
    by :func:`~pipeline.ik.sla_core.bind`.

    Returns:
        global_loop's six values, the kinematics (F, JF, C, JC, ceq) at the returned q, and
        whether they are those (true for a converged q the loop evaluated as it is; else the
        start's are returned, not valid for q).
    """
    n = q_start.shape[0]
    far = gopts.far
    switch = gopts.switch
    seed = gopts.seed
    lm = LMOptions(gopts.lm_iters, gopts.polish, gopts.damping, gopts.damping_min, 1e6,
                   gopts.progress_iters, False, np.inf)
    best_q = q_start.copy()
    best_status = STALLED
    best_merit = np.inf
    best_theta = np.inf
    best_viol = np.inf
    best_start = -1
    total = 0
    start = np.empty(n)
    finish = opts.copy()
    finish[MAX_PERTURB] = gopts.finish_perturb
    finish[MAX_ITERS] = gopts.finish_iters
    # restarts configured (more than the one start): LM fallbacks after a failed local solve
    lm_after_local = gopts.lm_after_local and first + count > 1
    local = opts
    if lm_after_local:
        # tracking with restarts: the local solve's own step-aside restarts (each a crawl of
        # some twenty iterations) are left to the LM fallbacks
        local = opts.copy()
        local[MAX_PERTURB] = min(opts[MAX_PERTURB], gopts.finish_perturb)
    for r in range(first, first + count):
        if r == 0:
            start[:] = q_start
        else:
            halton_start(r, lower, upper, seed, start)
        lm_starts = 1
        # (F, JF, C, JC, ceq): the kinematics at start, evaluated once for whichever of the
        # distance test, the local solve, the LM phase and the fold escapes needs it first
        at_start = known and r == 0
        if at_start:
            F, JF, C, JC, ceq = F_start, JF_start, C_start, JC_start, ceq_start
        near = False
        if r == 0:  # far = inf: every caller's start is near, no evaluation needed to know it
            near = far == np.inf
            if not near:
                F, JF, C, JC, ceq = evaluate(params, start)
                at_start = True
                near = task_norm(F, rows) + violation(C, ceq) < far
        if near:
            # a near start (tracking: the previous solution): the plain local solve first
            if not at_start:
                F, JF, C, JC, ceq = evaluate(params, start)
                at_start = True
            q, status, it, theta, viol, _, F1, JF1, C1, JC1, ceq1 = sla_solve_from(
                params, start.copy(), F, JF, C, JC, ceq, q_prev, lower, upper, active, weights,
                rows, local)
            total += it
            if status == CONVERGED:
                return q, status, total, theta, viol, r, F1, JF1, C1, JC1, ceq1, True
            if theta + viol < best_merit:
                best_q, best_status, best_theta, best_viol = q, status, theta, viol
                best_merit = theta + viol
                best_start = r
            if not lm_after_local:
                continue
            # failed (typically beyond a singular fold of the previous solution's branch): LM
            # from the start itself and from both sides of it along J's worst-conditioned
            # direction (where the other branch of the fold lies), before the far restarts
            lm_starts = 1 + 2 * FOLD_SIZES.shape[0]
        for c in range(lm_starts):
            if c == 0:
                if not at_start:
                    F, JF, C, JC, ceq = evaluate(params, start)
                    at_start = True
                lm_from, F0, JF0, C0, JC0, ceq0 = start, F, JF, C, JC, ceq
            else:
                lm_from = fold_escape(start, JF, lower, upper, active, FOLD_SIZES[(c - 1) // 2], c)
                F0, JF0, C0, JC0, ceq0 = evaluate(params, lm_from)
            q_lm, theta, its, F0, JF0, C0, JC0, ceq0 = lm_descent(
                params, lm_from, F0, JF0, C0, JC0, ceq0, lower, upper, active, rows, lm)
            total += its
            q0, excess = wrap_into_limits(q_lm, lower, upper, period, q_prev, np.bool_(False))
            if (r >= gopts.repair_from and theta < switch and
                    gopts.clip_tol < excess <= gopts.repair_max):
                # outside the limits: slide along the self-motion into them, if possible
                q0, theta = limit_repair(params, q0, lower, upper, active, rows,
                                         gopts.repair_iters, gopts.clip_tol)
            q0, excess = wrap_into_limits(q0, lower, upper, period, q_prev, np.bool_(True))
            # the LM's kinematics hold for q0 unless the wrap, repair or clip moved it
            moved = not same_point(q0, q_lm)
            if theta >= switch or excess > gopts.clip_tol:
                if theta < best_merit:
                    if moved:
                        F0, JF0, C0, JC0, ceq0 = evaluate(params, q0)
                    best_q, best_status, best_theta = q0, STALLED, theta
                    best_viol = violation(C0, ceq0)
                    best_merit = theta + best_viol
                    best_start = r
                continue
            if moved:
                F0, JF0, C0, JC0, ceq0 = evaluate(params, q0)
            ref = q_prev if gopts.move_from_start else q0
            q, status, it, theta, viol, _, F1, JF1, C1, JC1, ceq1 = sla_solve_from(
                params, q0, F0, JF0, C0, JC0, ceq0, ref, lower, upper, active, weights, rows,
                finish)
            total += it
            if status == CONVERGED:
                # the same pose without a needless full turn away from the reference
                q_w = wrap_into_limits(q, lower, upper, period, q_prev, np.bool_(True))[0]
                return (q_w, status, total, theta, viol, r, F1, JF1, C1, JC1, ceq1,
                        same_point(q_w, q))
            if theta + viol < best_merit:
                best_q, best_status, best_theta, best_viol = q, status, theta, viol
                best_merit = theta + viol
                best_start = r
    return (best_q, best_status, total, best_theta, best_viol, best_start, F_start, JF_start,
            C_start, JC_start, ceq_start, False)


evaluate = None  # the kinematics evaluator; bound per copy by bind
sla_solve_from = None  # sla_core.sla_loop_from bound to the same evaluator
search_from = None  # global_loop_from bound to the same evaluator (global_loop's)
