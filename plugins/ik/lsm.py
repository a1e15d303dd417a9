"""``ik=lsm``: least-squares method baseline (docs/method.md §4.2) — Levenberg–Marquardt / Gauss–Newton.

Each step solves min ‖[J; √λ·I] Δq + [F; 0]‖ by Householder QR (:mod:`pipeline.linalg.householder`;
the stacked matrix always has full column rank, so under- and over-determined task Jacobians are
handled alike). Joint limits and extra constraints only by rejection: a step that leaves the
limits or violates a constraint is rejected and the damping λ raised, as is a step that does not
reduce ‖F‖. No minimum-movement term (the small λ keeps steps short instead). With
``restarts`` > 0 a failed solve is repeated from the well-spread starts of the base class
(:meth:`~pipeline.ik.plugin_base.IKPlugin.with_restarts`, a Python loop).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from flexarm.pipeline.ik.plugin_base import RestartingIKPlugin
from flexarm.pipeline.ik.problem import IKProblem, finish
from flexarm.pipeline.ik.sla_core import task_norm, violation
from flexarm.pipeline.linalg.householder import HouseholderQR
from flexarm.pipeline.protocols import IKResult


@dataclass(kw_only=True, eq=False)
class LSM(RestartingIKPlugin):
    """Levenberg–Marquardt IK with Householder-QR steps.

    Args:
        tol: residual tolerance (m, rad). max_iter: iterations (accepted or rejected steps).
        damping: initial λ (relative to ‖J‖²); ×10 after a rejected step, ÷10 after an accepted one.
        orientation: use the target rotation when given. constraints: extra constraints
            (checked by rejection only).
    """

    max_iter: int = 200
    damping: float = 1e-6

    def _solve(self, problem: IKProblem) -> IKResult:
        """Levenberg–Marquardt from ``problem.q_start``."""
        robot = problem.robot
        evaluate, params, _ = problem.evaluator()
        tol = float(self.tol) * 0.5
        q = problem.q_start.copy()
        F, J, C, _, eq = evaluate(params, q)
        theta = task_norm(F, problem.rows)
        lam = float(self.damping) * max(1.0, float(np.sum(J * J)))
        n = robot.n
        it = 0
        while theta >= tol and it < int(self.max_iter):
            it += 1
            A = np.vstack([J, np.sqrt(lam) * np.eye(n)])
            b = np.concatenate([-F, np.zeros(n)])
            dq = HouseholderQR(A, rank_tol=0.0).solve(b)
            q_new = q + dq
            ok = robot.within_limits(q_new)
            if ok:
                F2, J2, C2, _, eq2 = evaluate(params, q_new)
                theta2 = task_norm(F2, problem.rows)
                ok = theta2 < theta and violation(C2, eq2) < tol
            if ok:
                q, F, J, theta = q_new, F2, J2, theta2
                lam = max(lam / 10.0, 1e-15)
            else:
                lam *= 10.0
                if lam > 1e12:
                    break
        msg = "converged" if theta < tol else ("damping limit reached (step blocked by limits "
                                               "or constraints)" if it < int(self.max_iter)
                                               else "iteration limit reached")
        return finish(problem, q, it, theta < tol, msg, float(self.tol))
