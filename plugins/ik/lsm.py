"""``ik=lsm``: least-squares method baseline (docs/method.md §4.2) — Levenberg–Marquardt.

The package's one LM (:func:`pipeline.ik.global_search.lm_phase`, also the first phase of the
SLA restart loop), compiled on the robot's kinematics: each step is the damped least-squares
step Δq = −Jᵀ(JJᵀ + λI)⁻¹F with λ = w·½‖F‖² (w ÷10 after an accepted step down to 10⁻³, ×10
after a rejected one). Joint limits and extra constraints only by rejection: a step that leaves
the limits or violates a constraint is rejected and the damping raised, as is a step that does
not reduce ‖F‖. No minimum-movement term (the damping keeps steps short instead). With
``restarts`` > 0 a failed solve is repeated from the restart sequence
(:func:`pipeline.ik.solve_loop.solve_loop`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from flexarm.pipeline.ik.global_search import LMOptions
from flexarm.pipeline.ik.plugin_base import RestartingIKPlugin
from flexarm.pipeline.ik.problem import IKProblem, finish
from flexarm.pipeline.protocols import IKResult
from flexarm.pipeline.schema import at_least

#: smallest and largest damping weight w (λ = w·½‖F‖²): the descent stops above the largest
DAMPING_MIN, DAMPING_MAX = 1e-3, 1e12


@dataclass(kw_only=True, eq=False)
class LSM(RestartingIKPlugin):
    """Levenberg–Marquardt IK.

    Args:
        tol: residual tolerance (m, rad). max_iter: iterations (accepted or rejected steps).
        damping: initial weight w of the damping λ = w·½‖F‖² (dimensionless).
        orientation: use the target rotation when given. constraints: extra constraints
            (checked by rejection only).
        restarts: extra starts of a failed solve (points of the restart sequence).
    """

    restarts: int = field(default=20, metadata=at_least(0))
    max_iter: int = field(default=200, metadata=at_least(1))
    damping: float = field(default=1.0, metadata=at_least(0.0))

    def _solve(self, problem: IKProblem) -> IKResult:
        """Levenberg–Marquardt from ``problem.q_start``, inside the limits."""
        robot = problem.robot
        kern, params = problem.kernels()
        tol = float(self.tol) * 0.5
        iters = int(self.max_iter)
        lm = LMOptions(iters, tol, float(self.damping), DAMPING_MIN, DAMPING_MAX, iters, True,
                       tol)
        q, theta, it = kern.lm(params, problem.q_start, robot.lower, robot.upper,
                               np.arange(robot.n), problem.rows, lm)
        msg = "converged" if theta < tol else ("damping limit reached (step blocked by limits "
                                               "or constraints)" if it < iters
                                               else "iteration limit reached")
        return finish(problem, q, it, theta < tol, msg, float(self.tol))
