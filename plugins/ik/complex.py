"""``ik=complex``: Box's complex method baseline (docs/method.md §4.2, the study's slow nonlinear search).

Minimises U = ‖F‖² + w·‖q − q⁰‖² by a constrained simplex search: a complex of 2k points
(k moving joints) is scattered inside the joint limits around the start; the worst point is
reflected through the centroid of the others by α (1.3) and moved halfway to the centroid while
it is infeasible (limits: clipped; extra constraints: rejected) or still the worst. Derivative
free; stops when ‖F‖ < tol or the evaluation budget is spent. ``w`` is tiny by default so that the
residual can reach the tolerance (the minimum-movement term only breaks ties).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from flexarm.pipeline.optim.box_complex import box_complex
from flexarm.pipeline.ik.plugin_base import RestartingIKPlugin
from flexarm.pipeline.ik.problem import IKProblem, finish
from flexarm.pipeline.ik.sla_core import task_norm, violation
from flexarm.pipeline.protocols import IKResult
from flexarm.pipeline.schema import at_least, greater_than


@dataclass(kw_only=True, eq=False)
class Complex(RestartingIKPlugin):
    """Box's complex method.

    Args:
        tol: residual tolerance (m, rad). max_evals: kinematics evaluations per solve.
        alpha: reflection factor. radius_deg: initial spread of the complex around the start
            (deg for revolute joints, m/57.3 for prismatic). movement_weight: w.
        seed_random: random seed of the initial complex (deterministic results; ``seed`` is
            the tracking start).
        orientation: use the target rotation when given. constraints: extra constraints.
    """

    multistart: int = 0
    max_evals: int = field(default=200000, metadata=at_least(1))
    alpha: float = field(default=1.3, metadata=greater_than(0.0))
    radius_deg: float = field(default=5.0, metadata=greater_than(0.0, unit="deg"))
    movement_weight: float = field(default=1e-24, metadata=at_least(0.0))
    seed_random: int = 0

    def _solve(self, problem: IKProblem) -> IKResult:
        """The complex method from ``problem.q_start``."""
        robot = problem.robot
        evaluate, params, _ = problem.evaluator()
        lo, hi, w = robot.lower, robot.upper, float(self.movement_weight)
        tol = float(self.tol) * 0.5

        def cost(q):
            F, _, C, _, eq = evaluate(params, q)
            if violation(C, eq) > tol:
                return np.inf, np.inf
            e = q - problem.q_prev
            return float(F @ F) + w * float(e @ e), task_norm(F, problem.rows)

        res = box_complex(cost, problem.q_start, lo, hi, np.radians(float(self.radius_deg)),
                          tol=tol, max_evals=int(self.max_evals), alpha=float(self.alpha),
                          rng=np.random.default_rng(int(self.seed_random)))
        return finish(problem, res.x, res.evals, res.converged,
                      "converged" if res.converged else "evaluation budget spent", float(self.tol))
