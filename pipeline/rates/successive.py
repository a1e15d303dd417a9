"""Successive linearisation for rate problems with nonlinear constraints g(x) ≤ 0.

Objective ½‖J x − b‖² (exactly quadratic). At the iterate x_k every nonlinear constraint is
replaced by its linearisation g(x_k) + ∇g(x_k)(x − x_k) ≤ 0 and the step is limited by move
limits |x − x_k| ≤ Δ; the linear bounds and rows are kept as they are. The subproblem is a QP
solved by the own active-set solver (:mod:`pipeline.optim.qp`). Its Hessian is
JᵀJ + εI (proximal term ε‖x − x_k‖², ε = ``eps_rel``·trace(JᵀJ)/n, which vanishes at the
fixed point), plus, with ``curvature``, Σ μ_i ∇²g_i(x_k) with the multipliers μ of the previous
subproblem and ∇²g_i from central differences of ∇g: the linearisation then converges
quadratically instead of zig-zagging along a curved constraint. A step is accepted when it
lowers the exact-penalty merit f(x) + ν Σ max(0, g_i(x)); otherwise Δ is halved.
Converged when the step is below ``tol``·max(1, |x|) and max g ≤ ``tol``·max(1, |g(x_0)|).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from ..optim.qp import OPTIMAL, qp_solve
from .arrays import ProblemArrays
from .least_squares import normal_equations


class SLAOutcome(NamedTuple):
    """x (n,), converged, iterations (accepted + rejected subproblems), message."""

    x: np.ndarray
    converged: bool
    iterations: int
    message: str


def _constraint_hessian(dg: Callable, x: np.ndarray, mu: np.ndarray, h: float) -> np.ndarray:
    """Σ_i μ_i ∇²g_i(x) (n, n) by central differences of dg, symmetrised."""
    n = x.shape[0]
    W = np.zeros((n, n))
    for j in range(n):
        e = np.zeros(n)
        e[j] = h
        W[:, j] = mu @ (np.atleast_2d(dg(x + e)) - np.atleast_2d(dg(x - e))) / (2.0 * h)
    return 0.5 * (W + W.T)


def sla_solve(arrays: ProblemArrays, g: Callable, dg: Callable, x0: np.ndarray,
              eps_rel: float = 1e-6, move_limit: float | None = None, max_iter: int = 100,
              tol: float = 1e-10, curvature: bool = True) -> SLAOutcome:
    """Minimise ½‖J x − b‖² s.t. bounds, A_ub x ≤ b_ub and g(x) ≤ 0, from x0 (n,).

    Args:
        arrays: the linear part of the problem. g: x ↦ (p,), dg: x ↦ (p, n).
        move_limit: initial Δ (units of x); None: max(1e-8, |x_lin − x0|∞) with x_lin the
            solution without the nonlinear constraints.
    """
    J, b, lower, upper, A_ub, b_ub, _ = arrays
    n = J.shape[1]
    H, f, eps = normal_equations(J, b, eps_rel)
    no_eq, no_rhs = np.zeros((0, n)), np.zeros(0)

    def objective(x: np.ndarray) -> float:
        return float(0.5 * x @ H @ x + f @ x)

    x = np.array(x0, dtype=float)
    if move_limit is None:
        st, x_lin, _, _ = qp_solve(H, f, A_ub, b_ub, no_eq, no_rhs, lower, upper, eps, 20, 0,
                                   1e-12, x)
        move_limit = max(1e-8, float(np.max(np.abs(x_lin - x))))
    delta = float(move_limit)
    g0 = np.atleast_1d(g(x))
    g_tol = tol * max(1.0, float(np.max(np.abs(g0))))
    mu = np.zeros(g0.shape[0])
    nu = 0.0
    it = 0
    for it in range(1, max_iter + 1):
        gx = np.atleast_1d(g(x))
        G = np.atleast_2d(dg(x))
        Hk = H + eps * np.eye(n)
        if curvature and np.any(mu > 0):
            Hk = Hk + _constraint_hessian(dg, x, mu, 1e-4 * max(float(np.max(np.abs(x))), 1e-6))
            lam_min = float(np.linalg.eigvalsh(Hk)[0])
            if lam_min < eps:
                Hk = Hk + (eps - lam_min) * np.eye(n)
        grad = H @ x + f
        rows = np.vstack([G, A_ub]) if A_ub.shape[0] else G
        rhs = np.concatenate([-gx, b_ub - A_ub @ x]) if A_ub.shape[0] else -gx
        lo = np.maximum(lower - x, -delta)
        hi = np.minimum(upper - x, delta)
        status, d, lam, _ = qp_solve(Hk, grad, np.ascontiguousarray(rows), rhs, no_eq, no_rhs,
                                     lo, hi, 0.0, 1, 0, 1e-12, np.zeros(n))
        if status != OPTIMAL:
            # the linearisation is infeasible within the move limits: widen them
            delta *= 2.0
            if delta > 1e12 * max(1.0, float(np.max(np.abs(x)))):
                return SLAOutcome(x, False, it, "sla: linearised constraints infeasible")
            continue
        mu_new = lam[-(rows.shape[0]):][:gx.shape[0]]
        nu = max(nu, 2.0 * float(np.max(mu_new, initial=0.0)))
        step = float(np.max(np.abs(d)))
        x_new = x + d

        def merit(z: np.ndarray) -> float:
            return objective(z) + nu * float(np.sum(np.maximum(np.atleast_1d(g(z)), 0.0)))

        if merit(x_new) <= merit(x) + 1e-14 * max(1.0, abs(merit(x))) or \
                step <= tol * max(1.0, float(np.max(np.abs(x)))):
            x, mu = x_new, mu_new
            if step <= tol * max(1.0, float(np.max(np.abs(x)))) and \
                    float(np.max(np.atleast_1d(g(x)))) <= g_tol:
                return SLAOutcome(x, True, it, "sla: converged")
            delta = max(delta, 2.0 * step) if step >= 0.5 * delta else delta
        else:
            delta = 0.5 * step
    return SLAOutcome(x, False, it, f"sla: no convergence in {max_iter} iterations")
