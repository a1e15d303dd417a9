"""Row and column scaling of an LP by powers of 2 (exact: no digit of the data changes).

The scaled problem of ``lp`` (:class:`~.standard_form.LPArrays`) with row factors R = diag(r)
(one per row of [A_ub; A_eq]) and column factors S = diag(s) is::

    min (S c)ᵀx'  s.t.  R_ub A_ub S x' ≤ R_ub b_ub,  R_eq A_eq S x' = R_eq b_eq,  lb/s ≤ x' ≤ ub/s

so x = S x', the row duals y = R y', a primal ray r = S r' and a Farkas ray y = R y'. The factors
come from geometric-mean passes (each row, then each column, divided by √(max·min) of its
nonzero magnitudes, until the spread max/min stops shrinking by 10 %), then one equilibration
pass (rows, then columns, divided by their largest magnitude), each factor rounded to the
nearest power of 2 and kept within 2^±20 — HiGHS's recipe. A matrix whose rows' and columns'
largest magnitudes are each within 2^10 of one another is left as it is (:data:`BALANCED`).
The objective is not scaled.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from .standard_form import LPArrays

#: geometric-mean passes at most (each halves the log-spread of a typical badly scaled matrix)
MAX_PASSES = 8
#: no scaling when the rows' largest magnitudes, and the columns', are within 2^BALANCED of each
#: other (a tiny entry inside a row, e.g. a round-off 1e-17 of a Jacobian, is no reason to
#: scale: geometric means would chase it with factors of 2^±25)
BALANCED = 10.0
#: factors at most 2^±MAX_LOG2 (HiGHS's limit of its matrix scale factors)
MAX_LOG2 = 20.0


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


class _Groups:
    """Max and min of per-entry values over the rows or the columns of a sparse pattern
    (entries sorted by group once, then ``np.maximum.reduceat``)."""

    def __init__(self, idx: np.ndarray, size: int) -> None:
        self.order = np.argsort(idx, kind="stable")
        counts = np.bincount(idx, minlength=size)
        self.nonempty = np.flatnonzero(counts)
        self.starts = np.concatenate([[0], np.cumsum(counts)[:-1]])[self.nonempty]
        self.size = size

    def spread(self, L: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(max, min) of L in each group (0, 0 for an empty one)."""
        v = L[self.order]
        hi, lo = np.zeros(self.size), np.zeros(self.size)
        hi[self.nonempty] = np.maximum.reduceat(v, self.starts)
        lo[self.nonempty] = np.minimum.reduceat(v, self.starts)
        return hi, lo


def _factors(i: np.ndarray, j: np.ndarray, values: np.ndarray, m: int, n: int,
             max_passes: int) -> Scaling:
    """:func:`scale_factors` of the matrix with nonzeros ``values`` at (i, j)."""
    keep = values != 0.0
    i, j = i[keep], j[keep]
    logs = np.log2(np.abs(values[keep]))
    if logs.size == 0 or logs.max() - logs.min() <= 1.0:   # within a factor 2 already
        return Scaling(np.ones(m), np.ones(n))
    rows, cols = _Groups(i, m), _Groups(j, n)
    if all(np.ptp(g.spread(logs)[0][g.nonempty]) <= BALANCED for g in (rows, cols)):
        return Scaling(np.ones(m), np.ones(n))
    r, s = np.zeros(m), np.zeros(n)
    spread = float(logs.max() - logs.min())
    for _ in range(max_passes):
        r = -0.5 * np.add(*rows.spread(logs + s[j]))
        s = -0.5 * np.add(*cols.spread(logs + r[i]))
        L = logs + r[i] + s[j]
        new = float(L.max() - L.min())
        done = new > 0.9 * spread or new <= 1.0
        spread = new
        if done:
            break
    r = np.round(np.clip(r - rows.spread(logs + r[i] + s[j])[0], -MAX_LOG2, MAX_LOG2))
    s = np.round(np.clip(s - cols.spread(logs + r[i] + s[j])[0], -MAX_LOG2, MAX_LOG2))
    return Scaling(np.exp2(r), np.exp2(s))


def scale_factors(A, max_passes: int = MAX_PASSES) -> Scaling:
    """Powers-of-2 factors (row (m,), col (n,)) that bring the nonzeros of A (m, n) near 1."""
    C = sp.coo_matrix(A)
    return _factors(C.row, C.col, C.data, *A.shape, max_passes)


def _row_index(A: sp.csr_matrix) -> np.ndarray:
    return np.repeat(np.arange(A.shape[0]), np.diff(A.indptr))


def _scaled(A: sp.csr_matrix, r: np.ndarray, s: np.ndarray) -> sp.csr_matrix:
    """diag(r) A diag(s) on A's own pattern (exact for powers of 2)."""
    return sp.csr_matrix((A.data * r[_row_index(A)] * s[A.indices], A.indices, A.indptr),
                         shape=A.shape)


def scale_lp(lp: LPArrays, max_passes: int = MAX_PASSES) -> tuple[LPArrays, Scaling]:
    """The scaled problem of ``lp`` and its factors (``lp`` itself when they are all 1)."""
    p, q, n = lp.b_ub.size, lp.b_eq.size, lp.c.size
    A_ub, A_eq = sp.csr_matrix(lp.A_ub), sp.csr_matrix(lp.A_eq)
    sc = _factors(np.concatenate([_row_index(A_ub), p + _row_index(A_eq)]),
                  np.concatenate([A_ub.indices, A_eq.indices]),
                  np.concatenate([A_ub.data, A_eq.data]), p + q, n, max_passes)
    if sc.identity:
        return lp, sc
    scaled = LPArrays(sc.col * lp.c, _scaled(A_ub, sc.row[:p], sc.col), sc.row[:p] * lp.b_ub,
                      _scaled(A_eq, sc.row[p:], sc.col), sc.row[p:] * lp.b_eq, lp.lb / sc.col,
                      lp.ub / sc.col)
    return scaled, sc
