"""Rate solver ``simplex``: minimum L1 norm of the residual with the shared simplex.

See :mod:`pipeline.rates.least_absolute` for the LP (split residuals, the small δ‖x − x_ref‖₁
term that selects a solution of redundant arms). Bounds and rows as for ``qp``. The simplex's
OPTIMAL counts only with its basis duals passing the KKT certificate of that LP
(:func:`~pipeline.optim.qp_certificate.kkt_residuals`, compiled, in the same call); the
measured residuals go into the result.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numba import njit

from flexarm.pipeline.rates.plugin_base import RatePlugin
from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.optim.qp_certificate import kkt_residuals, passes
from flexarm.pipeline.optim.simplex import OPTIMAL, STATUS_NAMES, simplex_solve_full
from flexarm.pipeline.protocols import RateProblem, RateResult
from flexarm.pipeline.rates.arrays import (first_bad_value, make_result, problem_arrays,
                                           raise_bad_value, residual_and_violation)
from flexarm.pipeline.rates.least_absolute import least_absolute_arrays

_NO_HESSIAN = np.zeros((0, 0))


@njit(cache=True)
def certified_least_absolute(J, b, lower, upper, A_ub, b_ub, x_ref, delta_rel, max_iter, no_h):
    """The LP of :mod:`pipeline.rates.least_absolute` by :func:`simplex_solve_full`, certified.

    Returns (status, x (n,), iterations, stats, (primal, dual, gap)): status −c < 0 for unusable
    values (as :func:`~pipeline.rates.least_absolute.least_absolute_lp`), stats the
    :func:`~pipeline.rates.arrays.residual_and_violation` of x, then the KKT measures of the LP
    at its solution with the basis duals (``no_h``: a (0, 0) array, the LP's absent Hessian).
    """
    n = J.shape[1]
    bad = first_bad_value(J, b, lower, upper, A_ub, b_ub, x_ref)
    if bad:
        return -bad, np.zeros(n), 0, (0.0, 0.0, 0.0, 1.0), (np.nan, np.nan, np.nan)
    c, G, h, A_eq, b_eq, lb, ub = least_absolute_arrays(J, b, lower, upper, A_ub, b_ub, x_ref,
                                                        delta_rel)
    status, z, _, it, y, _ = simplex_solve_full(c, G, h, A_eq, b_eq, lb, ub, max_iter)
    kkt = (np.nan, np.nan, np.nan)
    if status == OPTIMAL:
        p, q = G.shape[0], A_eq.shape[0]
        nb = 0
        for j in range(lb.shape[0]):
            nb += (ub[j] < np.inf) + (lb[j] > -np.inf)
        lam = np.zeros(q + nb + p)   # box_rows order, the qp core's sign (λ = −y)
        for i in range(q):
            lam[i] = -y[p + i]
        for i in range(p):
            lam[q + nb + i] = -y[i]
        kkt = kkt_residuals(no_h, c, G, h, A_eq, b_eq, lb, ub, z, lam)
    x = z[:n].copy()
    return status, x, it, residual_and_violation(J, b, lower, upper, A_ub, b_ub, x), kkt


class SimplexRateSolver(RatePlugin):
    """The ``simplex`` rate solver.

    Args:
        delta: weight of ‖x − x_ref‖₁ relative to max|J_ij| (0: none; keep ≪ σ_min(J)).
        max_iter: pivot limit (0: the simplex's automatic limit).
        residual_tol: success needs ‖J x − b‖₂ ≤ residual_tol·(1 + ‖b‖).
    """

    residual_norm = "l1"

    def __init__(self, delta: float = 1e-6, max_iter: int = 0,
                 residual_tol: float = 1e-9, **options: Any) -> None:
        super().__init__(**options)
        self.delta = delta
        self.max_iter = max_iter
        self.residual_tol = residual_tol

    def validate(self) -> None:
        """Raise :class:`ConfigError` for a bad parameter."""
        if not self.delta >= 0.0:
            raise ConfigError(f"rates.delta must be ≥ 0 (e.g. 1e-6), got {self.delta}.")

    def solve(self, problem: RateProblem) -> RateResult:
        arrays = problem_arrays(problem, check_values=False)
        status, x, it, stats, kkt = certified_least_absolute(*arrays, float(self.delta),
                                                             int(self.max_iter), _NO_HESSIAN)
        if status < 0:
            raise_bad_value(-status, arrays)
        word = STATUS_NAMES[status]
        certified = status == OPTIMAL and passes(*kkt)
        if status == OPTIMAL and not certified:
            word = "optimal basis, KKT certificate failed"
        return make_result(arrays, x, certified, it, f"simplex: {word}", self.residual_tol,
                           stats=stats, certificate=kkt)
