"""LP presolve and postsolve: the reductions every LP code makes before the solver sees the rows.

Problem form of :class:`~.standard_form.LPArrays` (min cᵀx, A_ub x ≤ b_ub, A_eq x = b_eq,
lb ≤ x ≤ ub). :func:`presolve` repeats, until nothing changes:

- fixed columns (lb = ub, also when singleton rows made them so) are substituted into b;
- singleton rows (one nonzero left) become bounds of their column (an equality row fixes it);
- empty rows are dropped (checked: 0 ≤ b_ub, 0 = b_eq);
- empty columns go to the bound their cost points at (kept when that bound is infinite, so the
  solver reports the LP unbounded with a ray);

then drops the linearly dependent equality rows. A row alone in one of its columns is independent
of the others; peeling such rows off repeatedly (removing one can leave another alone in a
column) leaves the core, which holds every dependency. An empty core proves the rows independent
at sparse cost — the slack and box columns of a standard form make most cores empty (the
restricted LP of grow22's crossover: 1320 × 1826, a dense QR of 0.77 s before) — otherwise a
rank-revealing QR with column pivoting of the remaining A_eqᵀ picks the dependent rows (a
dependent row whose b is not the same combination of the others' b makes the LP infeasible).

:meth:`Presolved.postsolve` maps the reduced problem's primal x and duals (y_ub ≤ 0, y_eq, the
sign convention of :mod:`.certificate`) back to the original problem: removed columns get their
fixed values, dependent and empty rows the dual 0, a singleton row the multiplier of the bound it
defined (the reduced cost d_j = c_j − a_jᵀy of its column, divided by its coefficient, when that
bound is the active one). The same map with c = 0 carries a Farkas ray of the reduced problem
back to one of the original (:meth:`Presolved.postsolve_ray`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as sla
import scipy.sparse as sp

from .standard_form import LPArrays

_TOL_FEAS = 1e-9   # relative slack allowed when presolve checks a removed row or a bound
_TOL_RANK = 1e-9   # |R_kk| ≤ _TOL_RANK·max|R_ii|: equality row k is dependent on the others


@dataclass
class Presolved:
    """The reduced LP and what is needed to map its answers back (see the module docstring).

    Attributes:
        lp: the reduced problem (``None`` when presolve proved the LP infeasible).
        infeasible: presolve found rows or bounds no x can meet; ``reason`` says which.
        removed: counts of the reductions (``fixed_columns``, ``empty_columns``,
            ``singleton_rows``, ``empty_rows``, ``dependent_rows``).
        cols: (n_red,) original indices of the reduced columns; ``ub_rows`` (p_red,) and
            ``eq_rows`` (q_red,) original indices of the reduced ≤ and = rows.
    """

    original: LPArrays
    lp: LPArrays | None
    infeasible: bool
    reason: str
    cols: np.ndarray
    ub_rows: np.ndarray
    eq_rows: np.ndarray
    removed: dict[str, int] = field(default_factory=dict)
    _x_fixed: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)
    _order: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int), repr=False)
    _lb_row: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int), repr=False)
    _ub_row: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int), repr=False)

    def postsolve(self, x_red, y_ub_red=None, y_eq_red=None
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(x (n,), y_ub (p,), y_eq (q,)) of the original LP from the reduced problem's answer
        (duals None = zeros)."""
        x = self._x_fixed.copy()
        x[self.cols] = np.asarray(x_red, dtype=float)
        return (x, *self._duals(self.original.c, y_ub_red, y_eq_red))

    def postsolve_ray(self, y_ub_red, y_eq_red) -> tuple[np.ndarray, np.ndarray]:
        """A Farkas ray (y_ub, y_eq) of the original LP from one of the reduced LP."""
        return self._duals(np.zeros_like(self.original.c), y_ub_red, y_eq_red)

    def postsolve_direction(self, r_red) -> np.ndarray:
        """A primal ray r (n,) of the original LP from one of the reduced LP (0 on removed
        columns)."""
        r = np.zeros(self.original.c.size)
        r[self.cols] = np.asarray(r_red, dtype=float)
        return r

    def _duals(self, c, y_ub_red, y_eq_red) -> tuple[np.ndarray, np.ndarray]:
        o = self.original
        p = o.b_ub.size
        y = np.zeros(p + o.b_eq.size)
        if y_ub_red is not None:
            y[self.ub_rows] = y_ub_red
        if y_eq_red is not None:
            y[p + self.eq_rows] = y_eq_red
        A = sp.vstack([o.A_ub, o.A_eq]).tocsc()
        for j in self._order:   # kept columns first, then removed ones in reverse order
            lo_i, hi_i = self._lb_row[j], self._ub_row[j]
            if lo_i < 0 and hi_i < 0:
                continue
            s, e = A.indptr[j], A.indptr[j + 1]
            rows, vals = A.indices[s:e], A.data[s:e]
            d = c[j] - float(vals @ y[rows])
            i = lo_i if d > 0 else hi_i if d < 0 else -1
            if i >= 0:
                y[i] += d / float(vals[rows == i][0])
        return y[:p], y[p:]


def _row_ok(value: float, is_eq: bool) -> bool:
    """An empty row 0 ≤ value (≤ row) or 0 = value (= row), to presolve's tolerance."""
    tol = _TOL_FEAS * (1.0 + abs(value))
    return abs(value) <= tol if is_eq else value >= -tol


def _core_rows(M: sp.csr_matrix) -> np.ndarray:
    """Indices of the rows of M (k, n) left after repeatedly removing a row that is the only
    (remaining) row with an entry in some column. Such a row is in no linear dependency (every
    vanishing combination of the rows has weight 0 on it), so the removed rows are independent
    of the others and the dependencies of M are those of its core."""
    R, C = sp.csr_matrix(M), sp.csc_matrix(M)
    alive = np.ones(M.shape[0], bool)
    count = np.diff(C.indptr)
    stack = list(np.flatnonzero(count == 1))
    while stack:
        j = stack.pop()
        if count[j] != 1:
            continue
        rows = C.indices[C.indptr[j]:C.indptr[j + 1]]
        i = rows[alive[rows]][0]
        alive[i] = False
        cols = R.indices[R.indptr[i]:R.indptr[i + 1]]
        count[cols] -= 1
        stack.extend(cols[count[cols] == 1])
    return np.flatnonzero(alive)


def _dependent_rows(M: sp.csr_matrix, b: np.ndarray) -> tuple[np.ndarray, bool]:
    """(indices of dependent rows of M (k, n) sparse, consistent?): none when the core
    (:func:`_core_rows`) is empty, else those of :func:`_dependent_dense` on all of M (the
    rows it picks, and so the reduced LP, are then the same as without the peeling)."""
    if _core_rows(M).size == 0:
        return np.zeros(0, dtype=int), True
    return _dependent_dense(M.toarray(), b)


def _dependent_dense(M: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, bool]:
    """(indices of dependent rows of M (k, n), consistent?) by QR with pivoting of Mᵀ."""
    if M.shape[0] == 0:
        return np.zeros(0, dtype=int), True
    R, perm = sla.qr(M.T, mode="r", pivoting=True)
    diag = np.abs(np.diag(R)) if R.size else np.zeros(0)
    big = float(diag.max()) if diag.size else 0.0
    rank = int(np.sum(diag > _TOL_RANK * big)) if big > 0 else 0
    ind, dep = perm[:rank], perm[rank:]
    if dep.size == 0:
        return dep, True
    if rank == 0:
        return dep, bool(np.all(np.abs(b[dep]) <= _TOL_FEAS * (1.0 + np.abs(b[dep]))))
    w = sla.lstsq(M[ind].T, M[dep].T)[0]          # M[dep] = wᵀ M[ind]
    implied = w.T @ b[ind]
    scale = 1.0 + np.abs(b[dep]) + np.abs(w).T @ np.abs(b[ind])
    return dep, bool(np.all(np.abs(b[dep] - implied) <= 1e-7 * scale))


def presolve(lp: LPArrays) -> Presolved:
    """Reduce ``lp`` (see the module docstring); the result maps answers back."""
    n, p, q = lp.c.size, lp.b_ub.size, lp.b_eq.size
    m = p + q
    A = sp.vstack([lp.A_ub, lp.A_eq]).tocsr()
    A.eliminate_zeros()
    Ac = A.tocsc()
    is_eq = np.arange(m) >= p
    b = np.concatenate([lp.b_ub, lp.b_eq]).astype(float)
    lb, ub = lp.lb.astype(float).copy(), lp.ub.astype(float).copy()
    row_on, col_on = np.ones(m, bool), np.ones(n, bool)
    row_nnz, col_nnz = np.diff(A.indptr).copy(), np.diff(Ac.indptr).copy()
    x_fixed = np.zeros(n)
    lb_row, ub_row = np.full(n, -1), np.full(n, -1)
    removed_cols: list[int] = []
    counts = dict(fixed_columns=0, empty_columns=0, singleton_rows=0, empty_rows=0,
                  dependent_rows=0)

    def fail(reason: str) -> Presolved:
        return Presolved(lp, None, True, reason, np.zeros(0, int), np.zeros(0, int),
                         np.zeros(0, int), counts)

    def remove_col(j: int, value: float) -> None:
        x_fixed[j] = value
        col_on[j] = False
        removed_cols.append(j)
        s, e = Ac.indptr[j], Ac.indptr[j + 1]
        rows = Ac.indices[s:e]
        live = row_on[rows]
        b[rows[live]] -= Ac.data[s:e][live] * value
        row_nnz[rows[live]] -= 1

    changed = True
    while changed:
        changed = False
        for j in np.flatnonzero(col_on & (lb == ub)):
            remove_col(int(j), float(lb[j]))
            counts["fixed_columns"] += 1
            changed = True
        for i in np.flatnonzero(row_on & (row_nnz == 1)):
            s, e = A.indptr[i], A.indptr[i + 1]
            cols = A.indices[s:e]
            k = np.flatnonzero(col_on[cols])
            if k.size != 1:
                continue
            j, a = int(cols[k[0]]), float(A.data[s + k[0]])
            v = b[i] / a
            row_on[i] = False
            col_nnz[j] -= 1
            counts["singleton_rows"] += 1
            changed = True
            if is_eq[i] or a < 0:
                if v > lb[j]:
                    lb[j], lb_row[j] = v, i
            if is_eq[i] or a > 0:
                if v < ub[j]:
                    ub[j], ub_row[j] = v, i
            if lb[j] > ub[j]:
                if lb[j] - ub[j] > _TOL_FEAS * (1.0 + abs(ub[j])):
                    return fail(f"row {i} leaves column {j} an empty bound "
                                f"[{lb[j]:.6g}, {ub[j]:.6g}]")
                lb[j] = ub[j]
        for i in np.flatnonzero(row_on & (row_nnz == 0)):
            if not _row_ok(b[i], bool(is_eq[i])):
                return fail(f"row {i} has no columns left and right-hand side {b[i]:.6g}")
            row_on[i] = False
            counts["empty_rows"] += 1
        for j in np.flatnonzero(col_on & (col_nnz == 0) & (lb < ub)):
            cj = lp.c[j]
            v = (lb[j] if cj > 0 else ub[j] if cj < 0 else
                 lb[j] if np.isfinite(lb[j]) else ub[j] if np.isfinite(ub[j]) else 0.0)
            if np.isfinite(v):
                remove_col(int(j), float(v))
                counts["empty_columns"] += 1
                changed = True
    cols = np.flatnonzero(col_on)
    eq_live = np.flatnonzero(row_on & is_eq)
    dep, consistent = _dependent_rows(A[eq_live][:, cols].tocsr(), b[eq_live])
    if not consistent:
        return fail(f"{dep.size} dependent equality rows with inconsistent right-hand sides")
    row_on[eq_live[dep]] = False
    counts["dependent_rows"] = int(dep.size)
    ub_rows = np.flatnonzero(row_on & ~is_eq)
    eq_rows = np.flatnonzero(row_on & is_eq)
    red = LPArrays(lp.c[cols].copy(), A[ub_rows][:, cols].tocsr(), b[ub_rows].copy(),
                   A[eq_rows][:, cols].tocsr(), b[eq_rows].copy(), lb[cols], ub[cols])
    order = np.concatenate([cols, np.array(removed_cols[::-1], dtype=int)]).astype(int)
    return Presolved(lp, red, False, "", cols, ub_rows, eq_rows - p, counts,
                     x_fixed, order, lb_row, ub_row)
