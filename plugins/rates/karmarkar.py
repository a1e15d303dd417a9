"""Rate solver ``karmarkar``: minimum L1 norm of the residual by Karmarkar's projective method.

The LP is the one of the ``simplex`` rate solver (:mod:`pipeline.rates.least_absolute`: split
residuals r± ≥ 0 and, for redundant arms, the small δ‖x − x_ref‖₁ term); :func:`linprog` brings
it to the standard form of restricted (non-negative) variables — joint rates shifted to their
lower bounds, or split x = x⁺ − x⁻ when unbounded — and Karmarkar's method solves it, finishing
on a vertex (the polish) so that exact solutions come out exact.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.optim.karmarkar import STEPS
from flexarm.pipeline.optim.lp import linprog
from flexarm.pipeline.protocols import RateProblem, RateResult
from flexarm.pipeline.rates.arrays import first_bad_value, make_result, problem_arrays, raise_bad_value
from flexarm.pipeline.rates.least_absolute import least_absolute_arrays
from flexarm.pipeline.rates.plugin_base import RatePlugin


class KarmarkarRateSolver(RatePlugin):
    """The ``karmarkar`` rate solver.

    Args:
        delta: weight of ‖x − x_ref‖₁ relative to max|J_ij| (0: none; keep ≪ σ_min(J)).
        alpha: step length (0.99 of the distance to the boundary with ``step="long"``; ¼ for
            Karmarkar's classical step).
        step: ``"long"`` or ``"classical"``.
        tol: relative gap at which the iteration stops.
        max_iter: projective steps per attempt.
        residual_tol: success needs ‖J x − b‖₂ ≤ residual_tol·(1 + ‖b‖).
        options: the problem options of every rate plugin (:class:`RatePlugin`).
    """

    residual_norm = "l1"

    def __init__(self, delta: float = 1e-6, alpha: float = 0.99, step: str = "long",
                 tol: float = 1e-9, max_iter: int = 500, residual_tol: float = 1e-9,
                 **options: Any) -> None:
        super().__init__(**options)
        self.delta = delta
        self.alpha = alpha
        self.step = step
        self.tol = tol
        self.max_iter = max_iter
        self.residual_tol = residual_tol

    def validate(self) -> None:
        """Raise :class:`ConfigError` for a bad parameter."""
        if not self.delta >= 0.0:
            raise ConfigError(f"rates.delta must be ≥ 0 (e.g. 1e-6), got {self.delta}.")
        if self.step not in STEPS:
            raise ConfigError(f"rates.step must be one of {list(STEPS)}, got {self.step!r}.")
        if not 0.0 < self.alpha < 1.0:
            raise ConfigError(f"rates.alpha must be in (0, 1) (0.99 long steps, 0.25 "
                              f"classical), got {self.alpha}.")

    def solve(self, problem: RateProblem) -> RateResult:
        arrays = problem_arrays(problem, check_values=False)
        raise_bad_value(first_bad_value(*arrays), arrays)
        c, A_ub, b_ub, A_eq, b_eq, lb, ub = least_absolute_arrays(*arrays, float(self.delta))
        r = linprog(c, A_ub if A_ub.shape[0] else None, b_ub if A_ub.shape[0] else None,
                    A_eq, b_eq, np.column_stack([lb, ub]), method="karmarkar",
                    alpha=float(self.alpha), step=self.step, tol=float(self.tol),
                    max_iter=int(self.max_iter))
        n = arrays.J.shape[1]
        return make_result(arrays, r.x[:n].copy(), r.success, r.iterations,
                           f"karmarkar: {r.status_name} ({r.stop_reason})", self.residual_tol)
