"""Rate solver ``lsm``: Householder-QR least squares, no inequality constraints (the baseline).

x = x_ref + d with d the least-squares solution of J d = b − J x_ref: for m ≥ n (square or
over-determined J) from the QR of J (:class:`~pipeline.linalg.householder.HouseholderQR`); for
m < n (redundant arms) the minimum-norm d from the QR of Jᵀ (Jᵀ = Q R, d = Q R⁻ᵀ r). Bounds and
rows are ignored by the method; a result outside them is reported with ``success`` false. A
rank-deficient J (singular configuration) is reported as a failure with x = x_ref. The result's
``dual_residual`` is the measured stationarity of x for the method's own (unconstrained)
problem, ‖Jᵀ(J x − b)‖∞ relative as in :mod:`pipeline.optim.certificate`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from flexarm.pipeline.rates.plugin_base import RatePlugin
from flexarm.pipeline.errors import SolverError
from flexarm.pipeline.linalg.householder import HouseholderQR, apply_reflectors, householder_inplace
from flexarm.pipeline.linalg.triangular import solve_lower
from flexarm.pipeline.optim.qp_certificate import kkt_residuals
from flexarm.pipeline.protocols import RateProblem, RateResult
from flexarm.pipeline.rates.arrays import make_result, problem_arrays
from flexarm.pipeline.rates.least_squares import normal_equations


def minimum_norm_solution(J: np.ndarray, r: np.ndarray, rank_tol: float) -> np.ndarray:
    """Minimum-norm d (n,) with J d = r for J (m, n), m < n, of full row rank (QR of Jᵀ)."""
    m, n = J.shape
    At = np.array(J, dtype=float, order="C")     # the storage of QR(Jᵀ) is (Jᵀ)ᵀ = J
    rownorm = np.sqrt(np.einsum("ij,ij->i", At, At))
    rdiag, beta = np.empty(m), np.empty(m)
    householder_inplace(At, rdiag, beta)
    if np.any(np.abs(rdiag) <= rank_tol * rownorm):
        raise SolverError("lsm: J has dependent rows (singular configuration).")
    y = np.zeros((n, 1))
    y[:m, 0] = r
    solve_lower(At, rdiag, y[:m])                  # Rᵀ y = r
    apply_reflectors(At, beta, y, False)           # d = Q y
    return y[:, 0]


class LSMRateSolver(RatePlugin):
    """The ``lsm`` rate solver.

    Args:
        rank_tol: treat J as rank deficient when |R_kk| ≤ rank_tol·(norm of that column/row).
        residual_tol: success needs ‖J x − b‖₂ ≤ residual_tol·(1 + ‖b‖).
    """

    reaches_kkt_point = False   # ignores bounds and rows

    def __init__(self, rank_tol: float = 1e-12, residual_tol: float = 1e-9,
                 **options: Any) -> None:
        super().__init__(**options)
        self.rank_tol = rank_tol
        self.residual_tol = residual_tol

    def solve(self, problem: RateProblem) -> RateResult:
        arrays = problem_arrays(problem)
        J, b, x_ref = arrays.J, arrays.b, arrays.x_ref
        r = b - J @ x_ref
        try:
            if J.shape[0] >= J.shape[1]:
                d = HouseholderQR(J, rank_tol=self.rank_tol, name="lsm").solve(r)
            else:
                d = minimum_norm_solution(J, r, self.rank_tol)
        except SolverError:
            return make_result(arrays, x_ref.copy(), False, 0, "lsm: J rank deficient (singular "
                               "configuration), x = x_ref", self.residual_tol)
        x = x_ref + d
        H, f, _ = normal_equations(J, b, 1.0)
        n = J.shape[1]
        free = np.full(n, np.inf)
        kkt = kkt_residuals(H, f, arrays.A_ub[:0], arrays.b_ub[:0], arrays.A_ub[:0],
                            arrays.b_ub[:0], -free, free, x, np.zeros(0))
        return make_result(arrays, x, True, 1, "lsm: least squares", self.residual_tol,
                           certificate=kkt)
