"""Successive Linear Approximation (SLA) for general smooth nonlinear programs.

    minimise f(x)  s.t.  g(x) ≤ 0,  h(x) = 0,  lb ≤ x ≤ ub

Each iteration linearises f, g and h at x* and solves, with the shared two-phase simplex, the LP

    min ∇f·d + μ·(Σ u_i + Σ (v⁺_j + v⁻_j))
    s.t. g + J_g d ≤ u,  h + J_h d = v⁺ − v⁻,  u, v± ≥ 0,
         max(lb − x*, −Δ) ≤ d ≤ min(ub − x*, Δ)          (move limits Δ)

(the elastic variables u, v keep the LP feasible when the linearised constraints cannot be met
inside the move limits). The step is accepted when the exact ℓ₁ merit f + μ·(Σ g⁺ + Σ|h|)
decreases by a fraction of the LP's predicted decrease; Δ grows after good steps and shrinks
after rejected ones (a trust region on the move limits). Converges to vertex solutions in a few
Newton-like steps (e.g. the unit example of docs/method.md §4.1, optimum (4, 3), f = −66).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from .simplex import OPTIMAL, linprog


@dataclass
class SLAResult:
    """Outcome of :func:`sla_minimize`: x (n,), f(x), the largest constraint violation,
    success, iterations and a message."""

    x: np.ndarray
    fun: float
    violation: float
    success: bool
    iterations: int
    message: str


def _vals(fn, jac, x, n):
    if fn is None:
        return np.zeros(0), np.zeros((0, n))
    v = np.atleast_1d(np.asarray(fn(x), float))
    return v, np.asarray(jac(x), float).reshape(v.shape[0], n)


def sla_minimize(f: Callable, grad: Callable, g: Callable | None = None,
                 jac_g: Callable | None = None, h: Callable | None = None,
                 jac_h: Callable | None = None, x0=None, lb=None, ub=None, *,
                 move_limit: float = 1.0, penalty: float | None = None, tol: float = 1e-10,
                 max_iter: int = 200) -> SLAResult:
    """Minimise f under g(x) ≤ 0, h(x) = 0 and bounds by SLA (see the module docstring).

    Args:
        f, grad: objective and its gradient (n,). g, jac_g / h, jac_h: constraint values (p,) /
            (r,) and Jacobians (p, n) / (r, n), or None.
        x0: (n,) start. lb, ub: (n,) bounds (default ±inf).
        move_limit: initial move limit Δ (units of x). penalty: μ of the merit (default
            100·(1 + ‖∇f(x0)‖∞)). tol: stop when the step and the violation are below tol.
    """
    x = np.asarray(x0, float).copy()
    n = x.size
    lo = np.full(n, -np.inf) if lb is None else np.asarray(lb, float)
    hi = np.full(n, np.inf) if ub is None else np.asarray(ub, float)
    x = np.clip(x, lo, hi)
    mu = 100.0 * (1.0 + np.max(np.abs(grad(x)))) if penalty is None else float(penalty)
    delta = float(move_limit)

    def merit(xv):
        gv, _ = _vals(g, jac_g, xv, n) if g is not None else (np.zeros(0), None)
        hv = np.atleast_1d(np.asarray(h(xv), float)) if h is not None else np.zeros(0)
        viol = np.sum(np.maximum(gv, 0.0)) + np.sum(np.abs(hv))
        return float(f(xv)) + mu * viol, viol

    phi, viol = merit(x)
    for it in range(1, max_iter + 1):
        gv, Jg = _vals(g, jac_g, x, n)
        hv, Jh = _vals(h, jac_h, x, n)
        p, r = gv.size, hv.size
        # variables: d (n), u (p), v+ (r), v- (r)
        c = np.concatenate([grad(x), np.full(p + 2 * r, mu)])
        d_lo = np.maximum(lo - x, -delta)
        d_hi = np.minimum(hi - x, delta)
        lbs = np.concatenate([d_lo, np.zeros(p + 2 * r)])
        ubs = np.concatenate([d_hi, np.full(p + 2 * r, np.inf)])
        A_ub = np.hstack([Jg, -np.eye(p), np.zeros((p, 2 * r))]) if p else None
        A_eq = np.hstack([Jh, np.zeros((r, p)), -np.eye(r), np.eye(r)]) if r else None
        lp = linprog(c, A_ub, -gv if p else None, A_eq, -hv if r else None, lbs, ubs)
        if lp.status != OPTIMAL:
            return SLAResult(x, float(f(x)), viol, False, it, f"LP {lp.status_name}")
        d = lp.x[:n]
        predicted = phi - (float(f(x)) + lp.fun)  # merit minus its linear model at d
        x_new = np.clip(x + d, lo, hi)
        phi_new, viol_new = merit(x_new)
        step = float(np.max(np.abs(d))) if n else 0.0
        if predicted <= 1e-14 * (1.0 + abs(phi)) or step < tol:
            if viol < max(tol, 1e-9):
                return SLAResult(x, float(f(x)), viol, True, it, "converged")
            delta *= 0.5
            if delta < 1e-14:
                return SLAResult(x, float(f(x)), viol, False, it,
                                 "infeasible: cannot reduce the constraint violation")
            continue
        if phi - phi_new >= 0.1 * predicted:
            if phi - phi_new >= 0.75 * predicted and step >= 0.99 * delta:
                delta *= 2.0
            x, phi, viol = x_new, phi_new, viol_new
        else:
            delta = 0.5 * step
    return SLAResult(x, float(f(x)), viol, False, max_iter, "iteration limit reached")
