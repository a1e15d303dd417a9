"""Row and column scaling of an LP by powers of 2 (exact: no digit of the data changes).

The scaled problem of ``lp`` (:class:`~.standard_form.LPArrays`) with row factors R = diag(r)
(one per row of [A_ub; A_eq]) and column factors S = diag(s) is::

    min (S c)ᵀx'  s.t.  R_ub A_ub S x' ≤ R_ub b_ub,  R_eq A_eq S x' = R_eq b_eq,  lb/s ≤ x' ≤ ub/s

so x = S x', the row duals y = R y', a primal ray r = S r' and a Farkas ray y = R y'. The factors
come from geometric-mean passes (each row, then each column, divided by √(max·min) of its
nonzero magnitudes, until the spread max/min stops shrinking by 10 %), then one equilibration
pass (rows, then columns, divided by their largest magnitude), each factor rounded to the
nearest power of 2 — Curtis and Reid's and HiGHS's recipe. The objective is not scaled.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .standard_form import LPArrays

#: geometric-mean passes at most (each halves the log-spread of a typical badly scaled matrix)
MAX_PASSES = 8


@dataclass(frozen=True)
class Scaling:
    """The factors of one scaled LP: ``row`` (p + q,) for [A_ub; A_eq], ``col`` (n,); both
    powers of 2 (all ones = the identity)."""

    row: np.ndarray
    col: np.ndarray

    @property
    def identity(self) -> bool:
        return bool(np.all(self.row == 1.0) and np.all(self.col == 1.0))

    def x(self, x_scaled: np.ndarray) -> np.ndarray:
        """A point (or primal ray) of the original problem from one of the scaled: S x'."""
        return self.col * x_scaled

    def duals(self, y_ub: np.ndarray | None, y_eq: np.ndarray | None
              ) -> tuple[np.ndarray | None, np.ndarray | None]:
        """Row duals (or a Farkas ray) of the original problem: R y' (None stays None)."""
        p = self.row.size - (0 if y_eq is None else y_eq.size)
        return (None if y_ub is None else self.row[:p] * y_ub,
                None if y_eq is None else self.row[p:] * y_eq)


def _log_spread(L: np.ndarray, idx: np.ndarray, size: int) -> tuple[np.ndarray, np.ndarray]:
    """(max, min) of L over each group idx ∈ [0, size) (0, 0 for an empty group)."""
    hi, lo = np.full(size, -np.inf), np.full(size, np.inf)
    np.maximum.at(hi, idx, L)
    np.minimum.at(lo, idx, L)
    empty = ~np.isfinite(hi)
    hi[empty], lo[empty] = 0.0, 0.0
    return hi, lo


def scale_factors(A: sp.spmatrix, max_passes: int = MAX_PASSES) -> Scaling:
    """Powers-of-2 factors (row (m,), col (n,)) that bring the nonzeros of A (m, n) near 1."""
    C = sp.coo_matrix(A)
    keep = C.data != 0.0
    i, j = C.row[keep], C.col[keep]
    logs = np.log2(np.abs(C.data[keep]))
    m, n = A.shape
    r, s = np.zeros(m), np.zeros(n)
    if logs.size == 0:
        return Scaling(np.ones(m), np.ones(n))
    spread = float(logs.max() - logs.min())
    for _ in range(max_passes):
        if spread <= 1.0:
            break
        hi, lo = _log_spread(logs + s[j], i, m)
        r = -0.5 * (hi + lo)
        hi, lo = _log_spread(logs + r[i], j, n)
        s = -0.5 * (hi + lo)
        L = logs + r[i] + s[j]
        new = float(L.max() - L.min())
        done = new > 0.9 * spread
        spread = new
        if done:
            break
    r = np.round(r - _log_spread(logs + r[i] + s[j], i, m)[0])
    s = np.round(s - _log_spread(logs + r[i] + s[j], j, n)[0])   # after r's rounding
    return Scaling(np.exp2(r), np.exp2(s))


def scale_lp(lp: LPArrays, max_passes: int = MAX_PASSES) -> tuple[LPArrays, Scaling]:
    """The scaled problem of ``lp`` and its factors (``lp`` itself when they are all 1)."""
    p = lp.b_ub.size
    sc = scale_factors(sp.vstack([lp.A_ub, lp.A_eq], format="csr"), max_passes)
    if sc.identity:
        return lp, sc
    Rub, Req, S = sp.diags(sc.row[:p]), sp.diags(sc.row[p:]), sp.diags(sc.col)
    scaled = LPArrays(sc.col * lp.c, (Rub @ lp.A_ub @ S).tocsr(), sc.row[:p] * lp.b_ub,
                      (Req @ lp.A_eq @ S).tocsr(), sc.row[p:] * lp.b_eq, lp.lb / sc.col,
                      lp.ub / sc.col)
    return scaled, sc
