"""One LP entry point with SciPy's arguments: the shared simplex, Karmarkar's method or HiGHS.

    linprog(c, A_ub, b_ub, A_eq, b_eq, bounds=(0, None), method="simplex", **options)

minimises cᵀx subject to A_ub x ≤ b_ub, A_eq x = b_eq and the bounds, with the arguments of
``scipy.optimize.linprog`` (dense or ``scipy.sparse`` matrices; ``bounds`` one (lo, hi) pair for
every variable or one pair per variable, ``None`` = unbounded). Methods:

- ``simplex``: the shared compiled two-phase simplex (:mod:`.simplex`, dense); options
  ``max_iter``.
- ``karmarkar``: Karmarkar's projective method (:mod:`.karmarkar`) on the standard form of
  :mod:`.standard_form`; options as :func:`~.karmarkar.karmarkar` (``alpha``, ``step``,
  ``sigma``, ``tol``, ``max_iter``, …).
- ``highs``: the reference, HiGHS through highspy; option ``solver`` = ``"simplex"``, ``"ipm"``
  or ``"choose"`` (HiGHS's default), ``crossover`` (default on for ipm).

:func:`read_lp` reads an MPS file (the project's reader, :mod:`.mps`) into ``linprog``'s
arguments, so NETLIB problems run through every method.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import scipy.sparse as sp

from ..errors import ConfigError
from .common import SolverStatus
from .karmarkar import karmarkar
from .mps import read_mps
from .simplex import linprog as simplex_linprog
from .standard_form import LPArrays, lp_arrays, to_standard

METHODS = ("simplex", "karmarkar", "highs")
STATUS_NAMES = ("optimal", "iteration_limit", "infeasible", "unbounded", "numerical_error")
OPTIMAL, ITERATION_LIMIT, INFEASIBLE, UNBOUNDED, NUMERICAL = range(5)


@dataclass
class LinprogResult(SolverStatus, names=STATUS_NAMES):
    """Outcome of :func:`linprog` (``status_name``, ``success`` from :class:`SolverStatus`).

    Attributes:
        x: (n,) solution (last iterate when not optimal); fun: cᵀx.
        status: 0 optimal, 1 iteration limit, 2 infeasible, 3 unbounded, 4 numerical error.
        iterations: pivots (simplex), projective steps (karmarkar), HiGHS's iteration count.
        time_s: wall time of the solve (conversions included), s.
        message: method and outcome in words.
        method: the method used. gap, stop_reason: Karmarkar's last relative gap and why it
            stopped (NaN and "" for the other methods). extra: method-specific details.
    """

    x: np.ndarray
    fun: float
    status: int
    iterations: int
    time_s: float
    message: str
    method: str
    gap: float = float("nan")
    stop_reason: str = ""
    extra: dict[str, Any] = field(default_factory=dict)


def _simplex(lp: LPArrays, max_iter: int | None = None) -> tuple:
    to_dense = lambda A: A.toarray() if A.shape[0] else None  # noqa: E731
    r = simplex_linprog(lp.c, to_dense(lp.A_ub), lp.b_ub if lp.A_ub.shape[0] else None,
                        to_dense(lp.A_eq), lp.b_eq if lp.A_eq.shape[0] else None,
                        lp.lb, lp.ub, max_iter)
    return r.x, r.status, r.iterations, {}


def _karmarkar(lp: LPArrays, **options) -> tuple:
    sf = to_standard(lp)
    r = karmarkar(sf.c, sf.A, sf.b, **options)
    extra = {"gap": r.gap, "stop_reason": r.stop_reason, "polished": r.polished,
             "restarts": r.restarts, "sigma": r.sigma}
    return sf.recover(r.x), r.status, r.iterations, extra


def _highs(lp: LPArrays, solver: str = "choose", crossover: bool = True) -> tuple:
    import highspy   # imported on use: the package is loaded by every simplex caller

    if solver not in ("simplex", "ipm", "choose"):
        raise ConfigError(f"linprog highs: solver must be 'simplex', 'ipm' or 'choose', got "
                          f"{solver!r}.")
    h = highspy.Highs()
    h.setOptionValue("output_flag", False)
    h.setOptionValue("solver", solver)
    if solver == "ipm" and not crossover:
        h.setOptionValue("run_crossover", "off")
    inf = highspy.kHighsInf
    A = sp.vstack([lp.A_ub, lp.A_eq]).tocsc()
    model = highspy.HighsLp()
    model.num_col_, model.num_row_ = lp.c.size, A.shape[0]
    model.col_cost_ = lp.c
    model.col_lower_ = np.where(np.isinf(lp.lb), -inf, lp.lb)
    model.col_upper_ = np.where(np.isinf(lp.ub), inf, lp.ub)
    model.row_lower_ = np.concatenate([np.full(lp.b_ub.size, -inf), lp.b_eq])
    model.row_upper_ = np.concatenate([lp.b_ub, lp.b_eq])
    model.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    model.a_matrix_.start_ = A.indptr
    model.a_matrix_.index_ = A.indices
    model.a_matrix_.value_ = A.data
    h.passModel(model)
    h.run()
    st = highspy.HighsModelStatus
    status = {st.kOptimal: OPTIMAL, st.kInfeasible: INFEASIBLE, st.kUnbounded: UNBOUNDED,
              st.kUnboundedOrInfeasible: INFEASIBLE,
              st.kIterationLimit: ITERATION_LIMIT}.get(h.getModelStatus(), NUMERICAL)
    info = h.getInfo()
    x = np.array(h.getSolution().col_value) if status == OPTIMAL else np.zeros(lp.c.size)
    its = int(info.simplex_iteration_count) + int(max(info.ipm_iteration_count, 0))
    return x, status, its, {"ipm_iterations": int(info.ipm_iteration_count),
                            "simplex_iterations": int(info.simplex_iteration_count),
                            "highs_status": h.modelStatusToString(h.getModelStatus())}


_SOLVE = {"simplex": _simplex, "karmarkar": _karmarkar, "highs": _highs}
_WORST_FIRST = (INFEASIBLE, UNBOUNDED, NUMERICAL, ITERATION_LIMIT)


def _free_column(c: float, lo: float, hi: float) -> tuple[float, int]:
    """(x, status) of min c·x over [lo, hi] (a column in no row)."""
    x = lo if c > 0 else hi if c < 0 else (lo if np.isfinite(lo) else hi if np.isfinite(hi)
                                            else 0.0)
    return (float(x), OPTIMAL) if np.isfinite(x) else (0.0, UNBOUNDED)


def _decomposed(lp: LPArrays, method: str, **options) -> tuple:
    """Solve the independent blocks of ``lp`` one by one (connected components of its rows and
    columns) and put the answers together; the status is the worst of the blocks'."""
    from scipy.sparse.csgraph import connected_components

    A = sp.vstack([lp.A_ub, lp.A_eq]).tocsr()
    p, n = lp.A_ub.shape[0], lp.c.size
    graph = sp.bmat([[None, A], [A.T, None]], format="csr")
    _, label = connected_components(graph, directed=False)
    rows_l, cols_l = label[:A.shape[0]], label[A.shape[0]:]
    x = np.zeros(n)
    statuses, its, extra = [], 0, {"blocks": 0}
    for lab in np.unique(cols_l):
        cols = np.flatnonzero(cols_l == lab)
        rows = np.flatnonzero(rows_l == lab)
        if rows.size == 0:
            for j in cols:
                x[j], st = _free_column(lp.c[j], lp.lb[j], lp.ub[j])
                statuses.append(st)
            continue
        ub_r, eq_r = rows[rows < p], rows[rows >= p] - p
        sub = LPArrays(lp.c[cols], lp.A_ub[ub_r][:, cols], lp.b_ub[ub_r],
                       lp.A_eq[eq_r][:, cols], lp.b_eq[eq_r], lp.lb[cols], lp.ub[cols])
        xs, st, it, ex = _SOLVE[method](sub, **options)
        x[cols] = xs
        statuses.append(st)
        its += it
        extra["blocks"] += 1
        if "gap" in ex:
            extra["gap"] = max(extra.get("gap", -np.inf), ex["gap"])
            extra["stop_reason"] = ex["stop_reason"]
    if np.any(np.isin(rows_l, cols_l, invert=True)):   # rows without any column
        empty = np.flatnonzero(np.isin(rows_l, cols_l, invert=True))
        b = np.concatenate([lp.b_ub, lp.b_eq])
        bad = [i for i in empty if (b[i] < 0 if i < p else b[i] != 0)]
        statuses += [INFEASIBLE] * len(bad)
    status = next((s for s in _WORST_FIRST if s in statuses), OPTIMAL)
    return x, status, its, extra


def linprog(c, A_ub=None, b_ub=None, A_eq=None, b_eq=None, bounds=(0, None),
            method: str = "simplex", decompose: bool = False, **options) -> LinprogResult:
    """Solve an LP given as ``scipy.optimize.linprog`` takes it (see the module docstring).

    ``decompose=True`` solves the LP's independent blocks (connected components of rows and
    columns, e.g. the points of a stacked analysis) one by one with ``method``; the iterations
    are then summed over the blocks and the status is the worst block's.

    Raises:
        ConfigError: unknown method or option (names the accepted ones).
        SolverError: malformed data (shapes, NaN, empty bounds).
    """
    if method not in _SOLVE:
        raise ConfigError(f"linprog: unknown method {method!r}; use one of {list(METHODS)}.")
    t0 = time.perf_counter()
    lp = lp_arrays(c, A_ub, b_ub, A_eq, b_eq, bounds)
    try:
        if decompose:
            x, status, its, extra = _decomposed(lp, method, **options)
        else:
            x, status, its, extra = _SOLVE[method](lp, **options)
    except TypeError as exc:
        if "argument" not in str(exc):
            raise
        raise ConfigError(f"linprog {method}: bad option in {sorted(options)} ({exc}).") from None
    dt = time.perf_counter() - t0
    x = np.asarray(x, float)
    return LinprogResult(x=x, fun=float(lp.c @ x), status=int(status), iterations=int(its),
                         time_s=dt, message=f"{method}: {STATUS_NAMES[status]}", method=method,
                         gap=float(extra.get("gap", float("nan"))),
                         stop_reason=str(extra.get("stop_reason", "")), extra=extra)


def read_lp(path: str | Path) -> tuple[dict[str, Any], float]:
    """(``linprog`` keyword arguments, objective offset) of an MPS file."""
    p = read_mps(path)
    kw: dict[str, Any] = {"c": p.c, "bounds": np.column_stack([p.lb, p.ub])}
    if p.A_ub.shape[0]:
        kw.update(A_ub=sp.csr_matrix(p.A_ub), b_ub=p.b_ub)
    if p.A_eq.shape[0]:
        kw.update(A_eq=sp.csr_matrix(p.A_eq), b_eq=p.b_eq)
    return kw, p.offset
