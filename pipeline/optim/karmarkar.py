"""Karmarkar's projective algorithm for min cᵀx, A x = b, x ≥ 0 (docs/method.md §7, reference §3.2.5).

Standard form → Karmarkar's canonical form (reference Eqs. 3.46–3.58). With ξ = x·n/σ (σ a
plausible bound on Σx, so the start x = σ/n·e) the bound Σξ ≤ n gets a slack, a homogenising
variable y_d and an artificial column make the centre e/N (N = n + 3) feasible::

    A y − β y_d − (A e − β) y_a = 0          β = b·n/σ
    eᵀy + y_s − n y_d − y_a = 0              (the σ row)
    eᵀy + y_s + y_d + y_a = 1,  w = (y, y_s, y_d, y_a) ≥ 0

with costs c̃ = (c, 0, 0, M) (M a big-M weight on the artificial). When y_a = 0, y_d = 1/(n + 1)
and x = σ/n · y/y_d.

Each iteration (D = diag(w), centre e/N after the projective transformation y ↦ D⁻¹y/eᵀD⁻¹y):
the projection of D(c̃ − z e) onto the null space of [ÃD; eᵀ] is the residual of the least-
squares problem min ‖DÃᵀu − D(c̃ − z e)‖ (Eqs. 3.60–3.63), solved by Householder QR block by
block (:mod:`.bordered_ls`; never the normal equations), minus its mean. The step goes from the
centre along the negative projection p: α·r·p/‖p‖ with r = 1/√(N(N−1)) (``step="classical"``,
α = ¼ Karmarkar's, 0.15 the study's example) or a fraction α of the distance to the boundary
of the simplex (``step="long"``, α ≤ 0.99), and is mapped back by the inverse transformation
w ← D y'/eᵀD y'. Round-off: the new point y' is projected once more (same factorisation), and
what is left of Ãw is taken up by the artificial column (:meth:`_Canonical.absorb_drift`).

The optimal value need not be known: z is Todd and Burrell's lower bound (1986). The least-
squares multipliers u(z) are dual estimates; z ← min_j (c̃ − Ãᵀu(z))_j whenever that is larger
(weak duality of the canonical form): the largest z with c̃ − Ãᵀu(z) ≥ z e. The iteration
stops when the gap c̃ᵀw − z is below ``tol`` relative to the objective and the artificial has
vanished, then (``polish``) the largest components pick a basis whose vertex is accepted when it
is feasible and no worse, and certified optimal when its reduced costs are ≥ 0 (an exact answer
instead of an interior point). A gap below −10·tol (the bound passed the objective: round-off)
is reported as ``numerical_error`` unless the vertex is certified. Infeasible: the bound rises
above every point without the artificial, also after σ and M grow ×100 (``restarts``);
unbounded: the σ row keeps binding while the objective keeps falling as σ grows.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import lsqr

from ..errors import ConfigError
from .bordered_ls import BorderedLS, block_groups

OPTIMAL, ITERATION_LIMIT, INFEASIBLE, UNBOUNDED, NUMERICAL = 0, 1, 2, 3, 4
STATUS_NAMES = ("optimal", "iteration_limit", "infeasible", "unbounded", "numerical_error")
STEPS = ("long", "classical")


@dataclass
class KarmarkarResult:
    """Outcome of :func:`karmarkar` on a standard-form LP.

    Attributes:
        x: (n,) solution (last iterate when not optimal); fun: cᵀx.
        status: OPTIMAL … NUMERICAL; iterations: projective steps (all restarts).
        gap: last relative gap (c̃ᵀw − z)/(1 + |c̃ᵀw|) in objective units.
        stop_reason: why it stopped, in words; polished: x is the polished vertex.
        restarts: how often σ or M were enlarged; sigma: the last σ.
    """

    x: np.ndarray
    fun: float
    status: int
    iterations: int
    gap: float
    stop_reason: str
    polished: bool
    restarts: int
    sigma: float


def _geometric_scale(M, values: np.ndarray) -> np.ndarray:
    """√(largest · smallest) of each compressed row (CSR) or column (CSC) of ``values``, the
    smallest taken as at least 1e-3 of the largest; 1 for empty ones."""
    counts = np.diff(M.indptr)
    out = np.ones(counts.size)
    full = counts > 0
    if values.size:
        starts = M.indptr[:-1][full]
        big = np.maximum.reduceat(values, starts)
        small = np.minimum.reduceat(values, starts)
        out[full] = np.sqrt(big * np.maximum(small, 1e-3 * big))
    return out


def equilibrate(A: sp.csr_matrix, passes: int = 4) -> tuple[np.ndarray, np.ndarray]:
    """Row and column scale factors (r (m,), s (n,)) making diag(r)·A·diag(s) entries near 1
    (geometric-mean passes, powers of 2 so that scaling adds no round-off). Entries below
    1e-3 of their row's or column's largest count as that (round-off such as cos(π/2) must not
    decide the scale)."""
    m, n = A.shape
    r, s = np.ones(m), np.ones(n)
    B = abs(A).tocsr()
    B.eliminate_zeros()
    Bc = B.tocsc()
    for _ in range(passes):
        r /= _geometric_scale(B, B.data * r[np.repeat(np.arange(m), np.diff(B.indptr))]
                              * s[B.indices])
        s /= _geometric_scale(Bc, Bc.data * s[np.repeat(np.arange(n), np.diff(Bc.indptr))]
                              * r[Bc.indices])
    return 2.0 ** np.round(np.log2(r)), 2.0 ** np.round(np.log2(s))


class _Canonical:
    """Karmarkar's canonical form of a scaled standard-form LP for one σ and M."""

    def __init__(self, A: sp.csr_matrix, b: np.ndarray, c: np.ndarray, sigma: float,
                 big_m: float, groups) -> None:
        m, n = A.shape
        self.A, self.n, self.m, self.sigma, self.groups = A, n, m, sigma, groups
        self.AT = A.T.tocsr()
        self.scale = max(1.0, float(abs(A).max()) if A.nnz else 1.0, float(np.abs(b).max(initial=0)))
        self.beta = b * n / sigma
        self.rho = np.asarray(A.sum(axis=1)).ravel() - self.beta
        self.rho_sigma = 1.0            # the artificial's coefficient in the σ row (negated)
        self.cost = np.concatenate([c, [0.0, 0.0, big_m]])
        self.N = n + 3

    def times_transpose(self, u: np.ndarray) -> np.ndarray:
        """Ãᵀu for u = (block multipliers (m,), σ-row multiplier)."""
        ub, us = u[:self.m], u[self.m]
        return np.concatenate([self.AT @ ub + us, [us, -self.beta @ ub - self.n * us,
                                                    -self.rho @ ub - self.rho_sigma * us]])

    def residual(self, w: np.ndarray) -> tuple[np.ndarray, float]:
        """Ã w: (block rows (m,), σ row) — zero up to round-off on the iterates."""
        n = self.n
        y, ys, yd, ya = w[:n], w[n], w[n + 1], w[n + 2]
        return (self.A @ y - self.beta * yd - self.rho * ya,
                float(y.sum() + ys - n * yd - self.rho_sigma * ya))

    def absorb_drift(self, w: np.ndarray) -> None:
        """Re-fit the artificial column so that Ã w = 0 exactly at the iterate w.

        The least-squares projection is exact only to round-off times the condition of DÃᵀ,
        which grows as components of w go to zero; the residual Ã w it leaves would accumulate.
        The artificial column serves only to make the start feasible, so it takes up that
        residual instead: the problem on y_a = 0 (the LP itself) does not change, and every
        Todd–Burrell bound stays a lower bound on it.
        """
        r1, r2 = self.residual(w)
        ya = w[self.n + 2]
        self.rho = self.rho + r1 / ya
        self.rho_sigma += r2 / ya

    def projector(self, w: np.ndarray) -> BorderedLS:
        """The least-squares factorisation of DÃᵀ at w."""
        n = self.n
        M_db = np.vstack([np.zeros(self.m), -w[n + 1] * self.beta, -w[n + 2] * self.rho])
        m_dc = np.array([w[n], -n * w[n + 1], -self.rho_sigma * w[n + 2]])
        return BorderedLS(self.groups, self.m, w[:n], M_db, w[:n], m_dc)

    def x_of(self, w: np.ndarray) -> np.ndarray:
        n = self.n
        return self.sigma / n * w[:n] / max(w[n + 1], 1e-300)


def _check(alpha: float, step: str) -> None:
    if step not in STEPS:
        raise ConfigError(f"karmarkar step must be one of {list(STEPS)}, got {step!r}.")
    if not 0.0 < alpha < 1.0:
        raise ConfigError(f"karmarkar alpha must be in (0, 1) (¼ classical, ≤ 0.99 long "
                          f"steps), got {alpha}.")


def _todd_burrell(rc: np.ndarray, re: np.ndarray) -> float:
    """The largest z with min_j (c̃ − Ãᵀu(z))_j ≥ z, u(z) = u_c − z u_e the least-squares
    multipliers (−inf if none): with rc = c̃ − Ãᵀu_c and re = e − Ãᵀu_e it is the largest z
    with rc − z re ≥ 0 componentwise."""
    pos, neg = re > 0, re < 0
    if np.any((re == 0) & (rc < 0)):
        return -np.inf
    hi = np.min(rc[pos] / re[pos]) if pos.any() else np.inf
    lo = np.max(rc[neg] / re[neg]) if neg.any() else -np.inf
    return float(hi) if hi >= lo and np.isfinite(hi) else -np.inf


def _iterate(can: _Canonical, alpha: float, step: str, tol: float, max_iter: int,
             fscale: float):
    """Projective iterations from the centre. Returns (w, iterations, gap, reason, ok)."""
    N = can.N
    w = np.full(N, 1.0 / N)
    z = float(can.cost.min())           # Todd–Burrell: any u gives min_j(c̃ − Ãᵀu)_j ≤ optimum
    radius = 1.0 / np.sqrt(N * (N - 1.0))
    # with y_a = 0, c̃ᵀw = cᵀy ≤ max(0, max c) on the simplex: a larger bound proves infeasibility
    z_feasible = max(0.0, float(can.cost[:-1].max()))
    z_feasible += 1e-9 * (1.0 + abs(z_feasible))
    gap = np.inf
    for it in range(1, max_iter + 1):
        ls = can.projector(w)
        u, r = ls.solve(np.column_stack([w * can.cost, w]))
        rc, re = r[:, 0], r[:, 1]
        # dual slacks computed from the multipliers themselves (any u gives a valid bound)
        a = can.cost - can.times_transpose(u[:, 0])
        g = 1.0 - can.times_transpose(u[:, 1])
        z = max(z, _todd_burrell(a, g))
        if z > z_feasible:
            return w, it - 1, gap, "lower bound above every point without the artificial", True
        obj = float(can.cost @ w)
        gap = (obj - z) * (can.n + 1) * fscale / (1.0 + abs(obj) * (can.n + 1) * fscale)
        if gap <= tol and w[-1] <= tol * 1e-2 / (can.n + 1):
            return w, it - 1, gap, "gap below tolerance", True
        p = rc - z * re
        p -= p.mean()
        pmax = p.max()
        if not np.isfinite(pmax) or pmax <= 0.0:
            return w, it - 1, gap, "projected direction vanished", gap <= tol
        if step == "classical":
            theta = alpha * radius / np.linalg.norm(p)
        else:
            theta = alpha / (N * pmax)
        y = 1.0 / N - theta * p
        # one more projection removes the round-off that would move the iterate off Ãw = 0
        # (long steps: only once it is visible, |Ã D y| above 1e-13 of |D y|·max|Ã|; the
        # hundreds of short classical steps would pile up what stays below that)
        r1, r2 = can.residual(w * y)
        if step == "classical" or max(np.abs(r1).max(initial=0.0), abs(r2)) \
                > 1e-13 * can.scale * (w * y).max():
            y_proj = ls.solve(y[:, None])[1][:, 0]
            if np.all(y_proj > 0.0):
                y = y_proj
        w_new = w * y
        w_new /= w_new.sum()
        if not np.all(np.isfinite(w_new)) or np.any(w_new <= 0.0):
            return w, it - 1, gap, "step left the simplex (round-off)", gap <= tol
        w = w_new
        can.absorb_drift(w)
    return w, max_iter, gap, "iteration limit", False


def _polish(A: sp.csr_matrix, b: np.ndarray, c: np.ndarray, x: np.ndarray,
            tol: float) -> tuple[np.ndarray | None, bool]:
    """(vertex, certified) near the interior point x (n,), or (None, False).

    The basis: the columns of A weighted by x, picked by a pivoted Householder QR (largest
    components first, linearly independent); the vertex (a sparse LU solve) is kept when it is
    feasible and no worse than x. ``certified``: its reduced costs c − Aᵀy (Bᵀy = c_B) are
    ≥ −tol, i.e. it is optimal by LP duality.
    """
    import scipy.linalg as sla
    from scipy.sparse.linalg import splu

    m, n = A.shape
    if m == 0:
        return None, False
    cand = np.argsort(-x)[:min(n, 2 * m + 1)]
    W = A[:, cand].toarray() * x[cand]
    R, piv = sla.qr(W, mode="r", pivoting=True)
    d = np.abs(np.diag(R))
    rank = int(np.sum(d > 1e-11 * max(d[0] if d.size else 0.0, 1e-300)))
    if rank < m:
        return None, False
    basis = np.sort(cand[piv[:m]])
    try:
        lu = splu(A[:, basis].tocsc())
    except RuntimeError:            # exactly singular
        return None, False
    z = np.zeros(n)
    z[basis] = lu.solve(b)
    scale = 1.0 + np.abs(b).max(initial=0.0)
    if not np.all(np.isfinite(z)) or z.min() < -1e-9 * (1.0 + np.abs(x).max()) \
            or np.abs(A @ z - b).max() > 1e-9 * scale:
        return None, False
    z = np.maximum(z, 0.0)
    if c @ z > c @ x + tol * (1.0 + abs(c @ x)):
        return None, False
    y = lu.solve(c[basis], trans="T")
    reduced = c - A.T @ y
    certified = bool(reduced.min(initial=0.0) >= -1e-9 * (1.0 + np.abs(c).max(initial=0.0)))
    return z, certified


def karmarkar(c, A, b, alpha: float = 0.99, step: str = "long", sigma: float | None = None,
              big_m: float | None = None, tol: float = 1e-9, max_iter: int = 500,
              scale: bool = True, polish: bool = True, restarts: int = 4) -> KarmarkarResult:
    """Solve min cᵀx s.t. A x = b, x ≥ 0 by Karmarkar's projective method.

    Args:
        c: (n,) costs; A: (m, n) dense or sparse; b: (m,).
        alpha: step length (fraction of the distance to the boundary for ``step="long"``, of
            the inscribed radius for ``"classical"``; Karmarkar's ¼).
        sigma: plausible bound on Σx (default: 1000·(1 + ‖A⁺b‖₁) after scaling, at least n).
        big_m: weight of the artificial column relative to max|c| (default 1e4·n).
        tol: relative gap (and polish) tolerance; max_iter: projective steps per attempt.
        scale: equilibrate rows and columns first; polish: finish on a vertex when possible.
        restarts: attempts with σ and M enlarged ×100 when the σ row binds or the artificial
            stays.
    """
    _check(alpha, step)
    t0 = time.perf_counter()
    A = sp.csr_matrix(A, dtype=float)
    b = np.asarray(b, float).ravel()
    c = np.asarray(c, float).ravel()
    m, n = A.shape
    if n == 0:
        return KarmarkarResult(np.zeros(0), 0.0, OPTIMAL if not np.any(b) else INFEASIBLE, 0,
                               0.0, "no variables", False, 0, 0.0)
    rs, cs = equilibrate(A) if scale and A.nnz else (np.ones(m), np.ones(n))
    As = (sp.diags(rs) @ A @ sp.diags(cs)).tocsr()
    bs, c_s = rs * b, cs * c
    cmax = max(np.abs(c_s).max(initial=0.0), 1e-300)
    cn = c_s / cmax if cmax > 1e-300 else c_s
    if sigma is None:
        if not m:
            x_ls = np.zeros(n)
        elif m * n <= 200_000:
            x_ls = np.linalg.lstsq(As.toarray(), bs, rcond=None)[0]
        else:
            x_ls = lsqr(As, bs, atol=1e-8, btol=1e-8, iter_lim=10 * (m + 10))[0]
        sigma = max(1e3 * (1.0 + np.abs(x_ls).sum()), float(n))
    else:
        sigma = float(sigma)
        if not sigma > 0:
            raise ConfigError(f"karmarkar sigma must be > 0 (a plausible bound on Σx), got "
                              f"{sigma}.")
    weight = 1e4 * n if big_m is None else float(big_m)
    groups = block_groups(As)
    total_it, attempt, prev_fun = 0, 0, None
    status, reason, x, gap = NUMERICAL, "", np.zeros(n), np.inf
    while True:
        can = _Canonical(As, bs, cn, sigma, weight, groups)
        w, it, gap, reason, ok = _iterate(can, alpha, step, tol, max_iter, sigma / n)
        total_it += it
        xs = can.x_of(w)
        art = 1.0 if reason.startswith("lower bound") else w[-1] * (n + 1)
        bound_binds = w[n] * (n + 1) < 1e-6
        fun_s = float(cn @ xs)
        if not ok:
            status = ITERATION_LIMIT if reason == "iteration limit" else NUMERICAL
            break
        if art > 1e-7:
            if attempt >= restarts:
                status, reason = INFEASIBLE, "the artificial variable does not vanish"
                break
        elif bound_binds:
            if prev_fun is not None and fun_s >= prev_fun - tol * (1.0 + abs(prev_fun)):
                status = OPTIMAL
                break
            if attempt >= restarts:
                status, reason = UNBOUNDED, "objective keeps falling as the bound σ grows"
                break
            prev_fun = fun_s
        else:
            status = OPTIMAL
            break
        attempt += 1
        sigma *= 100.0
        weight *= 100.0
    x = cs * xs
    polished = False
    if status in (OPTIMAL, NUMERICAL) and polish:
        z, certified = _polish(A, b, c, x, tol)
        if z is not None and (status == OPTIMAL or certified):
            x, polished = z, True
            status = OPTIMAL if certified or gap >= -10 * tol else status
    if status == OPTIMAL and not polished and gap < -10 * tol:
        status, reason = NUMERICAL, "the iterate drifted off Ãw = 0 (bound above objective)"
    return KarmarkarResult(x=x, fun=float(c @ x), status=status, iterations=total_it,
                           gap=float(gap), stop_reason=reason + (", polished to a vertex"
                                                                 if polished else ""),
                           polished=polished, restarts=attempt, sigma=sigma)
