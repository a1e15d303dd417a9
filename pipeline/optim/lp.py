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

Every answer is checked on the problem as the user gave it (:mod:`.certificate`) before it is
returned: OPTIMAL only with a passing KKT check (duals from the method, else recovered from the
active set), INFEASIBLE only with a checked Farkas ray, UNBOUNDED only with a checked ray;
otherwise NUMERICAL with the point and its measured residuals. ``presolve=True`` (default; own
methods) solves the reduced problem of :mod:`.presolve` and maps x and the duals back;
``scale=True`` (default; own methods) solves that problem scaled by powers of 2
(:mod:`.scaling`: geometric-mean passes, then equilibration) and unscales x, duals and rays.
When a method's claim has no certificate, the own simplex supplies one where it can and the result
says so (``crossover``); ``polished`` names a repair that turned NUMERICAL into OPTIMAL.

:func:`read_lp` reads an MPS file (the project's reader, :mod:`.mps`) into ``linprog``'s
arguments, so NETLIB problems run through every method.
"""

from __future__ import annotations

import functools
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import scipy.sparse as sp

from ..errors import ConfigError
from .common import SolverStatus
from .certificate import Certificate, certify_lp_status, primal_violation
from .karmarkar import karmarkar
from .mps import read_mps
from .presolve import Presolved, presolve as run_presolve
from .scaling import scale_lp
from .simplex import simplex_solve_full
from .standard_form import LPArrays, lp_arrays, to_standard

METHODS = ("simplex", "karmarkar", "highs")
STATUS_NAMES = ("optimal", "iteration_limit", "infeasible", "unbounded", "numerical_error")
OPTIMAL, ITERATION_LIMIT, INFEASIBLE, UNBOUNDED, NUMERICAL = range(5)


@dataclass
class LinprogResult(SolverStatus, names=STATUS_NAMES):
    """Outcome of :func:`linprog` (``status_name``, ``success`` from :class:`SolverStatus`).

    Attributes:
        x: (n,) solution (last iterate when not optimal); fun: cᵀx.
        status: 0 optimal, 1 iteration limit, 2 infeasible, 3 unbounded, 4 numerical error —
            0, 2 and 3 only with a passing certificate on the original problem.
        iterations: pivots (simplex), projective steps (karmarkar), HiGHS's iteration count.
        time_s: wall time of the solve (presolve and certificate included), s.
        message: method and outcome in words (the failed check when NUMERICAL).
        method: the method used.
        primal_residual, dual_residual, gap: the certificate's measures on the original
            problem (:mod:`.certificate`; for INFEASIBLE/UNBOUNDED the ray's, NaN unchecked).
        y_ub (p,) ≤ 0, y_eq (q,): duals (scipy's marginals) when optimal, the Farkas ray when
            infeasible; ray: (n,) the primal ray when unbounded (else None).
        polished: the repair that turned an uncertified answer into a certified one ("" none:
            ``"without_scaling"`` = solved again unscaled, ``"without_presolve"`` = solved
            again on the original rows).
        crossover: the method that supplied the certificate when the chosen one had none
            (``"simplex"``), else "".
        stop_reason: Karmarkar's reason to stop ("" for the other methods).
        extra: method-specific details (``karmarkar_gap``: Karmarkar's last relative gap;
            ``presolve``: what presolve removed; ``scaled``: True when the method ran on a
            scaled problem).
    """

    x: np.ndarray
    fun: float
    status: int
    iterations: int
    time_s: float
    message: str
    method: str
    primal_residual: float = float("nan")
    dual_residual: float = float("nan")
    gap: float = float("nan")
    y_ub: np.ndarray | None = None
    y_eq: np.ndarray | None = None
    ray: np.ndarray | None = None
    polished: str = ""
    crossover: str = ""
    stop_reason: str = ""
    extra: dict[str, Any] = field(default_factory=dict)


@dataclass
class _Answer:
    """What a method returns on the problem it was given (duals/rays None = it has none)."""

    x: np.ndarray
    status: int
    iterations: int
    y_ub: np.ndarray | None = None
    y_eq: np.ndarray | None = None
    ray: np.ndarray | None = None
    extra: dict[str, Any] = field(default_factory=dict)


def _simplex(lp: LPArrays, max_iter: int | None = None) -> _Answer:
    p, n = lp.b_ub.size, lp.c.size
    status, x, _, it, y, ray = simplex_solve_full(
        np.ascontiguousarray(lp.c, dtype=float), lp.A_ub.toarray(), lp.b_ub.astype(float),
        lp.A_eq.toarray(), lp.b_eq.astype(float), lp.lb.astype(float), lp.ub.astype(float),
        0 if max_iter is None else int(max_iter))
    return _Answer(x[:n], int(status), int(it), y[:p], y[p:],
                   ray if status == UNBOUNDED else None)


def _karmarkar(lp: LPArrays, **options) -> _Answer:
    sf = to_standard(lp)

    def on_lp(z: np.ndarray, v: np.ndarray) -> Certificate:
        """The stopping test on ``lp``'s rows: on the standard form, the split parts z⁺, z⁻ of a
        free variable can grow together and swell the rows' sizes |A||z|."""
        return certify_lp_status("optimal", lp, sf.recover(z), *sf.duals(v))

    r = karmarkar(sf.c, sf.A, sf.b, **{"certify": on_lp, **options})
    extra = {"karmarkar_gap": r.gap, "stop_reason": r.stop_reason, "polished": r.polished,
             "restarts": r.restarts, "sigma": r.sigma}
    y = getattr(r, "y", None)   # the standard form's row duals (when karmarkar gives them)
    y_ub, y_eq = sf.duals(y) if y is not None else (None, None)
    ray = getattr(r, "ray", None)   # a direction: z ↦ x without the shift
    ray = sf.recover(ray) - sf.shift if r.status == UNBOUNDED and ray is not None else None
    return _Answer(sf.recover(r.x), r.status, r.iterations, y_ub, y_eq, ray, extra=extra)


@functools.cache
def quiet_highs_banner() -> None:
    """Build this process's first ``highspy.Highs()`` with stdout sent to stderr: HiGHS prints
    its banner once per process from that constructor, before ``output_flag`` can be set, and
    stdout is the table/CSV output of the reports. Later instances (also qpsolvers') print none.
    """
    import highspy

    sys.stdout.flush()
    saved = os.dup(1)
    try:
        os.dup2(2, 1)
        highspy.Highs()
    finally:
        sys.stdout.flush()
        os.dup2(saved, 1)
        os.close(saved)


def _highs(lp: LPArrays, solver: str = "choose", crossover: bool = True) -> _Answer:
    import highspy   # imported on use: the package is loaded by every simplex caller

    quiet_highs_banner()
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
    sol = h.getSolution()
    p = lp.b_ub.size
    x = np.array(sol.col_value) if status == OPTIMAL else np.zeros(lp.c.size)
    y = np.array(sol.row_dual) if status == OPTIMAL and sol.dual_valid else None
    its = int(info.simplex_iteration_count) + int(max(info.ipm_iteration_count, 0))
    return _Answer(x, status, its, None if y is None else y[:p], None if y is None else y[p:],
                   extra={"ipm_iterations": int(info.ipm_iteration_count),
                          "simplex_iterations": int(info.simplex_iteration_count),
                          "highs_status": h.modelStatusToString(h.getModelStatus())})


_SOLVE = {"simplex": _simplex, "karmarkar": _karmarkar, "highs": _highs}
_WORST_FIRST = (INFEASIBLE, UNBOUNDED, NUMERICAL, ITERATION_LIMIT)


def _free_column(c: float, lo: float, hi: float) -> tuple[float, int]:
    """(x, status) of min c·x over [lo, hi] (a column in no row)."""
    x = lo if c > 0 else hi if c < 0 else (lo if np.isfinite(lo) else hi if np.isfinite(hi)
                                            else 0.0)
    return (float(x), OPTIMAL) if np.isfinite(x) else (0.0, UNBOUNDED)


def _decomposed(lp: LPArrays, method: str, **options) -> _Answer:
    """Solve the independent blocks of ``lp`` one by one (connected components of its rows and
    columns) and put the answers together; the status is the worst of the blocks', the ray
    (Farkas or primal) that of the first block with that status."""
    from scipy.sparse.csgraph import connected_components

    A = sp.vstack([lp.A_ub, lp.A_eq]).tocsr()
    p, n = lp.A_ub.shape[0], lp.c.size
    graph = sp.bmat([[None, A], [A.T, None]], format="csr")
    _, label = connected_components(graph, directed=False)
    rows_l, cols_l = label[:A.shape[0]], label[A.shape[0]:]
    x, y = np.zeros(n), np.zeros(A.shape[0])
    rays: dict[int, tuple] = {}
    statuses, its, extra = [], 0, {"blocks": 0}
    have_duals = True
    for lab in np.unique(cols_l):
        cols = np.flatnonzero(cols_l == lab)
        rows = np.flatnonzero(rows_l == lab)
        if rows.size == 0:
            for j in cols:
                x[j], st = _free_column(lp.c[j], lp.lb[j], lp.ub[j])
                statuses.append(st)
                if st == UNBOUNDED and UNBOUNDED not in rays:
                    r = np.zeros(n)
                    r[j] = -np.sign(lp.c[j])
                    rays[UNBOUNDED] = (None, r)
            continue
        ub_r, eq_r = rows[rows < p], rows[rows >= p] - p
        sub = LPArrays(lp.c[cols], lp.A_ub[ub_r][:, cols], lp.b_ub[ub_r],
                       lp.A_eq[eq_r][:, cols], lp.b_eq[eq_r], lp.lb[cols], lp.ub[cols])
        a = _SOLVE[method](sub, **options)
        x[cols] = a.x
        statuses.append(a.status)
        its += a.iterations
        extra["blocks"] += 1
        if a.y_ub is None or a.y_eq is None:
            have_duals = False
        else:
            yb = np.zeros(A.shape[0])
            yb[ub_r], yb[p + eq_r] = a.y_ub, a.y_eq
            if a.status == INFEASIBLE and INFEASIBLE not in rays:
                rays[INFEASIBLE] = (yb, None)
            y += np.where(np.isin(np.arange(A.shape[0]), rows), yb, 0.0)
        if a.status == UNBOUNDED and a.ray is not None and UNBOUNDED not in rays:
            r = np.zeros(n)
            r[cols] = a.ray
            rays[UNBOUNDED] = (None, r)
        if "karmarkar_gap" in a.extra:
            extra["karmarkar_gap"] = max(extra.get("karmarkar_gap", -np.inf),
                                         a.extra["karmarkar_gap"])
            extra["stop_reason"] = a.extra["stop_reason"]
    b = np.concatenate([lp.b_ub, lp.b_eq])
    for i in np.flatnonzero(np.isin(rows_l, cols_l, invert=True)):   # rows without columns
        if b[i] < 0 if i < p else b[i] != 0:
            statuses.append(INFEASIBLE)
            if INFEASIBLE not in rays:
                yb = np.zeros(A.shape[0])
                yb[i] = -1.0 if i < p else np.sign(b[i])
                rays[INFEASIBLE] = (yb, None)
    status = next((s for s in _WORST_FIRST if s in statuses), OPTIMAL)
    if status in rays:
        yr, r = rays[status]
        return _Answer(x, status, its, None if yr is None else yr[:p],
                       None if yr is None else yr[p:], r, extra)
    if status != OPTIMAL or not have_duals:
        return _Answer(x, status, its, extra=extra)
    return _Answer(x, status, its, y[:p], y[p:], extra=extra)


_CLAIMS = {OPTIMAL: "optimal", INFEASIBLE: "infeasible", UNBOUNDED: "unbounded"}


def _solve(lp: LPArrays, method: str, decompose: bool, options: dict,
           scale: bool = False) -> _Answer:
    """One method on ``lp`` (an empty problem, e.g. everything presolved away, is optimal);
    ``scale``: on the powers-of-2 scaled problem of :mod:`.scaling`, x, duals and rays mapped
    back to ``lp``."""
    if lp.c.size == 0:
        return _Answer(np.zeros(0), OPTIMAL, 0, np.zeros(lp.b_ub.size), np.zeros(lp.b_eq.size))
    sc = None
    if scale:
        lp, sc = scale_lp(lp)
    a = _decomposed(lp, method, **options) if decompose else _SOLVE[method](lp, **options)
    if sc is None or sc.identity:
        return a
    y_ub, y_eq = sc.duals(a.y_ub, a.y_eq)
    return _Answer(sc.x(a.x), a.status, a.iterations, y_ub, y_eq,
                   None if a.ray is None else sc.x(a.ray), {**a.extra, "scaled": True})


def _map_back(ps: Presolved | None, a: _Answer) -> _Answer:
    """The answer of the reduced problem on the original one (postsolve of x, duals, rays)."""
    if ps is None:
        return a
    if a.status == INFEASIBLE and a.y_ub is not None:
        y_ub, y_eq = ps.postsolve_ray(a.y_ub, a.y_eq)
        x = ps.postsolve(a.x)[0]
    else:
        x, y_ub, y_eq = ps.postsolve(a.x, a.y_ub, a.y_eq)
        if a.y_ub is None or a.y_eq is None:
            y_ub = y_eq = None
    ray = None if a.ray is None else ps.postsolve_direction(a.ray)
    return _Answer(x, a.status, a.iterations, y_ub, y_eq, ray, a.extra)


def _certify(lp: LPArrays, a: _Answer) -> Certificate | None:
    """The check of the answer's claimed status on the original problem (None: no claim)."""
    if a.status not in _CLAIMS:
        return None
    return certify_lp_status(_CLAIMS[a.status], lp, a.x, a.y_ub, a.y_eq, a.ray)


def linprog(c, A_ub=None, b_ub=None, A_eq=None, b_eq=None, bounds=(0, None),
            method: str = "simplex", decompose: bool = False, presolve: bool = True,
            scale: bool = True, **options) -> LinprogResult:
    """Solve an LP given as ``scipy.optimize.linprog`` takes it (see the module docstring).

    ``decompose=True`` solves the LP's independent blocks (connected components of rows and
    columns, e.g. the points of a stacked analysis) one by one with ``method``; the iterations
    are then summed over the blocks and the status is the worst block's. ``presolve`` and
    ``scale`` (row/column scaling by powers of 2, :mod:`.scaling`, after presolve) apply to
    the own methods (HiGHS presolves and scales itself); the certificate is always measured on
    the problem as given.

    Raises:
        ConfigError: unknown method or option (names the accepted ones).
        SolverError: malformed data (shapes, NaN, empty bounds).
    """
    if method not in _SOLVE:
        raise ConfigError(f"linprog: unknown method {method!r}; use one of {list(METHODS)}.")
    t0 = time.perf_counter()
    lp = lp_arrays(c, A_ub, b_ub, A_eq, b_eq, bounds)
    ps = run_presolve(lp) if presolve and method != "highs" else None
    own_scale = scale and method != "highs"
    extra_pre = {} if ps is None else {"presolve": dict(ps.removed)}
    if ps is not None and ps.infeasible:
        extra_pre["presolve"]["infeasible"] = ps.reason
        ps = None   # the solver on the original rows supplies the Farkas ray
    elif ps is not None and ps.lp.c.size == 0:
        ps = None   # presolve solved it: the method still runs (and checks its options)
    try:
        a = _map_back(ps, _solve(lp if ps is None else ps.lp, method, decompose, options,
                                 own_scale))
    except TypeError as exc:
        if "argument" not in str(exc):
            raise
        raise ConfigError(f"linprog {method}: bad option in {sorted(options)} ({exc}).") from None
    cert = _certify(lp, a)
    polished = crossover = ""
    if a.extra.get("scaled") and (a.status == NUMERICAL or cert is not None and not cert.passed):
        b = _map_back(ps, _solve(lp if ps is None else ps.lp, method, decompose, options))
        cert_b = _certify(lp, b)
        if cert_b is not None and cert_b.passed:
            a, cert, polished = b, cert_b, "without_scaling"
    if cert is not None and not cert.passed and ps is not None and method == "simplex":
        b = _solve(lp, method, decompose, options, own_scale)
        cert_b = _certify(lp, b)
        if cert_b is not None and cert_b.passed:
            a, cert, polished = b, cert_b, "without_presolve"
    if cert is not None and not cert.passed and a.status != OPTIMAL and method != "simplex":
        b = _map_back(ps, _solve(lp if ps is None else ps.lp, "simplex", decompose, {},
                                 scale))
        cert_b = _certify(lp, b)
        if b.status == a.status and cert_b is not None and cert_b.passed:
            a, cert, crossover = _Answer(a.x if a.status != UNBOUNDED else b.x, a.status,
                                         a.iterations, b.y_ub, b.y_eq, b.ray, a.extra), \
                cert_b, "simplex"
    extra = {**a.extra, **extra_pre}
    status, message = a.status, f"{method}: {STATUS_NAMES[a.status]}"
    if cert is not None and not cert.passed:
        status = NUMERICAL
        message = f"{method}: {_CLAIMS[a.status]} not certified ({cert.detail})"
    x = np.asarray(a.x, float)
    if cert is None:
        resid = (primal_violation(lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, lp.lb, lp.ub, x),
                 float("nan"), float("nan"))
    else:
        resid = (cert.primal_residual, cert.dual_residual, cert.gap)
    return LinprogResult(x=x, fun=float(lp.c @ x), status=int(status), iterations=int(a.iterations),
                         time_s=time.perf_counter() - t0, message=message, method=method,
                         primal_residual=float(resid[0]), dual_residual=float(resid[1]),
                         gap=float(resid[2]), y_ub=a.y_ub, y_eq=a.y_eq, ray=a.ray,
                         polished=polished, crossover=crossover,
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
