"""Rate solver ``complex``: Box's complex method on min ‖J x − b‖² (the study's Table 2.8 baseline).

Derivative free and slow on purpose: it reproduces the study's third method for the velocity and
acceleration problems. The search (:func:`pipeline.optim.box_complex.box_complex`) minimises
‖J x − b‖² + w‖x − x_ref‖² within the bounds (clipped; infinite bounds are replaced by a box of
``span`` times the least-squares scale around x_ref) and rejects points that break a general row
A_ub x ≤ b_ub. It stops when ‖J x − b‖₂ ≤ residual_tol·(1 + ‖b‖).

The position-IK plugin ``ik=complex`` (plugins/ik/complex.py) runs the same method on the
kinematic residuals; it keeps its own loop (unchanged here), this plugin uses the shared one.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from flexarm.pipeline.optim.box_complex import box_complex
from flexarm.pipeline.rates.plugin_base import RatePlugin
from flexarm.pipeline.protocols import RateProblem, RateResult
from flexarm.pipeline.rates.arrays import make_result, problem_arrays


class ComplexRateSolver(RatePlugin):
    """The ``complex`` rate solver.

    Args:
        residual_tol: stop (and succeed) when ‖J x − b‖₂ ≤ residual_tol·(1 + ‖b‖).
        max_evals: evaluations of the objective per solve.
        alpha: reflection factor. movement_weight: w (picks a solution of redundant arms).
        span: initial scatter, in units of ‖b‖/‖J‖ (the size of a least-squares answer).
        seed_random: seed of the initial complex (deterministic results).
    """

    reaches_kkt_point = False   # a derivative-free search
    #: weighs ‖x − x_ref‖² by 1e-12 and stops at the first point within its residual tolerance
    selects_among_exact = False
    #: stops at a residual of 1e-7 (residual_tol): x is as accurate as cond(J) × 1e-7 allows
    accuracy = 1e-6

    def __init__(self, residual_tol: float = 1e-7, max_evals: int = 200000, alpha: float = 1.3,
                 movement_weight: float = 1e-12, span: float = 4.0, seed_random: int = 0,
                 **options: Any) -> None:
        super().__init__(**options)
        self.residual_tol = residual_tol
        self.max_evals = max_evals
        self.alpha = alpha
        self.movement_weight = movement_weight
        self.span = span
        self.seed_random = seed_random

    def solve(self, problem: RateProblem) -> RateResult:
        a = problem_arrays(problem)
        J, b, x_ref, A, c = a.J, a.b, a.x_ref, a.A_ub, a.b_ub
        tol = self.residual_tol * (1.0 + float(np.linalg.norm(b)))
        scale = float(np.linalg.norm(b)) / max(float(np.linalg.norm(J)), 1e-300) * np.sqrt(J.shape[1])
        radius = self.span * max(scale, tol)
        lower = np.where(np.isfinite(a.lower), a.lower, x_ref - 10 * radius)
        upper = np.where(np.isfinite(a.upper), a.upper, x_ref + 10 * radius)
        w = float(self.movement_weight)

        def cost(x: np.ndarray) -> tuple[float, float]:
            if A.shape[0] and np.any(A @ x > c + 1e-12 * (1.0 + np.abs(c))):
                return np.inf, np.inf
            r = J @ x - b
            e = x - x_ref
            return float(r @ r) + w * float(e @ e), float(np.sqrt(r @ r))

        res = box_complex(cost, x_ref, lower, upper, radius, tol=tol, max_evals=int(self.max_evals),
                          alpha=float(self.alpha), rng=np.random.default_rng(int(self.seed_random)))
        message = "complex: converged" if res.converged else "complex: evaluation budget spent"
        return make_result(a, res.x, res.converged, res.evals, message, self.residual_tol)
