"""Purification of a near-optimal interior point of min cᵀx, A x = b, x ≥ 0.

An interior method ends on a point that is optimal only to its gap and feasible only to the
round-off it has gathered, with dual estimates that are loose where x_j → 0 (there the
least-squares weights vanish). Two corrections make such a point checkable:

- :func:`project_primal`: the step of least x-weighted size back onto A x = b,
  Δ = X (A X)⁺ (b − A x) (X = diag(x)): components near zero barely move, so x stays ≥ 0
  (the unweighted step on the support when that reaches the rows better);
- :func:`zero_set`: the columns whose x_j is below their reduced-cost estimate are taken as
  zero (strict complementarity); set to 0 and projected, the point lies on the guessed face;
- :func:`nearest_support_duals`, :func:`support_duals`, :func:`complementary_duals`: row duals
  with reduced costs 0 on the support (the nearest to the method's estimate, the least-squares
  ones; then also ≥ 0 off it, the bounded least squares of :func:`.certificate.recover_duals`
  on that active set) — exact when the guess of the support is right.

Both work best on an equilibrated problem (rows and columns of A near 1, max|c| = 1).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import lsqr

from .certificate import recover_duals

_DENSE = 4_000_000   # m·n up to which the least squares are dense LAPACK solves


def project_primal(A: sp.csr_matrix, b: np.ndarray, x: np.ndarray,
                   refinements: int = 3) -> np.ndarray:
    """The point nearest x (n,) ≥ 0 on A x = b (A (m, n), b (m,)) that moves only x's non-zero
    components and keeps them ≥ 0: x + W (A W)⁺ (b − A x) with the weights W = X (small
    components barely move) or, when A X is too ill-conditioned for that to reach the rows (x
    spread over many decades), W = the support's indicator; each repeated on the new residual
    (iterative refinement) while that falls. The candidate with the smallest residual, x itself
    when none improves on it."""
    best, best_res = x, float(np.abs(b - A @ x).max(initial=0.0))
    for weight in (x, (x > 0).astype(float)):
        out = _refined_step(A, b, x, weight, refinements)
        res = float(np.abs(b - A @ out).max(initial=0.0))
        if res < best_res:
            best, best_res = out, res
    return best


def _refined_step(A: sp.csr_matrix, b: np.ndarray, x: np.ndarray, weight: np.ndarray,
                  refinements: int) -> np.ndarray:
    """x + W v with (A W) v = b − A x in the least-squares sense (minimum norm; columns with
    weight 0 left out), refined; the last iterate that is ≥ 0 (to round-off, then clipped) and
    lowers the residual (x when none)."""
    cols = np.flatnonzero(weight)
    if not cols.size:
        return x
    AW = (A[:, cols] @ sp.diags(weight[cols])).tocsr()
    if AW.shape[0] * AW.shape[1] <= _DENSE:
        U, sv, Vt = np.linalg.svd(AW.toarray(), full_matrices=False)   # once for all passes
        keep = sv > sv[0] * max(AW.shape) * np.finfo(float).eps if sv.size else sv > 0
        solve = lambda r: Vt[keep].T @ ((U[:, keep].T @ r) / sv[keep])  # noqa: E731
    else:
        solve = lambda r: lsqr(AW, r, atol=1e-14, btol=1e-14,  # noqa: E731
                               iter_lim=20 * (A.shape[0] + 10))[0]
    best, best_res, out = x, float(np.abs(b - A @ x).max(initial=0.0)), x.copy()
    for _ in range(refinements):
        r = b - A @ out
        if not np.any(r):
            break
        out = out.copy()
        out[cols] += weight[cols] * solve(r)
        if out.min(initial=0.0) < -1e-12 * np.abs(out).max(initial=0.0):
            break
        out = np.maximum(out, 0.0)          # round-off below zero
        res = float(np.abs(b - A @ out).max(initial=0.0))
        if not np.isfinite(res) or res >= best_res:
            break
        best, best_res = out, res
    return best


def zero_set(x: np.ndarray, d_estimate: np.ndarray) -> np.ndarray:
    """(n,) mask of the columns taken as zero at the optimum: x_j < |d_estimate_j|
    (d_estimate (n,) the reduced costs of some dual estimate; strict complementarity makes one
    of the two vanish, in the units of an equilibrated problem)."""
    return x < np.abs(d_estimate)


def complementary_duals(A: sp.csr_matrix, b: np.ndarray, c: np.ndarray,
                        x: np.ndarray) -> np.ndarray:
    """Row duals y (m,) with c − Aᵀy = 0 where x_j > 0 and ≥ 0 where x_j = 0, in the least-
    squares sense (:func:`.certificate.recover_duals` with that active set)."""
    n = x.size
    _, y = recover_duals(c, x, None, None, A, b, np.zeros(n), np.full(n, np.inf),
                         active_tol=0.0)
    return y


def nearest_support_duals(A: sp.csr_matrix, c: np.ndarray, x: np.ndarray,
                          u: np.ndarray) -> np.ndarray:
    """The row duals y (m,) nearest the estimate u (m,) with reduced costs 0 on the support
    S = {x_j > 0} (in the least-squares sense): y = u + the minimum-norm Δ of
    A_Sᵀ Δ = c_S − A_Sᵀ u. On a degenerate vertex (|S| < m) the minimum-norm y of
    :func:`support_duals` may violate c − Aᵀy ≥ 0 off S where the interior method's u, near the
    centre of the dual face, does not; this keeps u's free part."""
    return u + support_duals(A, c - A.T @ u, x)


def support_duals(A: sp.csr_matrix, c: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Row duals y (m,) of min ‖A_Sᵀy − c_S‖ on the support S = {x_j > 0} (minimum norm): the
    cheap first guess of :func:`complementary_duals` (the same when it leaves c − Aᵀy ≥ 0 off
    the support)."""
    S = np.flatnonzero(x > 0)
    if not S.size:
        return np.zeros(A.shape[0])
    if A.shape[0] * S.size <= _DENSE:
        return np.linalg.lstsq(A[:, S].toarray().T, c[S], rcond=None)[0]
    return lsqr(A[:, S].T.tocsr(), c[S], atol=1e-14, btol=1e-14,
                iter_lim=20 * (A.shape[0] + 10))[0]
