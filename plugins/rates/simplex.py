"""Rate solver ``simplex``: minimum L1 norm of the residual with the shared simplex.

See :mod:`pipeline.rates.least_absolute` for the LP (split residuals, the small δ‖x − x_ref‖₁
term that selects a solution of redundant arms). Bounds and rows as for ``qp``.
"""

from __future__ import annotations

from typing import Any

from flexarm.pipeline.rates.plugin_base import RatePlugin
from flexarm.pipeline.errors import ConfigError
from flexarm.pipeline.optim.simplex import OPTIMAL, STATUS_NAMES
from flexarm.pipeline.protocols import RateProblem, RateResult
from flexarm.pipeline.rates.arrays import make_result, problem_arrays, raise_bad_value
from flexarm.pipeline.rates.least_absolute import least_absolute_lp


class SimplexRateSolver(RatePlugin):
    """The ``simplex`` rate solver.

    Args:
        delta: weight of ‖x − x_ref‖₁ relative to max|J_ij| (0: none; keep ≪ σ_min(J)).
        max_iter: pivot limit (0: the simplex's automatic limit).
        residual_tol: success needs ‖J x − b‖₂ ≤ residual_tol·(1 + ‖b‖).
    """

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
        status, x, it, stats = least_absolute_lp(*arrays, float(self.delta), int(self.max_iter))
        if status < 0:
            raise_bad_value(-status, arrays)
        return make_result(arrays, x, status == OPTIMAL, it, f"simplex: {STATUS_NAMES[status]}",
                           self.residual_tol, stats=stats)
