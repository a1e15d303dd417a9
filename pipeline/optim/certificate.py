"""Certificates of LP and QP answers, checked on the problem as the user posed it.

One module backs every solver status of the project (simplex, Karmarkar, the own QP, the rate
plugins, the constrained dynamics stage): a solver may call its answer OPTIMAL, INFEASIBLE or
UNBOUNDED only when the matching check below passes on the user's original rows (unscaled,
unpresolved); otherwise the answer is returned as not certified with its measured residuals.

Problem (the form of :class:`~.standard_form.LPArrays`; a QP adds ½xᵀHx)::

    minimise  ½ xᵀ H x + cᵀ x   s.t.  A_ub x ≤ b_ub,  A_eq x = b_eq,  lb ≤ x ≤ ub

Duals follow ``scipy.optimize.linprog``'s marginals: ``y_ub ≤ 0`` for the ≤ rows, ``y_eq`` free;
the reduced gradient ``d = g − A_ubᵀ y_ub − A_eqᵀ y_eq`` (g = Hx + c) is the multiplier of the
bounds: d_j > 0 needs a finite lb_j, d_j < 0 a finite ub_j.

Measured quantities (all relative, infinity norms; stated tolerances in :data:`TOL`). They are
backward errors, row by row and column by column, so that a badly scaled problem (rows of
size 10¹⁰ next to rows of size 1) is judged by each row's own size, and scaling a row (with its
dual) by any factor leaves the verdict unchanged:

- ``primal_residual`` — the largest violation of a row aᵢx ≤ bᵢ (or = bᵢ; a bound is the row
  ±xⱼ ≤ ±boundⱼ) divided by 1 + (|A||x|)ᵢ + |bᵢ|;
- ``dual_residual`` — the largest part of the reduced gradient no bound can carry (d_j of the
  wrong sign or on an infinite bound), plus the change (|A|ᵀy_ub⁺)_j that zeroing wrong-sign
  duals y_ub > 0 would make, in column j divided by 1 + |g_j| + (|A|ᵀ|y|)_j;
- ``gap`` — the complementarity Σ|y_ub,i|·slack_i + Σ d_j⁺(x_j − lb_j) + Σ d_j⁻(ub_j − x_j),
  divided by 1 + |objective|: for an LP this is the duality gap cᵀx − (dual objective), for a
  QP the KKT complementarity (scaling a row and its dual leaves every product unchanged).

INFEASIBLE is certified by a Farkas ray y (y_ub ≤ 0): with d = −Aᵀy,
bᵀy + Σ lb_j d_j⁺ − Σ ub_j d_j⁻ > 0 and no d_j on an infinite bound — then no x satisfies the
rows (for feasible x: dᵀx ≤ −bᵀy, while dᵀx ≥ Σ lb_j d_j⁺ − ub_j d_j⁻). UNBOUNDED is
certified by a feasible point and a ray r with A_ub r ≤ 0, A_eq r = 0, r inside the bounds'
recession cone and cᵀr < 0 (Hr = 0 for a QP).
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType

import numpy as np
import scipy.sparse as sp

#: stated tolerances of a certified answer (relative measures of the module docstring)
TOL = MappingProxyType({"primal": 1e-7, "dual": 1e-7, "gap": 1e-7, "ray": 1e-9})


@dataclass(frozen=True)
class Certificate:
    """The outcome of one check.

    Attributes:
        kind: what was checked: ``"optimal"``, ``"infeasible"`` or ``"unbounded"``.
        passed: True when every measure is within :data:`TOL`.
        primal_residual, dual_residual, gap: the measures of the module docstring (NaN when the
            check does not use them).
        detail: the failing measure in words ("" when passed).
    """

    kind: str
    passed: bool
    primal_residual: float
    dual_residual: float
    gap: float
    detail: str = ""


def _dense(v, size: int) -> np.ndarray:
    return np.zeros(size) if v is None else np.asarray(v, dtype=float).ravel()


def _matvec(A, x: np.ndarray) -> np.ndarray:
    return np.asarray(A @ x, dtype=float).ravel()


def _rmatvec(A, y: np.ndarray) -> np.ndarray:
    return np.asarray(A.T @ y, dtype=float).ravel()


def _absdot(A, v: np.ndarray) -> np.ndarray:
    """|A| v for v ≥ 0 (dense or sparse A)."""
    return _matvec(abs(A), v)


def _primal(A_ub, b_ub, A_eq, b_eq, lb, ub, x: np.ndarray) -> tuple[float, np.ndarray]:
    """(``primal_residual`` of x, the slacks b_ub − A_ub x (p,)) — one product per block."""
    absx = np.abs(x)
    worst = 0.0
    slack = np.zeros(0)
    if A_ub is not None and A_ub.shape[0]:
        slack = b_ub - _matvec(A_ub, x)
        size = 1.0 + _absdot(A_ub, absx) + np.abs(b_ub)
        worst = max(worst, float(np.max(-slack / size)))
    if A_eq is not None and A_eq.shape[0]:
        size = 1.0 + _absdot(A_eq, absx) + np.abs(b_eq)
        worst = max(worst, float(np.max(np.abs(_matvec(A_eq, x) - b_eq) / size)))
    if x.size:
        with np.errstate(invalid="ignore"):
            lo = np.where(np.isfinite(lb), (lb - x) / (1.0 + absx + np.abs(lb)), 0.0)
            hi = np.where(np.isfinite(ub), (x - ub) / (1.0 + absx + np.abs(ub)), 0.0)
        worst = max(worst, float(lo.max()), float(hi.max()))
    return max(worst, 0.0), slack


def primal_violation(A_ub, b_ub, A_eq, b_eq, lb, ub, x) -> float:
    """The largest relative row or bound violation of x (``primal_residual``; 0 = feasible)."""
    x = np.asarray(x, dtype=float)
    if not np.isfinite(x).all():
        return float("inf")
    return _primal(A_ub, b_ub, A_eq, b_eq, lb, ub, x)[0]


def _sign_split(d: np.ndarray, lb: np.ndarray, ub: np.ndarray) -> tuple[np.ndarray, np.ndarray,
                                                                          np.ndarray]:
    """(d⁺ on finite lb, d⁻ on finite ub, the part of d no finite bound can carry), each (n,)."""
    dp, dm = np.maximum(d, 0.0), np.maximum(-d, 0.0)
    has_lo, has_hi = np.isfinite(lb), np.isfinite(ub)
    wrong = np.where(has_lo, 0.0, dp) + np.where(has_hi, 0.0, dm)
    return np.where(has_lo, dp, 0.0), np.where(has_hi, dm, 0.0), wrong


#: problems with at most this many matrix entries (rows × columns) are checked densely by the
#: compiled kernel :func:`.qp_certificate.kkt_measures` (same formulas, no Python per entry)
DENSE_MAX = 40_000


def _dense_rows(A, n: int) -> np.ndarray:
    if A is None:
        return np.zeros((0, n))
    return np.ascontiguousarray(A.toarray() if sp.issparse(A) else A, dtype=float)


def _measures_compiled(g, x, A_ub, b_ub, A_eq, b_eq, lb, ub, y_ub, y_eq, objective):
    from .qp_certificate import kkt_measures   # it imports TOL from here

    n = x.size
    return kkt_measures(g, float(objective), _dense_rows(A_ub, n), np.asarray(b_ub, float),
                        _dense_rows(A_eq, n), np.asarray(b_eq, float), np.asarray(lb, float),
                        np.asarray(ub, float), x, -y_ub, -y_eq)


def _measures_numpy(g, x, A_ub, b_ub, A_eq, b_eq, lb, ub, y_ub, y_eq, objective):
    """(primal, dual, gap) of :func:`check_optimal` by vectorised numpy (dense or sparse)."""
    p, q = y_ub.size, y_eq.size
    if not np.isfinite(x).all():
        return float("inf"), float("inf"), float("inf")
    primal, slack = _primal(A_ub, b_ub, A_eq, b_eq, lb, ub, x)
    if not (np.isfinite(y_ub).all() and np.isfinite(y_eq).all() and np.isfinite(g).all()):
        return primal, float("inf"), float("inf")
    d = g.copy()
    size = 1.0 + np.abs(g)            # 1 + |g_j| + (|A|ᵀ|y|)_j
    wrong_sign = np.zeros_like(g)     # (|A_ub|ᵀ y_ub⁺)_j
    if p:
        d -= _rmatvec(A_ub, y_ub)
        absA = abs(A_ub)
        size += _rmatvec(absA, np.abs(y_ub))
        if y_ub.max() > 0.0:
            wrong_sign = _rmatvec(absA, np.maximum(y_ub, 0.0))
    if q:
        d -= _rmatvec(A_eq, y_eq)
        size += _rmatvec(abs(A_eq), np.abs(y_eq))
    dp, dm, wrong = _sign_split(d, lb, ub)
    dual = float(np.max((wrong + wrong_sign) / size)) if g.size else 0.0
    comp = float(np.abs(np.minimum(y_ub, 0.0)) @ np.abs(slack)) if p else 0.0
    with np.errstate(invalid="ignore"):
        comp += float(np.sum(np.where(dp > 0, dp * np.abs(x - lb), 0.0)))
        comp += float(np.sum(np.where(dm > 0, dm * np.abs(ub - x), 0.0)))
    return primal, dual, comp / (1.0 + abs(objective))


def check_optimal(g, x, A_ub, b_ub, A_eq, b_eq, lb, ub, y_ub, y_eq, objective: float,
                  tol=TOL, compiled: bool | None = None) -> Certificate:
    """Check the KKT conditions of x with duals (y_ub, y_eq) on the original problem.

    Args:
        g: (n,) objective gradient at x (c for an LP, H x + c for a QP).
        x: (n,) the answer. A_ub (p, n), A_eq (q, n): dense or sparse; b_ub, b_eq, lb, ub as
            in the module docstring. y_ub (p,) ≤ 0, y_eq (q,): the duals (None = zeros).
        objective: the objective value at x (scales the gap).
        compiled: measure with the compiled dense kernel (True) or numpy (False); None: the
            kernel when the matrices hold at most :data:`DENSE_MAX` entries (same numbers to
            round-off; the kernel saves ~0.5 ms of Python on a tiny LP).
    """
    g = np.asarray(g, dtype=float)
    x = np.asarray(x, dtype=float)
    p = 0 if A_ub is None else A_ub.shape[0]
    q = 0 if A_eq is None else A_eq.shape[0]
    y_ub, y_eq = _dense(y_ub, p), _dense(y_eq, q)
    if compiled is None:
        compiled = (p + q) * x.size <= DENSE_MAX
    measure = _measures_compiled if compiled else _measures_numpy
    primal, dual, gap = measure(g, x, A_ub, b_ub if p else np.zeros(0), A_eq,
                                b_eq if q else np.zeros(0), lb, ub, y_ub, y_eq, objective)
    ok = primal <= tol["primal"] and dual <= tol["dual"] and gap <= tol["gap"]
    if ok:
        return Certificate("optimal", True, primal, dual, gap)
    if not np.isfinite(x).all():
        detail = "non-finite x"
    elif not np.isfinite(dual):
        detail = "non-finite duals or gradient"
    else:
        detail = ", ".join(f"{n} residual {v:.2e} > {tol[n]:.0e}" for n, v in
                           zip(("primal", "dual", "gap"), (primal, dual, gap)) if not v <= tol[n])
    return Certificate("optimal", False, float(primal), float(dual), float(gap), detail)


def check_infeasible(A_ub, b_ub, A_eq, b_eq, lb, ub, y_ub, y_eq, tol=TOL) -> Certificate:
    """Check a Farkas ray (y_ub ≤ 0, y_eq) proving that no x meets the rows and bounds
    (no ray needed when a bound interval is empty, lb_j > ub_j).

    The ray is normalised by its largest entry; ``dual_residual`` is the part of d = −Aᵀy that
    no finite bound carries (relative to ‖Aᵀ|y|‖∞), ``gap`` the negated ray objective
    (must be < 0, i.e. the ray objective positive beyond ``tol["ray"]``).
    """
    lb, ub = np.asarray(lb, dtype=float), np.asarray(ub, dtype=float)
    if np.any(lb > ub):   # an empty bound interval is its own proof
        j = int(np.flatnonzero(lb > ub)[0])
        return Certificate("infeasible", True, float("nan"), 0.0, -1.0,
                           f"variable {j} has an empty bound")
    p = 0 if A_ub is None else A_ub.shape[0]
    q = 0 if A_eq is None else A_eq.shape[0]
    y_ub, y_eq = _dense(y_ub, p), _dense(y_eq, q)
    n = len(lb)
    scale = max(float(np.abs(y_ub).max()) if p else 0.0, float(np.abs(y_eq).max()) if q else 0.0)
    if not np.isfinite(scale) or scale == 0.0:
        return Certificate("infeasible", False, float("nan"), float("inf"), float("inf"),
                           "no ray")
    y_ub, y_eq = np.minimum(y_ub, 0.0) / scale, y_eq / scale
    d, size = np.zeros(n), np.zeros(n)
    if p:
        d -= _rmatvec(A_ub, y_ub)
        size += _rmatvec(abs(A_ub), np.abs(y_ub))
    if q:
        d -= _rmatvec(A_eq, y_eq)
        size += _rmatvec(abs(A_eq), np.abs(y_eq))
    ref = 1.0 + (float(size.max()) if n else 0.0)
    d = np.where(np.abs(d) <= tol["ray"] * ref, 0.0, d)   # round-off of an exact cancellation
    dp, dm, wrong_j = _sign_split(d, lb, ub)
    wrong = float(wrong_j.max()) if n else 0.0
    with np.errstate(invalid="ignore"):
        value = ((float(b_ub @ y_ub) if p else 0.0) + (float(b_eq @ y_eq) if q else 0.0)
                 + float(np.sum(np.where(dp > 0, dp * lb, 0.0)))
                 - float(np.sum(np.where(dm > 0, dm * ub, 0.0))))
    bscale = 1.0 + max(float(np.abs(b_ub).max()) if p else 0.0,
                       float(np.abs(b_eq).max()) if q else 0.0)
    dual = wrong / ref
    margin = value / (bscale * ref)
    ok = dual <= tol["ray"] and margin > tol["ray"]
    detail = "" if ok else (f"ray carries {dual:.2e} on unbounded columns" if dual > tol["ray"]
                            else f"ray objective {margin:.2e} not positive")
    return Certificate("infeasible", ok, float("nan"), dual, -margin, detail)


def check_unbounded(c, H, x, r, A_ub, b_ub, A_eq, b_eq, lb, ub, tol=TOL) -> Certificate:
    """Check a feasible x and a ray r along which the objective decreases without bound.

    ``primal_residual`` is x's violation, ``dual_residual`` the ray's violation of the recession
    cone (A_ub r ≤ 0, A_eq r = 0, r ≥ 0 on finite lb, ≤ 0 on finite ub; Hr = 0): a row's
    (A r)ᵢ relative to (|A||r|)ᵢ (0 when the row misses the ray), a bound's relative to ‖r‖∞;
    ``gap`` is cᵀr/(|c|ᵀ|r|) (must be < −``tol["ray"]``). Both measures are invariant under
    row and column scaling.
    """
    c = np.asarray(c, dtype=float)
    r = np.asarray(r, dtype=float)
    primal = primal_violation(A_ub, b_ub, A_eq, b_eq, lb, ub, x)
    rs = float(np.abs(r).max()) if r.size else 0.0
    if not np.isfinite(rs) or rs == 0.0:
        return Certificate("unbounded", False, primal, float("inf"), float("inf"), "no ray")
    r = r / rs
    absr = np.abs(r)
    cone = [np.where(np.isfinite(lb), np.maximum(-r, 0.0), 0.0),
            np.where(np.isfinite(ub), np.maximum(r, 0.0), 0.0)]
    blocks = [(A_ub, False), (A_eq, True)] + ([] if H is None else [(H, True)])
    for A, eq in blocks:
        if A is not None and A.shape[0]:
            size = _absdot(A, absr)
            v = np.divide(_matvec(A, r), size, out=np.zeros_like(size), where=size > 0)
            cone.append(np.abs(v) if eq else np.maximum(v, 0.0))
    dual = max(float(v.max()) for v in cone if v.size) if any(v.size for v in cone) else 0.0
    size = float(np.abs(c) @ absr)
    slope = float(c @ r) / size if size > 0 else 0.0
    ok = primal <= tol["primal"] and dual <= tol["ray"] and slope < -tol["ray"]
    detail = "" if ok else ("infeasible point" if primal > tol["primal"] else
                            "ray leaves the feasible cone" if dual > tol["ray"] else
                            "objective does not decrease along the ray")
    return Certificate("unbounded", ok, primal, dual, slope, detail)


def recover_duals(g, x, A_ub, b_ub, A_eq, b_eq, lb, ub, active_tol: float = 1e-9
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Duals (y_ub ≤ 0, y_eq) for a point x from a solver that returned none.

    Bounded least squares min ‖g − A_actᵀy − z‖ over the rows and bounds active at x (relative
    slack ≤ ``active_tol``), each multiplier with its sign (:func:`scipy.optimize.lsq_linear`),
    on the system equilibrated by :func:`.scaling.scale_factors` (exact powers of 2).
    Exact at a KKT point; elsewhere the best duals the active set allows, so
    :func:`check_optimal` then measures how far x is from one.
    """
    g = np.asarray(g, dtype=float)
    x = np.asarray(x, dtype=float)
    n = x.size
    p = 0 if A_ub is None else A_ub.shape[0]
    q = 0 if A_eq is None else A_eq.shape[0]
    blocks, lo, hi = [], [], []
    act_ub = np.zeros(0, dtype=int)
    if p:
        slack = (b_ub - _matvec(A_ub, x)) / (1.0 + np.abs(b_ub))
        act_ub = np.flatnonzero(slack <= active_tol)
        blocks.append(sp.csr_matrix(A_ub)[act_ub].T)
        lo.append(np.full(act_ub.size, -np.inf))
        hi.append(np.zeros(act_ub.size))
    if q:
        blocks.append(sp.csr_matrix(A_eq).T)
        lo.append(np.full(q, -np.inf))
        hi.append(np.full(q, np.inf))
    with np.errstate(invalid="ignore"):
        at_lo = np.flatnonzero(np.isfinite(lb) & (x - lb <= active_tol * (1.0 + np.abs(lb))))
        at_hi = np.flatnonzero(np.isfinite(ub) & (ub - x <= active_tol * (1.0 + np.abs(ub))))
    for idx, (a, b) in ((at_lo, (0.0, np.inf)), (at_hi, (-np.inf, 0.0))):
        blocks.append(sp.csr_matrix((np.ones(idx.size), (idx, np.arange(idx.size))),
                                    shape=(n, idx.size)))
        lo.append(np.full(idx.size, a))
        hi.append(np.full(idx.size, b))
    y_ub, y_eq = np.zeros(p), np.zeros(q)
    M = sp.hstack(blocks).tocsr() if blocks else sp.csr_matrix((n, 0))
    if M.shape[1] == 0:
        return y_ub, y_eq
    from scipy.optimize import lsq_linear

    from .scaling import scale_factors

    lo_v, hi_v = np.concatenate(lo), np.concatenate(hi)
    sc = scale_factors(M)     # rows of size 10¹⁰ next to rows of size 1: equilibrate first
    Ms = sp.diags(sc.row) @ M @ sp.diags(sc.col)
    if M.shape[1] <= 3000:
        sol = lsq_linear(Ms.toarray(), sc.row * g, bounds=(lo_v, hi_v), method="bvls",
                         tol=1e-13)
    else:
        sol = lsq_linear(Ms, sc.row * g, bounds=(lo_v, hi_v), lsmr_tol="auto", tol=1e-13)
    y = sc.col * sol.x
    y_ub[act_ub] = y[:act_ub.size]
    y_eq[:] = y[act_ub.size:act_ub.size + q]
    return y_ub, y_eq


def certify_lp(lp, x, y_ub=None, y_eq=None, tol=TOL) -> Certificate:
    """:func:`check_optimal` of an LP (``lp`` an :class:`~.standard_form.LPArrays`); duals
    recovered from the active set when not given (relative slack 1e-9, then 1e-7 for an
    interior-point answer that stops short of its bounds)."""
    def check(yu, ye):
        return check_optimal(lp.c, x, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, lp.lb, lp.ub, yu, ye,
                             float(lp.c @ x), tol)

    if y_ub is not None and y_eq is not None:
        return check(y_ub, y_eq)
    cert = None
    for active_tol in (1e-9, 1e-7):
        cert = check(*recover_duals(lp.c, x, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, lp.lb, lp.ub,
                                    active_tol))
        if cert.passed or cert.primal_residual > tol["primal"]:
            break
    return cert


def certify_lp_status(kind: str, lp, x, y_ub=None, y_eq=None, ray=None,
                      tol=TOL) -> Certificate:
    """The check of an LP answer claiming ``kind`` (``"optimal"``, ``"infeasible"`` or
    ``"unbounded"``) on ``lp`` (anything with the fields of
    :class:`~.standard_form.LPArrays`): :func:`certify_lp` with the duals (recovered when
    None), :func:`check_infeasible` with the Farkas ray (y_ub, y_eq), :func:`check_unbounded`
    with the feasible point x and the primal ray ``ray``."""
    if kind == "optimal":
        return certify_lp(lp, x, y_ub, y_eq, tol)
    if kind == "infeasible":
        return check_infeasible(lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, lp.lb, lp.ub, y_ub, y_eq,
                                tol)
    if kind == "unbounded":
        r = np.zeros_like(lp.c) if ray is None else ray
        return check_unbounded(lp.c, None, x, r, lp.A_ub, lp.b_ub, lp.A_eq, lp.b_eq, lp.lb,
                               lp.ub, tol)
    raise ValueError(f"certify_lp_status: kind must be optimal, infeasible or unbounded, got "
                     f"{kind!r}")


def certify_qp(H, f, x, A_ub, b_ub, A_eq, b_eq, lb, ub, y_ub=None, y_eq=None,
               tol=TOL) -> Certificate:
    """:func:`check_optimal` of the QP min ½xᵀHx + fᵀx (duals recovered when not given)."""
    x = np.asarray(x, dtype=float)
    Hx = _matvec(H, x)
    g = Hx + np.asarray(f, dtype=float)
    if y_ub is None or y_eq is None:
        y_ub, y_eq = recover_duals(g, x, A_ub, b_ub, A_eq, b_eq, lb, ub)
    obj = 0.5 * float(x @ Hx) + float(np.asarray(f, dtype=float) @ x)
    return check_optimal(g, x, A_ub, b_ub, A_eq, b_eq, lb, ub, y_ub, y_eq, obj, tol)
